#!/usr/bin/env python3
"""Writes the data files of scenes/data/ (run from anywhere; deterministic):
  duoprism_5_6.off     the 5-6 duoprism, a 4-D polytope (30 vertices, 60 edges, 41 faces), as 4OFF
  clifford_torus.csv   1200 points on the Clifford torus in 4-D, (cos a, sin a, cos b, sin b)/√2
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


(here / "duoprism_5_6.off").write_text(duoprism(5, 6))
(here / "clifford_torus.csv").write_text(clifford_torus(40, 30))
