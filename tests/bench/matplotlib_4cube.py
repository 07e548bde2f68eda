#!/usr/bin/env python3
"""The matplotlib script a Python user writes for ndrender's job: 120 frames of a
rotating 4-cube at 800x800, each frame a LineCollection of the 32 projected edges and one
savefig to PNG. The baseline of tests/bench/png_vs_matplotlib.sh, which times it beside
`ndrender render` of the same animation (tests/bench/cube4_800.json) with hyperfine.

    python3 tests/bench/matplotlib_4cube.py OUT_DIR [--frames 120] [--size 800]

Needs python3-matplotlib (Debian: apt-get install -y --no-install-recommends python3-matplotlib);
no test runs it, so renderer/tools/setup.sh does not install it.
"""
import argparse
import itertools
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402


def plane_rotation(n, i, j, degrees):
    r = np.eye(n)
    a = np.radians(degrees)
    r[i, i] = r[j, j] = np.cos(a)
    r[i, j], r[j, i] = -np.sin(a), np.sin(a)
    return r


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--frames", type=int, default=120)
    parser.add_argument("--size", type=int, default=800)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    # The 4-cube: vertices (±1/2)^4, edges between vertices that differ in one coordinate.
    vertices = np.array(list(itertools.product([-0.5, 0.5], repeat=4)))
    edges = [(a, b) for a in range(16) for b in range(a + 1, 16)
             if np.count_nonzero(vertices[a] != vertices[b]) == 1]

    dpi = 100
    fig = plt.figure(figsize=(args.size / dpi, args.size / dpi), dpi=dpi)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_xlim(-1, 1)
    ax.set_ylim(-1, 1)
    ax.set_aspect("equal")
    ax.axis("off")
    lines = LineCollection([], colors="#1a1a1a", linewidths=1.6 * 72 / dpi, antialiased=True)
    ax.add_collection(lines)
    for f in range(args.frames):
        t = f / max(args.frames - 1, 1)
        r = plane_rotation(4, 0, 3, 90 * t) @ plane_rotation(4, 1, 2, 45 * t)
        p = vertices @ r.T
        # Perspective 4-D → 3-D → 2-D (eye at distance 2.5 on the last axis each time).
        p3 = p[:, :3] / (2.5 - p[:, 3:4])
        p2 = p3[:, :2] / (2.5 - p3[:, 2:3]) * 2.2
        lines.set_segments([[p2[a], p2[b]] for a, b in edges])
        fig.savefig(os.path.join(args.out, "frame_%04d.png" % f), dpi=dpi)
    plt.close(fig)


if __name__ == "__main__":
    main()
