#!/usr/bin/env python3
"""make_csv_fixture.py: writes the CSV fixture of the experiment tests (a.csv, middle.csv, b.csv
beside this script): 40 samples each of three 8-D Gaussians, A and B with random axes and
distinct variances, and M drawn from the paper's interpolation of A and B at x = 0.5. Fixed seed;
the committed files are its output."""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from gaussian_reference import interpolate  # noqa: E402

rng = np.random.default_rng(7)
n = 8


def random_gaussian():
    q, r = np.linalg.qr(rng.standard_normal((n, n)))
    q = q * np.sign(np.diag(r))
    lam = np.sort(rng.uniform(0.2, 4.0, n))[::-1]
    return rng.standard_normal(n), (q * lam) @ q.T


mu_a, s_a = random_gaussian()
mu_b, s_b = random_gaussian()
mu_m, s_m = interpolate("paper", mu_a, s_a, mu_b, s_b, 0.5)
here = os.path.dirname(os.path.abspath(__file__))
for name, mu, cov in [("a", mu_a, s_a), ("middle", mu_m, s_m), ("b", mu_b, s_b)]:
    samples = rng.multivariate_normal(mu, cov, size=40)
    with open(os.path.join(here, name + ".csv"), "w") as f:
        f.write(f"# set {name}: 40 samples of an 8-D Gaussian (make_csv_fixture.py)\n")
        for row in samples:
            f.write(",".join(repr(float(v)) for v in row) + "\n")
