"""ndrender for Python: the paper's maths and the renderer, numpy in and numpy out.

Takahashi et al., *Interpolation of High-Dimensional Rotation Matrix and its Applications*:

- ``RotationPower(R)``: R^x in SO(n) through the real Schur form (eqs. 1-12), half-turns included;
- ``pose_interp(R0, R1, x)``: the geodesic (R1 R0ᵀ)^x R0 (eq. 13); ``RotationSpline`` through keys;
- ``nearest_rotation``, ``check_rotation`` (raising ``RotationError``), ``rotation_exp``;
- ``interpolate_gaussian`` (eqs. 16-20 and other methods), ``bhattacharyya``;
- ``Scene``: load a scene file or a dict, render frames as numpy arrays or into files, export glTF;
- ``show(scene)``: the scene inline in Jupyter, as the HTML viewer of ``Scene.to_html()`` in an
  iframe (play, scrub, turn it in n-D; no server), or with ``gif=True`` an animated GIF.

Every error is an ``ndrender.Error``; bad inputs are ``InputError`` (a ValueError) with the place
kept apart (``.file``, ``.line``, ``.column``, ``.pointer``, ``.message``), and bad scene content
``SceneError`` (an InputError). An argument of the wrong type is a ``TypeError`` that names the
parameter (``render(): frame: 0.5 is a float; expected an int``).

Threads: every object here is immutable once made and may be shared. Scene renders release the
GIL; the maths functions are short and keep it.
"""

from .errors import Error, InputError, OutputError, RotationError, SceneError
from . import _arguments, _core

_arguments.wrap_module(_core)  # a wrong argument type is a TypeError naming the parameter

from ._core import (  # noqa: E402
    __version__,
    GaussianInterpolation,
    PoseInterpolation,
    RotationPower,
    RotationSpline,
    Scene,
    bhattacharyya,
    check_rotation,
    gaussian_methods,
    interpolate_gaussian,
    nearest_rotation,
    pose_interp,
    rotation_exp,
    write_gif,
)
from .animation import Animation
from .viewer import Viewer, show

__all__ = [
    "Animation",
    "Error",
    "GaussianInterpolation",
    "InputError",
    "OutputError",
    "PoseInterpolation",
    "RotationError",
    "RotationPower",
    "RotationSpline",
    "Scene",
    "SceneError",
    "Viewer",
    "bhattacharyya",
    "check_rotation",
    "gaussian_methods",
    "interpolate_gaussian",
    "nearest_rotation",
    "pose_interp",
    "rotation_exp",
    "show",
    "write_gif",
]
