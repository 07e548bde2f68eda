"""numpy in and out: point sets as arrays in Scene.from_dict (no file, no text), mesh arrays, and
Scene.project's pixel coordinates."""

import copy

import numpy as np
import pytest

import ndrender

SEED = 20261225


def point_scene(shape, width=96, height=64):
    return {"dim": 4, "animation": {"frames": 4, "fps": 10},
            "image": {"width": width, "height": height},
            "objects": [{"shape": shape, "style": {"vertex_radius": 2},
                         "keys": [{"frame": 0, "rotations": [[0, 3, 10]]},
                                  {"frame": 3, "rotations": [[0, 3, 80], [1, 2, 30]]}]}]}


def data(n=300):
    rng = np.random.default_rng(SEED)
    print("seed", SEED)
    points = rng.standard_normal((n, 4))
    cls = rng.integers(0, 4, n)
    mass = rng.uniform(0.5, 3.0, n)
    names = np.array(["ab"[i % 2] + "xyz"[i % 3] for i in range(n)])
    return points, cls, mass, names


def write_csv(path, points, columns):
    """A point file with a header; repr() of a float round-trips it, so the CSV holds the same
    doubles as the array."""
    header = [f"x{k}" for k in range(points.shape[1])] + list(columns)
    rows = [",".join([repr(float(v)) for v in p] +
                     [str(c[i]) if not isinstance(c[i], (float, np.floating)) else repr(float(c[i]))
                      for c in columns.values()])
            for i, p in enumerate(points)]
    path.write_text(",".join(header) + "\n" + "\n".join(rows) + "\n")
    return path


@pytest.mark.parametrize("style", [
    {"color_by": "cls", "color_map": "okabe-ito"},
    {"color_by": "mass", "size_by": "mass"},
    {"color_by": "label"},
    {},
])
def test_an_array_renders_the_frames_of_the_same_csv_bit_for_bit(tmp_path, style):
    points, cls, mass, names = data()
    columns = {"cls": cls, "mass": mass, "label": names}
    csv = write_csv(tmp_path / "points.csv", points, columns)
    from_file = ndrender.Scene.from_dict(point_scene({"type": "points", "file": str(csv), **style}))
    from_array = ndrender.Scene.from_dict(
        point_scene({"type": "points", "points": points, "data": columns, **style}))
    for frame in range(4):
        a, b = from_file.render(frame), from_array.render(frame)
        assert a.any() and np.array_equal(a, b), frame  # the same doubles: the same pixels


def test_from_dict_leaves_the_callers_dict_as_it_was():
    points, cls, _, _ = data()
    d = point_scene({"type": "points", "points": points, "data": {"cls": cls}, "color_by": "cls"})
    before = copy.deepcopy(d)
    ndrender.Scene.from_dict(d)
    shape = d["objects"][0]["shape"]
    assert shape["points"] is points and set(shape) == set(before["objects"][0]["shape"])


def test_any_number_type_and_order_of_array(tmp_path):
    points, _, _, _ = data()
    reference = ndrender.Scene.from_dict(point_scene({"type": "points", "points": points}))
    for variant in (np.asfortranarray(points), points.tolist(), points.astype(np.float32)):
        s = ndrender.Scene.from_dict(point_scene({"type": "points", "points": variant}))
        expected = points.astype(np.float32).astype(np.float64) \
            if getattr(variant, "dtype", None) == np.float32 else points
        ref = reference if expected is points else ndrender.Scene.from_dict(
            point_scene({"type": "points", "points": expected}))
        assert np.array_equal(s.render(1), ref.render(1))


