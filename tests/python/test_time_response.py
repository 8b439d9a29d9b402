"""pyflexarm's exact time and frequency responses (issue 14, item 4): each against something
independent -- closed forms of a single oscillator, the joint's static stiffness 1 / (k + kp) of
the case-2 design, the scalar transfer-function binding, the modal model's own G."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import designed, spec_path, ticks_during

import pyflexarm as fa

# --- a single oscillator: J theta'' + c theta' + k theta = u ---------------------------------
# a rotary joint (stiffness k, damping c) to the ground carrying a rotary inertia J: G(s) of the
# angle is 1 / (J s^2 + c s + k) exactly, two poles and nothing else (E = 0)
K, J = 4.0, 2.0
C = 2e-3 * math.sqrt(K * J)  # zeta = 1e-3: the lightly damped case of the issue
SIGMA = C / (2 * J)
WD = math.sqrt(K / J - SIGMA**2)


def oscillator() -> fa.Plant:
    chain = fa.Chain([fa.RotaryJoint(K, C, actuated=True), fa.PointMass(0.0, J)], "clamped", "free")
    return fa.Plant(chain, [fa.Sensor("joint_angle", 0), fa.Sensor("joint_rate", 0)], [fa.Actuator("joint_torque", 0)])


def step_truth(t: np.ndarray) -> np.ndarray:
    return (1 - np.exp(-SIGMA * t) * (np.cos(WD * t) + SIGMA / WD * np.sin(WD * t))) / K


def impulse_truth(t: np.ndarray) -> np.ndarray:
    return np.exp(-SIGMA * t) * np.sin(WD * t) / (J * WD)


HORIZON = 100 * 2 * math.pi / WD  # 100 periods
T = np.linspace(0.0, HORIZON, 4001)


def test_oscillator_step_impulse_and_release_match_the_closed_forms_over_100_periods() -> None:
    plant = oscillator()
    expansion = fa.pole_expansion(plant, count=2)
    assert expansion.status == fa.Status.converged and expansion.certified, expansion.message
    assert expansion.poles_used == 2
    # the two poles are -sigma +- i wd (Muller's tolerance 1e-13 relative)
    assert np.allclose(np.sort_complex(expansion.poles()), [complex(-SIGMA, -WD), complex(-SIGMA, WD)], rtol=1e-12)
    step = fa.step_response(plant, 0, T, expansion=expansion)
    impulse = fa.impulse_response(plant, 0, T, expansion=expansion)
    release = fa.initial_response(plant, 0, T, amplitude=0.5, expansion=expansion)
    assert step.outputs.shape == (2, T.size)
    np.testing.assert_array_equal(step.times, T)
    # the C++ reaches 1e-14 on this case (docs/time_response.md); 1e-11 absolute on responses of
    # size 0.25-0.5 leaves room for the rounding of 4001 exponentials at |lambda t| up to 630
    np.testing.assert_allclose(step.outputs[0], step_truth(T), rtol=0, atol=1e-11)
    np.testing.assert_allclose(impulse.outputs[0], impulse_truth(T), rtol=0, atol=1e-11)
    # the rate of the step is the impulse response of the angle (s G = s x 1/(...))
    np.testing.assert_allclose(step.outputs[1], impulse_truth(T), rtol=0, atol=1e-11)
    # released from the static deflection 0.5 / k under u = 0.5: 0.5 / k - 0.5 x step
    np.testing.assert_allclose(release.outputs[0], 0.5 / K - 0.5 * step_truth(T), rtol=0, atol=1e-11)
    assert release.outputs[0, 0] == pytest.approx(0.5 / K, abs=1e-12)  # starts at the static value
    # static gain from the expansion (contour integrals) against 1 / k
    assert expansion.static_gain()[0, 0].real == pytest.approx(1 / K, rel=1e-12)


def test_a_rectangular_pulse_from_general_pieces_is_a_step_minus_a_delayed_step() -> None:
    plant = oscillator()
    width = 3.0
    pulse = fa.InputSignal(0, [fa.InputPiece(0.0, [1.0]), fa.InputPiece(width, [0.0])])
    y = fa.time_response(fa.pole_expansion(plant, count=2), pulse, T[:2001])
    t = T[:2001]
    truth = step_truth(t) - np.where(t >= width, step_truth(np.maximum(t - width, 0.0)), 0.0)
    np.testing.assert_allclose(y.outputs[0], truth, rtol=0, atol=1e-11)  # as the step above
    np.testing.assert_allclose(pulse.value(np.array([1.0, 2.9, 3.0, 10.0])), [1, 1, 0, 0])


def test_smooth_and_ramp_inputs_reach_their_closed_forms() -> None:
    plant = oscillator()
    e = fa.pole_expansion(plant, count=2)
    t = np.linspace(0.0, 20.0, 801)
    # a ramp u = 0.3 t: theta = 0.3 x int_0^t step(tau) dtau, by the trapezoid rule on a fine
    # grid (h = 2.5e-4) of the closed-form step (error ~ t h^2 / 12 max|step''| < 1e-7)
    ramp = fa.time_response(e, fa.ramp_input(0, 0.3), t)
    fine = np.linspace(0.0, 20.0, 80001)
    integral = np.concatenate([[0.0], np.cumsum((step_truth(fine[1:]) + step_truth(fine[:-1])) / 2 * np.diff(fine))])
    np.testing.assert_allclose(ramp.outputs[0], 0.3 * integral[::100], rtol=0, atol=1e-7)
    # a quintic move to 2 over 3 s: theta = int_0^t u'(tau) step(t - tau) dtau (Duhamel, u(0) = 0)
    # with the closed-form step, by the trapezoid rule on the fine grid (error < 1e-7)
    smooth = fa.time_response(e, fa.smooth_step_input(0, 2.0, 3.0), t)
    x = np.clip(fine / 3.0, 0, 1)
    du = 2.0 * 30 * x**2 * (1 - x) ** 2 / 3.0  # u'(t) of the quintic
    # theta = int u'(tau) step(t - tau) dtau
    truth = []
    for tk in t[::40]:
        mask = fine <= tk
        f = du[mask] * step_truth(tk - fine[mask])
        truth.append(np.trapezoid(f, fine[mask]) if mask.sum() > 1 else 0.0)
    np.testing.assert_allclose(smooth.outputs[0, ::40], truth, rtol=0, atol=1e-7)


# --- the case-2 design: a torque step at the joint -------------------------------------------


def case2_plant() -> tuple[fa.Plant, float, float]:
    _, result = designed("case2_flexible")
    loop = result.closed_loop
    joint = loop.joint(1)
    plant = fa.Plant(
        loop,
        [fa.Sensor("joint_angle", 1), fa.Sensor("joint_rate", 1), fa.Sensor("deflection", 2, 0.5), fa.Sensor("moment", 0, 0.0)],
        [fa.Actuator("joint_torque", 1)],
    )
    return plant, joint.stiffness, joint.position_gain


def test_case2_torque_step_starts_at_rest_and_approaches_the_static_value_one_over_k_plus_kp() -> None:
    plant, k, kp = case2_plant()
    static = 1 / (k + kp)  # the joint's spring and the position gain hold the torque alone
    t = np.linspace(0.0, 40.0, 2001)  # 54 time constants of the dominant -1.36 +- 1.36i pair
    y = fa.step_response(plant, 0, t, poles=50)
    assert y.certified and y.status == fa.Status.converged, y.message
    assert y.poles_used >= 50
    # the static gain is exact whatever N is (G(0) = G_N(0) + e_0): against 1/(k + kp) to 1e-10
    # relative (the contour rule's accuracy, ~0.4^48, times the conditioning)
    g0 = fa.pole_expansion(plant, count=50).static_gain().real
    assert g0[0, 0] == pytest.approx(static, rel=1e-10)
    assert g0[2, 0] == pytest.approx(-0.5 * static, rel=1e-10)  # the outer link turns rigidly: w = -theta x 0.5
    assert abs(g0[3, 0]) <= 1e-10 * static  # a joint torque is internal: no static root moment
    # at t = 0 the arm is at rest: the angle starts at 0 up to its own estimate (the omitted
    # modes' e_0: 2.1e-5 rad at N = 50, the documented limit of a step)
    assert abs(y.outputs[0, 0]) <= 1.01 * y.error_estimate[0]
    assert y.error_estimate[0] < 3e-5
    # the initial slope: at high frequency the joint's impedance k + kp + (c + kv) s dominates
    # the beams' (~ s^(1/2) for Bernoulli-Euler links), so at t = 0+ the damper takes the whole
    # torque and theta'(0+) = 1 / (c + kv) (c = 0 here). The rate's value at 0+ converges to it
    # like N^-2 (measured 1.2e-3 at N = 50, 7.2e-5 at N = 200): 2e-3 relative at N = 50
    kv = plant.chain.joint(1).velocity_gain + plant.chain.joint(1).damping
    assert y.outputs[1, 0] * kv == pytest.approx(1.0, rel=2e-3)
    # and it settles at the static value: e^{-1.36 x 30} leaves nothing of the dominant pair;
    # the lightly damped higher modes still ring after t = 30: 2.9e-6 relative in the angle,
    # 3.2e-5 at the tip (measured); checked to 1e-5 and 1e-4
    late = t >= 30
    np.testing.assert_allclose(y.outputs[0, late], static, rtol=1e-5)
    np.testing.assert_allclose(y.outputs[2, late], -0.5 * static, rtol=1e-4)


def test_case2_joint_command_settles_at_the_commanded_angle() -> None:
    plant, k, kp = case2_plant()
    t = np.linspace(0.0, 40.0, 401)
    # u = kp (r - theta) - kv theta': theta -> kp / (k + kp) r
    y = fa.step_response(plant, 0, t, amplitude=0.2, command="position_reference")
    assert y.outputs[0, -1] == pytest.approx(0.2 * kp / (k + kp), rel=1e-3)
    # the full command (kp r + kv r') and its smooth quintic version end at the same angle
    full = fa.step_response(plant, 0, t, amplitude=0.2, command="reference", duration=2.0)
    assert full.outputs[0, -1] == pytest.approx(0.2 * kp / (k + kp), rel=1e-3)
    # a smooth command converges very fast in N: its estimate is far below a step's
    assert full.error_estimate[0] < 1e-3 * y.error_estimate[0]


def test_heavy_calls_release_the_gil() -> None:
    plant, _, _ = case2_plant()
    ticks, _ = ticks_during(lambda: fa.pole_expansion(plant, count=50))
    assert ticks > 0  # another thread ran while the expansion did
    e = fa.pole_expansion(plant, count=50)
    ticks, _ = ticks_during(lambda: fa.time_response(e, fa.step_input(0), np.linspace(0, 20, 200000)))
    assert ticks > 0


# --- frequency responses and the state-space form ---------------------------------------------


def test_frequency_response_is_the_scalar_transfer_function_at_every_omega() -> None:
    plant, _, _ = case2_plant()
    omega = np.logspace(-2, 3, 37)
    g = fa.frequency_response(plant, omega)
    assert g.shape == (37, 4, 1) and g.dtype == np.complex128
    for k, w in enumerate(omega):
        # the same solve one s at a time: identical up to rounding (1e-13 relative)
        np.testing.assert_allclose(g[k], fa.transfer_function(plant, 1j * w), rtol=1e-13)
    grid = fa.frequency_response(plant, omega[:6].reshape(2, 3))
    assert grid.shape == (2, 3, 4, 1)
    np.testing.assert_allclose(grid.reshape(6, 4, 1), g[:6], rtol=1e-13)
    # and at a low frequency against the expansion's static gain (an independent algorithm:
    # contour integrals around the poles); G(j omega) - G(0) = O(omega) with |G'(0)| ~ 10
    low = fa.frequency_response(plant, 1e-9)
    np.testing.assert_allclose(low[:, 0].real[[0, 2]], fa.pole_expansion(plant, count=20).static_gain().real[[0, 2], 0],
                               rtol=1e-7)


def test_frequency_response_on_an_undamped_pole_raises_or_gives_nan() -> None:
    spec = fa.load_spec(spec_path("book_majette_fig4_1"))
    plant = fa.Plant(spec.chain, spec.sensors, spec.actuators)
    pole = abs(fa.find_eigenvalues(plant, count=2).values()[0])
    with pytest.raises(fa.PoleError):
        fa.frequency_response(plant, [0.1, pole])
    g = fa.frequency_response(plant, [0.1, pole], on_pole="nan")
    assert np.all(np.isnan(g[1])) and np.all(np.isfinite(g[0]))
    np.testing.assert_allclose(g[0], fa.transfer_function(plant, 0.1j), rtol=1e-13)


def resolvent(a: np.ndarray, b: np.ndarray, c: np.ndarray, s: complex) -> np.ndarray:
    return c @ np.linalg.solve(s * np.eye(a.shape[0]) - a, b)


@pytest.mark.parametrize("name", ["case2_flexible", "case2_free_joint"])
def test_to_statespace_has_the_modal_models_transfer_function(name: str) -> None:
    # the designed closed loop (complex pairs) and the free joint (a rigid-body Jordan block)
    spec = fa.load_spec(spec_path(name))
    chain = designed(name)[1].closed_loop if name == "case2_flexible" else spec.chain
    plant = fa.Plant(chain, spec.sensors, spec.actuators)
    model = fa.build_modal_model(plant, fa.find_eigenvalues(plant, count=8).values())
    n = len(model.eigenvalues)  # 8, or 9 when a pair is completed
    a, b, c, d = fa.to_statespace(model)
    assert all(x.dtype == np.float64 for x in (a, b, c, d))
    assert a.shape == (n, n) and b.shape == (n, 1) and c.shape == (2, n) and d.shape == (2, 1) and not d.any()
    for w in np.logspace(-1, 3, 25):
        s = 1j * w
        mine, theirs = resolvent(a, b, c, s), model.transfer_function(s)
        # the real block form is a similarity transform of the modal one: equal to rounding
        # (1e-12 relative, the bound; the condition of sI - A is ~|s| / distance to poles)
        assert np.max(np.abs(mine - theirs)) <= 1e-12 * np.max(np.abs(theirs)), w


def test_to_statespace_as_a_python_control_system() -> None:
    control = pytest.importorskip("control")
    _, result = designed("case2_flexible")
    spec = fa.load_spec(spec_path("case2_flexible"))
    plant = fa.Plant(result.closed_loop, spec.sensors, spec.actuators)
    model = fa.build_modal_model(plant, fa.find_eigenvalues(plant, count=6).values())
    system = fa.to_statespace(model, control=True)
    assert isinstance(system, control.StateSpace)
    for w in (0.3, 2.0, 40.0):
        # python-control's own evaluation of C (sI - A)^-1 B: 1e-11 relative (its solver)
        np.testing.assert_allclose(np.asarray(system(1j * w)).reshape(2, 1), model.transfer_function(1j * w), rtol=1e-11)


# --- bad input -------------------------------------------------------------------------------


def test_bad_input_raises_value_error_naming_the_field() -> None:
    plant = oscillator()
    e = fa.pole_expansion(plant, count=2)
    cases = [
        (lambda: fa.step_response(plant, 0, T, poles=0), "poles"),
        (lambda: fa.step_response(plant, 0, T, poles=2.5), "poles"),
        (lambda: fa.step_response(plant, 0, [0.0, 1.0, -1.0]), "t/2"),
        (lambda: fa.step_response(plant, 0, [[0.0, 1.0]]), "t"),
        (lambda: fa.step_response(plant, 0, [0.0, math.nan]), "t/1"),
        (lambda: fa.step_response(plant, 3, T, expansion=e), "actuator"),
        (lambda: fa.step_response(plant, 0, T, duration=-1.0), "duration"),
        (lambda: fa.step_response(plant, 0, T, command="move"), "command"),
        (lambda: fa.step_response(plant, 0, T, remainder_order=9), "remainder_order"),
        (lambda: fa.step_response("plant", 0, T), "plant"),
        (lambda: fa.impulse_response(plant, 0, T, expansion="e"), "expansion"),
        (lambda: fa.time_response(e, fa.step_input(0), [0.0, -2.0]), "times/1"),
        (lambda: fa.time_response(e, fa.InputSignal(0, []), T), "pieces"),
        (lambda: fa.time_response(e, fa.InputSignal(0, [fa.InputPiece(1.0, [1.0]), fa.InputPiece(0.5, [0.0])]), T),
         "pieces/1/start"),
        (lambda: fa.time_response(e, fa.InputSignal(0, [fa.InputPiece(0.0, [1.0] * 10)]), T), "pieces/0/taylor"),
        (lambda: fa.smooth_step_input(0, 1.0, 0.0), "duration"),
        (lambda: fa.pole_expansion(plant, count=0), "count"),
        (lambda: fa.pole_expansion(plant, fa.PoleExpansionOptions(samples=3)), "samples"),
        (lambda: fa.frequency_response(plant, [1.0, math.inf]), "omega"),
        (lambda: fa.frequency_response(plant, [1.0], on_pole="skip"), "on_pole"),
        (lambda: fa.to_statespace(plant), "model"),
        (lambda: fa.step_summary([0.0, 1.0], [0.0], 1.0), "y"),
    ]
    for call, field in cases:
        with pytest.raises(ValueError, match=f"^{field}"):
            call()
        with pytest.raises(fa.InvalidArgument):
            call()
    # a joint command needs a joint torque actuator
    beam = fa.Chain([fa.Beam(1.0, 1.0, 1.0)], "clamped", "free")
    forced = fa.Plant(beam, [fa.Sensor("deflection", 0, 1.0)], [fa.Actuator("point_force", 0, 1.0)])
    with pytest.raises(ValueError, match="^actuator"):
        fa.step_response(forced, 0, T, command="reference")
    with pytest.raises(ValueError, match="^actuator"):
        fa.step_response(forced, 0, T, command="position_reference")


def test_initial_response_refuses_a_rigid_body_mode() -> None:
    spec = fa.load_spec(spec_path("case2_free_joint"))
    plant = fa.Plant(spec.chain, spec.sensors, spec.actuators)
    with pytest.raises(ValueError, match="^expansion"):
        fa.initial_response(plant, 0, [0.0, 1.0], poles=6)


def test_step_summary_of_the_oscillator_against_its_closed_form() -> None:
    t = np.linspace(0.0, 4000.0, 400001)  # the 2 % settling takes ~2800 s at zeta = 1e-3
    s = fa.step_summary(t, step_truth(t), 1 / K)
    # first peak at pi / wd with overshoot exp(-sigma pi / wd) (grid spacing 1e-2 in t)
    assert s.peak_time == pytest.approx(math.pi / WD, abs=1e-2)
    assert s.overshoot == pytest.approx(math.exp(-SIGMA * math.pi / WD), rel=1e-5)
    # settling into 2 %: the envelope exp(-sigma t) sqrt(1 + (sigma/wd)^2) = 0.02, to within a period
    settle = math.log(math.sqrt(1 + (SIGMA / WD) ** 2) / 0.02) / SIGMA
    assert abs(s.settling_time - settle) <= 2 * math.pi / WD
