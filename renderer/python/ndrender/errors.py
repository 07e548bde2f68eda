"""The exceptions ndrender raises.

Every one is an ``ndrender.Error``. ``str(e)`` is the one-line message that the ``ndrender``
command prints after ``ndrender: error:``; the parts of an input error are also kept apart.
"""


class Error(Exception):
    """Base of every error raised by ndrender."""

    def __init__(self, text, message=None):
        super().__init__(text)
        #: The message without its place (for input errors: what is wrong; what was expected).
        self.message = text if message is None else message


class InputError(Error, ValueError):
    """A bad input: a matrix, a Gaussian, an argument or a scene.

    Attributes (None where unknown): ``file`` (the file or the named input), ``line`` and
    ``column`` (1-based), ``pointer`` (the RFC 6901 JSON pointer, e.g. ``/objects/0/keys/1``) and
    ``message`` ("X is Y; expected Z", without the place).
    """

    def __init__(self, text, *, file=None, line=None, column=None, pointer=None, message=None):
        super().__init__(text, message)
        self.file = file
        self.line = line
        self.column = column
        self.pointer = pointer


class SceneError(InputError):
    """A bad input met while loading, building or rendering a scene (``Scene.load``,
    ``Scene.from_dict``, a frame number out of range...)."""


class RotationError(InputError):
    """A matrix that is not in SO(n) (eq. 1 of the paper).

    ``residual`` is max|RᵀR − I| for ``kind == "not-orthogonal"`` (0 otherwise); ``kind`` is one of
    "empty", "not-square", "non-finite", "not-orthogonal", "reflection".
    """

    def __init__(self, text, *, residual=0.0, kind=None, **fields):
        super().__init__(text, **fields)
        self.residual = residual
        self.kind = kind


class OutputError(Error, OSError):
    """An output that could not be written (the message names the file)."""

    def __init__(self, text, message=None):
        Error.__init__(self, text, message)
