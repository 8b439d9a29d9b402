"""pyflexarm.summarize_design (design/design_summary.hpp) on the shipped Table 4-1 designs: the
static values against closed forms, the reference convention (a torque step of the total kp),
the torque's start at 0 (not kp), and no numbers where the loop cannot be trusted."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import designed

import pyflexarm as fa


@pytest.mark.parametrize("name", ["case1_stiff", "case2_flexible", "case3_floppy"])
def test_static_values_in_closed_form(name: str) -> None:
    spec, result = designed(name)
    summary = fa.summarize_design(result)
    assert summary.step.available, summary.step.reason
    (step,) = summary.step.steps  # the joint angle's reference; the rate's is held at 0
    joint = result.closed_loop_plant.chain.joint(1)
    k, kp = joint.stiffness, joint.position_gain
    # the step is a torque step of the total kp (rounding of what the design folded in: 1e-14)
    np.testing.assert_allclose(step.inputs, [kp], rtol=1e-14)
    # theta -> kp / (k + kp) and the outer link (0.5 long) turns rigidly: w_tip -> -0.5 theta; the
    # spring holds the arm, tau -> k theta. G(0) is exact up to rounding: 1e-10 (1e-8 for the
    # torque, a cancellation to 1e-6 of kp)
    theta = kp / (k + kp)
    assert step.commanded.final_value == pytest.approx(theta, rel=1e-10)
    assert step.tip_deflection.final_value == pytest.approx(-0.5 * theta, rel=1e-10)
    assert step.actuators[0].final_value == pytest.approx(k * theta, rel=1e-8)
    # the clamp carries no static moment (to rounding of the moment's size)
    assert abs(step.root_moment.final_value) <= 1e-12 * abs(step.root_moment.peak)
    # the motor torque starts at 0, not at kp (the links take no moment at t = 0+): its peak is later
    assert abs(step.actuators[0].peak) > 0 and step.actuators[0].peak_time > 0
    assert step.commanded.settled and step.commanded.rise_time < step.commanded.settling_time < summary.step.horizon
    # the horizon's rule: 10 / sigma, sigma the placed pair's decay (the targets, to 1e-6)
    sigma = -spec.design.targets[0].real
    assert summary.step.horizon == pytest.approx(10 / sigma, rel=1e-6)


def test_mode_shapes_are_the_checked_modes_with_im_at_least_zero() -> None:
    _, result = designed("case2_flexible")
    summary = fa.summarize_design(result)
    upper = [m.eigenvalue for m in result.higher_modes if m.eigenvalue.imag >= 0]
    assert [s.eigenvalue for s in summary.mode_shapes] == upper
    for shape in summary.mode_shapes:
        # clamped at z = 0 (1e-10 of the normalised |w| <= 1), normalised: the largest |w| is 1
        assert abs(shape.w[0]) <= 1e-10
        assert np.max(np.abs(shape.w)) == pytest.approx(1.0, rel=1e-12)


def test_no_step_numbers_for_an_observer() -> None:
    _, result = designed("observer_joint_angle")
    step = fa.summarize_design(result).step
    assert not step.available
    assert "dynamic compensator" in step.reason
    assert step.steps == []
    assert math.isfinite(step.horizon) and step.horizon == 0
