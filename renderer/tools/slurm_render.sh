#!/usr/bin/env bash
# slurm_render.sh: render an animation on a Slurm cluster as a job array, one task a shard, then
# check and assemble it in a dependent job.
#
#   renderer/tools/slurm_render.sh [options] SCENE [OUTDIR]
#
#   1. array job  `sbatch --array=0-(N-1)`: task I runs
#        ndrender frames SCENE -o OUTDIR --shard I/N --clean     (if a killed task left temporaries)
#        ndrender render SCENE -o OUTDIR --shard I/N --resume    (frames I, I+N, …; done ones skipped)
#   2. assembly job `--dependency=afterok:<array>`: runs
#        ndrender frames SCENE -o OUTDIR --check --clean         (fails naming every missing frame)
#        ndrender render SCENE -o OUTDIR --resume --gif          (renders nothing; builds the GIF)
#        ndrender render SCENE -o OUTDIR --resume --video FILE   (only with --video FILE: the
#                                                                 video of the frames on disk)
#        ndrender export gltf SCENE -o FILE                      (only with --gltf FILE)
#
# Run it again with the same arguments to finish an animation after a task failed or was
# cancelled: it submits only the shards that still have missing frames (each redoes only those),
# then a new assembly job. Slurm re-queues tasks of failed nodes by itself; the assembly job then
# still waits for them.
#
# Every path is made absolute, so the jobs work on any node of a cluster whose nodes all see the
# scene, the output folder and ndrender at the same paths (a shared file system).
#
# Options:
#   -n, --shards N         number of array tasks (default 4)
#   --frames A-B           only these frames (inclusive; also "A-" and "A")
#   --format png|exr       frame file format (render --format; default png)
#   --gltf FILE            also export the animation as glTF in the assembly job
#   --video FILE           also assemble FILE.mp4|.webm|.mov|.gif from the frames in that job
#   --no-gif               do not build the GIF preview
#   --ndrender PATH        the ndrender executable (default: $NDRENDER, else build/renderer/ndrender
#                          of this checkout, else ndrender on PATH)
#   --max-running K        at most K tasks at once (--array=…%K)
#   --cpus-per-task C      CPUs per task, and render threads per task (default 1)
#   --log-dir DIR          Slurm output files (default OUTDIR/slurm-logs)
#   --sbatch-arg ARG       extra sbatch argument for both jobs, repeatable
#                          (e.g. --sbatch-arg=--partition=render --sbatch-arg=--time=2:00:00)
#   --all                  submit every shard, even those whose frames are all done
#   --wait                 wait until the assembly job has ended; exit 0 only if it completed
#   --dry-run              print what would be submitted, submit nothing
#
# Prints the job ids as shell assignments on stdout (ARRAY_JOB=…, ASSEMBLY_JOB=…), everything else
# on stderr. OUTDIR defaults to out/<scene name> (as for `ndrender render`), made absolute.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)

