"""Scenes from Python: errors with fields, frames equal to the CLI's files, exports, threads."""

import copy
import json
import threading

import numpy as np
import pytest

import ndrender
from conftest import SOURCE_DIR, cli_error_line, read_png, run_cli, small_scene_dict


def write_scene(path, d):
    path.write_text(json.dumps(d, indent=2))
    return path


def test_load_and_properties(small_scene_file):
    s = ndrender.Scene.load(small_scene_file)
    assert (s.name, s.dim, s.frame_count, s.fps, s.width, s.height) == \
        ("small_cube", 4, 8, 10.0, 96, 64)
    assert s.objects == ["hypercube"] and s.source == str(small_scene_file)
    assert "4-D" in repr(s) and "hypercube" in s.summary
    r = s.resized(40, 30)
    assert (r.width, r.height, s.width) == (40, 30, 96)
    assert r.render(0).shape == (30, 40, 4)


def test_load_error_has_the_fields_of_the_cli_line(tmp_path):
    d = small_scene_dict()
    d["objects"][0]["style"] = {"edge_colour": "#ff0000"}
    path = write_scene(tmp_path / "bad.json", d)
    line = cli_error_line("check", path)
    with pytest.raises(ndrender.SceneError) as info:
        ndrender.Scene.load(path)
    e = info.value
    assert str(e) == line
    assert e.file == str(path) and e.pointer == "/objects/0/style/edge_colour"
    assert isinstance(e.line, int) and isinstance(e.column, int)
    assert line == f"{e.file}:{e.line}:{e.column}: {e.pointer}: {e.message}"
    # The line and column are those of the key in the file.
    text_line = path.read_text().splitlines()[e.line - 1]
    assert text_line[e.column - 1:].startswith('"edge_colour"')
    assert "did you mean \"edge_color\"" in e.message
    assert isinstance(e, ndrender.InputError) and isinstance(e, ValueError)


def test_syntax_and_missing_file_errors(tmp_path):
    path = tmp_path / "broken.json"
    path.write_text('{"dim": 4,\n  "objects": [ }')
    line = cli_error_line("check", path)
    with pytest.raises(ndrender.SceneError) as info:
        ndrender.Scene.load(path)
    assert str(info.value) == line and info.value.line == 2
    with pytest.raises(ndrender.SceneError) as info:
        ndrender.Scene.load(tmp_path / "missing.json")
    assert str(info.value) == cli_error_line("check", tmp_path / "missing.json")


def test_a_key_that_is_no_rotation_is_a_scene_error(tmp_path):
    d = small_scene_dict()
    d["objects"][0]["keys"][1] = {"frame": 7, "matrix": [[1, 0, 0, 0], [0, 1, 0, 0],
                                                         [0, 0, 1, 0], [0, 0, 0, 2]]}
    path = write_scene(tmp_path / "pose.json", d)
    line = cli_error_line("check", path)
    with pytest.raises(ndrender.SceneError) as info:
        ndrender.Scene.load(path)
    assert str(info.value) == line
    assert info.value.pointer.startswith("/objects/0/keys/1")


def test_from_dict(tmp_path):
    d = small_scene_dict()
    s = ndrender.Scene.from_dict(d)
    assert s.frame_count == 8 and s.name == "small_cube"
    nameless = copy.deepcopy(d)
    del nameless["name"]
    assert ndrender.Scene.from_dict(nameless).name == "scene"
    # numpy values are accepted as lists and numbers.
    d2 = copy.deepcopy(d)
    d2["image"]["width"] = np.int64(50)
    d2["objects"][0]["keys"][0]["rotations"] = np.array([[0, 3, 10]])
    assert ndrender.Scene.from_dict(d2).width == 50
    bad = copy.deepcopy(d)
    bad["animation"]["frames"] = -3
    with pytest.raises(ndrender.SceneError) as info:
        ndrender.Scene.from_dict(bad)
    e = info.value
    assert e.file == "<dict>" and e.pointer == "/animation/frames"
    # The place is the key path in the dict, not a line of a text made from it.
    assert e.line is None and str(e) == "<dict>: /animation/frames: " + e.message
    with pytest.raises(TypeError):
        ndrender.Scene.from_dict({"dim": 4, "objects": [object()]})
    # The same dict from the same text gives the same scene as the file.
    path = write_scene(tmp_path / "small_cube.json", d)
    assert np.array_equal(ndrender.Scene.load(path).render(3), s.render(3))


