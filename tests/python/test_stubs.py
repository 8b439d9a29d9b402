"""The type stubs (_core.pyi) are the ones scripts/generate_stubs.py generates from the extension
(pybind11-stubgen), they match it (mypy's stubtest: names, signatures, defaults, types), and every
public function and method has a numpy-style docstring."""

from __future__ import annotations

import inspect
import subprocess
import sys
from importlib import resources
from pathlib import Path

import pytest

import pyflexarm as fa
from pyflexarm import _core


def public(name: str) -> bool:
    return not name.startswith("_")


ALLOWLIST = Path(__file__).resolve().parents[2] / "scripts" / "stubtest-allowlist.txt"


def pybind11_artifact(line: str) -> bool:
    """Two things stubtest reports on every pybind11 class that are not stub errors: the metaclass
    (pybind11_type; a stub cannot name it usefully), and the catch-all __init__(self, *args,
    **kwargs) of a class without a constructor (the stub's inherited object.__init__ is the truer
    description: calling it raises TypeError). The second is accepted only when the class really
    has no constructor."""
    name, _, message = line.partition(" is inconsistent, ")
    if message == "metaclass differs":
        return inspect.isclass(getattr(_core, name.rsplit(".", 1)[1], None))
    if name.endswith(".__init__") and message == 'stub does not have *args parameter "args"':
        cls = getattr(_core, name.split(".")[-2])
        try:
            cls()
        except TypeError as error:
            return "No constructor defined" in str(error)
    return False


def test_stubtest_finds_no_difference_between_the_stubs_and_the_extension() -> None:
    # stubtest imports the installed pyflexarm._core and compares it with _core.pyi both ways:
    # a runtime name or member without a stub, a stub without a runtime object, and for each
    # function the parameters' names, kinds and defaults. The allowlist names (with the reason)
    # the known differences; an allowlist entry that no longer matches is an error too.
    done = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "pyflexarm._core", "--concise", "--allowlist", str(ALLOWLIST)],
        capture_output=True, text=True, timeout=600)
    lines = [l for l in done.stdout.splitlines() if l.strip()]
    assert lines or done.returncode == 0, done.stderr
    errors = [l for l in lines if not pybind11_artifact(l)]
    assert errors == [], "\n".join(errors) + done.stderr


def test_the_stubs_are_generated_from_the_extension() -> None:
    # the committed _core.pyi is exactly what pybind11-stubgen makes of the installed module (with
    # the script's four corrections): a binding changed without regenerating the stubs fails here
    script = Path(__file__).resolve().parents[2] / "scripts" / "generate_stubs.py"
    done = subprocess.run([sys.executable, str(script), "--check"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-4000:] + done.stderr


def test_the_installed_stubs_are_the_committed_ones() -> None:
    # stubtest reads the installed copy; it must be the one in the tree (pip install . puts it there)
    committed = Path(__file__).resolve().parents[2] / "bindings" / "python" / "pyflexarm" / "_core.pyi"
    assert resources.files("pyflexarm").joinpath("_core.pyi").read_text() == committed.read_text()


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
