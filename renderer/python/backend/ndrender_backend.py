"""The PEP 517 build backend of the ndrender Python package (pyproject.toml names it, in-tree).

`pip install .` and `python3 -m build --wheel` call build_wheel(). It builds the module alone
with CMake (the targets ndrender_python, which brings the image-I/O module and the package's
Python files into BUILD/python/ndrender, and ndrender, the command-line program) and writes the
wheel with the standard library's zipfile: no setuptools, no wheel package, nothing to download,
so it works offline in a plain venv of Debian's python3 with --no-build-isolation.

The build folder is, first found:
  the config setting build-dir (pip install --config-settings build-dir=DIR .),
  the environment variable NDRENDER_BUILD_DIR,
  build/ of the source tree where it is configured (the README's build: reused as it is),
  build-wheel/ of the source tree, configured here with the tests and benchmarks off.

The wheel holds ndrender/ (the extension _core, libndrender_imageio.so beside it, where
encode/image_io.h looks first, the Python files, the .pyi stubs and py.typed), the executable as
ndrender/ndrender-cli (beside the image-I/O module, so it finds it too) and the console script
`ndrender`, which runs it (ndrender/_cli.py).
"""

import base64
import hashlib
import os
import pathlib
import re
import stat
import subprocess
import sys
import sysconfig
import zipfile

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[3]
NAME = "ndrender"
CLI_IN_WHEEL = "ndrender-cli"
# Files of BUILD/python/ndrender that go into the wheel (no __pycache__, no stray outputs).
PACKAGE_FILE = re.compile(r"^(.+\.pyi?|py\.typed|libndrender_imageio\.so|_core\..+\.so)$")
SUMMARY = "Animations of n-dimensional objects, and SO(n) and Gaussian interpolation"


def _version():
    text = (SOURCE_DIR / "CMakeLists.txt").read_text()
    found = re.search(r"project\(\s*ndrender\s+VERSION\s+([0-9.]+)", text)
    if not found:
        raise RuntimeError("ndrender backend: no project(ndrender VERSION x.y.z) in CMakeLists.txt")
    return found.group(1)


def _tag():
    """The wheel's tag for the running interpreter: the module is built for it."""
    major, minor = sys.version_info[:2]
    interpreter = f"cp{major}{minor}"
    abi = interpreter + ("d" if sysconfig.get_config_var("Py_DEBUG") else "")
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{interpreter}-{abi}-{platform}"


def _say(text):
    print(f"ndrender backend: {text}", file=sys.stderr, flush=True)


def _build_dir(config_settings):
    setting = (config_settings or {}).get("build-dir") or os.environ.get("NDRENDER_BUILD_DIR")
    if setting:
        return pathlib.Path(setting).resolve(), False
    default = SOURCE_DIR / "build"
    if (default / "CMakeCache.txt").exists():
        return default, False
    return SOURCE_DIR / "build-wheel", True


def _run(command):
    _say(" ".join(str(c) for c in command))
    subprocess.run([str(c) for c in command], check=True, stdout=sys.stderr)


def _configure(build):
    generator = ["-G", "Ninja"] if _which("ninja") else []
    _run(["cmake", "-S", SOURCE_DIR, "-B", build, *generator, "-DCMAKE_BUILD_TYPE=Release",
          "-DNDRENDER_BUILD_TESTS=OFF", "-DNDRENDER_BUILD_BENCHMARKS=OFF",
          "-DNDRENDER_GLTF_TOOL_CHECKS=OFF", f"-DPython3_EXECUTABLE={sys.executable}"])


def _which(program):
    for folder in os.environ.get("PATH", "").split(os.pathsep):
        if folder and os.access(os.path.join(folder, program), os.X_OK):
            return True
    return False


