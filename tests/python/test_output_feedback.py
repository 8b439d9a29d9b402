"""Static output feedback from Python: Plant.with_output_feedback, find_eigenvalues on a plant,
and the two-motor design's gain matrix, checked against det(I + K G) of the open loop."""

from __future__ import annotations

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
