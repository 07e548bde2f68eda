#!/usr/bin/env bash
# slurm_test.sh NDRENDER SOURCE_DIR: the farm front end on a real, throwaway single-node Slurm.
#
#   1. start munged + slurmctld + slurmd on localhost (renderer/tools/slurm_local.sh); an EXIT
#      trap stops them by their recorded PIDs whatever happens, and the test fails if any process
#      of that cluster is still alive afterwards;
#   2. render tests/farm/tiny_animation.json once in one process (the reference);
#   3. render it with slurm_render.sh as a 4-task array plus the dependent assembly job (with the
#      glTF export): every frame, the GIF and the glTF must be byte-identical to the reference
#      (PNG, GIF and GLB bytes are deterministic);
#   4. render it again into a fresh folder, with shard 2 stalled after its first frame (leaving a
#      half-written temporary, as a kill during a write would), scancel that array index part-way:
#      the assembly job must be cancelled, `frames --check` must name the missing frames;
#      then re-queue it (the same slurm_render.sh command resubmits only shard 2): the animation
#      must complete, identical to the reference, the frame done before the kill not redone, and
#      no temporary file left;
#   5. as 4, with a 2-task array whose shard 1 Slurm itself re-queues part-way (scontrol requeue,
#      what it does after a node failure): the original assembly job must then complete;
#   6. a task that exits 0 but lost a frame: the assembly job must fail, naming the frame.
# All of it under a hostname that does not resolve (below), as in a fresh chroot.
#
# Exit 77 (ctest SKIP_RETURN_CODE) only when Slurm is not installed or we are not root.
# NDR_SLURM_TEST_KEEP=1 keeps the work folder (frames, Slurm logs) even when the test passes.
set -euo pipefail

ndrender=$(realpath "${1:?usage: slurm_test.sh NDRENDER SOURCE_DIR}")
src=$(realpath "${2:?usage: slurm_test.sh NDRENDER SOURCE_DIR}")
tools=$src/renderer/tools
scene=$src/tests/farm/tiny_animation.json
t_start=$SECONDS

if ! command -v slurmctld >/dev/null && [ ! -x /usr/sbin/slurmctld ]; then
  echo "SKIP: slurmctld is not installed (apt-get install slurm-wlm munge; renderer/tools/setup.sh --tests does)"
  exit 77
fi
if [ "$(id -u)" != 0 ]; then
  echo "SKIP: the local Slurm needs root (munged runs as user munge, slurmd as root)"
  exit 77
fi

# The machine's own name must not matter (a fresh chroot or a container whose /etc/hosts lacks it):
# where it can, the test runs in a UTS namespace of its own whose hostname resolves nowhere
# (unshare --uts, as root; the machine's hostname is not touched).
if [ -z "${NDR_SLURM_TEST_HOSTNAME:-}" ] && unshare --uts true 2>/dev/null; then
  export NDR_SLURM_TEST_HOSTNAME=ndr-farm-test-unresolvable
  exec unshare --uts -- bash -c 'hostname "$NDR_SLURM_TEST_HOSTNAME" && exec "$0" "$@"' "$0" "$@"
fi

work=$(mktemp -d /tmp/ndr-slurm-test.XXXXXX)
chmod 0755 "$work"  # munged runs as user munge and must reach its socket folder inside
slurm_dir=$work/slurm
step() { printf '[slurm_test %3ds] %s\n' $((SECONDS - t_start)) "$*"; }
fail() { echo "FAIL: $*" >&2; exit 1; }

