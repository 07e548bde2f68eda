"""The CSS named colours the C++ table is tested against (tests/scene/data/
css_color4_named_colors.txt, typed from CSS Color 4 §6.1) equal an independently written table:
Pillow's ImageColor.colormap (Debian's python3-pil), which lists the same 148 names."""
import os
import pathlib

import pytest

ImageColor = pytest.importorskip("PIL.ImageColor", reason="needs python3-pil")

DATA = pathlib.Path(os.environ["NDRENDER_SOURCE_DIR"]) / "tests/scene/data/css_color4_named_colors.txt"


def test_the_148_names_equal_pillows():
    ours = dict(line.split() for line in DATA.read_text().splitlines() if line.strip())
    theirs = {name: value.lower().lstrip("#") for name, value in ImageColor.colormap.items()}
    assert len(ours) == 148
    assert ours == theirs
