"""Type stubs of ndrender._core, written by renderer/tools/python_stubs.py from the module."""

import os
import pathlib
from typing import Any, Sequence

import numpy
from numpy.typing import ArrayLike, NDArray

__version__: str

class GaussianInterpolation:
    """N_x between N0 = N(mean0, cov0) (x = 0) and N1 = N(mean1, cov1) (x = 1)."""
    def __init__(self, mean0: ArrayLike, cov0: ArrayLike, mean1: ArrayLike, cov1: ArrayLike, method: str = ...) -> None: ...
    def __call__(self, x: Any) -> tuple[Any, ...]:
        """(mean, cov) of N_x; x may be an array of shape S, giving shapes S + (n,) and S + (n, n). Raises InputError at an x where N_x is no Gaussian (extrapolation)."""
    def frame_at(self, x: float) -> tuple[Any, ...]:
        """(mean, axes, axis_lengths) of N_x's drawable frame: for the paper's methods E_x of eq. 18, with the axes in matched order."""
    @property
    def method(self) -> str:
        """(arg0: ndrender._core.GaussianInterpolation) -> str"""
    @property
    def dim(self) -> int:
        """(arg0: ndrender._core.GaussianInterpolation) -> int"""

class PoseInterpolation:
    """R_x = (R1·R0ᵀ)^x · R0 (eq. 13), decomposed once; call it with x."""
    def __init__(self, R0: ArrayLike, R1: ArrayLike, tolerance: float = ...) -> None: ...
    def __call__(self, x: Any) -> Any:
        """R_x; x may be an array of shape S, giving shape S + (n, n)."""

class RotationPower:
    """R^x for a rotation R in SO(n) and any real x (paper §2)."""
    def __init__(self, R: ArrayLike, tolerance: float = ..., method: str = ...) -> None: ...
    def power(self, x: Any) -> Any:
        """R^x (eq. 8) as an (n, n) array; x may be an array of shape S, giving shape S + (n, n). x = 0 gives I, x = 1 gives R; other x interpolate or extrapolate."""
    def apply_power(self, x: Any, points: ArrayLike) -> Any:
        """R^x · points for an (n, m) array whose columns are points, without forming R^x when that is cheaper. x may be an array of shape S, giving shape S + (n, m)."""
    def log(self) -> NDArray[numpy.float64]:
        """The principal logarithm: the skew-symmetric L with exp(L) = R and R^x = exp(xL)."""
    @property
    def dim(self) -> int:
        """(arg0: ndrender._core.RotationPower) -> int"""
    @property
    def angles(self) -> NDArray[numpy.float64]:
        """(arg0: ndrender._core.RotationPower) -> numpy.ndarray[numpy.float64[m, 1]]"""
    @property
    def basis(self) -> NDArray[numpy.float64]:
        """(arg0: ndrender._core.RotationPower) -> numpy.ndarray[numpy.float64[m, n]]"""
    @property
    def rotating_planes(self) -> int:
        """(arg0: ndrender._core.RotationPower) -> int"""
    def __repr__(self) -> str: ...

class RotationSpline:
    """A rotation as a function of time through keys."""
    def __init__(self, keys: Sequence[Any], method: str = ...) -> None: ...
    def __call__(self, t: Any) -> Any: ...
    @property
    def method(self) -> str:
        """(arg0: ndrender._core.RotationSpline) -> str"""
    @property
    def times(self) -> list[float]:
        """(arg0: ndrender._core.RotationSpline) -> List[float]"""

