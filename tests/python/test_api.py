"""The Python API: building chains, loading specs (path, PathLike, dict), eigenvalues, mode
shapes as numpy arrays, the modal model and its real form, python-control interoperability."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from conftest import spec_path, ticks_during

import pyflexarm as fa


def fig_4_1() -> tuple[fa.Chain, list[fa.Sensor], list[fa.Actuator]]:
    """The arm of Fig. 4-1, built in Python."""
    chain = fa.Chain(
        [fa.Beam(0.5, 1.0, 1.0), fa.RotaryJoint(stiffness=1e-6, actuated=True), fa.Beam(0.5, 1.0, 1.0)],
        fa.Boundary.clamped,
        "free",
    )
    return chain, [fa.Sensor("joint_angle", 1), fa.Sensor(fa.SensorKind.joint_rate, 1)], [fa.Actuator("joint_torque", 1)]


def test_python_chain_equals_the_loaded_spec() -> None:
    chain, sensors, actuators = fig_4_1()
    spec = fa.load_spec(spec_path("book_majette_fig4_1"))
    assert spec.chain.elements() == chain.elements()
    assert spec.chain.left() == fa.Boundary.clamped
    assert spec.chain.right() == fa.Boundary.free
    assert spec.sensors == sensors
    assert spec.actuators == actuators
    assert spec.design is None
    assert len(chain) == chain.size() == 3
    assert chain.length() == 1.0
    assert fa.element_type_name(chain.element(1)) == "joint"
    assert fa.element_length(chain.element(0)) == 0.5
    # same chain, same numbers: bit for bit
    np.testing.assert_array_equal(fa.find_eigenvalues(chain).values(), fa.find_eigenvalues(spec.chain).values())


def test_specs_load_from_path_pathlike_text_and_dict() -> None:
    path = spec_path("case2_flexible")
    from_str = fa.load_spec(str(path))
    from_path = fa.load_spec(Path(path))
    text = path.read_text()
    from_text = fa.parse_spec(text, origin=str(path))
    from_dict = fa.spec_from_dict(json.loads(text))
    for spec in (from_path, from_text):
        assert fa.spec_to_json(spec) == fa.spec_to_json(from_str)
    # a dict has no file name: the name comes from the document here
    assert from_dict.name == "case2_flexible"
    assert fa.spec_to_json(from_dict) == fa.spec_to_json(from_str)
    # round trip through the writer
    again = fa.parse_spec(fa.spec_to_json(from_str))
    assert fa.spec_to_json(again) == fa.spec_to_json(from_str)
    # complex numbers and numpy values are accepted in dicts
    d = json.loads(text)
    d["design"]["targets"] = [complex(-1.36, 1.36)]
    d["chain"][0]["EI"] = np.float64(1.0)
    d["analysis"]["eigenvalues"] = np.int64(10)
    assert fa.spec_to_json(fa.spec_from_dict(d)) == fa.spec_to_json(from_str)
    np.testing.assert_array_equal(from_str.design.targets, [-1.36 + 1.36j])


def test_arm_spec_from_python_validates_ports() -> None:
    chain, sensors, actuators = fig_4_1()
    spec = fa.ArmSpec("mine", chain, sensors, actuators, design=fa.DesignSpec([-0.35 + 0.35j]))
    assert spec.design.model_order == 2
    assert json.loads(fa.spec_to_json(spec))["name"] == "mine"
    with pytest.raises(ValueError, match=r"^/sensors/0/element: element 0 is not a joint$"):
        fa.ArmSpec("bad", chain, [fa.Sensor("joint_angle", 0)])


def test_eigenvalues_are_certified_and_conjugate() -> None:
    chain, _, _ = fig_4_1()
    roots = fa.find_eigenvalues(chain, fa.RootSearchOptions(count=8))
    assert roots.certified
    assert roots.status == fa.Status.converged
    assert str(roots.status) == "converged"
    assert roots.counted_in_disc == roots.found_in_disc == len(roots) >= 8
    values = roots.values()
    np.testing.assert_array_equal(np.sort_complex(values), np.sort_complex(values.conj()))
    # |D| over the sum of the magnitudes of its terms (docs/residual.md): a few eps at a rounded
    # root; the C++ tests bound it by 4 b eps (tests/chain/characteristic.test.cpp), b <= |s| here
    # (L = 0.5), so 16 |s| eps is a loose bound that any correct root meets
    eps = np.finfo(float).eps
    for r in roots.roots:
        assert r.residual <= 16 * max(abs(r.value), 1.0) * eps, (r.value, r.residual)
    # the residual is the characteristic function's relative size there
    assert fa.characteristic(chain, values[2]).relative == roots.roots[2].residual
    # locking the joint gives the clamped-actuator frequency of the paper, 3.52 rad/s
    locked = fa.find_eigenvalues(chain.with_joints_locked(), count=2).values()
    # the cantilever of length 1 (L = EI = mu = 1): omega = (beta L)^2 with beta L = 1.8751040687119611
    # (1 + cos b cosh b = 0); 1e-13: the closed-form bound of tests/chain/closed_forms.test.cpp
    assert abs(locked[0]) == pytest.approx(1.8751040687119611**2, rel=1e-13)
    # options and count together: count wins
    assert len(fa.find_eigenvalues(chain, fa.RootSearchOptions(count=8), count=2)) == 2


def test_mode_shapes_are_numpy_arrays_along_the_arm() -> None:
    chain, sensors, _ = fig_4_1()
    lam = fa.find_eigenvalues(chain, count=4).values()[3]
    shape = fa.mode_shape(chain, lam, points_per_beam=11)
    n = 22  # 11 per beam
    assert shape.z.shape == shape.position.shape == shape.element.shape == (n,)
    assert shape.states.shape == (n, 4)
    np.testing.assert_array_equal(shape.w, -shape.states[:, 0])
    np.testing.assert_array_equal(shape.psi, shape.states[:, 1])
    assert list(shape.element) == [0] * 11 + [2] * 11
    assert shape.z[0] == 0.0 and shape.z[-1] == 1.0
    # normalised: the largest |w| at the element ends is 1, real and positive
    ends = np.abs(shape.w[[0, 10, 11, 21]])
    assert ends.max() == pytest.approx(1.0, rel=1e-15)  # a division by itself: exact to rounding
    # the null-vector residual of the chain's equations: rounding of |A| |x| (measured 2.7e-18;
    # the C++ mode_shape tests hold 1e-14)
    assert shape.residual < 1e-14
    assert shape.joint_angles.shape == (3,)
    assert shape.joint_angles[0] == 0 and shape.joint_angles[1] != 0
    # w is continuous across the joint; the slope jumps by the joint angle
    # (the states are O(1) after normalisation: a few roundings, measured 4e-16 and 3e-16 relative)
    assert shape.w[10] == pytest.approx(shape.w[11], abs=4e-15)
    assert shape.psi[11] - shape.psi[10] == pytest.approx(shape.joint_angles[1], rel=1e-14)
    # the sensors see the mode: angle theta and rate lambda * theta
    c = fa.mode_outputs(chain, lam, sensors)
    # (the same normalised mode: equal to rounding, one product for the rate; measured exact)
    assert c[0] == pytest.approx(shape.joint_angles[1], rel=1e-15)
    assert c[1] == pytest.approx(lam * shape.joint_angles[1], rel=1e-15)
    assert shape.samples[5].state.shape == (4,)


def test_modal_model_and_its_real_form() -> None:
    chain, sensors, actuators = fig_4_1()
    lam = fa.find_eigenvalues(chain, count=4).values()
    model = fa.build_modal_model(chain, sensors, actuators, lam)
    assert model.eigenvalues.shape == (4,)
    assert model.B.shape == (4, 1) and model.C.shape == (2, 4)
    np.testing.assert_array_equal(model.A(), np.diag(lam))
    assert len(model.sample_points) == 4 * fa.FitOptions().points_per_eigenvalue
    real = model.to_real_form()
    assert real.A.dtype == np.float64
    s = np.array([0.3j, 2.0 + 1j, 20j])
    g_real = np.array([real.C @ np.linalg.solve(sk * np.eye(4) - real.A, real.B) for sk in s])
    # A change of basis: equal to rounding, but rounding of the modal terms, not of G. The soft
    # mode's terms are up to 150x |G| here and cancel (measured 1.1e-11 elementwise at s = 20j);
    # the C++ test's 1e-12 is at one s of a damped arm without that cancellation. 1e-10: a
    # margin of 10 over what is reached (the former 1e-9 allowed 100).
    np.testing.assert_allclose(g_real, model.transfer_function(s), rtol=1e-10)
    # a model made in Python
    mine = fa.ModalModel([-1 + 2j, -1 - 2j], [[1], [1]], [[1j, -1j]])
    np.testing.assert_allclose(mine.to_real_form().A, [[-1, 2], [-2, -1]])
    with pytest.raises(ValueError, match="^B: "):
        fa.ModalModel([-1], [[1], [2]], [[1]])



def test_statespace_via_python_control() -> None:
    control = pytest.importorskip("control")
    chain, sensors, actuators = fig_4_1()
    model = fa.build_modal_model(chain, sensors, actuators, fa.find_eigenvalues(chain, count=4).values())
    sys = model.to_statespace()
    assert isinstance(sys, control.StateSpace)
    w = np.array([0.01, 1.0, 30.0])
    response = np.moveaxis(sys(1j * w), -1, 0)  # (len(w), p, m)
    ours = model.transfer_function(1j * w)
    # python-control evaluates the real form C (sI - A)^-1 B, which keeps only the conjugate-
    # symmetric part of the complex model: to_real_form takes .real of T^-1 B and C T, dropping
    # the parts dB_j = (B_j - conj B_j')/2, dC_j = (C_j - conj C_j')/2 (j' the conjugate mode)
    # that the fit leaves in at rounding level (measured |dB|/|B| = 6e-12 for the 9.87 rad/s pair:
    # the least-squares solve's cond(X) eps). So |G_real - G| <= sum_j (|C_j| |dB_j| + |dC_j| |B_j|)
    # / |s - lambda_j| (the asymmetric part), plus the rounding of the modal sum, bounded by
    # 8 n eps sum_j |C_j B_j| / |s - lambda_j| (n = 4 terms, a few roundings each, and those of dB,
    # dC themselves). Measured: the difference is 1.6e-11 relative at most (at 30j, where the
    # modal terms are 850 |G| and cancel), within 0.03 % of the asymmetric part at 1j; the former
    # rtol=1e-9 was never run with python-control installed. The bound is elementwise, 2e-11 |G| at most (measured error /
    # bound up to 0.998 at 1j: the difference is the dropped asymmetric part itself).
    lam, b, c = model.eigenvalues, model.B, model.C
    partner = [int(np.argmin(np.abs(lam - np.conj(lj)))) for lj in lam]
    db = (b - np.conj(b[partner, :])) / 2
    dc = (c - np.conj(c[:, partner])) / 2
    eps = np.finfo(float).eps
    for k, sk in enumerate(1j * w):
        d = 1 / np.abs(sk - lam)
        asymmetric = np.abs(c) @ np.diag(d) @ np.abs(db) + np.abs(dc) @ np.diag(d) @ np.abs(b)
        rounding = 8 * len(lam) * eps * (np.abs(c) @ np.diag(d) @ np.abs(b))
        error = np.abs(response[k] - ours[k])
        assert np.all(error <= asymmetric + rounding), (sk, error, asymmetric, rounding)
    # the former rtol (never weaker than before)
    np.testing.assert_allclose(response, ours, rtol=1e-9)


def test_gil_free_functions_give_identical_results_in_threads() -> None:
    """Two designs run concurrently (which the GIL release allows) give the same gains: no
    shared mutable state between runs. Whether the GIL is released is tested below."""
    from concurrent.futures import ThreadPoolExecutor

    spec = fa.load_spec(spec_path("case1_stiff"))
    runs = [lambda: fa.design(spec.chain, spec.sensors, spec.actuators, spec.design) for _ in range(2)]
    with ThreadPoolExecutor(2) as pool:
        results = list(pool.map(lambda f: f(), runs))
    assert results[0].position_gain == results[1].position_gain
    assert results[0].velocity_gain == results[1].velocity_gain


def gil_calls() -> dict[str, Callable[[], object]]:
    """One call of every binding that releases the GIL, each sized to last ~50..250 ms (measured
    on 2 shared cores), so that a released GIL shows as hundreds of ticks (~10 per ms)."""
    chain, _, _ = fig_4_1()
    beam = fa.Chain([fa.Beam(1.0, 1.0, 1.0)], "clamped", "free")
    lam = fa.find_eigenvalues(chain, count=4).values()[3]
    rng = np.random.default_rng(7)
    n, m = 240, 2  # KNV on 240 general states: ~60 ms (120 took 8 ms after the O(n^3) rewrite)
    a, b = rng.standard_normal((n, n)), rng.standard_normal((n, m))
    poles = np.concatenate([[complex(-1 - 0.05 * k, 1 + 0.1 * k), complex(-1 - 0.05 * k, -1 - 0.1 * k)] for k in range(n // 2)])
    spec = fa.load_spec(spec_path("case3_floppy"))
    design_spec = spec.design
    design_spec.check_modes = 600  # the loop itself takes ~1 ms; the higher-mode check ~100 ms
    sizing = fa.SizingProblem(fa.Arm(1.4, 10.0, fa.material_by_name("steel")), servo_bandwidth=2 * np.pi * 10.0)
    return {
        "design": lambda: fa.design(spec.chain, spec.sensors, spec.actuators, design_spec),
        # the contour forced: on this conservative beam the default count takes only ~3 ms
        "find_eigenvalues": lambda: fa.find_eigenvalues(
            beam, fa.RootSearchOptions(count=3000, certificate=fa.Certificate.argument_principle)
        ),
        "place_poles": lambda: fa.place_poles(a, b, poles),
        "mode_shape": lambda: fa.mode_shape(chain, lam, points_per_beam=40_000),
        "sizing_sweep": lambda: fa.sizing_sweep(sizing, [0.6, 0.8, 1.0, 1.2, 1.4], [1.0, 2.0, 5.0, 10.0, 20.0]),
    }


@pytest.mark.parametrize("name", ["design", "find_eigenvalues", "place_poles", "mode_shape", "sizing_sweep"])
def test_long_calls_release_the_gil(name: str) -> None:
    during, elapsed = ticks_during(gil_calls()[name])
    # With the GIL held the counting thread cannot run at all during the call (a tick or two
    # at its edges); released, it runs ~10 times per ms even on a loaded machine (measured 200
    # to 1700 ticks in these calls). 20 ticks separate the two by an order of magnitude either
    # way; the call must last long enough (10 ms: ~100 ticks) to tell.
    assert elapsed > 0.01, f"{name} took only {elapsed:.4f} s: too short to tell"
    assert during > 20, f"{during} ticks in {elapsed:.3f} s: {name} held the GIL"


def test_an_exception_inside_a_gil_free_call_arrives_intact() -> None:
    """C++ throws while the GIL is released: the exception must come back as the documented
    ValueError with its message, from any thread, and leave the interpreter usable."""
    from concurrent.futures import ThreadPoolExecutor

    chain, _, _ = fig_4_1()

    def bad_count() -> str:
        with pytest.raises(ValueError, match=r"^count: must be at least 1$") as error:
            fa.find_eigenvalues(chain, count=0)
        return str(error.value)

    def bad_shape() -> str:
        with pytest.raises(ValueError, match=r"^points_per_beam: must be at least 2$") as error:
            fa.mode_shape(chain, 0.0049j, 1)
        return str(error.value)

    def bad_poles() -> str:
        with pytest.raises(ValueError, match=r"^poles: ") as error:
            fa.place_poles(np.eye(3), np.ones((3, 1)), [-1.0, -2.0])
        return str(error.value)

    with ThreadPoolExecutor(4) as pool:
        messages = list(pool.map(lambda f: f(), [bad_count, bad_shape, bad_poles] * 8))
    assert len(messages) == 24
    # and the same calls still work afterwards
    assert fa.find_eigenvalues(chain, count=2).certified


def test_design_callback_sees_every_iteration() -> None:
    spec = fa.load_spec(spec_path("case1_stiff"))
    seen = []
    result = fa.design(spec.chain, spec.sensors, spec.actuators, spec.design, on_iteration=lambda it: seen.append(it))
    assert [it.index for it in seen] == [it.index for it in result.iterations]
    np.testing.assert_array_equal(seen[-1].true_poles, result.iterations[-1].true_poles)


def test_reprs_and_strings() -> None:
    chain, sensors, actuators = fig_4_1()
    assert repr(chain.element(0)) == "Beam(length=0.5, EI=1.0, mu=1.0)"
    assert "RotaryJoint(stiffness=1e-06" in repr(chain)
    assert repr(sensors[0]) == 'Sensor("joint_angle", element=1)'
    assert str(fa.Boundary.sliding) == "sliding"
    assert str(fa.SensorKind.deflection) == "deflection"
    assert fa.Beam(1, 2, 3) == fa.Beam(1, 2, 3)
    assert fa.Beam(1, 2, 3) != fa.PointMass(1)
    assert "certified=True" in repr(fa.find_eigenvalues(chain, count=2))
    assert fa.damping_ratio(-1 + 1j) == pytest.approx(2**-0.5, rel=1e-15)  # one division
    # omega and zeta come back from the poles of s^2 + 2 zeta omega s + omega^2 (quadratic formula)
    omega, zeta = 7.5, 0.3
    pole = complex(-zeta * omega, omega * np.sqrt(1 - zeta**2))
    assert fa.natural_frequency(pole) == pytest.approx(omega, rel=4e-15)
    assert fa.damping_ratio(pole.conjugate()) == pytest.approx(zeta, rel=1e-14)
    assert fa.damping_ratio(0) is None  # s = 0 (a rigid-body mode) has no damping ratio, not a sentinel


def test_a_damped_beam_from_python_matches_its_closed_form() -> None:
    # Kelvin-Voigt damping time c: each cantilever mode of frequency omega_k becomes a root of
    # s^2 + c omega_k^2 s + omega_k^2 = 0 (tests/chain/closed_forms.test.cpp checks 10 of them);
    # here the binding's keyword, repr, equality and the spec round trip reach the same roots
    beam = fa.Beam(1.0, 1.0, 1.0, damping_time=2e-3)
    assert beam.damping_time == 2e-3
    assert repr(beam) == "Beam(length=1.0, EI=1.0, mu=1.0, damping_time=0.002)"
    assert beam != fa.Beam(1.0, 1.0, 1.0)
    found = fa.find_eigenvalues(fa.Chain([beam], "clamped", "free"), count=2)
    assert found.certified
    omega = 1.8751040687119611**2  # the first root of 1 + cos b cosh b = 0, squared
    expected = complex(-2e-3 * omega**2 / 2, omega * np.sqrt(1 - (2e-3 * omega) ** 2 / 4))
    root = max(found.values(), key=lambda z: z.imag)
    assert abs(root - expected) <= 1e-14 * abs(expected)  # the roots are right to rounding
    spec = fa.spec_from_dict(
        {
            "name": "damped",
            "chain": [{"type": "beam", "length": 1.0, "EI": 1.0, "mu": 1.0, "damping_time": 2e-3}],
            "boundary": {"left": "clamped", "right": "free"},
        }
    )
    assert spec.chain.element(0) == beam
    assert '"damping_time": 0.002' in fa.spec_to_json(spec)


def test_a_root_at_zero_has_no_damping_ratio_in_the_verdict() -> None:
    # case 2 on a free joint without gains: the outer link turns freely, a double root at s = 0
    spec = fa.load_spec(spec_path("case2_free_joint"))
    check = fa.check_closed_loop(spec.chain, [-1.36 + 1.36j], count=6)
    assert check.roots.certified
    modes = check.verdict.modes
    zero = [m for m in modes if m.eigenvalue == 0]
    assert len(zero) == 2
    for m in zero:
        assert m.damping_ratio is None
        assert m.unstable and not m.lightly_damped  # (b) catches it, not the light-damping test
        assert "damping_ratio=None" in repr(m)
    moving = [m for m in modes if m.eigenvalue != 0]
    for m in moving:  # the definition: one division and |s| (hypot), to an ulp
        assert m.damping_ratio == pytest.approx(-m.eigenvalue.real / abs(m.eigenvalue), rel=1e-15, abs=1e-300)
    # the worst damping ratio is over the roots that have one
    assert check.worst_damping_ratio == min(m.damping_ratio for m in moving)
    assert check.smallest_decay_rate == 0.0


def test_rigid_body_pairs_in_the_modal_model() -> None:
    # a free-free beam moves two ways at s = 0; a free joint's model carries a Jordan pair
    free_free = fa.Chain([fa.Beam(1.0, 1.0, 1.0)], fa.Boundary.free, fa.Boundary.free)
    assert len(fa.mode_shapes(free_free, 0)) == 2
    spec = fa.load_spec(spec_path("case2_free_joint"))
    model = fa.build_modal_model(spec.plant, [0, 0])
    assert model.rigid_modes == 1
    np.testing.assert_array_equal(model.A(), [[0, 1], [0, 0]])
    # theta / tau -> 1 / (J s^2), J = mu L^3 / 3 of the outer link about the hinge (1/24); the
    # fit on the circle about 0 leaves rounding times its conditioning (1e-11 measured)
    assert (model.C[0, 0] * model.B[1, 0]).real == pytest.approx(24.0, rel=1e-9)
    with pytest.raises(ValueError, match="rigid_modes"):
        fa.ModalModel([0, 0], [[1], [1]], [[1, 0]], rigid_modes=2)
