"""A 1000-frame render loop, and loops over scene loading and errors, leak nothing.

Measured as the growth of the process's resident set (VmRSS) after a warm-up, so that caches,
the allocator's pools and numpy's first allocations are in place before the first reading.
"""

import gc

import numpy as np
import pytest

import ndrender
from conftest import small_scene_dict

MIB = 1 << 20


def rss_bytes():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    pytest.skip("no VmRSS in /proc/self/status")


def growth(step, warmup, count):
    for i in range(warmup):
        step(i)
    gc.collect()
    before = rss_bytes()
    for i in range(count):
        step(i)
    gc.collect()
    return rss_bytes() - before


def test_a_1000_frame_render_loop_leaks_nothing():
    # 200×150 frames: each returns a 480 KB float32 array and a 120 KB uint8 one. A leak of one
    # array per frame would grow the RSS by ≥ 117 MiB over 1000 frames; of the C++ framebuffer
    # (480 KB) as much. Tolerance 4 MiB (4 KB per frame): the allocator's and Python's own
    # bookkeeping stay well below it, and any leak of a frame's buffers is far above it.
    s = ndrender.Scene.from_dict(small_scene_dict(frames=50, width=200, height=150))
    checksum = [0.0]

    def step(i):
        frame = i % s.frame_count
        checksum[0] += float(s.render(frame, threads=1)[75, 100, 0])
        checksum[0] += float(s.render(frame, dtype=np.uint8, threads=1)[0, 0, 0])

    grew = growth(step, warmup=100, count=1000)
    print(f"RSS growth over 1000 frames (2 renders each): {grew / MIB:.2f} MiB")
    assert grew < 4 * MIB, grew


def test_loading_and_errors_leak_nothing():
    # 300 scenes built and dropped, 300 SceneErrors raised, 300 rotation powers: tolerance
    # 4 MiB again; a scene (its meshes, paths and FrameRenderer) is tens of KB, so leaking each
    # would grow the RSS by far more.
    d = small_scene_dict()
    bad = small_scene_dict()
    bad["dim"] = 1
    r = np.linalg.qr(np.random.default_rng(0).standard_normal((16, 16)))[0]
    if np.linalg.det(r) < 0:
        r[:, 0] = -r[:, 0]

    def step(i):
        s = ndrender.Scene.from_dict(d)
        s.render(i % s.frame_count, threads=1)
        with pytest.raises(ndrender.SceneError):
            ndrender.Scene.from_dict(bad)
        ndrender.RotationPower(r).power(np.linspace(0, 1, 8))

    grew = growth(step, warmup=30, count=300)
    print(f"RSS growth over 300 loads, errors and powers: {grew / MIB:.2f} MiB")
    assert grew < 4 * MIB, grew
