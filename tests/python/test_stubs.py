"""The type stubs (_core.pyi) match the extension, name for name, and every public function and
method has a numpy-style docstring."""

from __future__ import annotations

import ast
import inspect
from importlib import resources

import pytest

import pyflexarm as fa
from pyflexarm import _core

# class attributes every pybind11 class or enum has, which the stubs do not repeat
INHERENT = {"__init__", "__eq__", "__len__", "__repr__", "__str__", "__hash__", "__doc__", "__module__"}
ENUM_INHERENT = {"name", "value", "__members__", "__entries", "__index__", "__int__"}


def stub_tree() -> ast.Module:
    text = resources.files("pyflexarm").joinpath("_core.pyi").read_text()
    return ast.parse(text)


def stub_names() -> dict[str, set[str] | None]:
    """Top-level public names of the stubs; for classes, the set of their public members."""
    out: dict[str, set[str] | None] = {}
    for node in stub_tree().body:
        if isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                    members.add(item.target.id)
                elif isinstance(item, ast.Assign):
                    members.update(t.id for t in item.targets if isinstance(t, ast.Name))
            out[node.name] = members
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            out[node.name] = None
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            out[node.target.id] = None
        elif isinstance(node, ast.Assign):
            for t in node.targets:
                if isinstance(t, ast.Name):
                    out[t.id] = None
    return {k: v for k, v in out.items() if not k.startswith("_") or k == "__version__"}


def public(name: str) -> bool:
    return not name.startswith("_")


def runtime_members(cls: type) -> set[str]:
    members = {n for n, _ in vars(cls).items() if public(n)}
    if issubclass(cls, BaseException):
        return set()
    return members


def test_every_public_name_has_a_stub_and_vice_versa() -> None:
    stubs = stub_names()
    runtime = {n for n in dir(_core) if public(n)} | {"__version__"}
    assert sorted(runtime - set(stubs)) == [], "names of _core without a stub"
    assert sorted(set(stubs) - runtime) == [], "stubs of names _core does not have"


def test_class_members_match_the_stubs() -> None:
    problems = []
    for name, members in stub_names().items():
        obj = getattr(_core, name)
        if not inspect.isclass(obj) or members is None:
            continue
        runtime = runtime_members(obj)
        if hasattr(obj, "__members__"):  # a pybind11 enum: its values are class attributes
            runtime -= ENUM_INHERENT
            members = members - ENUM_INHERENT
        members = members - INHERENT
        if runtime - members:
            problems.append(f"{name}: no stub for {sorted(runtime - members)}")
        if members - runtime:
            problems.append(f"{name}: stubs for missing {sorted(members - runtime)}")
    assert problems == []


def test_the_package_re_exports_the_core() -> None:
    for name in dir(_core):
        if public(name) and name not in ("load_spec", "load_sizing_spec"):
            assert getattr(fa, name) is getattr(_core, name)
    assert set(fa.__all__) >= {n for n in dir(_core) if public(n)}
    assert {"load_spec", "spec_from_dict", "load_sizing_spec", "sizing_spec_from_dict", "plot"} <= set(fa.__all__)
    assert resources.files("pyflexarm").joinpath("py.typed").is_file()


def documented_callables() -> list[tuple[str, object]]:
    out = []
    for name in dir(_core):
        obj = getattr(_core, name)
        if not public(name):
            continue
        if inspect.isclass(obj):
            for member in vars(obj):
                value = getattr(obj, member)  # unwraps staticmethod
                if public(member) and callable(value) and not hasattr(obj, "__members__"):
                    out.append((f"{name}.{member}", value))
        elif callable(obj):
            out.append((name, obj))
    for name in ("load_spec", "spec_from_dict", "load_sizing_spec", "sizing_spec_from_dict"):
        out.append((f"pyflexarm.{name}", getattr(fa, name)))
    return out


@pytest.mark.parametrize(("name", "obj"), documented_callables(), ids=[n for n, _ in documented_callables()])
def test_every_public_function_has_a_numpy_docstring(name: str, obj: object) -> None:
    doc = inspect.getdoc(obj) or ""
    # pybind11 prepends the signature(s); the text after them is ours
    assert len(doc.strip()) > 20, f"{name} has no docstring"
    assert "Returns\n-------" in doc or "-> None" in doc, f"{name}: no Returns section"
    signature = doc.splitlines()[0]
    inside = signature[signature.find("(") + 1 : signature.rfind(")")] if "(" in signature else ""
    arguments = [a for a in inside.split(", ") if a and not a.startswith("self")]
    if arguments:
        assert "Parameters\n----------" in doc, f"{name}: no Parameters section"


def test_classes_document_units() -> None:
    for name in ("Beam", "RotaryJoint", "PointMass", "TranslationalSpring", "RigidLink", "RigidBody", "Sensor"):
        doc = getattr(_core, name).__doc__
        assert "Parameters" in doc and "(" in doc, name  # units in parentheses