class Scene:
    """A built ndrender scene (the format: scenes/README.md)."""
    @staticmethod
    def load(path: str | os.PathLike[str]) -> Scene:
        """Reads, checks and builds a scene file (JSON with comments), as `ndrender check` does; relative file names in it are relative to its folder."""
    @staticmethod
    def from_json(text: str, file: str = ..., directory: str | os.PathLike[str] = ...) -> Scene:
        """A scene from JSON text; `file` names it in errors, `directory` is where its relative file names point. Without a "name" the scene is called "scene"."""
    @staticmethod
    def from_dict(d: Any, directory: str | os.PathLike[str] = ...) -> Scene:
        """A scene from a dict of the scene file's form (numpy arrays allowed as values). Errors name "<dict>" and the key path, e.g. "<dict>: /objects/0/style/edge_width: ..." (SceneError's .pointer). Without a "name" the scene is called "scene"."""
    @property
    def name(self) -> str:
        """(arg0: ndrender._core.Scene) -> str"""
    @property
    def source(self) -> str:
        """(arg0: ndrender._core.Scene) -> str"""
    @property
    def dim(self) -> int:
        """(arg0: ndrender._core.Scene) -> int"""
    @property
    def frame_count(self) -> int:
        """(arg0: ndrender._core.Scene) -> int"""
    @property
    def fps(self) -> float:
        """(arg0: ndrender._core.Scene) -> float"""
    @property
    def width(self) -> int:
        """(arg0: ndrender._core.Scene) -> int"""
    @property
    def height(self) -> int:
        """(arg0: ndrender._core.Scene) -> int"""
    @property
    def objects(self) -> list[str]:
        """(arg0: ndrender._core.Scene) -> List[str]"""
    @property
    def summary(self) -> str:
        """(arg0: ndrender._core.Scene) -> str"""
    def pose(self, frame: float, object: int = ...) -> tuple[Any, ...]:
        """(R, t) of object `object` at `frame` (any real frame): world = R @ p + t, R an (n, n) rotation, t an (n,) vector; what `ndrender check` reports and every renderer uses."""
    def projection_frame(self, frame: float, object: int = ...) -> NDArray[numpy.float64]:
        """The (n, d) frame F of object `object` at `frame`: the first d rows of the view rotation (camera Rᵀ @ object R), transposed, d = 2 for an orthographic camera, else 3; an orthographic picture of a point p is F.T @ p, up to translation and scale."""
    def resized(self, width: int, height: int) -> Scene:
        """The same scene at another image size (as `ndrender render --width W --height H`)."""
    def render(self, frame: int, dtype: Any = ..., threads: int = ..., depth: bool = ...) -> Any:
        """Frame `frame` as an (height, width, 4) numpy array."""
    def project(self, frame: int, threads: int = ...) -> list:
        """Frame `frame`'s projected vertices, for overlays and hit tests: one (xy, depth) pair for each object, in scene order (as `objects`)."""
    def render_to(self, dir: str | os.PathLike[str], frames: Any = ..., format: str = ..., bits: int = ..., threads: int = ..., resume: bool = ..., clean: bool = ...) -> list[pathlib.Path]:
        """Renders frames into files dir/frame_0000.png ..., as `ndrender render SCENE -o dir`."""
    def to_video(self, path: str | os.PathLike[str], quality: Any = ..., threads: int = ...) -> pathlib.Path:
        """Renders the whole animation into a video, as `ndrender render SCENE --video path`."""
    def export_gltf(self, path: str | os.PathLike[str], frames: Any = ..., max_keys: int = ..., step: bool = ...) -> None:
        """Writes the animation as glTF (.glb or .gltf), as `ndrender export gltf`: frames is None, "A-B" or range(A, B + 1); at most max_keys keyed frames; step=True holds each key instead of cross-fading."""
    def to_html(self, frames: Any = ...) -> str:
        """The HTML viewer of `ndrender export html`, as one self-contained string: the page draws the frames with WebGL2 in the browser, plays them, and turns the scene in n-D with the mouse. frames: None (all), "A-B" or range(A, B + 1). Jupyter shows it through _repr_html_ (an iframe)."""
    def __repr__(self) -> str: ...
    def to_gif(self, path: Any = ..., frames: Any = ..., size: Any = ..., threads: Any = ...) -> Any:
        """The animation as an animated GIF, rendered at most size x size (aspect kept, lines keep their widths in pixels; size 2 to 16384). frames: as Scene.render_to (None: all). Returns an Animation; with path, also writes it there."""

def bhattacharyya(mean0: ArrayLike, cov0: ArrayLike, mean1: ArrayLike, cov1: ArrayLike) -> float:
    """The Bhattacharyya distance between N(mean0, cov0) and N(mean1, cov1) (method.md §5): D_B = ⅛ Δμᵀ Σ̄⁻¹ Δμ + ½ ln(det Σ̄ / √(det Σ0 det Σ1)), Σ̄ = (Σ0 + Σ1)/2."""

def check_rotation(M: ArrayLike, tolerance: float = ...) -> None:
    """Returns None if M is in SO(n) (eq. 1: MᵀM = I to max|MᵀM − I| ≤ tolerance·n, det M = +1); raises RotationError otherwise, with .kind and, for a matrix that is not orthogonal, .residual = max|MᵀM − I|."""

def gaussian_methods() -> list[str]:
    """The names interpolate_gaussian's method takes."""

def interpolate_gaussian(mean0: ArrayLike, cov0: ArrayLike, mean1: ArrayLike, cov1: ArrayLike, x: Any, method: str = ...) -> tuple[Any, ...]:
    """(mean, cov) of N_x, the Gaussian interpolated from N(mean0, cov0) at x = 0 to N(mean1, cov1) at x = 1; x may be an array of shape S, giving shapes S + (n,) and S + (n, n). The same numbers as `ndrender interp gaussian --from G0.json --to G1.json --at x --method M`. method: "paper" (eqs. 16-19: axes along the SO(n) geodesic, axis lengths linear), "linear" (eq. 20), "log-euclidean", "affine-invariant", "bures-wasserstein" or "paper-matched" (the paper's method with the eigenvector assignment of its §5)."""

def nearest_rotation(M: ArrayLike) -> NDArray[numpy.float64]:
    """The rotation nearest to M in the Frobenius norm (polar decomposition, via SVD), to repair a matrix that is slightly off. Raises RotationError if M is not square, not finite, or its nearest orthogonal matrix is a reflection."""

def pose_interp(R0: ArrayLike, R1: ArrayLike, x: Any, tolerance: float = ...) -> Any:
    """R_x = (R1·R0ᵀ)^x · R0, the paper's eq. 13: the SO(n) geodesic from R0 (x = 0) to R1 (x = 1)."""

def rotation_exp(L: ArrayLike) -> NDArray[numpy.float64]:
    """exp(L) of a skew-symmetric matrix: the inverse of RotationPower(R).log()."""

def write_gif(frames: Sequence[str | os.PathLike[str]], target: str | os.PathLike[str], fps: float, max_size: int = ...) -> float:
    """An animated GIF from frame files (PNG or EXR), as `ndrender render --gif` writes it: scaled down in linear light to fit max_size × max_size, looping forever; above 50 fps every k-th frame, k = ceil(fps / 50). Returns the frame rate it plays at, fps / k."""
