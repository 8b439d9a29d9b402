"""Bad input raises ValueError with the C++ message, naming the field (a JSON pointer for specs);
non-convergence is a status on the result, not an exception."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import ROOT, spec_path

import pyflexarm as fa

BAD = sorted((ROOT / "tests" / "data" / "bad").glob("*"))


def resolves(document: object, pointer: str) -> bool:
    """Whether the JSON pointer, or the object it would be added to, exists in the document."""
    tokens = [t.replace("~1", "/").replace("~0", "~") for t in pointer.split("/")[1:]]
    node = document
    for depth, token in enumerate(tokens):
        last = depth == len(tokens) - 1
        if isinstance(node, dict) and token in node:
            node = node[token]
        elif isinstance(node, list) and token.isdigit() and int(token) < len(node):
            node = node[int(token)]
        else:
            return last and isinstance(node, (dict, list))  # a missing field of an existing object
    return True


@pytest.mark.skipif(not BAD, reason="tests/data/bad is not in this checkout")
@pytest.mark.parametrize("path", BAD, ids=[p.name for p in BAD])
def test_every_bad_spec_raises_value_error_naming_the_field(path: Path) -> None:
    with pytest.raises(ValueError) as error:
        fa.load_spec(path)
    assert isinstance(error.value, fa.InvalidArgument)
    message = str(error.value)
    where, _, what = message.partition(": ")
    assert what, message
    try:
        document = json.loads(path.read_text(encoding="utf-8", errors="strict"))
    except (ValueError, UnicodeDecodeError, RecursionError):
        document = None
    if where.startswith("/") and not where.startswith(str(path)) and document is not None:
        # the pointer names a field of this very document
        assert resolves(document, where), f"{where} is not in {path.name}"
    else:
        # not JSON, or not an object: the message starts with the file, or a pointer
        assert where.startswith((str(path), "/")), message


EXPECTED = {
    "negative_mu.json": "/chain/2/mu: must be positive",
    "zero_EI.json": "/chain/0/EI: must be positive",
    "missing_field.json": "/chain/0/mu: missing field",
    "unknown_key.json": "/chain/0/EIx: unknown field",
    "bad_boundary.json": '/boundary/left: unknown boundary condition "welded"',
    "sensor_on_beam.json": "/sensors/1/element: element 0 is not a joint",
    "actuator_unactuated_joint.json": "/actuators/0/element: joint 1 is not actuated",
    "rhp_target.json": "/design/targets/0: target [0.35,0.35] is in the closed right half plane",
    "model_order_unpaired.json": "/design/targets: the targets stand for 2 poles",
}


@pytest.mark.parametrize(("name", "start"), sorted(EXPECTED.items()))
def test_known_messages(name: str, start: str) -> None:
    path = ROOT / "tests" / "data" / "bad" / name
    if not path.exists():
        pytest.skip(f"{name} is not in this checkout")
    with pytest.raises(ValueError) as error:
        fa.load_spec(path)
    assert str(error.value).startswith(start)


def good_dict() -> dict:
    return json.loads(spec_path("case1_stiff").read_text())


def test_dict_specs_are_checked_like_files() -> None:
    d = good_dict()
    d["chain"][2]["EI"] = -1.0
    with pytest.raises(ValueError, match=r"^/chain/2/EI: must be positive$"):
        fa.spec_from_dict(d)
    d = good_dict()
    d["chain"][0]["EI"] = float("nan")  # JSON has no NaN: caught before json.dumps
    with pytest.raises(ValueError, match=r"^/chain/0/EI: must be a finite number$"):
        fa.spec_from_dict(d)
    d = good_dict()
    d["design"]["targets"] = [complex(-0.35, float("inf"))]
    with pytest.raises(ValueError, match=r"^/design/targets/0/1: must be a finite number$"):
        fa.spec_from_dict(d)
    d = good_dict()
    del d["boundary"]
    with pytest.raises(ValueError, match=r"^/boundary: missing field$"):
        fa.spec_from_dict(d)
    with pytest.raises(ValueError, match=r"^mine: expected a JSON object at the top level"):
        fa.spec_from_dict([1, 2], origin="mine")  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        fa.spec_from_dict({"chain": [object()]})


def test_missing_file_names_the_path(tmp_path: Path) -> None:
    missing = tmp_path / "nope.json"
    with pytest.raises(ValueError, match="nope.json"):
        fa.load_spec(missing)


def test_python_built_chains_name_the_field() -> None:
    with pytest.raises(ValueError, match=r"^/chain/1/length: must be positive$"):
        fa.Chain([fa.Beam(1, 1, 1), fa.Beam(-1, 1, 1)], "clamped", "free")
    with pytest.raises(ValueError, match=r"^/chain: a chain needs at least one element$"):
        fa.Chain([], "clamped", "free")
    with pytest.raises(ValueError, match=r'^right: unknown boundary condition "welded"'):
        fa.Chain([fa.Beam(1, 1, 1)], "clamped", "welded")
    with pytest.raises(ValueError, match="unknown boundary condition"):
        fa.Boundary("welded")
    with pytest.raises(ValueError, match=r"^/chain/0/stiffness: must be non-negative$"):
        fa.Chain([fa.RotaryJoint(stiffness=-1)], "clamped", "free")
    with pytest.raises(ValueError, match=r"^arm/3/center_offset: must not exceed length$"):
        fa.Chain([fa.Beam(1, 1, 1)] * 3 + [fa.RigidBody(1, 1, 1, 2)], "clamped", "free", field="arm")
    with pytest.raises(ValueError, match=r"^mine/EI: must be positive$"):
        fa.Beam(1, 0, 1).validate("mine")
    chain = fa.Chain([fa.Beam(1, 1, 1)], "clamped", "free")
    with pytest.raises(ValueError, match="element 0 is not a joint"):
        chain.joint(0)
    with pytest.raises(IndexError):
        chain.element(3)


def test_design_input_errors_name_the_field() -> None:
    spec = fa.load_spec(spec_path("case1_stiff"))
    bad = fa.DesignSpec(targets=[0.35 + 0.35j])
    with pytest.raises(ValueError, match=r"^design/targets: every target must lie in the open left half plane$"):
        fa.design(spec.chain, spec.sensors, spec.actuators, bad)
    with pytest.raises(ValueError, match=r"^design/targets: with conjugates the targets number 2, the model order is 3$"):
        fa.design(spec.chain, spec.sensors, spec.actuators, fa.DesignSpec(targets=[-1 + 1j], model_order=3))
    # one sensor, a pair: static output feedback has one gain for two conditions
    with pytest.raises(ValueError, match=r"^design/model_order: static output feedback .* places no target"):
        fa.design(spec.chain, spec.sensors[:1], spec.actuators, fa.DesignSpec(targets=[-1 + 1j]))
    with pytest.raises(ValueError, match=r"^actuators: "):
        fa.design(spec.chain, spec.sensors, [], spec.design)
    with pytest.raises(ValueError, match=r"^fit/offset: must lie in \(0, 1\)$"):
        fa.build_modal_model(spec.chain, spec.sensors, spec.actuators, [0.0049j, -0.0049j], fa.FitOptions(offset=2))
    with pytest.raises(ValueError, match=r"^count: must be at least 1$"):
        fa.find_eigenvalues(spec.chain, count=0)
    with pytest.raises(ValueError, match=r"^points_per_beam: must be at least 2$"):
        fa.mode_shape(spec.chain, 0.0049j, 1)


def test_non_convergence_is_a_status() -> None:
    spec = fa.load_spec(spec_path("case2_flexible"))
    d = spec.design
    d.max_iterations = 1  # the flexible case needs 5
    result = fa.design(spec.chain, spec.sensors, spec.actuators, d)
    assert result.status == fa.Status.max_iterations
    assert "not met within 1 iterations" in result.message
    assert len(result.iterations) == 2


def test_callback_errors_propagate() -> None:
    spec = fa.load_spec(spec_path("case1_stiff"))
    seen = []

    def stop(it: fa.DesignIteration) -> None:
        seen.append(it.index)
        if it.index == 1:
            msg = "enough"
            raise KeyError(msg)

    with pytest.raises(KeyError, match="enough"):
        fa.design(spec.chain, spec.sensors, spec.actuators, spec.design, stop)
    assert seen == [0, 1]
