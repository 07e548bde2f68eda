#!/usr/bin/env bash
# png_vs_matplotlib.sh [BUILD_DIR] [BASELINE_NDRENDER]: 120 PNG frames of a rotating 4-cube at
# 800×800 (tests/bench/cube4_800.json), whole processes timed by hyperfine (target: ≥ 10× matplotlib):
#   ndrender render, on every core and on one thread;
#   the matplotlib script a Python user writes for the same animation
#     (tests/bench/matplotlib_4cube.py: a LineCollection, savefig per frame; one core);
#   with BASELINE_NDRENDER, another build's executable (e.g. one that wrote PNG through
#     OpenImageIO) rendering the same scene, in the same run.
# Needs hyperfine and python3-matplotlib (apt-get install -y --no-install-recommends hyperfine
# python3-matplotlib). Prints hyperfine's table and the ratios to the matplotlib script, and the
# size of the frames each wrote. Debian's /usr/bin/python3 runs the script (a python3 earlier on PATH
# may lack matplotlib).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
baseline=${2:-}
exe=$build/renderer/ndrender
command -v hyperfine >/dev/null || { echo "png_vs_matplotlib.sh: needs hyperfine" >&2; exit 2; }
/usr/bin/python3 -c "import matplotlib" 2>/dev/null ||
  { echo "png_vs_matplotlib.sh: needs python3-matplotlib" >&2; exit 2; }
[ -x "$exe" ] || { echo "png_vs_matplotlib.sh: no executable at $exe; build first" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$root"
scene=tests/bench/cube4_800.json
cmds=(-n ndrender "$exe render $scene -o $tmp/nd --clean -q"
      -n ndrender_1_thread "$exe render $scene -o $tmp/nd1 --clean -q --threads 1"
      -n matplotlib "/usr/bin/python3 tests/bench/matplotlib_4cube.py $tmp/mpl")
[ -n "$baseline" ] && cmds+=(-n baseline "$baseline render $scene -o $tmp/base --clean -q")
hyperfine -N --warmup 1 --runs "${RUNS:-5}" --export-json "$tmp/times.json" "${cmds[@]}"
/usr/bin/python3 - "$tmp" <<'PY'
import json, os, sys
tmp = sys.argv[1]
r = {x["command"]: x["mean"] for x in json.load(open(f"{tmp}/times.json"))["results"]}
folders = {"ndrender": "nd", "ndrender_1_thread": "nd1", "matplotlib": "mpl", "baseline": "base"}
def size(name):
    d = os.path.join(tmp, folders[name])
    return sum(os.path.getsize(os.path.join(d, f)) for f in os.listdir(d) if f.endswith(".png"))
print("\n| process | time | matplotlib ÷ it | PNG bytes (120 frames) |")
print("|---|---|---|---|")
for name, t in r.items():
    print(f"| {name} | {t:.3f} s | {r['matplotlib'] / t:.1f}× | {size(name):,} |")
PY
