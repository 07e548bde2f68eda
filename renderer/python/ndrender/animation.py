"""Animations for notebooks: a scene's frames as an animated GIF, shown inline with no server.

``Scene.to_gif()`` renders the frames at a preview size into a temporary folder and assembles
them with the library's GIF writer (the same as ``ndrender render --gif``); ``show(scene,
gif=True)`` (viewer.py) makes one with a single palette through ffmpeg instead. Either is an
``Animation``, which Jupyter displays as an ``<img>`` whose source is a
``data:image/gif;base64,...`` URI, so the notebook carries the animation itself.
"""

import base64
import numbers
import os
import tempfile

from ._core import Scene, write_gif
from .errors import InputError


class Animation:
    """An animated GIF in memory. ``data`` holds its bytes; ``save(path)`` writes them."""

    def __init__(self, data, width, height, fps):
        self.data = data
        self.width = width
        self.height = height
        self.fps = fps

    def data_uri(self):
        """The GIF as a data: URI."""
        return "data:image/gif;base64," + base64.b64encode(self.data).decode("ascii")

    def _repr_html_(self):
        return '<img src="{}" width="{}" height="{}" alt="ndrender animation"/>'.format(
            self.data_uri(), self.width, self.height)

    def _repr_mimebundle_(self, include=None, exclude=None):
        return {"text/html": self._repr_html_(), "text/plain": repr(self)}

    def save(self, path):
        """Writes the GIF to path (a temporary beside it, then renamed)."""
        tmp = "{}.tmp-{}".format(path, os.getpid())
        with open(tmp, "wb") as f:
            f.write(self.data)
        os.replace(tmp, path)

    def __repr__(self):
        return "<ndrender.Animation {}x{}, {} bytes of GIF at {:g} fps>".format(
            self.width, self.height, len(self.data), self.fps)


# A preview's largest side: 2 pixels up to the largest image side a scene may have.
_MIN_SIZE = 2
_MAX_SIZE = 16384


def _checked_size(size):
    """size, if it is a number of pixels from _MIN_SIZE to _MAX_SIZE (an InputError otherwise:
    0 or a fraction of a pixel would make a 1 x 1 animation)."""
    if isinstance(size, bool) or not isinstance(size, numbers.Real):
        raise InputError("to_gif: size is {}; expected a number of pixels from {} to {}".format(
            type(size).__name__, _MIN_SIZE, _MAX_SIZE))
    if not _MIN_SIZE <= size <= _MAX_SIZE:  # NaN fails too
        raise InputError("to_gif: size is {:g}; expected a number of pixels from {} to {}".format(
            float(size), _MIN_SIZE, _MAX_SIZE))
    return size


def _preview_size(scene, size):
    """The scene's image size scaled down (never up) to fit size x size, aspect kept."""
    size = _checked_size(size)
    scale = min(1.0, size / max(scene.width, scene.height))
    return max(1, round(scene.width * scale)), max(1, round(scene.height * scale))


def to_gif(scene, path=None, frames=None, size=480, threads=0):
    """The animation as an animated GIF, rendered at most size x size (aspect kept, lines keep
    their widths in pixels; size 2 to 16384). frames: as Scene.render_to (None: all). Returns an
    Animation; with path, also writes it there."""
    width, height = _preview_size(scene, size)
    small = scene.resized(width, height) if (width, height) != (scene.width, scene.height) else scene
    with tempfile.TemporaryDirectory(prefix="ndrender-gif-") as tmp:
        files = small.render_to(tmp, frames=frames, threads=threads)
        target = os.path.join(tmp, "animation.gif")
        fps = write_gif([str(f) for f in files], target, small.fps, max(width, height))
        with open(target, "rb") as f:
            animation = Animation(f.read(), width, height, fps)
    if path is not None:
        animation.save(path)
    return animation


Scene.to_gif = to_gif
