"""`cmake --install` puts a working package where Debian's python3 finds it.

The package is installed into a temporary prefix (the same layout as the default /usr/local:
PREFIX/lib/python3.X/dist-packages/ndrender) and imported from there, by /usr/bin/python3, in a
fresh process with nothing of the build on its path; an EXR frame there shows that the image I/O
module (encode/image_io.h) is found beside the installed _core.so.
"""

import os
import subprocess
import sys
import sysconfig

from conftest import BINARY_DIR


def test_install_then_import(tmp_path):
    prefix = tmp_path / "prefix"
    r = subprocess.run(["cmake", "--install", str(BINARY_DIR), "--prefix", str(prefix),
                        "--component", "python"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    site = prefix / "lib" / version / "dist-packages"
    assert (site / "ndrender" / "__init__.py").exists()
    # The image I/O module (EXR, GIF, reading images) goes beside _core.so, where it is looked for.
    assert (site / "ndrender" / "libndrender_imageio.so").exists()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    scene = tmp_path / "cube.json"
    scene.write_text('{"dim": 4, "image": {"width": 32, "height": 24},'
                     ' "objects": [{"shape": "hypercube"}]}')
    code = ("import ndrender, numpy; "
            "print(ndrender.__file__); "
            "print(ndrender.RotationPower(-numpy.eye(4)).power(0.5).shape); "
            f"s = ndrender.Scene.load({str(scene)!r}); "
            f"f = s.render_to({str(tmp_path / 'exr')!r}, frames=0, format='exr'); "
            "print(f[0].suffix)")
    r = subprocess.run(["/usr/bin/python3", "-c", code], capture_output=True, text=True,
                       env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines() == [str(site / "ndrender" / "__init__.py"), "(4, 4)", ".exr"]


def test_the_default_install_folder_is_on_debians_path():
    # With the default prefix /usr/local, the package goes to /usr/local/lib/python3.X/
    # dist-packages: a folder on /usr/bin/python3's sys.path.
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    r = subprocess.run(["/usr/bin/python3", "-c", "import sys; print('\\n'.join(sys.path))"],
                       capture_output=True, text=True, env={"PATH": "/usr/bin:/bin"})
    assert f"/usr/local/lib/{version}/dist-packages" in r.stdout.splitlines()
    assert sysconfig.get_config_var("VERSION") == version[len("python"):]
