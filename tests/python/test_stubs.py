"""The type stubs (renderer/python/ndrender/_core.pyi) match the built module.

The stubs are written from the module's docstring signatures by renderer/tools/python_stubs.py;
the committed file must be what it writes now, so every public name, parameter name, default and
type of the bindings is in the stubs (a renamed parameter fails here, which mypy's stubtest
misses for pybind11 functions). The stubs must also parse, and name everything ndrender exports.
"""

import ast
import importlib.util
import inspect

import ndrender
import ndrender._core as core

from conftest import SOURCE_DIR

STUBS = SOURCE_DIR / "renderer" / "python" / "ndrender" / "_core.pyi"
REGENERATE = ("PYTHONPATH=build/python /usr/bin/python3 renderer/tools/python_stubs.py "
              "> renderer/python/ndrender/_core.pyi")


def generator():
    spec = importlib.util.spec_from_file_location(
        "python_stubs", SOURCE_DIR / "renderer" / "tools" / "python_stubs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_stubs_are_the_generators_output_for_this_module():
    assert STUBS.read_text() == generator().stubs(core), "stale stubs; run: " + REGENERATE


def stub_tree():
    return ast.parse(STUBS.read_text())


def test_every_public_name_of_the_module_has_a_stub():
    tree = stub_tree()
    names = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    names |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    public = {n for n in vars(core) if not n.startswith("_")} | {"__version__"}
    assert public == names
    python_parts = {n for n in ndrender.__all__ if not hasattr(core, n)}
    for name in python_parts:  # Error classes, Animation, show: typed by their own .py files
        assert inspect.getmodule(getattr(ndrender, name)).__name__.startswith("ndrender.")


def test_every_parameter_of_every_function_is_in_the_stubs():
    gen = generator()
    stubs = {}
    for node in ast.walk(stub_tree()):
        if isinstance(node, ast.ClassDef):
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    stubs[f"{node.name}.{item.name}"] = [a.arg for a in item.args.args]
        elif isinstance(node, ast.FunctionDef) and f"{node.name}" not in stubs:
            stubs.setdefault(node.name, [a.arg for a in node.args.args])
    checked = 0
    for name, value in vars(core).items():
        if name.startswith("_"):
            continue
        members = vars(value).items() if inspect.isclass(value) else [(None, value)]
        for attr, member in members:
            function = member.__func__ if isinstance(member, staticmethod) else member
            qualified = name if attr is None else f"{name}.{attr}"
            sigs = gen.signatures(getattr(function, "__doc__", None), attr or name)
            if not sigs or not hasattr(function, "__wrapped__") and hasattr(function, "__code__"):
                continue
            params = [p[0] for p in sigs[0][0]]
            if attr is not None and not isinstance(member, staticmethod):
                params[0] = "self"
            assert stubs.get(qualified) == params, qualified
            checked += 1
    assert checked > 25  # the bindings' functions and methods were found