cleanup() {
  local rc=$? left
  trap - EXIT
  if [ $rc != 0 ] && [ -d "$slurm_dir/log" ]; then
    for f in "$work"/run*/slurm-logs/*.out; do [ -f "$f" ] && { echo "=== $f"; tail -n 20 "$f"; }; done >&2
    echo "=== slurmctld.log" >&2; tail -n 30 "$slurm_dir/log/slurmctld.log" >&2 || true
  fi
  [ "${NDR_SLURM_TEST_KEEP:-0}" = 1 ] && cp -r "$slurm_dir/log" "$work/slurm-log" 2>/dev/null
  "$tools/slurm_local.sh" stop "$slurm_dir" || rc=1
  # Nothing of this cluster may be left: not the daemons (by their PIDs), nor any job process.
  for pid in ${daemon_pids:-}; do
    if kill -0 "$pid" 2>/dev/null; then echo "FAIL: daemon pid $pid still running" >&2; rc=1; fi
  done
  left=$(SLURM_LOCAL_KEEP=1 "$tools/slurm_local.sh" leftovers "$slurm_dir")
  if [ -n "$left" ]; then echo "FAIL: processes left running: $left" >&2; rc=1; fi
  if [ $rc = 0 ] && [ "${NDR_SLURM_TEST_KEEP:-0}" != 1 ]; then rm -rf "$work"; else echo "(work folder kept: $work)" >&2; fi
  step "done, exit $rc"
  exit $rc
}
trap cleanup EXIT
trap 'exit 143' TERM INT HUP  # a killed test (ctest TIMEOUT, Ctrl-C) still runs the cleanup

# Shards must come from the jobs, never from an environment this test happens to run in.
unset SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_TASK_MIN SLURM_ARRAY_TASK_MAX SLURM_ARRAY_TASK_STEP

step "starting a local Slurm in $slurm_dir (hostname $(hostname): $(getent hosts "$(hostname)" >/dev/null && echo resolves || echo "does not resolve"))"
eval "$("$tools/slurm_local.sh" start "$slurm_dir")"  # exports SLURM_CONF
daemon_pids=$(cat "$slurm_dir"/{munged,slurmctld,slurmd}.pid)

step "reference: one process renders every frame"
"$ndrender" render "$scene" -o "$work/ref" --gif >/dev/null
mapfile -t ref_frames < <(cd "$work/ref" && ls frame_*.png)
[ ${#ref_frames[@]} = 10 ] || fail "the reference has ${#ref_frames[@]} frames, expected 10"
ref_gif=$(cd "$work/ref" && ls ./*.gif 2>/dev/null | head -n 1 || true)
ref_gif=${ref_gif#./}

# The tasks run ndrender through this wrapper. With NDR_TEST_CHECK_ENV=I/N, shard I checks that
# the Slurm environment alone names the shard the script passes explicitly (one task suffices,
# and each ndrender start costs ≈0.5 s of CPU); with NDR_TEST_STALL_SHARD=I/N
# it stalls that shard once, after its first frame; with NDR_TEST_LOSE_FRAME=F a shard deletes
# frame F after rendering and still exits 0.
wrapper=$work/ndrender-task
cat >"$wrapper" <<EOF
#!/usr/bin/env bash
set -euo pipefail
real=$(printf %q "$ndrender")
if [ "\$1" = render ]; then
  scene=\$2 shard="" out=""
  args=("\$@")
  for ((i = 0; i < \${#args[@]}; ++i)); do
    case \${args[i]} in --shard) shard=\${args[i+1]} ;; -o) out=\${args[i+1]} ;; esac
  done
  if [ "\${NDR_TEST_CHECK_ENV:-}" = "\$shard" ] && [ -n "\$shard" ] &&
     [ "\${SLURM_ARRAY_TASK_COUNT:-}" = "\${shard#*/}" ]; then
    # Without --shard, SLURM_ARRAY_TASK_ID/COUNT alone must select frames I, I+N, … (10 frames).
    expected=\$(for ((f = \${shard%/*}; f < 10; f += \${shard#*/})); do echo \$f; done)
    actual=\$("\$real" frames "\$scene" -o "\$out" | cut -d' ' -f1)
    [ "\$actual" = "\$expected" ] ||
      { echo "wrapper: the Slurm environment selects frames \$actual, not those of --shard \$shard" >&2; exit 9; }
    touch "\$out/../env-checked"
  fi
  if [ -n "\$shard" ] && [ "\$shard" = "\${NDR_TEST_STALL_SHARD:-}" ] && [ ! -e "\$out/../stalled" ]; then
    mapfile -t mine < <("\$real" frames "\$scene" -o "\$out" --shard "\$shard")
    "\$real" render "\$scene" -o "\$out" --frames "\${mine[0]%% *}" --shard 0/1 --resume
    # What a kill in the middle of writing the next frame leaves: a half-written temporary,
    # named as AtomicFile names it (six random letters and digits).
    next=\${mine[1]#* }
    head -c 100 "\${mine[0]#* }" >"\$(dirname "\$next")/.\$(basename "\$next" .png).k3Xq9Z.tmp.png"
    touch "\$out/../stalled"
    sleep 300  # until scancel
  fi
  if [ -n "\$shard" ] && [ -n "\${NDR_TEST_LOSE_FRAME:-}" ]; then
    # A task that "succeeds" but loses a frame (say, to a node's failing disk).
    "\$real" "\$@"
    rm -f "\$out/frame_\$(printf %04d "\$NDR_TEST_LOSE_FRAME").png"
    exit 0
  fi
fi
exec "\$real" "\$@"
EOF
chmod +x "$wrapper"

expect_identical() {  # expect_identical DIR: every frame (and the GIF) as in the reference
  local dir=$1 f
  for f in "${ref_frames[@]}"; do
    [ -f "$dir/$f" ] || fail "$dir/$f is missing"
    cmp -s "$work/ref/$f" "$dir/$f" || fail "$dir/$f differs from the single-process render"
  done
  [ "$(cd "$dir" && ls frame_*.png | wc -l)" = ${#ref_frames[@]} ] || fail "$dir has extra frames"
  if [ -n "$ref_gif" ]; then
    cmp -s "$work/ref/$ref_gif" "$dir/$ref_gif" || fail "$dir/$ref_gif is missing or differs from the reference GIF"
  fi
  local temps
  temps=$(find "$dir" -name '*.tmp*')
  [ -z "$temps" ] || fail "temporary files left: $temps"
}

job_state() { scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 | sort -u | paste -sd, ; }

step "run 1: a 4-task array and the assembly job"
NDR_TEST_CHECK_ENV=3/4 "$tools/slurm_render.sh" --ndrender "$wrapper" -n 4 --gltf "$work/run1/anim.glb" \
  --video "$work/run1/anim.mp4" --wait \
  "$scene" "$work/run1" >"$work/run1.ids" || fail "slurm_render.sh --wait failed"
source "$work/run1.ids"
[ "$(job_state "$ARRAY_JOB")" = COMPLETED ] || fail "array job $ARRAY_JOB: $(job_state "$ARRAY_JOB")"
expect_identical "$work/run1"
[ -e "$work/env-checked" ] || fail "task 3 did not check the shard its Slurm environment selects"
"$ndrender" export gltf "$scene" -o "$work/ref/anim.glb" >/dev/null
cmp -s "$work/ref/anim.glb" "$work/run1/anim.glb" || fail "the assembly job's glTF differs from a direct export"
# The assembly job's video: every frame of the animation, at the scene's 10 fps.
video_frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,r_frame_rate \
  -of csv=p=0 "$work/run1/anim.mp4") || fail "the assembly job wrote no readable video"
[ "$video_frames" = "10/1,10" ] || fail "the assembly job's video: $video_frames (expected 10/1,10)"
step "run 1: 10 frames, the GIF and the glTF byte-identical to the single-process render; the video has 10 frames"

step "run 2: shard 2 stalls after its first frame; scancel that index part-way"
mkdir -p "$work/run2"
NDR_TEST_STALL_SHARD=2/4 "$tools/slurm_render.sh" --ndrender "$wrapper" -n 4 "$scene" "$work/run2/frames" >"$work/run2.ids"
source "$work/run2.ids"
for _ in $(seq 600); do [ -e "$work/run2/stalled" ] && break; sleep 0.1; done
[ -e "$work/run2/stalled" ] || fail "shard 2 did not reach its stall point within 60 s"
scancel "${ARRAY_JOB}_2"
for _ in $(seq 600); do [ -z "$(squeue -h -j "$ARRAY_JOB,$ASSEMBLY_JOB" 2>/dev/null)" ] && break; sleep 0.1; done
[ -z "$(squeue -h -j "$ARRAY_JOB,$ASSEMBLY_JOB")" ] || fail "jobs still queued 60 s after scancel"
[ "$(job_state "${ARRAY_JOB}_2")" = CANCELLED ] || fail "task ${ARRAY_JOB}_2: $(job_state "${ARRAY_JOB}_2")"
[ "$(job_state "$ASSEMBLY_JOB")" = CANCELLED ] ||
  fail "the assembly job must not run after a cancelled task; it is $(job_state "$ASSEMBLY_JOB")"
# Shard 2 of 10 frames is frames 2 and 6: 2 was done before the kill, 6 was not.
set +e
check=$("$ndrender" frames "$scene" -o "$work/run2/frames" --check 2>&1)
check_rc=$?
set -e
[ $check_rc = 1 ] || fail "frames --check exited $check_rc on an incomplete animation: $check"
grep -q "^missing 6 " <<<"$check" || fail "frames --check does not name frame 6: $check"
[ "$(grep -c '^missing' <<<"$check")" = 1 ] || fail "frames --check names other frames than 6: $check"
[ -n "$(find "$work/run2/frames" -name '.frame_0006.*.tmp.png')" ] || fail "the stalled task left no temporary"
done_before=$(stat -c '%i %Y.%y' "$work/run2/frames/frame_0002.png")
step "run 2: task cancelled, assembly cancelled, frames --check names frame 6"

step "run 2: re-queue (the same command submits only the shards with missing frames)"
NDR_TEST_STALL_SHARD=2/4 "$tools/slurm_render.sh" --ndrender "$wrapper" -n 4 --wait "$scene" "$work/run2/frames" \
  >"$work/run2-requeue.ids" 2>"$work/run2-requeue.err" || { cat "$work/run2-requeue.err" >&2; fail "re-queued run failed"; }
grep -q "shards 2 of 4" "$work/run2-requeue.err" || fail "expected only shard 2 resubmitted: $(cat "$work/run2-requeue.err")"
expect_identical "$work/run2/frames"
[ "$(stat -c '%i %Y.%y' "$work/run2/frames/frame_0002.png")" = "$done_before" ] ||
  fail "frame 2 was rendered again; a resumed shard must redo only its missing frames"
step "run 2: complete and byte-identical; frame 2 kept, no temporaries left"

step "run 3: shard 1 of 2 stalls; Slurm re-queues it part-way (scontrol requeue, as after a node failure)"
mkdir -p "$work/run3"
NDR_TEST_STALL_SHARD=1/2 "$tools/slurm_render.sh" --ndrender "$wrapper" -n 2 "$scene" "$work/run3/frames" >"$work/run3.ids"
source "$work/run3.ids"
for _ in $(seq 600); do [ -e "$work/run3/stalled" ] && break; sleep 0.1; done
[ -e "$work/run3/stalled" ] || fail "shard 1 did not reach its stall point within 60 s"
done_before=$(stat -c '%i %Y.%y' "$work/run3/frames/frame_0001.png")
scontrol requeue "${ARRAY_JOB}_1"
# A re-queued job is held for about two minutes (Slurm's fixed requeue delay, Reason=BeginTime);
# release it once it is pending again (an update before the requeue has finished is lost), but
# not within the second of the requeue: slurmd revokes the old launch credential with a timestamp
# in whole seconds, and refuses a new launch whose credential carries the same second ("Job
# credential revoked", seen on a loaded machine), which cancels the assembly job.
for _ in $(seq 600); do
  reason=$(squeue -h -j "${ARRAY_JOB}_1" -o '%T %r' 2>/dev/null || true)
  case $reason in
    "PENDING BeginTime") sleep 2; scontrol update JobId="${ARRAY_JOB}_1" StartTime=now ;;
    RUNNING*|"") break ;;
  esac
  sleep 0.1
