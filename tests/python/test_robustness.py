"""pyflexarm.robustness on the case-2 spec with a tip payload of 0 ... 0.5 (with inertia): the
report's numbers against single `analyze` runs at those payloads, the change of the verdict
against checks on either side of it, the schema's errors and the root-locus plot."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import spec_path

import pyflexarm as fa

NAME = "case2_robustness"


@pytest.fixture(scope="module")
def report() -> fa.RobustnessReport:
    return fa.robustness(spec_path(NAME))


def analyzed(report: fa.RobustnessReport, values: dict[str, float]) -> np.ndarray:
    """Eigenvalues from `analyze` of the spec with the designed gains and the given numbers."""
    doc = json.loads(spec_path(NAME).read_text())
    doc.pop("robustness")
    joint = report.result.joint
    doc["chain"][joint]["position_gain"] = report.result.position_gain
    doc["chain"][joint]["velocity_gain"] = report.result.velocity_gain
    for pointer, value in values.items():
        _, _, element, field = pointer.split("/")
        doc["chain"][int(element)][field] = value
    doc["analysis"] = {"eigenvalues": 12, "mode_shapes": 0}
    return fa.analyze(fa.spec_from_dict(doc)).roots.values()


def test_the_design_holds_at_no_payload_and_stops_within_the_range(report: fa.RobustnessReport) -> None:
    r = report.result
    assert report.design.specification_met
    assert r.nominal.verdict.specification_met
    payload = report.scan("payload")
    assert [p.pointer() for p in payload.parameters] == ["/chain/3/mass", "/chain/3/inertia"]
    assert len(payload.points) == 11
    assert payload.points[0].values == [0.0, 0.0] and payload.points[-1].values == [0.5, 0.005]
    assert payload.points[0].check.verdict.specification_met
    assert not payload.all_met and not r.all_met
    assert payload.changes, "the design should stop meeting its targets within 0 ... 0.5"
    change = payload.changes[0]
    assert change.met_below
    assert 0.0 < change.values[0] < 0.5
    assert change.values[1] == pytest.approx(0.01 * change.values[0], rel=1e-12)  # inertia moves with the mass


def test_every_payload_point_agrees_with_a_single_analyze_run(report: fa.RobustnessReport) -> None:
    # the same closed loop found by `analyze` (12 roots, its own seeds): the roots agree to
    # their accuracy (~1e-10 relative); 1e-8 leaves room. The worst damping ratio and the
    # smallest decay rate are then recomputed from the analysed roots.
    payload = report.scan("payload")
    names = [p.pointer() for p in payload.parameters]
    for point in payload.points:
        eigenvalues = analyzed(report, dict(zip(names, point.values)))
        roots = [r.value for r in point.check.roots.roots]
        matched = []
        for s in roots:
            k = int(np.argmin(np.abs(eigenvalues - s)))
            assert abs(eigenvalues[k] - s) <= 1e-8 * abs(s)
            matched.append(eigenvalues[k])
        matched = np.array(matched)
        moving = matched[matched != 0]  # a root at s = 0 has no damping ratio
        assert point.check.worst_damping_ratio == pytest.approx(np.min(-moving.real / np.abs(moving)), abs=1e-8)
        assert point.check.smallest_decay_rate == pytest.approx(np.min(-matched.real), abs=1e-8)
        # the dominant poles are the analysed roots nearest the targets
        for d in point.check.dominant:
            assert np.min(np.abs(eigenvalues - d)) <= 1e-8 * abs(d)


def test_the_change_is_bracketed_by_checks_that_disagree(report: fa.RobustnessReport) -> None:
    # on either side of the bisected payload the verdict (by an independent analyze run and the
    # target tolerance) differs: within 5 % of the target on the met side, not on the other
    payload = report.scan("payload")
    names = [p.pointer() for p in payload.parameters]
    change = payload.changes[0]
    targets = np.asarray(report.result.targets)
    tol = report.result.verdict_options.tolerance
    assert tol == 0.05

    def worst_target_distance(u: float) -> float:
        values = {n: p.low + u * (p.high - p.low) for n, p in zip(names, payload.parameters)}
        eigenvalues = analyzed(report, values)
        return max(np.min(np.abs(eigenvalues - t)) / abs(t) for t in targets)

    # the bracket is 2^-30 of a grid step; the change lies where the distance crosses 5 %
    assert change.u_not_met - change.u_met == pytest.approx(0.1 / 2**30, rel=1e-6)
    met, not_met = worst_target_distance(change.u_met), worst_target_distance(change.u_not_met)
    if all("is not met" in f for f in change.failures):
        assert met <= tol < not_met
        assert met == pytest.approx(tol, abs=1e-6)
    report_json = report.to_dict()
    assert report_json["scans"][0]["changes"][0]["values"] == change.values
    assert report_json["all_met"] is False


def test_worst_values_over_every_point(report: fa.RobustnessReport) -> None:
    r = report.result
    every = [r.nominal.worst_damping_ratio] + [p.check.worst_damping_ratio for s in r.scans for p in s.points]
    assert r.worst_damping_ratio == min(every)
    decay = [r.nominal.smallest_decay_rate] + [p.check.smallest_decay_rate for s in r.scans for p in s.points]
    assert r.smallest_decay_rate == min(decay)
    where = r.scans[r.worst_damping_scan].points[r.worst_damping_point]
    assert where.check.worst_damping_ratio == r.worst_damping_ratio
    # the EI tolerance scans: one parameter each, over +-10 % of the nominal 1.0
    ei = report.scan("/chain/0/EI")
    assert ei.parameters[0].low == pytest.approx(0.9, rel=1e-15) and ei.parameters[0].high == pytest.approx(1.1, rel=1e-15)


def test_the_sweep_check_gives_the_same_points(report: fa.RobustnessReport) -> None:
    # a fixed-gain sweep over the payload grid runs the same closed-loop check (same search
    # count, same verdict options): bit-identical poles and the same verdicts
    payload = report.scan("payload")
    study = fa.Study.from_spec(
        spec_path(NAME), kind="check",
        gains=(report.result.position_gain, report.result.velocity_gain), target_tolerance=0.05,
    )
    points = [{"/chain/3/mass": p.values[0], "/chain/3/inertia": p.values[1]} for p in payload.points]
    swept = fa.sweep(study, points)
    for record, point in zip(swept, payload.points):
        assert record.poles == tuple(r.value for r in point.check.roots.roots)
        assert record.specification_met == point.check.verdict.specification_met


def test_bad_robustness_objects_are_refused_with_their_pointer() -> None:
    doc = json.loads(spec_path(NAME).read_text())
    doc["robustness"]["payload"]["element"] = 0
    with pytest.raises(ValueError, match="/robustness/payload/element: the payload must be a mass or rigid_body"):
        fa.robustness(doc)
    doc = json.loads(spec_path(NAME).read_text())
    doc["robustness"]["tolerances"][0]["parameter"] = "/chain/1/EI"
    with pytest.raises(ValueError, match='/robustness/tolerances/0/parameter: "/chain/1/EI": a joint has no number "EI"'):
        fa.robustness(doc)
    doc = json.loads(spec_path(NAME).read_text())
    doc["robustness"]["payload"]["mass"] = [0.0, -1.0]
    with pytest.raises(ValueError, match="/robustness/payload/mass: the range must have low <= high"):
        fa.robustness(doc)


def test_the_spec_still_loads_for_the_other_commands() -> None:
    spec = fa.load_spec(spec_path(NAME))
    assert spec.design is not None and len(spec.chain) == 4


def test_root_locus_plot(report: fa.RobustnessReport) -> None:
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from pyflexarm import plot

    ax = plot.robustness_locus(report)
    lines = ax.get_lines()
    # the dominant pair's two tracks pass through the report's dominant poles
    locus = report.locus()
    upper = locus["dominant"][:, 0]
    def same(line) -> bool:
        x, y = np.asarray(line.get_xdata()), np.asarray(line.get_ydata())
        return x.shape == upper.shape and np.array_equal(x, upper.real) and np.array_equal(y, upper.imag)

    assert sum(same(line) for line in lines) == 1  # exactly one track per dominant pole
    assert len(report.scan().changes) == sum(line.get_marker() == "*" for line in lines)  # a star per change
    assert "payload" in ax.get_title()
    plt.close(ax.figure)
