#!/usr/bin/env bash
# throughput_vs_cairo.sh [BUILD_DIR]: whole-process throughput of `ndrender render` with PNG
# frames against cairo doing the same, timed by hyperfine in the same run:
#   12-cube: 10 frames of tests/bench/cube12_1920.json (fitted, 1920×1920, 24 576 edges);
#            target: cairo's process time ≥ 5× ndrender's on one thread;
#   4-cube:  frames 0-29 of tests/bench/cube4_800.json (800×800, the animation png_vs_matplotlib.sh
#            times), and the same 30 frames at 1920×1920 (--width/--height); target ≥ 3×.
# For each: ndrender with --threads 1 (the comparison), ndrender on every core (a second line),
# and BUILD_DIR/tests/bench/cairo_frames, the same frames drawn by cairo in one process on one
# thread (tests/bench/cairo_frames.cpp names what each side does). The targets are checked on
# process time, the mean CPU time (user + system) of each process: on this shared 2-core machine
# the wall time of a run depends on what else runs meanwhile (hyperfine times one command's runs
# after the other's, so the load drifts between them), its CPU time much less. The wall-time
# ratios are printed too, and ndrender on every core is compared by wall time (its CPU time is
# spread over the cores). RUNS (default 3) runs of each after one warm-up. Needs hyperfine (Debian's; setup.sh
# --tests installs it) and a build of the ndrender and cairo_frames targets.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
exe=$build/renderer/ndrender
cairo=$build/tests/bench/cairo_frames
command -v hyperfine >/dev/null || { echo "throughput_vs_cairo.sh: needs hyperfine" >&2; exit 2; }
[ -x "$exe" ] || { echo "throughput_vs_cairo.sh: no executable at $exe; build first" >&2; exit 2; }
[ -x "$cairo" ] ||
  { echo "throughput_vs_cairo.sh: no $cairo; build the cairo_frames target" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$root"

case_() {  # case_ NAME SCENE FRAMES [EXTRA ARGS…]: ndrender on one thread, on every core, cairo
  local name=$1 scene=$2 frames=$3
  shift 3
  local extra="$*"
  echo "== $name: $scene --frames $frames $extra"
  hyperfine -N --warmup 1 --runs "${RUNS:-3}" --export-json "$tmp/$name.json" \
    -n ndrender_1_thread "$exe render $scene --frames $frames $extra --threads 1 -q --clean -o $tmp/$name-nd1" \
    -n ndrender_all_cores "$exe render $scene --frames $frames $extra -q --clean -o $tmp/$name-nd" \
    -n cairo "$cairo $scene --frames $frames $extra -o $tmp/$name-cairo"
}

case_ cube12_1920 tests/bench/cube12_1920.json 0-9
case_ cube4_800 tests/bench/cube4_800.json 0-29
case_ cube4_1920 tests/bench/cube4_800.json 0-29 --width 1920 --height 1920

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
/usr/bin/python3 - "$tmp" <<'PY'
import json, os, sys
tmp = sys.argv[1]
cases = [("cube12_1920", "12-cube, 10 frames, 1920×1920", 5),
         ("cube4_800", "4-cube, 30 frames, 800×800", 3),
         ("cube4_1920", "4-cube, 30 frames, 1920×1920", 3)]
folders = {"ndrender_1_thread": "nd1", "ndrender_all_cores": "nd", "cairo": "cairo"}
def size(name, who):
    d = os.path.join(tmp, f"{name}-{folders[who]}")
    return sum(os.path.getsize(os.path.join(d, f)) for f in os.listdir(d) if f.endswith(".png"))
verdicts = []
print("\n| case | process | wall time | CPU time | cairo ÷ it (wall) | cairo ÷ it (CPU) | PNG bytes |")
print("|---|---|---|---|---|---|---|")
for name, label, target in cases:
    r = {x["command"]: x for x in json.load(open(f"{tmp}/{name}.json"))["results"]}
    cpu = {k: v["user"] + v["system"] for k, v in r.items()}
    for who, x in r.items():
        print(f"| {label} | {who} | {x['mean']:.3f} ± {x['stddev'] or 0:.3f} s | {cpu[who]:.3f} s"
              f" | {r['cairo']['mean'] / x['mean']:.2f}× | {cpu['cairo'] / cpu[who]:.2f}×"
              f" | {size(name, who):,} |")
    ratio = cpu["cairo"] / cpu["ndrender_1_thread"]
    wall = r["cairo"]["mean"] / r["ndrender_1_thread"]["mean"]
    verdicts.append(f"target: {label}, cairo's process time >= {target}x ndrender's on one thread: "
                    f"{ratio:.2f}x {'PASS' if ratio >= target else 'FAIL'} (wall time: {wall:.2f}x)")
    both = r["cairo"]["mean"] / r["ndrender_all_cores"]["mean"]
    verdicts.append(f"        ndrender on every core, wall time against cairo's: {both:.2f}x")
print()
print("\n".join(verdicts))
PY
