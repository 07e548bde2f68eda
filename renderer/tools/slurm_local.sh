#!/usr/bin/env bash
# slurm_local.sh: a throwaway single-node Slurm on localhost, for tests and for trying
# slurm_render.sh on one machine. Debian 12 (Slurm 22.05, munge), as root, no systemd needed.
#
#   renderer/tools/slurm_local.sh start [DIR]   write DIR/slurm.conf, start munged, slurmctld and
#                                               slurmd in the foreground-in-background, record their
#                                               PIDs in DIR/*.pid; prints "export SLURM_CONF=…"
#   renderer/tools/slurm_local.sh stop [DIR]    cancel every job, stop the daemons by their recorded
#                                               PIDs, make sure no process of this cluster is left,
#                                               remove DIR (keep it with SLURM_LOCAL_KEEP=1)
#   renderer/tools/slurm_local.sh leftovers [DIR]   PIDs of processes of this cluster still running
#
# DIR defaults to $SLURM_LOCAL_DIR, else /tmp/ndrender-slurm. It holds the config, state, spool,
# logs and munge's private socket; nothing is written to /etc. Ports 6817 (slurmctld) and 6818
# (slurmd), bound to 127.0.0.1 only. One such cluster per machine (one slurmd per host).
# The facts behind every config line: shared notes "slurm-local.md" (see the README).
set -Eeuo pipefail