@pytest.mark.parametrize("shape, pointer, text", [
    ({"type": "points", "points": np.zeros((5, 3))}, "/objects/0/shape/points",
     "have 3 coordinates but the scene's dim is 4"),
    ({"type": "points", "points": np.zeros(5)}, "/objects/0/shape/points", "expected (N, n)"),
    ({"type": "points", "points": np.full((2, 4), np.nan)}, "/objects/0/shape/points",
     "not finite"),
    ({"type": "points", "points": np.zeros((5, 4)), "data": {"m": np.zeros(4)}, "size_by": "m"},
     "/objects/0/shape/data/m", "has 4 values; expected 5"),
    ({"type": "points", "points": np.zeros((5, 4)), "data": {"mass": np.zeros(5)},
      "color_by": "mas"}, "/objects/0/shape/color_by", 'did you mean "mass"'),
    ({"type": "points", "points": np.zeros((5, 4)), "data": {"t": np.array(list("abcde"))},
      "size_by": "t"}, "/objects/0/shape/data/t", "holds text"),
])
def test_bad_arrays_are_scene_errors_at_the_key(shape, pointer, text):
    with pytest.raises(ndrender.SceneError) as info:
        ndrender.Scene.from_dict(point_scene(shape))
    assert info.value.pointer == pointer, str(info.value)
    assert text in str(info.value) and str(info.value).startswith(f"<dict>: {pointer}: ")


def test_points_that_are_not_numbers_are_a_type_error():
    with pytest.raises(TypeError) as info:
        ndrender.Scene.from_dict(point_scene({"type": "points", "points": [["a", "b"]]}))
    assert "/objects/0/shape/points" in str(info.value)


def test_the_manifest_tells_two_arrays_apart(tmp_path):
    points, _, _, _ = data()
    s = ndrender.Scene.from_dict(point_scene({"type": "points", "points": points}))
    s.render_to(tmp_path / "out", frames=0)
    same = ndrender.Scene.from_dict(point_scene({"type": "points", "points": points.copy()}))
    assert same.render_to(tmp_path / "out", frames=0, resume=True)
    moved = ndrender.Scene.from_dict(point_scene({"type": "points", "points": points + 1e-9}))
    with pytest.raises(ndrender.InputError):
        moved.render_to(tmp_path / "out", frames=0, resume=True)


def test_mesh_arrays_equal_mesh_lists():
    vertices = np.array([[1, 1, 0, 0], [-1, 1, 0, 0], [-1, -1, 0, 0], [1, -1, 0, 0.5]], float)
    edges = np.array([[0, 1], [1, 2], [2, 3], [3, 0]])
    faces = np.array([[0, 1, 2, 3]])
    arrays = {"type": "mesh", "vertices": vertices, "edges": edges, "faces": faces}
    lists = {"type": "mesh", "vertices": vertices.tolist(), "edges": edges.tolist(),
             "faces": faces.tolist()}
    a = ndrender.Scene.from_dict(point_scene(arrays)).render(2)
    b = ndrender.Scene.from_dict(point_scene(lists)).render(2)
    assert a.any() and np.array_equal(a, b)


def test_project_gives_the_pixels_that_render_draws():
    points, _, _, _ = data(50)
    s = ndrender.Scene.from_dict(point_scene({"type": "points", "points": points}, 120, 90))
    [(xy, depth)] = s.project(2)
    assert xy.shape == (50, 2) and depth.shape == (50,) and xy.dtype == np.float64
    assert np.isfinite(xy).all() and np.isfinite(depth).all()
    image = s.render(2, dtype=np.uint8)
    background = image[0, 0].copy()
    inside = (xy[:, 0] >= 0) & (xy[:, 0] < 120) & (xy[:, 1] >= 0) & (xy[:, 1] < 90)
    assert inside.sum() > 25
    for x, y in xy[inside]:
        # The dot (radius 2 px) covers the vertex's own pixel.
        assert not np.array_equal(image[int(y), int(x)], background), (x, y)
    assert not np.array_equal(s.project(0)[0][0], xy)  # the points move between frames
    assert np.array_equal(s.project(2, threads=1)[0][0], xy)


