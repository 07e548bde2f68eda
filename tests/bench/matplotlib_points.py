#!/usr/bin/python3
"""The matplotlib script a Python user writes for a data tour's frames: N points in 8-D, each
frame the points turned by a rotation (numpy), projected orthographically to the first two
axes, drawn by one `scatter` (2.5 px dots, coloured by class) and saved by `savefig` to PNG at
1920x1080. The baseline of tests/bench/points_vs_matplotlib.sh, which times it beside
`ndrender render` of the same frames.

    /usr/bin/python3 tests/bench/matplotlib_points.py POINTS.npy CLASSES.npy OUT_DIR --frames F

Needs python3-matplotlib (not installed by setup: no test runs it).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib_4cube import plane_rotation  # noqa: E402  (degrees)

# Okabe–Ito, as ndrender's class palette.
PALETTE = ["#E69F00", "#56B4E9", "#009E73", "#F0E442", "#0072B2", "#D55E00", "#CC79A7"]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("points")
    parser.add_argument("classes")
    parser.add_argument("out")
    parser.add_argument("--frames", type=int, default=5)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    x = np.load(args.points)
    colours = np.array(PALETTE)[np.load(args.classes) % len(PALETTE)]
    n = x.shape[1]
    fig = plt.figure(figsize=(19.2, 10.8), dpi=100)
    ax = fig.add_axes([0, 0, 1, 1])
    for f in range(args.frames):
        t = f / max(1, args.frames - 1)
        r = plane_rotation(n, 0, n - 1, np.degrees(0.8 * t)) @ plane_rotation(n, 1, n - 2, np.degrees(0.5 * t))
        y = x @ r.T
        ax.clear()
        ax.set_axis_off()
        ax.set_facecolor("#101014")
        ax.scatter(y[:, 0], y[:, 1], s=(2 * 2.5 * 72 / 100) ** 2, c=colours, linewidths=0)
        ax.set_aspect("equal")
        fig.savefig(os.path.join(args.out, "frame_%04d.png" % f), facecolor="#101014")


if __name__ == "__main__":
    main()
