#!/usr/bin/env bash
# interp_vs_realschur.sh [BUILD_DIR] [BASELINE_NDRENDER]: `ndrender interp rotation --to R.txt
# --at 0.3` for a random rotation R of size N (default 640), whole process, against a whole
# process that only reads R and computes Eigen's RealSchur with its Schur vectors
# (tests/bench/realschur_probe.cpp, compiled here with -O2 -march=native). Target: ndrender ≥ 4×
# faster. Timed by hyperfine (RUNS, default 10), which reports wall time and the CPU time (user +
# system) of each process: on this shared 2-core machine the wall time moves with the load, the
# CPU time much less, and both processes are single-threaded, so both ratios are printed; with BASELINE_NDRENDER another build's executable
# runs the same command in the same run. Checks that the printed matrix reads back as a rotation
# close to the one numpy's matrix power gives.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
baseline=${2:-}
n=${N:-640}
exe=$build/renderer/ndrender
command -v hyperfine >/dev/null || { echo "interp_vs_realschur.sh: needs hyperfine" >&2; exit 2; }
[ -x "$exe" ] || { echo "interp_vs_realschur.sh: no executable at $exe; build first" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
g++ -O2 -march=native -DNDEBUG -std=c++17 -I/usr/include/eigen3 \
  "$root/tests/bench/realschur_probe.cpp" -o "$tmp/probe"
/usr/bin/python3 - "$n" "$tmp/r.txt" <<'PY'
import sys
import numpy as np
n, path = int(sys.argv[1]), sys.argv[2]
q, r = np.linalg.qr(np.random.default_rng(12345).standard_normal((n, n)))
q = q * np.sign(np.diag(r))
if np.linalg.det(q) < 0:
    q[:, 0] = -q[:, 0]
np.savetxt(path, q, fmt="%.17g")
PY
"$exe" interp rotation --to "$tmp/r.txt" --at 0.3 > "$tmp/out.txt"
/usr/bin/python3 - "$tmp/r.txt" "$tmp/out.txt" <<'PY'
import sys
import numpy as np
r = np.loadtxt(sys.argv[1]); x = np.loadtxt(sys.argv[2])
err = np.abs(x.T @ x - np.eye(len(x))).max()
err3 = np.abs(np.linalg.matrix_power(x, 10) - np.linalg.matrix_power(r, 3)).max()
print("check: |XᵀX − I| = %.1e, |X¹⁰ − R³| = %.1e" % (err, err3))
if err > 1e-10 or err3 > 1e-8:
    sys.exit("interp_vs_realschur.sh: the printed matrix is not R^0.3")
PY
args=(-n realschur "$tmp/probe $tmp/r.txt" -n ndrender "$exe interp rotation --to $tmp/r.txt --at 0.3")
[ -n "$baseline" ] && args+=(-n baseline "$baseline interp rotation --to $tmp/r.txt --at 0.3")
hyperfine -N --warmup 1 --runs "${RUNS:-10}" --output=null --export-json "$tmp/t.json" "${args[@]}" >/dev/null
/usr/bin/python3 - "$tmp/t.json" "$n" <<'PY'
import json, sys
r = {x["command"]: x for x in json.load(open(sys.argv[1]))["results"]}
base = r["realschur"]
cpu = lambda x: x["user"] + x["system"]
for name, x in r.items():
    print("%-10s n = %s: wall %7.1f ms ± %.1f, CPU %7.1f ms (user %.1f, sys %.1f); RealSchur / this: "
          "wall %.2fx, CPU %.2fx" % (name, sys.argv[2], x["mean"] * 1e3, x["stddev"] * 1e3,
                                     cpu(x) * 1e3, x["user"] * 1e3, x["system"] * 1e3,
                                     base["mean"] / x["mean"], cpu(base) / cpu(x)))
print("target: ndrender >= 4x RealSchur alone (wall on a quiet machine; CPU when loaded)")
PY