def test_a_million_8d_points_cost_at_most_twice_their_bytes(tmp_path):
    # In a fresh process, so that ru_maxrss (the peak) before from_dict is the array's and the
    # interpreter's. The peak grows by the one copy of the array (the point table's, which the
    # builder moves into the scene's mesh) and the colours: 1.33x measured, 2x allowed. The time
    # is about a second; 5 s allowed, the machine being shared (printed).
    import subprocess
    import sys
    code = """if True:
        import resource, time
        import numpy as np
        import ndrender
        X = np.random.default_rng(7).standard_normal((1_000_000, 8))
        cls = np.arange(1_000_000) % 5
        d = {"dim": 8, "image": {"width": 64, "height": 64},
             "objects": [{"shape": {"type": "points", "points": X, "data": {"cls": cls},
                                    "color_by": "cls", "color_map": "okabe-ito"}}]}
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
        start = time.perf_counter()
        scene = ndrender.Scene.from_dict(d)
        seconds = time.perf_counter() - start
        after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
        print(seconds, (after - before) / X.nbytes)
    """
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    seconds, ratio = map(float, r.stdout.split())
    print(f"from_dict of 1e6 x 8 points: {seconds:.3f} s, peak {ratio:.2f}x the array's bytes")
    assert ratio <= 2.0 and seconds <= 5.0, (seconds, ratio)


@pytest.mark.parametrize("shape, pointer, text", [
    ({"type": "mesh", "vertices": np.zeros((3, 3)), "edges": np.array([[0, 1]])},
     "/objects/0/shape/vertices", "have 3 coordinates each; expected 4"),
    ({"type": "mesh", "vertices": np.zeros((3, 4)), "edges": np.array([[0, 1], [1, 3]])},
     "/objects/0/shape/edges/1/1", "vertex index 3 is out of range; expected 0 … 2"),
    ({"type": "mesh", "vertices": np.zeros((3, 4)), "edges": np.array([[0, 1], [2, 2]])},
     "/objects/0/shape/edges/1", "expected"),
    ({"type": "mesh", "vertices": np.zeros((3, 4)), "edges": np.array([0, 1])},
     "/objects/0/shape/edges", "expected (M, 2)"),
    ({"type": "mesh", "vertices": np.zeros((4, 4)), "faces": np.array([[0, 1, 2], [0, 3, 3]])},
     "/objects/0/shape/faces/1/2", "repeated in this face"),
    ({"type": "mesh", "vertices": np.array([[0, 0, 0, np.inf]] * 2), "edges": np.array([[0, 1]])},
     "/objects/0/shape/vertices/0/3", "expected a finite number"),
])
def test_bad_mesh_arrays_are_scene_errors_at_the_element(shape, pointer, text):
    with pytest.raises(ndrender.SceneError) as info:
        ndrender.Scene.from_dict(point_scene(shape))
    assert info.value.pointer == pointer, str(info.value)
    assert text in str(info.value) and str(info.value).startswith(f"<dict>: {pointer}: ")


def test_mesh_indices_that_are_not_integers_are_a_type_error():
    with pytest.raises(TypeError) as info:
        ndrender.Scene.from_dict(point_scene({"type": "mesh", "vertices": np.zeros((2, 4)),
                                              "edges": np.array([[0.0, 1.0]])}))
    assert "/objects/0/shape/edges" in str(info.value) and "expected integers" in str(info.value)


def test_a_million_vertex_mesh_goes_in_without_text():
    # 1e6 vertices in 3-D and 1e6 - 1 edges (40 MB of arrays): from_dict takes the arrays as they
    # are (no JSON text: that took 48 s and 1.7 GB), so about 0.25 s and one copy of each array:
    # at most 2x their bytes and 5 s allowed on a shared machine (printed).
    import subprocess
    import sys
    code = """if True:
        import resource, time
        import numpy as np
        import ndrender
        V = np.random.default_rng(3).standard_normal((1_000_000, 3))
        E = np.stack([np.arange(999_999), np.arange(1, 1_000_000)], 1)
        d = {"dim": 3, "image": {"width": 64, "height": 64},
             "objects": [{"shape": {"type": "mesh", "vertices": V, "edges": E}}]}
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
        start = time.perf_counter()
        scene = ndrender.Scene.from_dict(d)
        seconds = time.perf_counter() - start
        after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
        print(seconds, (after - before) / (V.nbytes + E.nbytes))
    """
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    seconds, ratio = map(float, r.stdout.split())
    print(f"from_dict of a 1e6-vertex mesh: {seconds:.3f} s, peak {ratio:.2f}x the arrays' bytes")
    assert seconds < 5 and ratio <= 2.0
