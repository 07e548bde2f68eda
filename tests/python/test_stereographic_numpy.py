"""The stereographic 120-cell against an independent numpy computation: the 600 vertices built
from the 120-cell's standard coordinates here (not by ndrender), posed by the documented plane
rotations, projected by the documented formula (x = y/|y|, x'_k = x_k/(1 + x_4), then the pinhole
3 -> 2), and compared with where Scene.project says ndrender draws them.

The frame's fit (a uniform scale and a centre, y down) is the one thing not recomputed: both
point sets are normalised by their centroid and root-mean-square radius, which a uniform scale
and a shift leave invariant whatever the vertex order, and then matched one to one."""

import itertools
import math

import numpy as np

import ndrender

PHI = (1 + math.sqrt(5)) / 2


def even_permutations(n):
    """The permutations of range(n) with an even number of inversions."""
    def inversions(p):
        return sum(1 for i in range(n) for j in range(i + 1, n) if p[i] > p[j])
    return [p for p in itertools.permutations(range(n)) if inversions(p) % 2 == 0]


def signed(values):
    """Every choice of signs of the nonzero entries."""
    choices = [(v, -v) if v != 0 else (0.0,) for v in values]
    return itertools.product(*choices)


def cell120_vertices():
    """The 120-cell's 600 vertices from its standard coordinates (circumradius 2*sqrt(2))."""
    s5 = math.sqrt(5)
    every = [(0, 0, 2, 2), (1, 1, 1, s5), (PHI ** -2, PHI, PHI, PHI), (1 / PHI, 1 / PHI, 1 / PHI,
                                                                       PHI ** 2)]
    even = [(0, PHI ** -2, 1, PHI ** 2), (0, 1 / PHI, PHI, s5), (1 / PHI, 1, PHI, 2)]
    points = set()
    for base in every:
        for signs in signed(base):
            for p in itertools.permutations(range(4)):
                points.add(tuple(round(signs[i], 12) for i in p))
    for base in even:
        for signs in signed(base):
            for p in even_permutations(4):
                points.add(tuple(round(signs[i], 12) for i in p))
    v = np.array(sorted(points))
    assert v.shape == (600, 4), v.shape
    assert np.allclose(np.linalg.norm(v, axis=1), 2 * math.sqrt(2))
    return v


def plane_rotation(n, i, j, degrees):
    """R_ij(theta): turns e_i toward e_j (R e_i = cos e_i + sin e_j)."""
    t = math.radians(degrees)
    r = np.eye(n)
    r[i, i] = r[j, j] = math.cos(t)
    r[j, i] = math.sin(t)
    r[i, j] = -math.sin(t)
    return r


def pose(rotations):
    """R = R_k ... R_2 R_1: the first rotation applied first."""
    r = np.eye(4)
    for i, j, degrees in rotations:
        r = plane_rotation(4, i, j, degrees) @ r
    return r


def stereographic_image(y, eye_distance):
    """The documented chain: radially onto S^3, from the pole -e_4 onto x_4 = 0, then the
    pinhole 3 -> 2 (focal length 1: the frame's fit absorbs it)."""
    x = y / np.linalg.norm(y, axis=1, keepdims=True)
    s = x[:, :3] / (1 + x[:, 3:4])
    return s[:, :2] / (s[:, 2:3] + eye_distance)


def normalised(points):
    centred = points - points.mean(axis=0)
    return centred / math.sqrt((centred ** 2).sum(axis=1).mean())


# Double arithmetic on numbers of order 1 through a dozen operations, and a fit over 600 points:
# far below a pixel's 1e-4 at this size, and far above rounding (1e-15).
TOLERANCE = 1e-9


def test_every_vertex_lands_where_numpy_says():
    rotations = [[0, 1, 20], [1, 2, 25]]
    eye_distance = 14
    scene = ndrender.Scene.from_dict({
        "dim": 4, "animation": {"frames": 1}, "image": {"width": 800, "height": 600},
        "camera": {"projection": "stereographic", "eye_distance": eye_distance},
        "objects": [{"shape": "120-cell", "keys": [{"frame": 0, "rotations": rotations}]}]})
    xy, depth = scene.project(0)[0]
    assert xy.shape == (600, 2)
    assert np.isfinite(xy).all() and np.isfinite(depth).all()

    y = cell120_vertices() / (2 * math.sqrt(2)) @ pose(rotations).T
    want = stereographic_image(y, eye_distance)
    want[:, 1] = -want[:, 1]  # pixel rows grow downwards

    got_n, want_n = normalised(xy), normalised(want)
    # One to one: each computed vertex's nearest drawn vertex, all different.
    distances = np.linalg.norm(want_n[:, None, :] - got_n[None, :, :], axis=2)
    nearest = distances.argmin(axis=1)
    assert len(set(nearest.tolist())) == 600
    worst = distances[np.arange(600), nearest].max()
    print("largest normalised distance", worst)
    assert worst < TOLERANCE
    # The nearest other vertex is far away, so a match cannot be a near miss.
    assert np.sort(distances, axis=1)[:, 1].min() > 1e3 * TOLERANCE