@pytest.mark.parametrize("image", [{}, {"background": "#204060", "background_alpha": 0.5}])
def test_render_uint8_equals_the_cli_png(tmp_path, image):
    # The same pipeline and the same quantisation as the PNG writer: equal bytes, no tolerance.
    d = small_scene_dict(**image)
    path = write_scene(tmp_path / "small_cube.json", d)
    out = tmp_path / "cli"
    run_cli("render", path, "-o", out, "-q")
    s = ndrender.Scene.load(path)
    opaque = not image
    for frame in range(s.frame_count):
        png = read_png(out / f"frame_{frame:04d}.png")
        pixels = s.render(frame, dtype=np.uint8)
        assert pixels.shape == (64, 96, 4) and pixels.dtype == np.uint8
        if opaque:
            assert png.shape[2] == 3 and (pixels[..., 3] == 255).all()
            assert np.array_equal(pixels[..., :3], png), frame
        else:
            assert png.shape[2] == 4
            assert np.array_equal(pixels, png), frame


def test_render_float_is_linear_premultiplied(tmp_path):
    d = small_scene_dict(background="#ffffff")
    s = ndrender.Scene.from_dict(d)
    image = s.render(0)
    assert image.dtype == np.float32 and image.shape == (64, 96, 4)
    assert np.array_equal(image[0, 0], np.ones(4, dtype=np.float32))  # white, opaque corner
    assert image[..., :3].min() < 0.5  # the cube's dark edges are drawn
    image2, depth = s.render(0, depth=True)
    assert np.array_equal(image, image2) and depth.shape == (64, 96)
    assert np.isinf(depth[0, 0]) and np.isfinite(depth).any()
    # One thread or many: the same picture (frame_renderer.h).
    assert np.array_equal(s.render(5, threads=1), s.render(5, threads=3))


def test_frame_errors():
    s = ndrender.Scene.from_dict(small_scene_dict())
    with pytest.raises(ndrender.SceneError) as info:
        s.render(8)
    assert "8 is not a frame" in str(info.value) and "0 … 7" in str(info.value)
    with pytest.raises(ndrender.SceneError):
        s.render(-1)
    with pytest.raises(TypeError):
        s.render(0, dtype=np.float64)
    with pytest.raises(ndrender.SceneError):
        s.render_to("/nonexistent-dir-never", frames=[99])
    with pytest.raises(ndrender.SceneError):
        s.render_to("/nonexistent-dir-never", frames="3-20")


def test_render_to_writes_the_files_of_the_cli(tmp_path, small_scene_file):
    cli_dir, py_dir = tmp_path / "cli", tmp_path / "py"
    run_cli("render", small_scene_file, "-o", cli_dir, "--frames", "2-5", "-q")
    s = ndrender.Scene.load(small_scene_file)
    files = s.render_to(py_dir, frames="2-5")
    assert [f.name for f in files] == [f"frame_{k:04d}.png" for k in range(2, 6)]
    for f in files:
        assert f.read_bytes() == (cli_dir / f.name).read_bytes(), f.name
    assert [f.name for f in s.render_to(py_dir, frames=[7, 1, 7])] == \
        ["frame_0001.png", "frame_0007.png"]
    exr = s.render_to(tmp_path / "exr", frames=0, format="exr")
    assert exr[0].suffix == ".exr" and exr[0].stat().st_size > 0
    with pytest.raises(ndrender.OutputError):
        s.render_to(small_scene_file / "sub", frames=0)  # a file is in the way
    with pytest.raises(ndrender.InputError):
        s.render_to(py_dir, bits=12)