def _build(config_settings):
    build, fresh = _build_dir(config_settings)
    if fresh and not (build / "CMakeCache.txt").exists():
        _configure(build)
    elif not (build / "CMakeCache.txt").exists():
        raise RuntimeError(f"ndrender backend: {build} is not a configured CMake build folder")
    jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
    _run(["cmake", "--build", build, "--parallel", jobs, "--target", "ndrender_python",
          "ndrender"])
    package = build / "python" / NAME
    module = package / ("_core" + sysconfig.get_config_var("EXT_SUFFIX"))
    if not module.exists():
        built = sorted(p.name for p in package.glob("_core*.so"))
        raise RuntimeError(
            f"ndrender backend: {build} has no {module.name} for this python ({sys.executable}): "
            f"it holds {', '.join(built) or 'no module'}; give a build folder configured with "
            f"-DPython3_EXECUTABLE={sys.executable} (config setting build-dir or NDRENDER_BUILD_DIR)")
    cli = build / "renderer" / NAME
    if not cli.exists():
        raise RuntimeError(f"ndrender backend: {build} has no executable renderer/{NAME}")
    return package, cli


def _metadata(version):
    readme = (SOURCE_DIR / "renderer" / "python" / "README.md")
    lines = [
        "Metadata-Version: 2.1",
        f"Name: {NAME}",
        f"Version: {version}",
        f"Summary: {SUMMARY}",
        "Requires-Python: >=3.9",
        "Requires-Dist: numpy",
    ]
    text = "\n".join(lines) + "\n"
    if readme.exists():
        text += "Description-Content-Type: text/markdown\n\n" + readme.read_text()
    return text


def _dist_info_files(version, tag):
    return {
        "METADATA": _metadata(version),
        "WHEEL": ("Wheel-Version: 1.0\nGenerator: ndrender_backend\nRoot-Is-Purelib: false\n"
                  f"Tag: {tag}\n"),
        "entry_points.txt": "[console_scripts]\nndrender = ndrender._cli:main\n",
        "top_level.txt": f"{NAME}\n",
    }


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}"


def _zip_date():
    epoch = int(os.environ.get("SOURCE_DATE_EPOCH", "315532800"))  # 1980-01-01, zip's first day
    return __import__("time").gmtime(max(epoch, 315532800))[:6]


def _write_wheel(path, entries):
    """entries: (name in the wheel, bytes, executable) in order; RECORD is added last."""
    record = []
    date = _zip_date()
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as wheel:
        for name, data, executable in entries:
            info = zipfile.ZipInfo(name, date_time=date)
            info.compress_type = zipfile.ZIP_DEFLATED
            # A regular file's mode: pip sets the executable bits only with S_IFREG there.
            info.external_attr = (stat.S_IFREG | (0o755 if executable else 0o644)) << 16
            wheel.writestr(info, data)
            record.append(_record_line(name, data))
        record_name = entries[-1][0].split("/")[0] + "/RECORD"
        record.append(f"{record_name},,")
        info = zipfile.ZipInfo(record_name, date_time=date)
        info.external_attr = (stat.S_IFREG | 0o644) << 16
        wheel.writestr(info, "\n".join(record) + "\n")


def get_requires_for_build_wheel(config_settings=None):
    return []


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    version, tag = _version(), _tag()
    package, cli = _build(config_settings)
    entries = []
    for file in sorted(package.iterdir()):
        if file.is_file() and PACKAGE_FILE.match(file.name):
            entries.append((f"{NAME}/{file.name}", file.read_bytes(), file.suffix == ".so"))
    entries.append((f"{NAME}/{CLI_IN_WHEEL}", cli.read_bytes(), True))
    dist_info = f"{NAME}-{version}.dist-info"
    for name, text in _dist_info_files(version, tag).items():
        entries.append((f"{dist_info}/{name}", text.encode(), False))
    wheel_name = f"{NAME}-{version}-{tag}.whl"
    _write_wheel(pathlib.Path(wheel_directory) / wheel_name, entries)
    _say(f"wrote {wheel_name} ({len(entries) + 1} files)")
    return wheel_name
