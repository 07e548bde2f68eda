"""TypeErrors that name the parameter.

pybind11 answers an argument of the wrong type with "f(): incompatible function arguments. The
following argument types are supported: ..." and the whole signature. named_type_errors() wraps
a bound function so that such an error names the parameter and what it takes instead:

    TypeError: render(): frame: 0.5 is a float; expected an int

The check runs only once pybind11 has refused the call: it reads the signature from the first
line of the function's docstring (which pybind11 writes, parameter names included), binds the
call's arguments to it and tests each against its declared type. A call it cannot explain keeps
pybind11's own error.
"""

import functools
import operator
import os
import re

_SIGNATURE = re.compile(r"^(\w+)\((.*)\)\s*->\s*(.+)$")


def _split(text):
    """text split at commas outside brackets (also renderer/tools/python_stubs.py's)."""
    parts, depth, current = [], 0, ""
    for ch in text:
        depth += ch in "[("
        depth -= ch in "])"
        if ch == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += ch
    if current.strip():
        parts.append(current.strip())
    return parts


def signature(doc, name):
    """[(parameter, type name, has_default)] from a pybind11 docstring, or None."""
    for line in (doc or "").splitlines():
        m = _SIGNATURE.match(line.strip())
        if m and m.group(1) == name:
            out = []
            for part in _split(m.group(2)):
                head, _, default = part.partition(" = ")
                pname, _, annotation = head.partition(":")
                out.append((pname.strip(), annotation.strip(), bool(default)))
            return out
    return None


def _is_int(value):
    if isinstance(value, float):
        return False
    try:
        operator.index(value)
        return True
    except TypeError:
        return False


def _is_number(value):
    if isinstance(value, (str, bytes)):
        return False
    try:
        float(value)
        return True
    except (TypeError, ValueError):
        return False


def _is_array(value):
    import numpy
    try:
        numpy.asarray(value, dtype=numpy.float64)
        return True
    except (TypeError, ValueError):
        return False


def _is_path(value):
    return isinstance(value, (str, os.PathLike))


def _is_sequence(value, item=None):
    if isinstance(value, (str, bytes)):
        return False
    try:
        items = list(value)
    except TypeError:
        return False
    return item is None or all(item(v) for v in items)


def _check(type_name):
    """(test, what it takes) for a pybind11 type name; None for types not checked here."""
    if type_name.startswith("numpy.ndarray"):
        return _is_array, "an array of numbers"
    if type_name == "List[os.PathLike]":
        return (lambda v: _is_sequence(v, _is_path)), "a list of paths"
    return {
        "int": (_is_int, "an int"),
        "float": (_is_number, "a number"),
        "str": ((lambda v: isinstance(v, str)), "a str"),
        "bool": ((lambda v: _is_int(v) and not isinstance(v, float)), "a bool"),
        "os.PathLike": (_is_path, "a path (str or os.PathLike)"),
        "sequence": (_is_sequence, "a sequence"),
    }.get(type_name)


def _shown(value):
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def argument_problem(doc, name, args, kwargs):
    """What is wrong with the call name(*args, **kwargs), or None if that is not found."""
    params = signature(doc, name)
    if params is None:
        return None
    bound = {}
    for (pname, _, _), value in zip(params, args):
        bound[pname] = value
    names = [p[0] for p in params]
    for key, value in kwargs.items():
        if key not in names:
            return f"unexpected keyword argument {key!r}; expected one of {', '.join(names)}"
        bound[key] = value
    if len(args) > len(params):
        return f"takes at most {len(params)} arguments, {len(args)} given"
    for pname, type_name, has_default in params:
        if pname not in bound:
            if not has_default:
                return f"missing the argument {pname!r}"
            continue
        check = _check(type_name)
        if check and not check[0](bound[pname]):
            value = bound[pname]
            return f"{pname}: {_shown(value)} is a {type(value).__name__}; expected {check[1]}"
    return None


def named_type_errors(function, name=None, shown_as=None):
    """function, raising a TypeError that names the parameter where pybind11 refuses a call.
    name: the function's name in its signature; shown_as: in the message (a class for __init__)."""
    name = name or function.__name__
    shown_as = shown_as or name

    @functools.wraps(function)
    def call(*args, **kwargs):
        try:
            return function(*args, **kwargs)
        except TypeError as error:
            if "incompatible function arguments" not in str(error) and \
                    "incompatible constructor arguments" not in str(error):
                raise
            problem = argument_problem(function.__doc__, name, args, kwargs)
            if problem is None:
                raise
        raise TypeError(f"{shown_as}(): {problem}")

    return call


def _wrap_class(cls):
    """Every bound method of cls (static ones, __init__ and __call__ included) wrapped."""
    for attr, value in list(vars(cls).items()):
        if attr.startswith("_") and attr not in ("__init__", "__call__"):
            continue
        if isinstance(value, staticmethod):
            setattr(cls, attr, staticmethod(named_type_errors(value.__func__, attr)))
            continue
        function = getattr(cls, attr)  # the bound function itself, not pybind11's descriptor
        if callable(function) and not hasattr(function, "__wrapped__") and \
                signature(function.__doc__, attr):
            shown_as = cls.__name__ if attr == "__init__" else attr
            setattr(cls, attr, named_type_errors(function, attr, shown_as))


def wrap_module(module):
    """Every function and class method of a pybind11 module wrapped, in place (once)."""
    if getattr(module, "_named_type_errors", False):
        return
    for attr, value in list(vars(module).items()):
        if attr.startswith("_"):
            continue
        if isinstance(value, type):
            _wrap_class(value)
        elif callable(value) and signature(value.__doc__, attr):
            setattr(module, attr, named_type_errors(value, attr))
    module._named_type_errors = True