say() { echo "[slurm_render] $*" >&2; }
die() { say "error: $*"; exit 2; }
absolute() { case $1 in /*) printf '%s\n' "$1" ;; *) printf '%s\n' "$PWD/$1" ;; esac; }

shards=4 frames="" format=png gltf="" video="" gif=1 ndrender=${NDRENDER:-} max_running="" cpus=1 log_dir="" all=0
wait_for_it=0 dry_run=0
sbatch_args=()
positional=()
while [ $# -gt 0 ]; do
  case $1 in
    -n|--shards) shards=${2:?}; shift 2 ;;
    --shards=*) shards=${1#*=}; shift ;;
    --frames) frames=${2:?}; shift 2 ;;
    --frames=*) frames=${1#*=}; shift ;;
    --format) format=${2:?}; shift 2 ;;
    --format=*) format=${1#*=}; shift ;;
    --gltf) gltf=${2:?}; shift 2 ;;
    --gltf=*) gltf=${1#*=}; shift ;;
    --video) video=${2:?}; shift 2 ;;
    --video=*) video=${1#*=}; shift ;;
    --no-gif) gif=0; shift ;;
    --ndrender) ndrender=${2:?}; shift 2 ;;
    --ndrender=*) ndrender=${1#*=}; shift ;;
    --max-running) max_running=${2:?}; shift 2 ;;
    --max-running=*) max_running=${1#*=}; shift ;;
    --cpus-per-task) cpus=${2:?}; shift 2 ;;
    --cpus-per-task=*) cpus=${1#*=}; shift ;;
    --log-dir) log_dir=${2:?}; shift 2 ;;
    --log-dir=*) log_dir=${1#*=}; shift ;;
    --sbatch-arg) sbatch_args+=("${2:?}"); shift 2 ;;
    --sbatch-arg=*) sbatch_args+=("${1#*=}"); shift ;;
    --all) all=1; shift ;;
    --wait) wait_for_it=1; shift ;;
    --dry-run) dry_run=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    --) shift; positional+=("$@"); break ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *) positional+=("$1"); shift ;;
  esac
done
[ ${#positional[@]} -ge 1 ] && [ ${#positional[@]} -le 2 ] || die "expected SCENE [OUTDIR] (see --help)"
[[ $shards =~ ^[1-9][0-9]*$ ]] || die "--shards '$shards': expected a whole number ≥ 1"
[[ $format =~ ^(png|exr)$ ]] || die "--format '$format': expected png or exr"
[[ $cpus =~ ^[1-9][0-9]*$ ]] || die "--cpus-per-task '$cpus': expected a whole number ≥ 1"
[ -z "$max_running" ] || [[ $max_running =~ ^[1-9][0-9]*$ ]] || die "--max-running '$max_running': expected a whole number ≥ 1"

if [ -z "$ndrender" ]; then
  if [ -x "$root/build/renderer/ndrender" ]; then ndrender=$root/build/renderer/ndrender
  else ndrender=$(command -v ndrender) || die "no ndrender found; pass --ndrender PATH"; fi
fi
case $ndrender in */*) ndrender=$(absolute "$ndrender") ;; *) ndrender=$(command -v "$ndrender") ;; esac
[ -x "$ndrender" ] || die "--ndrender '$ndrender' is not executable"
scene=$(absolute "${positional[0]}")
[ -f "$scene" ] || die "scene '$scene' does not exist"
if [ ${#positional[@]} = 2 ]; then
  outdir=$(absolute "${positional[1]}")
else
  # The render command's default folder, as `ndrender frames` reports it.
  first_path=$("$ndrender" frames "$scene" --shard 0/1 | head -n 1 | cut -d' ' -f2-)
  outdir=$(absolute "$(dirname "$first_path")")
fi
[ -n "$gltf" ] && gltf=$(absolute "$gltf")
[ -n "$video" ] && video=$(absolute "$video")
log_dir=$(absolute "${log_dir:-$outdir/slurm-logs}")
range_args=(--format "$format")
[ -n "$frames" ] && range_args+=(--frames "$frames")

for tool in sbatch squeue scontrol; do
  command -v "$tool" >/dev/null || die "$tool not found: this script needs the Slurm client commands"
done

# Which shards still have work? A frame belongs to shard (frame − first) mod N, where first is
# the range's first frame. One ndrender call (`--shard 0/1`: the whole range, even when this
# script itself runs inside a job array); it also validates --frames against the scene.
first=${frames%%-*}
first=${first:-0}
missing=$("$ndrender" frames "$scene" -o "$outdir" "${range_args[@]}" --shard 0/1 --missing)
missing_count=$(grep -c . <<<"$missing" || true)
if [ $all = 1 ]; then
  todo=$(seq 0 $((shards - 1)))
else
  todo=$(while read -r f _; do [ -n "$f" ] && echo $(((f - first) % shards)); done <<<"$missing" | sort -nu)
fi
# --array takes a list: "0-3" when all are due, else e.g. "2,5".
if [ -n "$todo" ]; then
  if [ "$(wc -l <<<"$todo")" = "$shards" ]; then array_spec="0-$((shards - 1))"
  else array_spec=$(paste -sd, <<<"$todo"); fi
  [ -n "$max_running" ] && array_spec+="%$max_running"
fi

q() { printf '%q' "$1"; }
nd=$(q "$ndrender") sc=$(q "$scene") od=$(q "$outdir") range=" --format $format"
[ -n "$frames" ] && range+=" --frames $(q "$frames")"
task_script="#!/bin/bash
# one shard of $sc
set -euo pipefail
shard=\"\$SLURM_ARRAY_TASK_ID/$shards\"  # explicit, so a resubmitted single index keeps its shard
# A task killed while writing leaves temporaries; only this shard writes its frames, so it may
# remove its own before it starts (skipped, and so costs nothing, when there are none at all).
if compgen -G $(q "$outdir")'/.frame_*.tmp.*' >/dev/null; then
  $nd frames $sc -o $od$range --shard \"\$shard\" --clean
fi
exec $nd render $sc -o $od$range --shard \"\$shard\" --resume --threads $cpus
"
assembly_script="#!/bin/bash
# check and assemble $sc
set -euo pipefail
# Not a shard: the whole range, even if the submitting shell was inside a job array.
unset SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_TASK_MIN SLURM_ARRAY_TASK_MAX SLURM_ARRAY_TASK_STEP
$nd frames $sc -o $od$range --check --clean
"
[ $gif = 1 ] && assembly_script+="$nd render $sc -o $od$range --resume --gif
"
[ -n "$video" ] && assembly_script+="$nd render $sc -o $od$range --resume --video $(q "$video")
"
[ -n "$gltf" ] && assembly_script+="$nd export gltf $sc -o $(q "$gltf")${frames:+ --frames $(q "$frames")}
"

name=ndr-$(basename "${scene%.*}")
common=(--parsable --export=ALL --chdir="$outdir" "${sbatch_args[@]}")
if [ $dry_run = 1 ]; then
  say "would create $outdir and $log_dir"
  if [ -n "$todo" ]; then
    say "would submit: sbatch ${common[*]} --job-name=$name --array=$array_spec --cpus-per-task=$cpus -o $log_dir/%A_%a.out <<'EOF'"
    printf '%s' "$task_script" >&2; say "EOF"
  fi
  say "would submit: sbatch ${common[*]} --job-name=$name-assemble --dependency=afterok:<array> --kill-on-invalid-dep=yes -o $log_dir/assemble-%j.out <<'EOF'"
  printf '%s' "$assembly_script" >&2; say "EOF"
  exit 0
fi

mkdir -p "$outdir" "$log_dir"
dependency=()
if [ -n "$todo" ]; then
  array_job=$(sbatch "${common[@]}" --job-name="$name" --array="$array_spec" --cpus-per-task="$cpus" \
                -o "$log_dir/%A_%a.out" <<<"$task_script")
  array_job=${array_job%%;*}  # --parsable prints "id" or "id;cluster"
  say "array job $array_job: shards $array_spec of $shards, $missing_count frames to render into $outdir"
  echo "ARRAY_JOB=$array_job"
  # afterok: only when every task succeeded; a failed or cancelled task cancels the assembly
  # (--kill-on-invalid-dep) instead of leaving it pending for ever.
  dependency=(--dependency="afterok:$array_job" --kill-on-invalid-dep=yes)
else
  say "every frame of $outdir exists already; submitting the assembly only"
fi
assembly_job=$(sbatch "${common[@]}" --job-name="$name-assemble" "${dependency[@]}" \
                 -o "$log_dir/assemble-%j.out" <<<"$assembly_script")
assembly_job=${assembly_job%%;*}
say "assembly job $assembly_job: check the frames$([ $gif = 1 ] && echo ", GIF preview")$([ -n "$gltf" ] && echo ", glTF $gltf"); log $log_dir/assemble-$assembly_job.out"
echo "ASSEMBLY_JOB=$assembly_job"

[ $wait_for_it = 1 ] || exit 0
while [ -n "$(squeue -h -j "$assembly_job" -o %T 2>/dev/null)" ]; do sleep 0.2; done
state=$(scontrol show job "$assembly_job" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 || true)
if [ "$state" = COMPLETED ]; then
  say "assembly job $assembly_job completed: $outdir is complete"
  exit 0
fi
say "assembly job $assembly_job ended ${state:-(state no longer known)}; run this command again to resubmit the shards with missing frames"
log_file=$log_dir/assemble-$assembly_job.out
if [ -s "$log_file" ]; then
  say "its log, $log_file:"
  tail -n 30 "$log_file" >&2
else
  say "it did not run (a task failed or was cancelled); task logs: $log_dir"
fi
exit 1
