"""Scene.render_to follows the CLI's output policy (renderer/output/output_policy.h).

Each case sets up two identical folders, renders into one with `ndrender render -o` and into the
other with Scene.render_to, and checks the two agree: the error (exit 2 / InputError, the same
text), the warnings (stderr / UserWarning, the same text), the frames trusted under resume, the
files left and the manifest written. Frames are trusted when resume keeps a planted frame: a
complete frame file of the right size holding another frame's picture.
"""

import json
import shutil
import subprocess
import warnings

import pytest

import ndrender
from conftest import EXE, SOURCE_DIR, run_cli, small_scene_dict


@pytest.fixture
def scenes(tmp_path):
    """Two scene files: an 8-frame cube, and the same cube with 12 frames (another render)."""
    short = tmp_path / "short.json"
    short.write_text(json.dumps(small_scene_dict(frames=8), indent=2))
    long = tmp_path / "long.json"
    long.write_text(json.dumps(small_scene_dict(frames=12), indent=2))
    return short, long


def twin_folders(tmp_path, setup):
    """Two folders set up alike by `setup(dir)`."""
    cli, py = tmp_path / "cli", tmp_path / "py"
    for d in (cli, py):
        setup(d)
    return cli, py


def render_cli(scene, folder, *flags):
    """`ndrender render` into folder: (exit code, stderr lines with folder written DIR)."""
    r = subprocess.run([EXE, "render", str(scene), "-o", str(folder), "-q", *flags],
                       capture_output=True, text=True, cwd=SOURCE_DIR)
    return r.returncode, r.stderr.replace(str(folder), "DIR").splitlines()


def render_py(scene_file, folder, from_text=False, **kwargs):
    """Scene.render_to into folder: (the error or None, the warning lines), as the CLI's."""
    if from_text:
        scene = ndrender.Scene.from_json(scene_file.read_text(), str(scene_file),
                                         str(scene_file.parent))
    else:
        scene = ndrender.Scene.load(scene_file)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            scene.render_to(folder, **kwargs)
            error = None
        except ndrender.Error as e:
            error = e
    lines = [f"ndrender: warning: {w.message}".replace(str(folder), "DIR") for w in caught
             if issubclass(w.category, UserWarning)]
    if error is not None:
        lines.append(f"ndrender: error: {error}".replace(str(folder), "DIR"))
    return error, lines


def contents(folder):
    """Every file of the folder with its bytes (the manifest included)."""
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def plant(folder, target, source):
    """frame `target` replaced by a copy of frame `source`: complete, of the right size, wrong."""
    shutil.copyfile(folder / f"frame_{source:04d}.png", folder / f"frame_{target:04d}.png")


def test_resume_into_a_matching_folder_trusts_its_frames(tmp_path, scenes):
    short, _ = scenes

    def setup(d):
        run_cli("render", short, "-o", d, "--frames", "0-3", "-q")
        plant(d, 0, 3)

    cli, py = twin_folders(tmp_path, setup)
    assert render_cli(short, cli, "--resume") == (0, [])
    assert render_py(short, py, resume=True) == (None, [])
    assert contents(cli) == contents(py)
    assert contents(py)["frame_0000.png"] == contents(py)["frame_0003.png"]  # kept: trusted
    # The same scene made from its file's text has the same manifest: also trusted.
    plant(py, 1, 3)
    assert render_py(short, py, from_text=True, resume=True) == (None, [])
    assert contents(py)["frame_0001.png"] == contents(py)["frame_0003.png"]


def test_resume_into_another_scenes_folder_is_refused(tmp_path, scenes):
    short, long = scenes
    cli, py = twin_folders(tmp_path, lambda d: run_cli("render", long, "-o", d, "-q"))
    before = contents(py)
    code, cli_lines = render_cli(short, cli, "--resume")
    error, py_lines = render_py(short, py, resume=True)
    assert code == 2 and type(error) is ndrender.InputError  # exit 2 is InputError, not SceneError
    assert py_lines == cli_lines and len(cli_lines) == 1, (cli_lines, py_lines)
    assert cli_lines[0].startswith(
        "ndrender: error: DIR/ndrender.json: --resume: this folder holds another render: the scene "
        "(or a file it reads), the frame count changed; expected the same scene,"), cli_lines
    assert error.file == str(py / "ndrender.json")
    assert contents(py) == before == contents(cli)  # nothing written
    # A scene from a dict hashes its own text (json.dumps(d, indent=2)), not the file's: from a
    # file of the same scene written otherwise, another scene.
    compact = tmp_path / "compact.json"
    compact.write_text(json.dumps(small_scene_dict(frames=8)))
    same = tmp_path / "same"
    run_cli("render", compact, "-o", same, "--frames", "0-1", "-q")
    with pytest.raises(ndrender.InputError, match="another render: the scene \\(or a file it "
                                                  "reads\\) changed; expected"):
        ndrender.Scene.from_dict(small_scene_dict(frames=8)).render_to(same, resume=True)


