"""`pip install .` into a venv of Debian's python3, and the wheel of `python3 -m build --wheel`.

Each test makes a venv as the README does (/usr/bin/python3 -m venv --system-site-packages, for
Debian's numpy), installs the package offline (--no-build-isolation --no-index; the in-tree
backend reuses this build folder through NDRENDER_BUILD_DIR), and then, from a folder outside the
source tree with nothing of the build on PYTHONPATH: imports ndrender from the venv, renders a
frame (and an EXR, which needs the image-I/O module beside _core), runs `python -m ndrender
--version` and the `ndrender` console script, and uninstalls, after which the venv's own folders
hold exactly the files they held before. (A root install in /usr/local stays importable through
--system-site-packages, so the venv's files are what is compared.) Both tests are in this one file
so that they run one after the other: each runs `cmake --build` on the build folder.
"""

import os
import subprocess
import sys
import zipfile

from conftest import BINARY_DIR, SOURCE_DIR

VERSION_LINE = "ndrender " + next(
    line.split("VERSION")[1].split()[0].rstrip(")")
    for line in (SOURCE_DIR / "CMakeLists.txt").read_text().splitlines()
    if line.startswith("project(ndrender"))


def clean_env():
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env["NDRENDER_BUILD_DIR"] = str(BINARY_DIR)
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    return env


def run(args, cwd, expect=0):
    r = subprocess.run([str(a) for a in args], capture_output=True, text=True, cwd=cwd,
                       env=clean_env())
    assert r.returncode == expect, (args, r.returncode, r.stdout[-3000:], r.stderr[-3000:])
    return r


def venv_files(venv):
    # The venv's own files; pip's and the interpreter's byte-code caches come and go on their own.
    return {str(p.relative_to(venv)) for p in venv.rglob("*")
            if "__pycache__" not in p.parts and not p.is_dir()}


def make_venv(path):
    run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", path], cwd=path.parent)
    return path


def site_packages(venv):
    return venv / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"


def check_installed(venv, work):
    work.mkdir()
    scene = work / "cube.json"
    scene.write_text('{"dim": 4, "image": {"width": 32, "height": 24},'
                     ' "objects": [{"shape": "hypercube"}]}')
    python = venv / "bin" / "python"
    code = ("import ndrender, numpy; "
            "print(ndrender.__file__); "
            f"s = ndrender.Scene.load({str(scene)!r}); "
            "print(s.render(0, dtype=numpy.uint8).shape); "
            f"print(s.render_to({str(work / 'exr')!r}, frames=0, format='exr')[0].suffix)")
    out = run([python, "-c", code], cwd=work).stdout.splitlines()
    package = site_packages(venv) / "ndrender"
    assert out == [str(package / "__init__.py"), "(24, 32, 4)", ".exr"], out
    for name in ("py.typed", "_core.pyi", "ndrender-cli", "libndrender_imageio.so"):
        assert (package / name).exists(), name
    assert run([python, "-m", "ndrender", "--version"], cwd=work).stdout.strip() == VERSION_LINE
    assert run([venv / "bin" / "ndrender", "--version"], cwd=work).stdout.strip() == VERSION_LINE
    # The console script runs the real program: its errors and exit codes are the CLI's.
    r = run([venv / "bin" / "ndrender", "check", work / "missing.json"], cwd=work, expect=2)
    assert r.stderr.startswith("ndrender: error: "), r.stderr


def uninstall_leaves_nothing(venv, before, work):
    run([venv / "bin" / "python", "-m", "pip", "uninstall", "-y", "ndrender"], cwd=work)
    after = venv_files(venv)
    assert after == before, (sorted(after - before), sorted(before - after))


def test_pip_install_into_a_venv(tmp_path):
    venv = make_venv(tmp_path / "venv")
    before = venv_files(venv)
    run([venv / "bin" / "pip", "install", "--no-build-isolation", "--no-index", SOURCE_DIR],
        cwd=tmp_path)
    check_installed(venv, tmp_path / "work")
    uninstall_leaves_nothing(venv, before, tmp_path)


def test_wheel_from_python_build(tmp_path):
    dist = tmp_path / "dist"
    run(["/usr/bin/python3", "-m", "build", "--no-isolation", "--wheel", "--outdir", dist,
         SOURCE_DIR], cwd=tmp_path)
    wheels = list(dist.glob("*.whl"))
    assert len(wheels) == 1, wheels
    names = set(zipfile.ZipFile(wheels[0]).namelist())
    for name in ("ndrender/__init__.py", "ndrender/_core.pyi", "ndrender/py.typed",
                 "ndrender/libndrender_imageio.so", "ndrender/ndrender-cli"):
        assert name in names, (name, sorted(names))
    assert any(n.startswith("ndrender/_core.") and n.endswith(".so") for n in names)
    dist_info = [n for n in names if n.endswith(".dist-info/entry_points.txt")]
    assert len(dist_info) == 1
    entry_points = zipfile.ZipFile(wheels[0]).read(dist_info[0]).decode()
    assert "ndrender = ndrender._cli:main" in entry_points
    venv = make_venv(tmp_path / "venv")
    before = venv_files(venv)
    run([venv / "bin" / "pip", "install", "--no-index", wheels[0]], cwd=tmp_path)
    check_installed(venv, tmp_path / "work")
    uninstall_leaves_nothing(venv, before, tmp_path)