def test_export_gltf_equals_the_cli(tmp_path, small_scene_file):
    run_cli("export", "gltf", small_scene_file, "-o", tmp_path / "cli.glb")
    ndrender.Scene.load(small_scene_file).export_gltf(tmp_path / "py.glb")
    assert (tmp_path / "py.glb").read_bytes() == (tmp_path / "cli.glb").read_bytes()
    run_cli("export", "gltf", small_scene_file, "-o", tmp_path / "cli2.gltf", "--frames", "1-4",
            "--step")
    ndrender.Scene.load(small_scene_file).export_gltf(tmp_path / "py2.gltf", frames="1-4",
                                                       step=True)
    assert (tmp_path / "py2.gltf").read_bytes() == (tmp_path / "cli2.gltf").read_bytes()
    with pytest.raises(ndrender.SceneError):
        ndrender.Scene.load(small_scene_file).export_gltf(tmp_path / "x.glb", frames=[1, 3])


def test_threads_render_one_scene_at_once():
    s = ndrender.Scene.from_dict(small_scene_dict(frames=16))
    expected = [s.render(k, threads=1) for k in range(16)]
    results = {}

    def work(k):
        results[k] = s.render(k, threads=1)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(16)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in range(16):
        assert np.array_equal(results[k], expected[k]), k


def test_the_default_scene_renders():
    s = ndrender.Scene.load(SOURCE_DIR / "scenes" / "paper_fig1.json")
    assert s.frame_count == 60 and s.dim == 4
    image = s.resized(160, 120).render(30, dtype=np.uint8)
    assert image.shape == (120, 160, 4)
    assert (image[..., :3] < 128).any()  # dark lines on the white background


def test_render_to_stops_on_keyboard_interrupt(tmp_path):
    # SIGINT arrives while render_to runs with the GIL released: it finishes the frames in
    # flight, raises KeyboardInterrupt, and leaves only complete frames (no temporaries).
    import os
    import signal

    s = ndrender.Scene.from_dict(small_scene_dict(frames=3000, width=200, height=150))
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            s.render_to(tmp_path, threads=2)
    finally:
        timer.cancel()
    assert (tmp_path / "ndrender.json").exists()  # the manifest, as the CLI writes it
    names = sorted(p.name for p in tmp_path.iterdir() if p.name != "ndrender.json")
    assert 0 < len(names) < 3000, len(names)  # stopped early, after some frames
    assert all(n.startswith("frame_") and n.endswith(".png") for n in names), names[:5]
    last = read_png(tmp_path / names[-1])
    assert last.shape == (150, 200, 3)  # the last one written is whole


def test_a_long_frame_stops_on_keyboard_interrupt():
    # One frame of the 120-cell's cells at 4096 x 4096 on one thread takes about 5 s here (21 s
    # at 8192 x 8192): SIGINT 0.3 s in stops it between its tiles, well before it would end.
    import os
    import signal
    import time

    s = ndrender.Scene.load(SOURCE_DIR / "scenes" / "cell120_cells.json").resized(4096, 4096)
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    start = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            s.render(0, threads=1)
    finally:
        timer.cancel()
    # 0.3 s, then at most a tile and the 50 ms signal poll; 1.5 s leaves room for a busy machine.
    assert time.monotonic() - start < 1.8


def test_to_video_equals_the_cli(tmp_path, small_scene_file):
    """Scene.to_video is `ndrender render SCENE --video FILE`: the same frames to the same ffmpeg
    command, so the two mp4 files decode to the same pixels (x264 with the same settings and input
    is deterministic on one machine), and ffprobe sees the scene's frames, fps and size."""
    import shutil
    import subprocess
    if shutil.which("ffmpeg") is None:
        pytest.skip("ffmpeg is missing (renderer/tools/setup.sh installs it)")
    s = ndrender.Scene.load(small_scene_file)
    ours = tmp_path / "python.mp4"
    assert s.to_video(ours) == ours
    cli = tmp_path / "cli.mp4"
    run_cli("render", small_scene_file, "--video", cli, "-q")
    probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                            "-show_entries", "stream=nb_read_frames,r_frame_rate,width,height",
                            "-of", "csv=p=0", str(ours)], capture_output=True, text=True, check=True)
    assert probe.stdout.strip() == f"{s.width},{s.height},10/1,{s.frame_count}"

    def decoded(path):
        return subprocess.run(["ffmpeg", "-v", "error", "-i", str(path), "-f", "rawvideo",
                               "-pix_fmt", "rgb24", "-"], capture_output=True, check=True).stdout
    assert decoded(ours) == decoded(cli)
    with pytest.raises(ndrender.InputError, match="quality"):
        s.to_video(tmp_path / "bad.mp4", quality=99)
    assert not (tmp_path / "bad.mp4").exists()


