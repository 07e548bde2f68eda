"""The HTML viewer in notebooks: ``Scene.to_html()`` (the page of ``ndrender export html``) shown in
an ``<iframe srcdoc>``, so that several scenes on one page never share scripts or element ids.

``Scene._repr_html_()`` is the viewer at the scene's size (Jupyter calls it when a cell's value
is a Scene); ``ndrender.show(scene)`` returns a ``Viewer`` for it, or with ``gif=True`` the
animation as an animated GIF (ffmpeg, one palette for the whole animation, as ``ndrender render
--video x.gif``).
"""

import html as _html
import os
import tempfile

from ._core import Scene
from .animation import Animation, _preview_size

# Room around the canvas inside the iframe: the page's margin, its toolbar (one row from
# _ONE_ROW_WIDTH pixels on, two below) and the help line. The page shrinks the canvas to the room
# left if the toolbar takes more.
_FRAME_WIDTH_PAD = 16
_FRAME_HEIGHT_PAD = 96
_SECOND_ROW = 36
_ONE_ROW_WIDTH = 760


class Viewer:
    """A scene's HTML viewer. ``html`` is the page; ``save(path)`` writes it; in a notebook it
    shows as an iframe ``width`` pixels wide (the canvas scaled to fit, never up)."""

    def __init__(self, page, width, height):
        self.html = page
        self.width = width
        self.height = height

    def _repr_html_(self):
        return ('<iframe srcdoc="{}" width="{}" height="{}" style="border: 0" '
                'sandbox="allow-scripts" title="ndrender viewer"></iframe>').format(
            _html.escape(self.html, quote=True), self.width + _FRAME_WIDTH_PAD,
            self.height + _FRAME_HEIGHT_PAD + (_SECOND_ROW if self.width < _ONE_ROW_WIDTH else 0))

    def _repr_mimebundle_(self, include=None, exclude=None):
        return {"text/html": self._repr_html_(), "text/plain": repr(self)}

    def save(self, path):
        """Writes the page to path (a temporary beside it, then renamed)."""
        tmp = "{}.tmp-{}".format(path, os.getpid())
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(self.html)
        os.replace(tmp, path)

    def __repr__(self):
        return "<ndrender.Viewer {}x{}, {} bytes of HTML>".format(self.width, self.height,
                                                                   len(self.html))


def viewer(scene, frames=None, size=None):
    """The scene's viewer; size: the largest width or height shown (None: the scene's)."""
    width, height = (scene.width, scene.height) if size is None else _preview_size(scene, size)
    return Viewer(scene.to_html(frames=frames), width, height)


def gif(scene, size=480, threads=0):
    """The animation as a GIF at most size x size, one palette for all frames (ffmpeg, as
    ``ndrender render --video x.gif``)."""
    width, height = _preview_size(scene, size)
    small = scene.resized(width, height) if (width, height) != (scene.width, scene.height) else scene
    with tempfile.TemporaryDirectory(prefix="ndrender-gif-") as tmp:
        target = os.path.join(tmp, "animation.gif")
        small.to_video(target, threads=threads)
        with open(target, "rb") as f:
            return Animation(f.read(), width, height, small.fps)


def show(scene, frames=None, size=480, gif=False, threads=0):
    """The scene for a notebook cell: its HTML viewer (play, scrub, drag to turn it in n-D), shown
    at most size pixels wide or high, for the frames (None: all, "A-B" or range(A, B + 1)); with
    gif=True the whole animation as an animated GIF instead (one palette, as ``ndrender render
    --video x.gif``, rendered on threads threads, 0: every core).

    ``ndrender.show(ndrender.Scene.load("scenes/paper_fig1.json"))``
    """
    if gif:
        return _gif(scene, size=size, threads=threads)
    return viewer(scene, frames=frames, size=size)


_gif = gif


def _scene_repr_html(self):
    return viewer(self)._repr_html_()


Scene._repr_html_ = _scene_repr_html