done
for _ in $(seq 600); do [ -z "$(squeue -h -j "$ARRAY_JOB,$ASSEMBLY_JOB" 2>/dev/null)" ] && break; sleep 0.1; done
[ -z "$(squeue -h -j "$ARRAY_JOB,$ASSEMBLY_JOB")" ] || fail "jobs still queued 60 s after the requeue"
# The same assembly job, still waiting on afterok, ran once the re-queued task had succeeded.
[ "$(job_state "$ASSEMBLY_JOB")" = COMPLETED ] || fail "assembly job $ASSEMBLY_JOB: $(job_state "$ASSEMBLY_JOB")"
[ "$(scontrol show job "${ARRAY_JOB}_1" | grep -o 'Restarts=[0-9]*')" = Restarts=1 ] ||
  fail "task ${ARRAY_JOB}_1 was not restarted by Slurm"
expect_identical "$work/run3/frames"
[ "$(stat -c '%i %Y.%y' "$work/run3/frames/frame_0001.png")" = "$done_before" ] ||
  fail "frame 1 was rendered again; a re-queued shard must redo only its missing frames"
step "run 3: the original assembly completed; byte-identical, frame 1 kept, no temporaries left"

step "run 4: a task succeeds but loses frame 4; the assembly job must fail and name it"
set +e
NDR_TEST_LOSE_FRAME=4 "$tools/slurm_render.sh" --ndrender "$wrapper" -n 1 --no-gif --wait "$scene" "$work/run4" \
  >"$work/run4.ids" 2>"$work/run4.err"
rc=$?
set -e
source "$work/run4.ids"
[ $rc = 1 ] || fail "slurm_render.sh --wait exited $rc with a frame missing: $(cat "$work/run4.err")"
[ "$(job_state "$ASSEMBLY_JOB")" = FAILED ] || fail "assembly job $ASSEMBLY_JOB: $(job_state "$ASSEMBLY_JOB")"
grep -q "^missing 4 $work/run4/frame_0004.png" "$work/run4.err" ||
  fail "the assembly job's failure does not name frame 4: $(cat "$work/run4.err")"
step "run 4: the assembly job failed, naming frame 4"
