#!/usr/bin/env python3
"""Writes the data files of scenes/data/ (run from anywhere; deterministic):
  duoprism_5_6.off     the 5-6 duoprism, a 4-D polytope (30 vertices, 60 edges, 41 faces), as 4OFF
  clifford_torus.csv   1200 points on the Clifford torus in 4-D, (cos a, sin a, cos b, sin b)/√2
  clusters_6d.csv      600 points in 6-D: three clusters (column "class") around the vertices of
                       a simplex, with a numeric column "weight" (the distance from the cluster's
                       centre) and a header naming the columns
  shell_ball_4d.csv    2400 points in 4-D: 1200 on the unit sphere S³ (class "shell") and 1200
                       in the unit ball (class "ball"), both about the origin, for the slice tour
  hidden_square_8d.csv 1000 points in 8-D: four clusters (column "class") at the corners (±2, ±2)
                       of a square in a random 2-plane, standard normal noise in the other six
                       directions, for the guided tour
"""
import math
import pathlib

here = pathlib.Path(__file__).resolve().parent


def duoprism(p, q):
    # Vertex (i, j) = (cos 2πi/p, sin 2πi/p, cos 2πj/q, sin 2πj/q), index i·q + j.
    vertices = [(math.cos(2 * math.pi * i / p), math.sin(2 * math.pi * i / p),
                 math.cos(2 * math.pi * j / q), math.sin(2 * math.pi * j / q)) for i in range(p) for j in range(q)]
    v = lambda i, j: (i % p) * q + (j % q)
    faces = [[v(i, j) for i in range(p)] for j in range(q)]        # q p-gons
    faces += [[v(i, j) for j in range(q)] for i in range(p)]       # p q-gons
    faces += [[v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)] for i in range(p) for j in range(q)]  # squares
    cells = p + q  # q-gonal prisms and p-gonal prisms (not listed: the renderer needs only faces)
    lines = ["4OFF", f"# the {p}-{q} duoprism, written by scenes/data/make_data.py",
             "# Vertices, Faces, Edges, Cells", f"{len(vertices)} {len(faces)} {2 * p * q} {cells}", "# Vertices"]
    lines += [" ".join("%.12g" % (0.0 if abs(x) < 1e-15 else x) for x in vtx) for vtx in vertices]
    lines += ["# Faces"] + [f"{len(f)} " + " ".join(map(str, f)) for f in faces]
    return "\n".join(lines) + "\n"


def clifford_torus(na, nb):
    rows = ["# x,y,z,w: points on the Clifford torus, written by scenes/data/make_data.py", "x,y,z,w"]
    s = 1 / math.sqrt(2)
    for i in range(na):
        for j in range(nb):
            a, b = 2 * math.pi * i / na, 2 * math.pi * (j + 0.5 * (i % 2)) / nb
            rows.append(",".join("%.9g" % x for x in (s * math.cos(a), s * math.sin(a), s * math.cos(b), s * math.sin(b))))
    return "\n".join(rows) + "\n"


def clusters_6d(per_cluster):
    # A fixed linear congruential generator (not random.Random: its algorithm may change),
    # Box–Muller for normal deviates.
    state = [12345]

    def uniform():
        state[0] = (1103515245 * state[0] + 12345) % 2**31
        return (state[0] + 0.5) / 2**31

    def normal():
        return math.sqrt(-2 * math.log(uniform())) * math.cos(2 * math.pi * uniform())

    centres = {"north": (1, 0, 0, 0, 0, 0.5), "east": (-0.5, 0.87, 0, 0, 0.5, 0), "south": (-0.5, -0.87, 0.6, 0.5, 0, 0)}
    rows = ["# three clusters in 6-D, written by scenes/data/make_data.py", "x0,x1,x2,x3,x4,x5,class,weight"]
    for i in range(per_cluster):
        for name, c in centres.items():
            d = [0.28 * normal() for _ in c]
            weight = math.sqrt(sum(x * x for x in d))
            rows.append(",".join("%.6g" % (a + b) for a, b in zip(c, d)) + f",{name},%.6g" % weight)
    return "\n".join(rows) + "\n"


def shell_ball_4d(per_class):
    # The generator of clusters_6d, its own seed; a normal vector's direction is uniform on the
    # sphere, and radius u^(1/4) makes the ball uniform.
    state = [2024]

    def uniform():
        state[0] = (1103515245 * state[0] + 12345) % 2**31
        return (state[0] + 0.5) / 2**31

    def normal():
        return math.sqrt(-2 * math.log(uniform())) * math.cos(2 * math.pi * uniform())

    def direction():
        v = [normal() for _ in range(4)]
        r = math.sqrt(sum(x * x for x in v))
        return [x / r for x in v]

    rows = ["# a sphere shell and a solid ball in 4-D, written by scenes/data/make_data.py", "x0,x1,x2,x3,class"]
    for i in range(per_class):
        rows.append(",".join("%.6g" % x for x in direction()) + ",shell")
        r = uniform() ** 0.25
        rows.append(",".join("%.6g" % (r * x) for x in direction()) + ",ball")
    return "\n".join(rows) + "\n"


def hidden_square_8d(per_cluster):
    # The generator of clusters_6d, its own seed. The plane: the first two columns of a random
    # orthonormal basis (Gram-Schmidt of normal vectors).
    state = [31337]

    def uniform():
        state[0] = (1103515245 * state[0] + 12345) % 2**31
        return (state[0] + 0.5) / 2**31

    def normal():
        return math.sqrt(-2 * math.log(uniform())) * math.cos(2 * math.pi * uniform())

    n = 8
    basis = []
    while len(basis) < n:
        v = [normal() for _ in range(n)]
        for b in basis:
            d = sum(x * y for x, y in zip(v, b))
            v = [x - d * y for x, y in zip(v, b)]
        r = math.sqrt(sum(x * x for x in v))
        basis.append([x / r for x in v])
    names = {(-1, -1): "a", (1, -1): "b", (-1, 1): "c", (1, 1): "d"}
    rows = ["# four clusters on a square hidden in a random plane of 8-D, written by scenes/data/make_data.py",
            ",".join("x%d" % i for i in range(n)) + ",class"]
    for i in range(per_cluster):
        for (sx, sy), name in names.items():
            local = [2 * sx + 0.45 * normal(), 2 * sy + 0.45 * normal()] + [normal() for _ in range(n - 2)]
            p = [sum(local[k] * basis[k][j] for k in range(n)) for j in range(n)]
            rows.append(",".join("%.6g" % x for x in p) + "," + name)
    return "\n".join(rows) + "\n"


(here / "duoprism_5_6.off").write_text(duoprism(5, 6))
(here / "clifford_torus.csv").write_text(clifford_torus(40, 30))
(here / "clusters_6d.csv").write_text(clusters_6d(200))
(here / "shell_ball_4d.csv").write_text(shell_ball_4d(1200))
(here / "hidden_square_8d.csv").write_text(hidden_square_8d(250))
