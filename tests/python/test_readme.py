"""The README's Python example runs as written (so that it cannot rot).

Every ```python block of the README's "## Python" section is executed, in order, in one
namespace, from the source folder (the example's paths are relative to it) with the output going
to a temporary folder (the example writes into out/..., relative to the working folder, so it is
run from a copy of the paths it reads).
"""

import os
import re

import numpy as np

from conftest import SOURCE_DIR


def python_blocks():
    text = (SOURCE_DIR / "README.md").read_text()
    section = re.search(r"^## Python\n(.*?)(?=^## )", text, re.S | re.M)
    assert section, "README.md has no '## Python' section"
    blocks = re.findall(r"^```python\n(.*?)^```", section.group(1), re.S | re.M)
    assert blocks, "the README's Python section has no ```python block"
    return blocks


def test_readme_example_runs(tmp_path, monkeypatch):
    (tmp_path / "scenes").symlink_to(SOURCE_DIR / "scenes")
    monkeypatch.chdir(tmp_path)
    namespace = {}
    for block in python_blocks():
        exec(compile(block, "README.md (Python section)", "exec"), namespace)
    # What the example promises: a frame as an array and files on disk.
    assert isinstance(namespace.get("image"), np.ndarray)
    assert any((tmp_path / "out").rglob("*.png"))
    assert not os.path.exists(SOURCE_DIR / "scenes" / "out")
