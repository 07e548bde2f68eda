"""The `ndrender` command from Python: the console script of the wheel and `python -m ndrender`.

Both run the ndrender executable with the same arguments (os.execv: its exit code, output and
signals are the program's own). The executable is looked for, first found:
  ndrender-cli beside this file (a wheel or `pip install`),
  ../../renderer/ndrender (the package as built, PYTHONPATH=build/python),
  ../../../../bin/ndrender (`cmake --install`: PREFIX/lib/python3.X/dist-packages/ndrender).
"""

import os
import sys

_HERE = os.path.dirname(os.path.abspath(__file__))
_CANDIDATES = (
    os.path.join(_HERE, "ndrender-cli"),
    os.path.join(_HERE, "..", "..", "renderer", "ndrender"),
    os.path.join(_HERE, "..", "..", "..", "..", "bin", "ndrender"),
)


def _is_program(path):
    """An executable ELF file: not a script (in a venv, ../../../../bin/ndrender is the console
    script that calls main(), which must not run itself)."""
    try:
        with open(path, "rb") as f:
            return f.read(4) == b"\x7fELF" and os.access(path, os.X_OK)
    except OSError:
        return False


def executable():
    """The path of the ndrender executable that belongs to this package, or None."""
    for candidate in _CANDIDATES:
        path = os.path.normpath(candidate)
        if _is_program(path):
            return path
    return None


def main(argv=None):
    """Runs `ndrender ARGS...`; does not return (exit 3 when the executable is missing)."""
    args = sys.argv[1:] if argv is None else list(argv)
    path = executable()
    if path is None:
        looked = ", ".join(os.path.normpath(c) for c in _CANDIDATES)
        print(f"ndrender: error: the ndrender executable is missing: looked for {looked}; "
              "reinstall ndrender", file=sys.stderr)
        sys.exit(3)
    sys.stdout.flush()
    sys.stderr.flush()
    os.execv(path, ["ndrender", *args])
