#!/usr/bin/env python3
"""reference_experiment.py NDRENDER WORKDIR: runs `ndrender experiment gaussian` on the CSV
fixture (data/a.csv, data/b.csv, data/middle.csv) with --pca 5 and --pca 0, and checks every
number of DIR/distances.csv against an independent numpy pipeline (PCA → fit → interpolate →
Bhattacharyya, gaussian_reference.py) to 1e-6 relative (looser than interp's 1e-9: the PCA is an
SVD in ndrender and an eigen-decomposition of the covariance in numpy). Also checks the CSV
header, the x column, the printed minima and that the plot was written."""
import os
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree

import numpy as np

from gaussian_reference import METHODS, bhattacharyya, fit, interpolate, pca_project

exe, work = sys.argv[1], sys.argv[2]
here = os.path.dirname(os.path.abspath(__file__))
data = os.path.join(here, "data")
sets = [np.loadtxt(os.path.join(data, f + ".csv"), delimiter=",", comments="#") for f in ("a", "b", "middle")]

worst = 0.0
for k, step in [(5, 0.05), (0, 0.125)]:
    out = os.path.join(work, f"pca{k}")
    run = subprocess.run([exe, "experiment", "gaussian", "--a", os.path.join(data, "a.csv"), "--b",
                          os.path.join(data, "b.csv"), "--middle", os.path.join(data, "middle.csv"),
                          "--pca", str(k), "--step", str(step), "-o", out], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"FAIL: experiment --pca {k} exited {run.returncode}: {run.stderr.strip()}")
    with open(os.path.join(out, "distances.csv")) as f:
        header = f.readline().strip().split(",")
    if header != ["x"] + METHODS:
        sys.exit(f"FAIL: header {header}, expected {['x'] + METHODS}")
    table = np.loadtxt(os.path.join(out, "distances.csv"), delimiter=",", skiprows=1)
    xs = np.arange(0, 1 + 1e-9, step)
    if table.shape != (len(xs), 1 + len(METHODS)) or np.abs(table[:, 0] - xs).max() > 1e-9:
        sys.exit(f"FAIL: --pca {k}: x column {table[:, 0]} is not 0, {step}, …, 1")
    feats = pca_project(sets, k) if k > 0 else sets
    (mu_a, s_a), (mu_b, s_b), (mu_m, s_m) = (fit(s) for s in feats)
    for j, method in enumerate(METHODS):
        for i, x in enumerate(xs):
            mu, cov = interpolate(method, mu_a, s_a, mu_b, s_b, x)
            ref = bhattacharyya(mu, cov, mu_m, s_m)
            got = table[i, 1 + j]
            rel = abs(got - ref) / abs(ref)
            worst = max(worst, rel)
            if rel > 1e-6:
                sys.exit(f"FAIL: --pca {k} {method} x={x}: {got!r} vs numpy {ref!r} (relative {rel:.2e} > 1e-6)")
        # The printed minimum is the column's minimum, at its x.
        i_min = int(np.argmin(table[:, 1 + j]))
        line = next((l for l in run.stdout.splitlines() if l.split() and l.split()[0] == method), None)
        if line is None or abs(float(line.split()[1]) - xs[i_min]) > 1e-9 or \
                abs(float(line.split()[2]) - table[i_min, 1 + j]) > 1e-12 * abs(table[i_min, 1 + j]):
            sys.exit(f"FAIL: --pca {k}: printed minimum of {method} is {line!r}, expected x={xs[i_min]} "
                     f"D={table[i_min, 1 + j]!r}")
    png = os.path.join(out, "distances.png")
    if not os.path.isfile(png) or os.path.getsize(png) < 1000:
        sys.exit(f"FAIL: --pca {k}: no plot at {png}")
    print(f"--pca {k}: {len(xs)} x values × {len(METHODS)} methods match numpy")
print(f"largest relative difference {worst:.2e}")
print("PASS: the experiment matches the independent numpy pipeline to 1e-6 relative")