def test_without_resume_frames_outside_the_animation_are_a_warning(tmp_path, scenes):
    short, long = scenes
    cli, py = twin_folders(tmp_path, lambda d: run_cli("render", long, "-o", d, "-q"))
    code, cli_lines = render_cli(short, cli)
    error, py_lines = render_py(short, py)
    assert (code, error) == (0, None)
    assert py_lines == cli_lines == [
        "ndrender: warning: DIR holds 4 frame files outside this animation's frames 0-7 (the first "
        "is frame_0008.png), which this render's manifest does not record, so render --clean "
        "keeps them: remove them, or use another folder"]
    assert contents(cli) == contents(py)


def test_clean_removes_the_earlier_render_only(tmp_path, scenes):
    short, long = scenes

    def setup(d):
        run_cli("render", long, "-o", d, "-q")
        (d / "notes.txt").write_text("mine")

    cli, py = twin_folders(tmp_path, setup)
    assert render_cli(short, cli, "--clean") == (0, [])
    assert render_py(short, py, clean=True) == (None, [])
    assert contents(cli) == contents(py)
    assert sorted(contents(py)) == [f"frame_{k:04d}.png" for k in range(8)] + \
        ["ndrender.json", "notes.txt"]


def test_resume_without_a_manifest_renders_every_frame_again(tmp_path, scenes):
    short, _ = scenes

    def setup(d):
        run_cli("render", short, "-o", d, "--frames", "0-3", "-q")
        (d / "ndrender.json").unlink()
        plant(d, 2, 3)

    cli, py = twin_folders(tmp_path, setup)
    code, cli_lines = render_cli(short, cli, "--resume")
    error, py_lines = render_py(short, py, resume=True)
    assert (code, error) == (0, None)
    assert py_lines == cli_lines == [
        "ndrender: warning: --resume: DIR has no manifest (ndrender.json) to prove its 4 frame "
        "files are this render's, so every frame is rendered again"]
    assert contents(cli) == contents(py)
    assert contents(py)["frame_0002.png"] != contents(py)["frame_0003.png"]  # not trusted
    assert json.loads(contents(py)["ndrender.json"])["frames"]["count"] == 8  # written


def test_clean_of_some_frames_removes_only_theirs(tmp_path, scenes):
    """--frames 1-2 --clean and render_to(frames=[1, 2], clean=True): only frames 1 and 2 of the
    earlier render go (and are rendered again); the manifest and the other frames stay."""
    short, _ = scenes

    def setup(d):
        run_cli("render", short, "-o", d, "-q")
        plant(d, 0, 3)  # marks frame 0: a clean of the whole render would remove it
        for k in (1, 2, 5):
            (d / f".frame_{k:04d}.a1B2c3.tmp.png").write_bytes(b"x")

    cli, py = twin_folders(tmp_path, setup)
    r = subprocess.run([EXE, "render", str(short), "-o", str(cli), "--frames", "1-2", "--clean"],
                       capture_output=True, text=True, cwd=SOURCE_DIR)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    assert r.stdout.startswith(f"removed 4 files of an earlier render from {cli}\n"), r.stdout
    assert render_py(short, py, frames=[1, 2], clean=True) == (None, [])
    assert contents(cli) == contents(py)
    names = sorted(contents(py))
    assert names == [".frame_0005.a1B2c3.tmp.png"] + [f"frame_{k:04d}.png" for k in range(8)] + \
        ["ndrender.json"], names
    assert contents(py)["frame_0000.png"] == contents(py)["frame_0003.png"]  # kept


def test_clean_without_a_manifest_removes_only_temporaries(tmp_path, scenes):
    short, _ = scenes

    def setup(d):
        d.mkdir()
        (d / "frame_0000.png").write_text("not a frame")
        (d / ".frame_0001.a1B2c3.tmp.png").write_bytes(b"x")
        (d / ".preview.Zz09Aa.tmp.gif").write_bytes(b"x")

    cli, py = twin_folders(tmp_path, setup)
    r = subprocess.run([EXE, "render", str(short), "-o", str(cli), "--frames", "1", "--clean",
                        "-q"], capture_output=True, text=True, cwd=SOURCE_DIR)
    error, py_lines = render_py(short, py, frames=[1], clean=True)
    assert (r.returncode, error) == (0, None)
    cli_lines = r.stderr.replace(str(cli), "DIR").splitlines()
    assert py_lines == cli_lines == [
        "ndrender: warning: --clean: DIR has no manifest (ndrender.json) to say which frame files "
        "are a render's own, so it removed only temporaries and kept its 1 frame files"]
    assert contents(cli) == contents(py)
    # Frame 1's temporary goes; frame 0 (not a frame at all) stays; the preview's temporary stays
    # too, as this run covers only frame 1.
    assert sorted(contents(py)) == [".preview.Zz09Aa.tmp.gif", "frame_0000.png", "frame_0001.png",
                                    "ndrender.json"]
    assert contents(py)["frame_0000.png"] == b"not a frame"
