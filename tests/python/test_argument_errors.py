"""Errors like Python's: a wrong type is a TypeError naming the parameter, a bad value a
ValueError (ndrender.InputError) or, for scene content, ndrender.SceneError; errors from a dict
name the key path in it."""

import numpy as np
import pytest

import ndrender
from conftest import small_scene_dict


@pytest.fixture(scope="module")
def scene():
    return ndrender.Scene.from_dict(small_scene_dict())


@pytest.mark.parametrize("call, text", [
    (lambda s, d: s.render_to(d, frames=[0.5]), "frames: 0.5 is a float; expected ints"),
    (lambda s, d: s.render_to(d, frames=1.5), "frames: 1.5 is a float; expected None, an int"),
    (lambda s, d: s.render_to(d, frames=[1, "2"]), "frames: '2' is a str; expected ints"),
    (lambda s, d: s.to_video(d / "a.mp4", quality="x"), "quality: 'x' is a str; expected an int"),
    (lambda s, d: s.to_video(d / "a.mp4", quality=20.5), "quality: 20.5 is a float"),
    (lambda s, d: s.render(0.5), "render(): frame: 0.5 is a float; expected an int"),
    (lambda s, d: s.render(0, threads="2"), "render(): threads: '2' is a str; expected an int"),
    (lambda s, d: s.render_to(d, format=3), "render_to(): format: 3 is a int; expected a str"),
    (lambda s, d: s.render_to(7), "render_to(): dir: 7 is a int; expected a path"),
    (lambda s, d: s.resized(10, None), "resized(): height: None is a NoneType; expected an int"),
    (lambda s, d: s.render(0, colour=1), "render(): unexpected keyword argument 'colour'"),
    (lambda s, d: ndrender.Scene.load(3), "load(): path: 3 is a int; expected a path"),
    (lambda s, d: ndrender.Scene.from_dict([1]), "d: [1] is a list; expected a dict"),
    (lambda s, d: ndrender.RotationPower("R"), "RotationPower(): R: 'R' is a str; expected an array"),
    (lambda s, d: ndrender.pose_interp(np.eye(3), np.eye(3), 0.5, tolerance="t"),
     "pose_interp(): tolerance: 't' is a str; expected a number"),
])
def test_a_wrong_type_is_a_type_error_naming_the_parameter(scene, tmp_path, call, text):
    with pytest.raises(TypeError) as info:
        call(scene, tmp_path)
    assert text in str(info.value)
    assert "incompatible function arguments" not in str(info.value)
    assert "Unable to cast" not in str(info.value)


def test_numpy_integers_are_ints(scene, tmp_path):
    assert scene.render(np.int64(1)).shape == (64, 96, 4)
    files = scene.render_to(tmp_path / "out", frames=np.array([0, 2]))
    assert [f.name for f in files] == ["frame_0000.png", "frame_0002.png"]


def test_a_bad_value_is_a_value_error(scene, tmp_path):
    for call in (lambda: scene.render(99), lambda: scene.render_to(tmp_path, frames=[99]),
                 lambda: scene.render_to(tmp_path, frames="x"),
                 lambda: scene.render_to(tmp_path, format="bmp"),
                 lambda: scene.to_video(tmp_path / "a.mp4", quality=999)):
        with pytest.raises(ndrender.SceneError) as info:
            call()
        assert isinstance(info.value, ValueError)
    with pytest.raises(ndrender.InputError) as info:
        scene.render_to(tmp_path, bits=12)
    assert isinstance(info.value, ValueError) and "bits: 12" in str(info.value)


@pytest.mark.parametrize("edit, pointer", [
    (lambda d: d["objects"][0].update(style={"edge_width": -1}), "/objects/0/style/edge_width"),
    (lambda d: d["objects"][0].update(stye={}), "/objects/0/stye"),
    (lambda d: d["animation"].update(frames="many"), "/animation/frames"),
    (lambda d: d["image"].update(width=np.int64(-5)), "/image/width"),
])
def test_dict_errors_name_the_key_path(edit, pointer):
    d = small_scene_dict()
    edit(d)
    with pytest.raises(ndrender.SceneError) as info:
        ndrender.Scene.from_dict(d)
    e = info.value
    assert e.pointer == pointer and e.file == "<dict>" and e.line is None and e.column is None
    assert str(e).startswith(f"<dict>: {pointer}: "), str(e)