cmd=${1:-}
BASE=${2:-${SLURM_LOCAL_DIR:-/tmp/ndrender-slurm}}
case $BASE in /*) ;; *) BASE=$PWD/$BASE ;; esac
CPUS=${SLURM_LOCAL_CPUS:-$(nproc)}
CONF=$BASE/slurm.conf
MSOCK=$BASE/munge/munge.socket.2
export SLURM_CONF=$CONF  # for the client commands (sinfo, squeue, scancel)

log() { echo "[slurm_local] $*" >&2; }

# wait_for SECONDS NAME CMD...: retry CMD until it succeeds; fail early if daemon NAME died.
wait_for() {
  local t=$1 what=$2; shift 2
  local end=$((SECONDS + t))
  until "$@" >/dev/null 2>&1; do
    if [ -f "$BASE/$what.pid" ] && ! kill -0 "$(cat "$BASE/$what.pid")" 2>/dev/null; then
      log "$what exited during startup"; return 1
    fi
    if ((SECONDS >= end)); then log "timeout waiting for $what"; return 1; fi
    sleep 0.1
  done
}

# start_bg NAME CMD...: run CMD in the background (it stays in the foreground: -D/-F), record its PID.
start_bg() {
  local name=$1; shift
  NDR_SLURM_LOCAL=$BASE "$@" >"$BASE/log/$name.out" 2>&1 &
  echo $! >"$BASE/$name.pid"
  log "started $name (pid $!)"
}

# "${NAMED_127[@]}" CMD...: CMD (exec'd, so the PID start_bg records is CMD's) in a UTS namespace
# of its own whose hostname is 127.0.0.1. With NoCtldInAddrAny/NoInAddrAny, slurmctld and slurmd bind to the address their
# hostname resolves to; a hostname that is an address resolves without any lookup, so the cluster
# starts where the machine's own name does not resolve (a fresh chroot or container whose
# /etc/hosts lacks it: "slurm_set_addr: Unable to resolve" and slurmctld exits) and still listens
# on 127.0.0.1 only. Its jobs see that hostname too; the machine's own is not touched.
NAMED_127=(unshare --uts -- sh -c 'hostname 127.0.0.1 && exec "$@"' sh)

node_idle() { [ "$(sinfo -h -n localhost -o %t)" = idle ]; }

dump_logs() {
  local f
  for f in "$BASE"/log/* "$BASE"/munge/munged.log; do
    [ -f "$f" ] && { echo "=== $f"; tail -n 20 "$f"; } >&2
  done
  return 0
}

# PIDs of this cluster's processes, found without matching names: the daemons carry
# NDR_SLURM_LOCAL=DIR (set by start_bg); slurmstepd (started by slurmd with a clean environment)
# and the job processes carry this cluster's SLURM_CONF, the jobs also its SLURM_CLUSTER_NAME.
# This script and its ancestors are never listed.
leftovers() {
  local f p exe ancestors=" " q=$BASHPID
  while [ -n "$q" ] && [ "$q" != 0 ]; do
    ancestors+="$q "
    q=$(awk '{print $4}' "/proc/$q/stat" 2>/dev/null) || break
  done
  {
    # grep exits 2 when a process vanished during the scan; that is not an error here.
    grep -lsxzF "NDR_SLURM_LOCAL=$BASE" /proc/[0-9]*/environ || true
    { grep -lsxzF "SLURM_CONF=$CONF" /proc/[0-9]*/environ || true; } |
      while read -r f; do
        p=${f#/proc/}; p=${p%/environ}
        exe=$(readlink "/proc/$p/exe" 2>/dev/null) || continue
        # Debian's binary is slurmstepd-wlm (slurmstepd is an alternatives link to it).
        if [[ ${exe##*/} == slurmstepd* ]] || grep -qsxzF "SLURM_CLUSTER_NAME=ndrlocal" "$f"; then
          echo "$f"
        fi
      done
  } | while read -r f; do
    p=${f#/proc/}; p=${p%/environ}
    [[ $ancestors == *" $p "* ]] || echo "$p"
  done | sort -un
  return 0
}

do_start() {
  for tool in munged slurmctld slurmd sbatch; do
    command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] || {
      log "$tool is not installed: apt-get install slurm-wlm munge (renderer/tools/setup.sh --tests does)"; exit 1; }
  done
  [ "$(id -u)" = 0 ] || { log "must run as root (munged runs as user munge, slurmd as root)"; exit 1; }
  if [ -e "$BASE/slurmctld.pid" ]; then log "$BASE is in use; run '$0 stop $BASE' first"; exit 1; fi
  if command -v ss >/dev/null && ss -Hltn 'sport = :6817 or sport = :6818' | grep -q .; then
    log "port 6817 or 6818 is in use: another Slurm runs on this machine"; exit 1
  fi
  trap 'dump_logs' ERR
  [ -s /etc/munge/munge.key ] || setpriv --reuid=munge --regid=munge --init-groups mungekey -c

  mkdir -p "$BASE"/{state,spool,log,munge}
  chmod 0755 "$BASE"
  chown munge:munge "$BASE/munge"; chmod 0755 "$BASE/munge"  # munged wants o+x on its socket dir
  if ! setpriv --reuid=munge --regid=munge --init-groups test -w "$BASE/munge"; then
    log "user munge cannot reach $BASE/munge: every folder above it needs o+x (mktemp -d makes 0700 ones)"
    exit 1
  fi
  cat >"$CONF" <<EOF
# Written by slurm_local.sh: one node, localhost only, no accounting, no cgroups.
ClusterName=ndrlocal
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=6817
SlurmdPort=6818
# Listen on 127.0.0.1 only, not on every interface: the daemons bind to the address of their own
# hostname, which NAMED_127 makes 127.0.0.1 (no name lookup at all).
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
# State dirs under DIR need no chown to a slurm user.
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$MSOCK
MpiDefault=none
# No cgroups: nothing under /sys/fs/cgroup is touched.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
# Per-CPU allocation, so 1-CPU array tasks run side by side.
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
# The node is idle as soon as slurmd registers.
ReturnToService=2
MailProg=/bin/true
# A cancelled task gets SIGTERM, then SIGKILL after this many seconds.
KillWait=5
StateSaveLocation=$BASE/state
SlurmdSpoolDir=$BASE/spool
SlurmctldPidFile=$BASE/slurmctld.daemon.pid
SlurmdPidFile=$BASE/slurmd.daemon.pid
SlurmctldLogFile=$BASE/log/slurmctld.log
SlurmdLogFile=$BASE/log/slurmd.log
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF

  # munged must not run as root; setpriv exec()s, so $! is munged itself.
  start_bg munged setpriv --reuid=munge --regid=munge --init-groups \
    /usr/sbin/munged -F -S "$MSOCK" --pid-file="$BASE/munge/munged.pid" \
    --log-file="$BASE/munge/munged.log" --seed-file="$BASE/munge/munged.seed"
  wait_for 10 munged bash -c "munge -S '$MSOCK' -n | unmunge -S '$MSOCK'"

  start_bg slurmctld "${NAMED_127[@]}" /usr/sbin/slurmctld -D -c -f "$CONF"  # -c: no old job state
  wait_for 20 slurmctld bash -c "scontrol ping | grep -q UP"

  # -N localhost: the node name does not depend on the machine's hostname resolving.
  start_bg slurmd "${NAMED_127[@]}" /usr/sbin/slurmd -D -N localhost -f "$CONF"
  wait_for 30 slurmd node_idle
  trap - ERR
  log "ready ($CPUS CPUs)"
  echo "export SLURM_CONF=$CONF"
}

# stop_pids NAME=PID...: TERM them all at once (each daemon takes ≈2 s to exit on TERM, so one
# after another would cost three times that), wait up to 10 s, then KILL what is left.
stop_pids() {
  local entry name pid alive
  for entry in "$@"; do kill -TERM "${entry#*=}" 2>/dev/null || true; done
  for _ in $(seq 100); do
    alive=0
    for entry in "$@"; do kill -0 "${entry#*=}" 2>/dev/null && alive=1; done
    [ $alive = 0 ] && break
    sleep 0.1
  done
  for entry in "$@"; do
    name=${entry%%=*}; pid=${entry#*=}
    if kill -0 "$pid" 2>/dev/null; then
      log "$name (pid $pid) ignored TERM; sending KILL"
      kill -KILL "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    fi
    log "stopped $name (pid $pid)"
  done
}

do_stop() {
  local name pid left status=0
  [ -d "$BASE" ] || { log "$BASE does not exist; nothing to stop"; return 0; }
  # Cancel the jobs first: stopping slurmd does not end running jobs' slurmstepd.
  if [ -f "$BASE/slurmctld.pid" ] && kill -0 "$(cat "$BASE/slurmctld.pid")" 2>/dev/null; then
    squeue -h -o %A 2>/dev/null | xargs -r scancel 2>/dev/null || true
    wait_for 30 "queue to drain" bash -c '[ -z "$(squeue -h 2>/dev/null)" ]' || true
  fi
  local daemons=()
  for name in slurmd slurmctld munged; do
    if [ -f "$BASE/$name.pid" ]; then daemons+=("$name=$(cat "$BASE/$name.pid")"); fi
  done
  [ ${#daemons[@]} = 0 ] || stop_pids "${daemons[@]}"
  # Anything of this cluster still alive (a job step that outlived its slurmd)?
  left=$(leftovers)
  if [ -n "$left" ]; then
    log "processes of this cluster still running: $(echo $left); stopping them"
    local entries=()
    for pid in $left; do entries+=("leftover=$pid"); done
    stop_pids "${entries[@]}"
    left=$(leftovers)
  fi
  for name in slurmd slurmctld munged; do
    if [ -f "$BASE/$name.pid" ] && kill -0 "$(cat "$BASE/$name.pid")" 2>/dev/null; then
      log "$name (pid $(cat "$BASE/$name.pid")) is still running"; status=1
    fi
  done
  if [ -n "$left" ]; then log "still running: $(echo $left)"; status=1; fi
  if [ $status = 0 ]; then
    rm -f "$BASE"/{slurmd,slurmctld,munged}.pid
    [ "${SLURM_LOCAL_KEEP:-0}" = 1 ] || rm -rf "$BASE"
  fi
  return $status
}

case $cmd in
  start) do_start ;;
  stop) do_stop ;;
  leftovers) leftovers ;;
  *) echo "usage: $0 start|stop|leftovers [DIR]" >&2; exit 2 ;;
esac
