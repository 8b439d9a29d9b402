"""Static output feedback from Python: Plant.with_output_feedback, find_eigenvalues on a plant,
and the two-motor design's gain matrix, checked against det(I + K G) of the open loop."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import spec_path

import pyflexarm as fa


def test_joint_feedback_through_slopes_gives_the_folded_roots() -> None:
    # theta = slope right of the joint - slope left of it: K = [-kp, kp, -kv, kv] on four point
    # sensors is the joint feedback (kp, kv) taken through the bordered block system; both routes
    # agree to 1e-13 relative (both accurate to ~1e-15)
    spec = fa.load_spec(spec_path("case2_flexible"))
    sensors = [
        fa.Sensor("slope", 0, 0.5),
        fa.Sensor("slope", 2, 0.0),
        fa.Sensor("slope_rate", 0, 0.5),
        fa.Sensor("slope_rate", 2, 0.0),
    ]
    plant = fa.Plant(spec.chain, sensors, spec.actuators)
    kp, kv = 3.1, 1.7
    closed = plant.with_output_feedback(np.array([[-kp, kp, -kv, kv]]))
    assert closed.has_output_feedback
    general = fa.find_eigenvalues(closed, count=10)
    folded = fa.find_eigenvalues(spec.chain.with_joint_gains(1, kp, kv), count=10)
    assert general.certified and folded.certified
    np.testing.assert_allclose(general.values(), folded.values(), rtol=1e-13)


def test_two_motor_design_places_the_targets_of_the_exact_loop() -> None:
    spec = fa.load_spec(spec_path("two_link_two_motors"))
    result = fa.design(spec.plant, spec.design)
    assert result.status == fa.Status.converged
    assert result.specification_met
    assert not result.joint_feedback
    k = result.gains
    assert k.shape == (2, 4)
    # every target is a zero of det(I + K G(s)), G the open loop's exact transfer function; the
    # loop meets the targets to 1e-6 relative, so the determinant is small against (1 + |K||G|)^2
    for t in result.targets:
        g = fa.transfer_function(spec.plant, t)
        scale = 1 + np.linalg.norm(k) * np.linalg.norm(g)
        assert abs(np.linalg.det(np.eye(2) + k @ g)) <= 1e-4 * scale**2
    assert result.closed_loop_plant is not None
    roots = fa.find_eigenvalues(result.closed_loop_plant, count=8)
    assert roots.certified
    assert all(r.value.real < 0 for r in roots.roots)


def test_a_gain_matrix_of_the_wrong_shape_is_refused() -> None:
    spec = fa.load_spec(spec_path("case2_flexible"))
    with pytest.raises(ValueError, match="gains"):
        spec.plant.with_output_feedback(np.zeros((2, 2)))


def test_fewer_sensors_than_states_places_what_the_gains_can_and_reports_the_rest() -> None:
    # the paper's arm, one motor, its angle and rate, four model states: m + p - 1 = 2 conditions
    # place the dominant pair (docs/static_output_feedback.md); the independent check is the
    # closed-form one-joint solution for that pair (agreement 1e-10 relative: both solve the same
    # exact conditions, to ~1e-13)
    spec = fa.load_spec(spec_path("case2_flexible"))
    ask = fa.DesignSpec(targets=[-1.36 + 1.36j, -2.0 + 10.0j], model_order=4)
    result = fa.design(spec.plant, ask)
    assert result.status == fa.Status.converged
    assert not result.specification_met
    np.testing.assert_array_equal(result.unplaced_targets, [-2.0 + 10.0j, -2.0 - 10.0j])
    exact = fa.exact_joint_gains(spec.chain, 1, [-1.36 + 1.36j, -1.36 - 1.36j])
    np.testing.assert_allclose([result.position_gain, result.velocity_gain],
                               [exact.position_gain, exact.velocity_gain], rtol=1e-10)
    report = json.loads(fa.design_report_json(result, spec.name, ask))
    assert [complex(*p) for p in report["unplaced_targets"]] == list(result.unplaced_targets)
    assert "not placed" in report["verdict"]["failures"][0]
