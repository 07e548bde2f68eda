#!/usr/bin/env python3
"""Writes the type stubs of ndrender._core (renderer/python/ndrender/_core.pyi) from the module.

pybind11 starts every function's docstring with its signature, parameter names included
("render(self: ndrender._core.Scene, frame: int, dtype: object = None, ...) -> object"); this
reads those, maps pybind11's type names to typing's (numpy.ndarray[...] → ArrayLike in and NDArray
out, os.PathLike → str | os.PathLike[str] in and pathlib.Path out, object → Any) and prints one
stub a function, with the docstring's first line. tests/python/test_stubs.py checks that the
committed file is what this writes for the built module, so a renamed parameter or a new function
fails the test until the stubs are regenerated:

    PYTHONPATH=build/python /usr/bin/python3 renderer/tools/python_stubs.py \\
        > renderer/python/ndrender/_core.pyi
"""

import inspect
import re
import sys

HEADER = '''"""Type stubs of ndrender._core, written by renderer/tools/python_stubs.py from the module."""

import os
import pathlib
from typing import Any, Sequence

import numpy
from numpy.typing import ArrayLike, NDArray

__version__: str
'''

# pybind11's signature lines, read as the package reads them for its argument errors.
from ndrender._arguments import _SIGNATURE as SIGNATURE  # noqa: E402
from ndrender._arguments import _split as split_top  # noqa: E402


def python_type(name, out):
    """pybind11's type name as a typing annotation; out: a return type (else a parameter's)."""
    name = name.strip()
    if name.startswith("numpy.ndarray"):
        return "NDArray[numpy.float64]" if out else "ArrayLike"
    if name == "os.PathLike":
        return "pathlib.Path" if out else "str | os.PathLike[str]"
    if name.startswith("List[") and name.endswith("]"):
        inner = python_type(name[5:-1], out)
        return f"list[{inner}]" if out else f"Sequence[{inner}]"
    simple = {"object": "Any", "sequence": "Sequence[Any]", "tuple": "tuple[Any, ...]",
              "None": "None", "float": "float", "int": "int", "str": "str", "bool": "bool"}
    if name in simple:
        return simple[name]
    if name.startswith("ndrender._core."):
        return name[len("ndrender._core."):]
    return name


def parameters(text):
    """[(name, annotation or None, has_default)] of a pybind11 parameter list."""
    out = []
    for part in split_top(text):
        head, _, default = part.partition(" = ")
        name, _, annotation = head.partition(":")
        out.append((name.strip(), annotation.strip() or None, bool(default)))
    return out


def signatures(doc, name):
    """The signatures in a pybind11 docstring (several for an overloaded function)."""
    found = []
    for line in (doc or "").splitlines():
        line = re.sub(r"^\d+\.\s+", "", line.strip())
        m = SIGNATURE.match(line)
        if m and m.group(1) == name:
            found.append((parameters(m.group(2)), m.group(3)))
    return found


def summary(doc):
    """The docstring's first paragraph of prose (after the signature lines), on one line."""
    words = []
    for line in (doc or "").splitlines():
        line = line.strip()
        if SIGNATURE.match(re.sub(r"^\d+\.\s+", "", line)) or line == "Overloaded function.":
            continue
        if not line:
            if words:
                break
            continue
        words.append(line)
    return " ".join(words).replace('"""', "'''") or None


def python_function_stub(name, function, indent):
    """A pure-Python addition to a class (ndrender/animation.py's Scene.to_gif): untyped."""
    args = ["self"]  # the first parameter, whatever its name there
    for p in list(inspect.signature(function).parameters.values())[1:]:
        args.append(p.name if p.default is p.empty else f"{p.name}: Any = ...")
    return [f"{indent}def {name}({', '.join(args)}) -> Any:",
            f'{indent}    """{summary(function.__doc__)}"""']


def function_stub(name, doc, indent, method, static=False):
    sigs = signatures(doc, name)
    if not sigs:
        raise SystemExit(f"python_stubs: no signature in the docstring of {name}")
    lines = []
    text = summary(doc)
    for params, returns in sigs:
        if len(sigs) > 1:
            lines.append(f"{indent}@overload")
        if static:
            lines.append(f"{indent}@staticmethod")
        args = []
        for i, (pname, annotation, has_default) in enumerate(params):
            if method and not static and i == 0:
                args.append("self")
                continue
            arg = pname
            if annotation:
                arg += ": " + python_type(annotation, out=False)
            if has_default:
                arg += " = ..."
            args.append(arg)
        body = f'\n{indent}    """{text}"""' if text and len(sigs) == 1 else " ..."
        head = f"{indent}def {name}({', '.join(args)}) -> {python_type(returns, out=True)}:"
        lines.append(head + body if body == " ..." else head + body)
    return lines


def property_stub(name, prop, indent):
    doc = prop.fget.__doc__ or ""
    m = re.match(r"^\(.*\)\s*->\s*(.+)$", doc.splitlines()[0] if doc else "")
    annotation = python_type(m.group(1), out=True) if m else "Any"
    lines = [f"{indent}@property", f"{indent}def {name}(self) -> {annotation}:"]
    text = summary(doc)
    lines[-1] += f'\n{indent}    """{text}"""' if text else " ..."
    return lines


def class_stub(name, cls):
    lines = [f"class {name}:"]
    doc = (cls.__doc__ or "").strip().splitlines()
    if doc:
        lines.append(f'    """{doc[0]}"""')
    for attr, value in cls.__dict__.items():
        if attr.startswith("_") and attr not in ("__init__", "__call__", "__repr__"):
            continue
        if isinstance(value, property):
            lines += property_stub(attr, value, "    ")
        elif isinstance(value, staticmethod):
            function = getattr(value.__func__, "__wrapped__", value.__func__)
            lines += function_stub(attr, function.__doc__, "    ", True, static=True)
        elif hasattr(value, "__wrapped__"):  # ndrender/_arguments.py's TypeError naming
            lines += function_stub(attr, value.__wrapped__.__doc__, "    ", True)
        elif getattr(value, "__code__", None) is not None:
            lines += python_function_stub(attr, value, "    ")
        elif callable(value):
            if attr == "__init__" and not signatures(value.__doc__, attr):
                continue  # no constructor bound (Scene is made by its static methods)
            lines += function_stub(attr, value.__doc__, "    ", True)
    return lines


def stubs(module):
    out = HEADER.splitlines()
    for name, value in sorted(vars(module).items()):
        if name.startswith("_"):
            continue
        out.append("")
        if inspect.isclass(value):
            out += class_stub(name, value)
        elif callable(value):
            out += function_stub(name, value.__doc__, "", False)
    text = "\n".join(out) + "\n"
    if "@overload" in text:
        text = text.replace("from typing import Any, Sequence", "from typing import Any, Sequence, overload")
    return text


def main():
    import ndrender  # noqa: F401  (its Python files add methods to _core's classes)
    import ndrender._core as core
    sys.stdout.write(stubs(core))


if __name__ == "__main__":
    main()
