"""Python and the CLI (flexarm_design) give the same numbers, to the last printed digit, for the
shipped specs. The CLI writes every double as the shortest decimal that reads back to the same
double, so "the last printed digit" is exact equality of the parsed doubles.

The CLI must be built from the same sources as the installed module (it is looked up in
$FLEXARM_DESIGN, then build/release/apps/flexarm_design/flexarm_design, then PATH); the tests
skip when it is absent."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT, designed, shipped_specs

import pyflexarm as fa


def arm_specs() -> list[Path]:
    """The shipped specs that are arm specs (other schemas, e.g. sizing studies, are left out)."""
    out = []
    for path in shipped_specs():
        text = path.read_text()
        if '"chain"' in text:
            out.append(path)
    return out


SPECS = arm_specs()
DESIGN_SPECS = [p for p in SPECS if '"design"' in p.read_text()]
if not SPECS:
    pytest.skip("no shipped specs in examples/specs", allow_module_level=True)


def run(cli: Path, *args: str) -> tuple[int, dict, str]:
    done = subprocess.run([str(cli), *args, "--quiet"], capture_output=True, text=True, timeout=600, cwd=ROOT)
    if done.returncode == 2:
        if "no design command" in done.stderr:
            pytest.skip(f"{cli} was built without the design command")
        pytest.fail(f"{cli} {' '.join(args)} failed: {done.stderr}")
    return done.returncode, json.loads(done.stdout), done.stderr


def body(report: dict) -> dict:
    """The report without what only the CLI adds."""
    return {k: v for k, v in report.items() if k not in ("flexarm_version", "command")}


def complex_of(pair: list[float]) -> complex:
    return complex(pair[0], pair[1])


@pytest.mark.parametrize("path", SPECS, ids=[p.stem for p in SPECS])
def test_analyze_agrees_with_cli(cli: Path, path: Path) -> None:
    code, report, _ = run(cli, "analyze", str(path))
    spec = fa.load_spec(path)
    result = fa.analyze(spec)
    assert code == (0 if result.roots.certified else 1)
    assert report["flexarm_version"] == fa.__version__
    # the whole report, every number exactly
    assert json.loads(fa.analysis_report_json(result)) == body(report)

    # and independently of the report writer: the eigenvalue search and the mode shapes called
    # one by one, as a Python user would
    options = spec.analysis
    roots = fa.find_eigenvalues(spec.chain, count=max(options.eigenvalues, 2 * options.mode_shapes))
    pairs = [(r.value, r.residual) for r in roots.roots]
    for i in range(len(pairs) - 1):  # the report lists the Im s > 0 member of a pair first
        if pairs[i][0].imag < 0 and pairs[i + 1][0] == pairs[i][0].conjugate():
            pairs[i], pairs[i + 1] = pairs[i + 1], pairs[i]
    assert pairs == [(complex(e["re"], e["im"]), e["residual"]) for e in report["eigenvalues"]]
    cli_values = [complex(e["re"], e["im"]) for e in report["eigenvalues"]]
    assert roots.certified == report["certificate"]["certified"]
    assert roots.radius == report["certificate"]["radius"]
    for mode in report.get("mode_shapes", []):
        index = mode["eigenvalue_index"]
        s = cli_values[index]
        # a repeated root (the rigid-body motions at s = 0) has its independent shapes, one per
        # index of its run in the list (mode_shapes, as the report takes them)
        first = index
        while first > 0 and cli_values[first - 1] == s:
            first -= 1
        shape = (
            fa.mode_shapes(spec.chain, s, options.points_per_element)[index - first]
            if cli_values.count(s) > 1
            else fa.mode_shape(spec.chain, s, options.points_per_element)
        )
        np.testing.assert_array_equal(shape.z, mode["samples"]["z"])
        np.testing.assert_array_equal(shape.w, [complex_of(w) for w in mode["samples"]["w"]])
        np.testing.assert_array_equal(shape.M, [complex_of(m) for m in mode["samples"]["M"]])
        assert shape.residual == mode["residual"]


@pytest.mark.slow
@pytest.mark.parametrize("path", DESIGN_SPECS, ids=[p.stem for p in DESIGN_SPECS])
def test_design_agrees_with_cli(cli: Path, path: Path) -> None:
    code, report, _ = run(cli, "design", str(path))
    spec, result = designed(path.stem)
    assert code == (0 if result.specification_met else 1)  # the exit status is the verdict's
    assert json.loads(fa.design_report_json(result, spec.name, spec.design)) == body(report)

    # independently of the report writer
    assert report["status"] == str(result.status)
    assert report["gains"] == {"position_gain": result.position_gain, "velocity_gain": result.velocity_gain}
    assert len(report["iterations"]) == len(result.iterations)
    for cli_it, it in zip(report["iterations"], result.iterations):
        assert [complex_of(p) for p in cli_it["dominant_poles"]] == list(it.true_poles)
        assert cli_it["position_gain"] == it.position_gain
        assert cli_it["velocity_gain"] == it.velocity_gain
        assert cli_it["error"] == it.error
    assert [complex(m["re"], m["im"]) for m in report["higher_modes"]] == [m.eigenvalue for m in result.higher_modes]
    assert report["warnings"] == result.warnings

    # the closed loop's mode shapes and step summary, as summarize_design gives them to a Python user
    summary = fa.summarize_design(result)
    assert len(report["mode_shapes"]) == len(summary.mode_shapes)
    for cli_mode, shape in zip(report["mode_shapes"], summary.mode_shapes):
        assert complex_of(cli_mode["eigenvalue"]) == shape.eigenvalue
        assert result.higher_modes[cli_mode["mode_index"]].eigenvalue == shape.eigenvalue
        assert cli_mode["residual"] == shape.residual
        np.testing.assert_array_equal(shape.z, cli_mode["samples"]["z"])
        np.testing.assert_array_equal(shape.w, [complex_of(w) for w in cli_mode["samples"]["w"]])
        np.testing.assert_array_equal(shape.M, [complex_of(m) for m in cli_mode["samples"]["M"]])
    step = summary.step
    cli_step = report["step_response"]
    assert cli_step["available"] == step.available
    if not step.available:
        assert cli_step["reason"] == step.reason
        return
    for key in ("decay_rate", "horizon", "points", "poles_used", "certified", "message"):
        assert cli_step[key] == getattr(step, key), key

    def number(x: float) -> float | None:  # the CLI writes NaN (undefined) as null
        return None if np.isnan(x) else x

    assert len(cli_step["steps"]) == len(step.steps)
    for cli_ref, ref in zip(cli_step["steps"], step.steps):
        assert cli_ref["sensor_index"] == ref.sensor
        assert cli_ref["inputs"] == list(ref.inputs)
        outputs = [("commanded", ref.commanded), ("tip_deflection", ref.tip_deflection), ("root_moment", ref.root_moment)]
        outputs += list(zip([""] * len(ref.actuators), ref.actuators))
        cli_outputs = [cli_ref["commanded"], cli_ref["tip_deflection"], cli_ref["root_moment"], *cli_ref["actuators"]]
        for cli_out, (_, out) in zip(cli_outputs, outputs):
            for key in ("final_value", "peak", "peak_time", "error_estimate"):
                assert cli_out[key] == number(getattr(out, key)), key
        for key in ("overshoot", "rise_time", "settling_time"):
            assert cli_ref["commanded"][key] == number(getattr(ref.commanded, key)), key
        assert cli_ref["commanded"]["settled"] == ref.commanded.settled


BAD = sorted((ROOT / "tests" / "data" / "bad").glob("*"))


@pytest.mark.parametrize("path", BAD, ids=[p.name for p in BAD])
def test_bad_spec_messages_agree_with_cli(cli: Path, path: Path) -> None:
    done = subprocess.run([str(cli), "analyze", str(path)], capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert done.returncode == 2
    with pytest.raises(ValueError) as error:
        fa.load_spec(str(path))  # the same string as the CLI got: it names the file in messages
    # the CLI prints "flexarm_design: error: <message>" with control characters escaped
    assert done.stderr.strip().endswith(str(error.value).replace("\n", "\\n"))
