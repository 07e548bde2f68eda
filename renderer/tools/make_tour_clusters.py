#!/usr/bin/env python3
"""Writes the clustered 6-D data of scenes/tour_6d_clusters.json (deterministic; run from anywhere):
  scenes/data/clusters_6d_<k>.csv, k = 0 … 3: 160 points each of four Gaussian clusters in 6-D.

The centres differ only in the coordinates 2 … 5, and each pair of clusters differs in one pair of
them, so no coordinate-aligned view shows all four apart: the tour has to find the planes that do.
The points come from a fixed 64-bit LCG (Knuth's MMIX constants) and Box-Muller, not from Python's
random module, so the file is the same whatever the Python version.
"""
import math
import pathlib

root = pathlib.Path(__file__).resolve().parents[2]
out = root / "scenes" / "data"

CENTRES = [
    (0.0, 0.0, 0.55, 0.55, 0.0, 0.0),
    (0.0, 0.0, -0.55, -0.55, 0.0, 0.0),
    (0.0, 0.0, 0.0, 0.0, 0.55, -0.55),
    (0.0, 0.0, 0.0, 0.0, -0.55, 0.55),
]
SPREAD = (0.32, 0.32, 0.12, 0.12, 0.12, 0.12)  # wide in the first two axes, tight elsewhere
POINTS = 160


class Lcg:
    def __init__(self, seed):
        self.state = seed & (2**64 - 1)

    def uniform(self):
        self.state = (6364136223846793005 * self.state + 1442695040888963407) % 2**64
        return ((self.state >> 11) + 0.5) / 2**53  # in (0, 1)

    def normal(self):
        r = math.sqrt(-2.0 * math.log(self.uniform()))
        return r * math.cos(2.0 * math.pi * self.uniform())


def cluster(k, rng):
    rows = [f"# cluster {k} of scenes/tour_6d_clusters.json, written by renderer/tools/make_tour_clusters.py",
            "x0,x1,x2,x3,x4,x5"]
    for _ in range(POINTS):
        p = [c + s * rng.normal() for c, s in zip(CENTRES[k], SPREAD)]
        rows.append(",".join("%.6f" % x for x in p))
    return "\n".join(rows) + "\n"


rng = Lcg(2026)
for k in range(len(CENTRES)):
    path = out / f"clusters_6d_{k}.csv"
    path.write_text(cluster(k, rng))
    print(path.relative_to(root))
