#!/usr/bin/env bash
# points_vs_matplotlib.sh [BUILD_DIR] [BASELINE_NDRENDER]: point clouds of 10⁴, 10⁵ and 10⁶ points
# in 8-D (four Gaussian clusters, a class column), 2.5 px dots coloured by class, FRAMES frames
# (default 5) of a turn at 1920×1080, PNG frames; whole processes timed by hyperfine in one run:
#   ndrender render of a scene reading the points' CSV, on every core (two frames in flight);
#   the matplotlib script a Python user writes (tests/bench/matplotlib_points.py: numpy rotation,
#     one scatter and one savefig per frame, one core), reading the same points from .npy;
#   each also as a process of one frame; with BASELINE_NDRENDER, another build's executable too.
# Each process reads its points once and renders several frames, as a user's would. Two ratios:
#   whole process  matplotlib's FRAMES-frame process ÷ ndrender's (start-up and reading included:
#                  the CSV's parse weighs more the fewer frames a process renders);
#   per frame      the same for the cost of one more frame: (FRAMES-frame process − 1-frame
#                  process) ÷ (FRAMES − 1), for each side, so reading and start-up are left out.
# Targets: ≥ 20× matplotlib at 10⁶ points per frame, and a 10⁶-point frame in ≤ 60 ms on both
# cores (ndrender's per-frame time). Printed for wall time and for CPU time (user + system, from
# hyperfine): on a loaded machine the wall times wait for the cores, the CPU times much less.
# Needs hyperfine and python3-matplotlib.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
baseline=${2:-}
exe=$build/renderer/ndrender
frames=${FRAMES:-5}
command -v hyperfine >/dev/null || { echo "points_vs_matplotlib.sh: needs hyperfine" >&2; exit 2; }
/usr/bin/python3 -c "import matplotlib" 2>/dev/null ||
  { echo "points_vs_matplotlib.sh: needs python3-matplotlib" >&2; exit 2; }
[ -x "$exe" ] || { echo "points_vs_matplotlib.sh: no executable at $exe; build first" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmds=()
for count in 10000 100000 1000000; do
  /usr/bin/python3 - "$tmp" "$count" "$frames" <<'PY'
import json, sys
import numpy as np
tmp, count, frames = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
rng = np.random.default_rng(8)
centres = rng.normal(0, 1.5, (4, 8))
cls = rng.integers(0, 4, count)
x = centres[cls] + rng.normal(0, 0.4, (count, 8))
np.save(f"{tmp}/p{count}.npy", x)
np.save(f"{tmp}/c{count}.npy", cls)
with open(f"{tmp}/p{count}.csv", "w") as f:
    f.write(",".join(f"x{i}" for i in range(8)) + ",class\n")
    np.savetxt(f, np.column_stack([x, cls]), fmt=["%.6g"] * 8 + ["c%d"], delimiter=",")
for name, n_frames in (("scene", frames), ("one", 1)):
    scene = {"dim": 8, "animation": {"frames": n_frames}, "image": {"width": 1920, "height": 1080, "background": "#101014"},
             "camera": {"projection": "orthographic"},
             "objects": [{"shape": {"type": "points", "file": f"p{count}.csv", "color_by": "class"},
                          "style": {"vertex_radius": 2.5},
                          "keys": [{"frame": 0},
                                   {"frame": max(1, frames - 1),
                                    "rotations": [[0, 7, 45.8], [1, 6, 28.6]]}]}]}
    json.dump(scene, open(f"{tmp}/{name}{count}.json", "w"))
PY
  cmds+=(-n "ndrender_$count" "$exe render $tmp/scene$count.json -o $tmp/nd$count --clean -q"
         -n "ndrender_1frame_$count" "$exe render $tmp/one$count.json -o $tmp/nd1$count --clean -q"
         -n "matplotlib_$count" "/usr/bin/python3 $root/tests/bench/matplotlib_points.py $tmp/p$count.npy $tmp/c$count.npy $tmp/mpl$count --frames $frames"
         -n "matplotlib_1frame_$count" "/usr/bin/python3 $root/tests/bench/matplotlib_points.py $tmp/p$count.npy $tmp/c$count.npy $tmp/mpl1$count --frames 1")
  if [ -n "$baseline" ]; then
    cmds+=(-n "baseline_$count" "$baseline render $tmp/scene$count.json -o $tmp/base$count --clean -q"
           -n "baseline_1frame_$count" "$baseline render $tmp/one$count.json -o $tmp/base1$count --clean -q")
  fi
done
hyperfine -N --warmup 1 --runs "${RUNS:-3}" --export-json "$tmp/times.json" "${cmds[@]}"
/usr/bin/python3 - "$tmp" "$frames" <<'PY'
import json, sys
tmp, frames = sys.argv[1], int(sys.argv[2])
results = json.load(open(f"{tmp}/times.json"))["results"]
wall = {x["command"]: x["mean"] for x in results}
cpu = {x["command"]: x["user"] + x["system"] for x in results}
base = "baseline_10000" in wall
for title, r in (("wall time", wall), ("CPU time (user + system)", cpu)):
    per = lambda name, count: (r[f"{name}_{count}"] - r[f"{name}_1frame_{count}"]) / max(1, frames - 1)
    print(f"\n{title}:\n| points | ndrender, {frames} frames | matplotlib, {frames} frames | "
          "whole process | ndrender a frame (target at 10⁶: ≤ 60 ms) | matplotlib a frame | "
          "per frame (target at 10⁶: ≥ 20×) |"
          + (" baseline, whole process | baseline a frame |" if base else ""))
    print("|---|---|---|---|---|---|---|" + ("---|---|" if base else ""))
    for count in (10000, 100000, 1000000):
        nd, mpl = r[f"ndrender_{count}"], r[f"matplotlib_{count}"]
        nd1, mpl1 = per("ndrender", count), per("matplotlib", count)
        row = (f"| {count:,} | {nd:.3f} s | {mpl:.3f} s | {mpl / nd:.1f}× | {nd1 * 1e3:.1f} ms | "
               f"{mpl1 * 1e3:.0f} ms | {mpl1 / nd1:.1f}× |")
        if base:
            row += f" {r[f'baseline_{count}']:.3f} s | {per('baseline', count) * 1e3:.1f} ms |"
        print(row)
PY
