#!/usr/bin/env python3
"""Draws scenes/images/tour_speed.png, the README's picture of plane paths and speed: one grand
tour of the 6-D clusters (seed 5, five targets), timed and joined four ways, measured frame by
frame through Scene.projection_frame (run from anywhere, with the built module on PYTHONPATH and
matplotlib installed):

    PYTHONPATH=build/python python3 renderer/tools/plot_tour_speed.py

Left: the arc the projection plane moves each frame, in degrees: the norm of the principal angles
between the planes of frames k and k + 1, summed over 16 sub-steps of the frame. With frames_per_target and the smooth ease the view
stops at every target; linear, it jumps from step to step; with angular_speed it is constant.
Right: the spin within the plane each frame, the angle of the rotation part (polar decomposition)
of F_kᵀF_{k+1}: the rotation geodesic turns the picture within itself, the plane path never does.
"""
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import ndrender  # noqa: E402

root = pathlib.Path(__file__).resolve().parents[2]


def scene(tour):
    tour = dict(tour)
    ease = tour.pop("ease", "linear")  # an object's key: the timing of its tour's steps
    return ndrender.Scene.from_dict({
        "dim": 6, "camera": {"projection": "orthographic"},
        "objects": [{"shape": {"type": "points", "file": str(root / "scenes/data/clusters_6d.csv")},
                     "ease": ease, "tour": dict({"type": "grand", "targets": 5, "seed": 5}, **tour)}]})


def distance(a, b):
    """The geodesic distance of two planes: the norm of their principal angles, in degrees."""
    sv = np.clip(np.linalg.svd(a.T @ b, compute_uv=False), -1.0, 1.0)
    return np.degrees(np.linalg.norm(np.arccos(sv)))


def per_frame(s, pieces=16):
    """Each frame's arc, summed over `pieces` sub-steps (so that a frame across a target measures
    the path's two sides, not the chord that cuts its corner), and its spin."""
    arc, spin = [], []
    for k in range(s.frame_count - 1):
        sub = [s.projection_frame(k + i / pieces) for i in range(pieces + 1)]
        arc.append(sum(distance(a, b) for a, b in zip(sub, sub[1:])))
        u, _, vt = np.linalg.svd(sub[0].T @ sub[-1])
        q = u @ vt  # the rotation part of m
        spin.append(abs(np.degrees(np.arctan2(q[1, 0], q[0, 0]))))
    return np.array(arc), np.array(spin)


runs = [
    ("frames_per_target 60, smooth ease", {"frames_per_target": 60, "ease": "smooth"}, "#d55e00"),
    ("frames_per_target 60, linear", {"frames_per_target": 60}, "#e69f00"),
    ("angular_speed 40°/s", {"angular_speed": 40}, "#0072b2"),
]
fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.2), dpi=100)
for label, tour, color in runs:
    arc, _ = per_frame(scene(tour))
    left.plot(arc, label=label, color=color, lw=1.6)
left.set_xlabel("frame")
left.set_ylabel("plane's arc a frame (°)")
left.set_title("speed")
left.legend(fontsize=8, frameon=False)
for label, tour, color in [("path rotations", {"path": "rotations", "angular_speed": 40}, "#cc79a7"),
                           ("path planes", {"angular_speed": 40}, "#0072b2")]:
    _, spin = per_frame(scene(tour))
    right.plot(spin, label=label, color=color, lw=1.6)
right.set_xlabel("frame")
right.set_ylabel("spin within the plane a frame (°)")
right.set_title("within-plane spin, 40°/s")
right.legend(fontsize=8, frameon=False)
for ax in (left, right):
    ax.spines[["top", "right"]].set_visible(False)
fig.tight_layout()
fig.savefig(root / "scenes/images/tour_speed.png")
print(root / "scenes/images/tour_speed.png")
