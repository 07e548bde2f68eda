#!/usr/bin/env bash
# hypercube20.sh [BUILD_DIR [OLD_NDRENDER]]: one 1920×1080 frame of the 20-cube (scenes/hypercube_20d.json:
# 1 048 576 vertices, 10 485 760 edges), whole process, on every core, against its
# target (≤ 2 s wall on both cores, ≤ 1 GiB peak).
#
# Two ways of running it, because on a virtual machine the memory a process touches first costs
# very different amounts (a frame touches about 390 MB):
#   warm: back to back, after one warm-up run: the memory the run before freed is touched again;
#   cold: PAUSE seconds (default 10) before each run: by then the guest has handed the freed
#         memory back to the host (virtio-balloon free page reporting), and every page the run
#         touches first is a fault in the host too (about 1 ms per MiB here, 0.6 s of system time
#         a run). This is how a user who renders one frame now and then meets it.
# RUNS (default 5) runs of each; for each: wall time, CPU time (user + system) and peak resident
# memory of the process. The verdict is on the median wall time of each way. OLD_NDRENDER: an
# older build's executable, timed the same way in the same run (the speed-up is printed; it
# renders the scene from this checkout).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
exe=$build/renderer/ndrender
[ -x "$exe" ] || { echo "hypercube20.sh: no executable at $exe; build first" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$root"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
old=${2:-}
[ -z "$old" ] || [ -x "$old" ] || { echo "hypercube20.sh: $old is not an executable" >&2; exit 2; }
/usr/bin/python3 - "$exe" "$tmp" "${RUNS:-5}" "${PAUSE:-10}" "$old" <<'PY'
import os, statistics, sys, time
exe, tmp, runs, pause, old = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), sys.argv[5]

def run_once(exe=exe):
    """Wall s, CPU s and peak MiB of one `ndrender render` of the 20-cube."""
    out = os.path.join(tmp, "frames")
    start = time.perf_counter()
    pid = os.fork()
    if pid == 0:
        os.execv(exe, [exe, "render", "scenes/hypercube_20d.json", "-o", out, "-q", "--clean"])
    _, status, usage = os.wait4(pid, 0)
    wall = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit("hypercube20.sh: ndrender failed")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0

verdicts = []
for way in ("warm", "cold"):
    if way == "warm":
        run_once()  # the warm-up
    rows = []
    for _ in range(runs):
        if way == "cold":
            time.sleep(pause)
        rows.append(run_once())
    walls = [w for w, _, _ in rows]
    print(f"\n{way}: " + ", ".join(f"{w:.2f} s ({c:.2f} s CPU, {m:.0f} MiB)" for w, c, m in rows))
    median, peak = statistics.median(walls), max(m for _, _, m in rows)
    ok = median <= 2.0 and peak <= 1024
    print(f"{way}: median {median:.2f} s wall (max {max(walls):.2f} s), peak {peak:.0f} MiB; "
          f"target ≤ 2 s, ≤ 1 GiB: {'met' if ok else 'MISSED'}"
          f" ({2.0 / median:.2f}× inside the time)")
    verdicts.append(ok)
    if old:
        old_rows = []
        for _ in range(runs):
            if way == "cold":
                time.sleep(pause)
            old_rows.append(run_once(old))
        old_median = statistics.median(w for w, _, _ in old_rows)
        print(f"{way}, {old}: " + ", ".join(f"{w:.2f} s ({c:.2f} s CPU, {m:.0f} MiB)"
                                            for w, c, m in old_rows))
        print(f"{way}: this build is {old_median / median:.2f}× faster (median {old_median:.2f} s)")
sys.exit(0 if all(verdicts) else 1)
PY
