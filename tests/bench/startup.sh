#!/usr/bin/env bash
# startup.sh [BUILD_DIR] [BASELINE_NDRENDER]: how long ndrender takes to start (targets: ≤ 60 ms
# for --version, check and interp; ≤ 100 ms for render to reach its first frame),
# whole processes timed by hyperfine (Debian's hyperfine; renderer/tools/setup.sh --tests installs
# it):
#   --version; check scenes/paper_fig1.json; interp rotation (a quarter turn at x = 0.5);
#   render of one frame of paper_fig1 at 320×240, and of ten, on one thread: the first frame's
#   start-up is then the one-frame time minus the cost of a frame ((ten − one) / 9).
# With BASELINE_NDRENDER (another build's executable, e.g. one linked with OpenImageIO) the same
# commands run for it too, in the same run. Also prints how many shared libraries each executable
# loads for --version (LD_DEBUG=statistics is not needed: ldd counts them).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
baseline=${2:-}
exe=$build/renderer/ndrender
command -v hyperfine >/dev/null || { echo "startup.sh: needs hyperfine (apt-get install -y hyperfine)" >&2; exit 2; }
[ -x "$exe" ] || { echo "startup.sh: no executable at $exe; build first" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$root"
rot=tests/cli/data/rotation/quarter_turn_z.txt
scene=scenes/paper_fig1.json

run() {  # run NAME EXE
  local name=$1 x=$2
  echo "== $name: $x ($(ldd "$x" | wc -l) shared libraries linked)"
  hyperfine -N --warmup 3 --runs "${RUNS:-30}" --export-json "$tmp/$name.json" \
    -n version "$x --version" \
    -n check "$x check $scene" \
    -n interp "$x interp rotation --to $rot --at 0.5" \
    -n render_1 "$x render $scene --frames 0 --width 320 --height 240 --threads 1 -q --clean -o $tmp/$name-r1" \
    -n render_10 "$x render $scene --frames 0-9 --width 320 --height 240 --threads 1 -q --clean -o $tmp/$name-r10"
}

run ndrender "$exe"
[ -n "$baseline" ] && run baseline "$baseline"

/usr/bin/python3 - "$tmp" ${baseline:+baseline} <<'PY'
import json, sys
tmp = sys.argv[1]
names = ["ndrender"] + sys.argv[2:]
rows = {}
for n in names:
    r = {x["command"]: x for x in json.load(open(f"{tmp}/{n}.json"))["results"]}
    per_frame = (r["render_10"]["mean"] - r["render_1"]["mean"]) / 9
    rows[n] = {
        "--version": r["version"]["mean"], "check": r["check"]["mean"],
        "interp": r["interp"]["mean"], "render, 1 frame": r["render_1"]["mean"],
        "one frame's cost": per_frame,
        "start-up to first frame": r["render_1"]["mean"] - per_frame,
    }
print("\n| command | " + " | ".join(names) + (" | ratio |" if len(names) > 1 else ""))
print("|---|" + "---|" * len(names) + ("---|" if len(names) > 1 else ""))
for key in rows["ndrender"]:
    cells = " | ".join(f"{rows[n][key] * 1e3:.1f} ms" for n in names)
    ratio = f" | {rows[names[1]][key] / rows['ndrender'][key]:.1f}×" if len(names) > 1 else ""
    print(f"| {key} | {cells}{ratio} |")
PY