def test_to_gif_size_is_a_number_of_pixels(small_scene_file):
    """to_gif's size bounds the preview's largest side: 2 to 16384 pixels. 0, a fraction, NaN or
    a non-number is an InputError before anything is rendered (0 used to give a 1 x 1 GIF); a size
    in range scales the 96 x 64 scene, aspect kept."""
    s = ndrender.Scene.load(small_scene_file)
    for bad in (0, -5, 1, 1.5, 0.001, float("nan"), float("inf"), 16385, 1e300):
        with pytest.raises(ndrender.InputError, match="expected a number of pixels from 2 to 16384"):
            s.to_gif(size=bad)
    for bad in ("480", None, True, [48]):
        with pytest.raises(ndrender.InputError, match="to_gif: size is"):
            s.to_gif(size=bad)
    a = s.to_gif(size=48, frames=[0, 1])
    assert (a.width, a.height) == (48, 32)
    assert a.data[:6] == b"GIF89a" and a.data[-1:] == b";"
    b = s.to_gif(size=2, frames=[0])
    assert (b.width, b.height) == (2, 1)


@pytest.fixture
def fig1():
    return ndrender.Scene.load(SOURCE_DIR / "scenes" / "paper_fig1.json")


def test_to_html_is_the_viewer_within_budget(fig1):
    page = fig1.to_html()
    assert page.startswith("<!DOCTYPE html>")
    assert "window.ndrenderViewer" in page and "@NDR_" not in page
    assert len(page.encode("utf-8")) < 200 * 1024, "the viewer of paper_fig1 must stay under 200 KB"
    part = fig1.to_html(frames="10-20")
    assert part != page
    with pytest.raises(ndrender.InputError):
        fig1.to_html(frames=[1, 3])


def test_repr_html_is_an_escaped_iframe(fig1):
    html = fig1._repr_html_()
    assert html.startswith('<iframe srcdoc="') and html.endswith("</iframe>")
    inside = html[len('<iframe srcdoc="'):html.index('" width=')]
    assert '"' not in inside and "<" not in inside, "srcdoc is escaped"
    import html as html_module
    assert html_module.unescape(inside) == fig1.to_html()


def gif_palettes(data):
    """The colour tables the GIF's frames use (a frame without a local table uses the global one),
    as a list with one entry per frame."""
    assert data[:6] in (b"GIF87a", b"GIF89a")
    packed = data[10]
    size = 3 << ((packed & 7) + 1) if packed & 0x80 else 0
    global_table = data[13:13 + size]
    at = 13 + size
    used = []

    def skip_sub_blocks(at):
        while data[at]:
            at += data[at] + 1
        return at + 1

    while data[at] != 0x3B:
        if data[at] == 0x21:  # an extension: label, then sub-blocks
            at = skip_sub_blocks(at + 2)
        elif data[at] == 0x2C:  # an image: descriptor, optional local table, LZW size, data
            flags = data[at + 9]
            at += 10
            table = global_table
            if flags & 0x80:
                size = 3 << ((flags & 7) + 1)
                table = data[at:at + size]
                at += size
            used.append(bytes(table))
            at = skip_sub_blocks(at + 1)
        else:
            raise AssertionError("not a GIF block at byte {}".format(at))
    return used


def test_show_gives_the_viewer_or_a_one_palette_gif(fig1):
    v = ndrender.show(fig1, size=240)
    assert isinstance(v, ndrender.Viewer) and v.width == 240 and v.height == 180
    assert "<iframe" in v._repr_html_()
    small = fig1.resized(80, 60)
    g = ndrender.show(small, gif=True, size=80)
    assert g.data[:6] == b"GIF89a" and (g.width, g.height) == (80, 60)
    tables = gif_palettes(g.data)
    assert len(tables) == small.frame_count
    assert len(set(tables)) == 1 and tables[0], \
        "one palette for every frame, not {}".format(len(set(tables)))
