"""Shared helpers of the Python tests (run by ctest: tests/python/CMakeLists.txt).

NDRENDER_EXE is the CLI built beside the module, NDRENDER_SOURCE_DIR the source tree and
NDRENDER_BINARY_DIR the build folder; PYTHONPATH points at build/python.
"""

import os
import pathlib
import subprocess
import zlib

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("NDRENDER_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
BINARY_DIR = pathlib.Path(os.environ.get("NDRENDER_BINARY_DIR", SOURCE_DIR / "build"))
EXE = os.environ.get("NDRENDER_EXE", str(BINARY_DIR / "renderer" / "ndrender"))


def run_cli(*args, expect=0):
    """Runs the ndrender executable; checks its exit code; returns the CompletedProcess."""
    r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, cwd=SOURCE_DIR)
    assert r.returncode == expect, (r.returncode, r.stdout, r.stderr)
    return r


def cli_error_line(*args):
    """The one error line the CLI prints for a bad input (exit 2), without "ndrender: error: "."""
    r = run_cli(*args, expect=2)
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    head = "ndrender: error: "
    assert lines[0].startswith(head), lines[0]
    return lines[0][len(head):]


def parse_matrix(text):
    """A matrix as math/matrix_io.h prints it: rows of %.17g numbers (which round-trip a double)."""
    return np.array([[float(v) for v in line.split()] for line in text.splitlines() if line.strip()])


def write_matrix(path, m):
    """A matrix file the CLI reads; repr() of a float round-trips it exactly."""
    path.write_text("".join(" ".join(repr(float(v)) for v in row) + "\n" for row in m))
    return path


def random_rotation(n, seed):
    """A random rotation (QR of a Gaussian matrix, signs fixed, det +1)."""
    rng = np.random.default_rng(seed)
    q, r = np.linalg.qr(rng.standard_normal((n, n)))
    q = q * np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def read_png(path):
    """The pixels of an 8-bit RGB or RGBA PNG, as (height, width, channels) uint8, decoded here
    (zlib and the five row filters of the PNG spec), so the test needs no imaging library."""
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            idat += body
    width, height = int.from_bytes(header[0:4], "big"), int.from_bytes(header[4:8], "big")
    bit_depth, colour_type, interlace = header[8], header[9], header[12]
    assert bit_depth == 8 and colour_type in (2, 6) and interlace == 0, header
    channels = 3 if colour_type == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    out = np.zeros((height, stride), dtype=np.uint8)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = np.frombuffer(raw, dtype=np.uint8, count=stride, offset=y * (stride + 1) + 1)
        line = line.astype(np.int32)
        cur = np.zeros(stride, dtype=np.int32)
        if f in (0, 2):  # None and Up, vectorised (ndrender writes None)
            cur = (line + (prev if f == 2 else 0)) & 0xFF
        for x in range(stride if f not in (0, 2) else 0):
            a = cur[x - channels] if x >= channels else 0
            b = prev[x]
            c = prev[x - channels] if x >= channels else 0
            if f == 0:
                pred = 0
            elif f == 1:
                pred = a
            elif f == 2:
                pred = b
            elif f == 3:
                pred = (a + b) // 2
            else:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            cur[x] = (line[x] + pred) & 0xFF
        out[y] = cur
        prev = cur
    return out.reshape(height, width, channels)


def small_scene_dict(frames=8, width=96, height=64, **image):
    """A small rotating 4-cube with a trail, as a dict in the scene file's form."""
    return {
        "name": "small_cube",
        "dim": 4,
        "animation": {"frames": frames, "fps": 10},
        "image": {"width": width, "height": height, **image},
        "objects": [{
            "shape": "hypercube",
            "trails": [{"vertices": [0], "every": 2}],
            "keys": [{"frame": 0, "rotations": [[0, 3, 10]]},
                     {"frame": frames - 1, "rotations": [[0, 3, 100], [1, 2, 40]]}],
        }],
    }


@pytest.fixture
def small_scene_file(tmp_path):
    import json
    path = tmp_path / "small_cube.json"
    path.write_text(json.dumps(small_scene_dict(), indent=2))
    return path
