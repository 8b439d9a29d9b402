"""The exact G(s) from the bindings against an independent finite-element model, and the
vectorised evaluation (shapes, agreement with scalar calls, the GIL released)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import ticks_during

import pyflexarm as fa

# A clamped-free beam with a tip mass: L = 1.2, EI = 3.0, mu = 0.8, tip mass 0.25.
L, EI, MU, TIP_MASS = 1.2, 3.0, 0.8, 0.25


def fe_tip_compliance(n_elements: int, s: np.ndarray) -> np.ndarray:
    """G(s) = tip deflection / tip force of a Hermite-cubic Bernoulli-Euler FE model with
    consistent mass: (K + s^2 M) u = f, clamped at z = 0, the tip mass lumped at z = L."""
    h = L / n_elements
    k_e = EI / h**3 * np.array(
        [[12, 6 * h, -12, 6 * h], [6 * h, 4 * h**2, -6 * h, 2 * h**2], [-12, -6 * h, 12, -6 * h], [6 * h, 2 * h**2, -6 * h, 4 * h**2]]
    )
    m_e = MU * h / 420 * np.array(
        [
            [156, 22 * h, 54, -13 * h],
            [22 * h, 4 * h**2, 13 * h, -3 * h**2],
            [54, 13 * h, 156, -22 * h],
            [-13 * h, -3 * h**2, -22 * h, 4 * h**2],
        ]
    )
    dofs = 2 * (n_elements + 1)  # (w, dw/dz) at each node
    k = np.zeros((dofs, dofs))
    m = np.zeros((dofs, dofs))
    for e in range(n_elements):
        idx = slice(2 * e, 2 * e + 4)
        k[idx, idx] += k_e
        m[idx, idx] += m_e
    m[-2, -2] += TIP_MASS
    k, m = k[2:, 2:], m[2:, 2:]  # clamped: w = dw/dz = 0 at the root
    f = np.zeros(dofs - 2)
    f[-2] = 1.0
    return np.array([np.linalg.solve(k + sk**2 * m, f)[-2] for sk in np.atleast_1d(s)])


def exact_model() -> tuple[fa.Chain, list[fa.Sensor], list[fa.Actuator]]:
    chain = fa.Chain([fa.Beam(L, EI, MU), fa.PointMass(TIP_MASS)], "clamped", "free")
    return chain, [fa.Sensor("deflection", 0, L)], [fa.Actuator("point_force", 0, L)]


def first_frequency() -> float:
    chain, _, _ = exact_model()
    return float(abs(fa.find_eigenvalues(chain, count=2).values()[0]))


def test_static_compliance_is_closed_form() -> None:
    chain, sensors, actuators = exact_model()
    # G(0) = L^3 / (3 EI) for a cantilever under a tip force, whatever the masses
    assert fa.transfer_function(chain, sensors, actuators, 0.0)[0, 0].real == pytest.approx(L**3 / (3 * EI), rel=1e-12)


def test_agrees_with_finite_elements_and_converges_with_mesh() -> None:
    chain, sensors, actuators = exact_model()
    w1 = first_frequency()
    # below, between and above the first modes; damped-looking and real s; none on a pole
    s = np.array([0.37j * w1, 1.9j * w1, 4.3j * w1, -0.2 * w1 + 1.3j * w1, 0.8 * w1, 2.5 * w1 * np.exp(0.7j)])
    exact = fa.transfer_function(chain, sensors, actuators, s)[:, 0, 0]
    errors = []
    for n in (2, 4, 8, 16, 32):
        fe = fe_tip_compliance(n, s)
        errors.append(np.max(np.abs(fe - exact) / np.abs(exact)))
    errors = np.array(errors)
    # Hermite cubics with consistent mass converge like h^4 in these response values: each
    # halving of h divides the error by ~16; demand at least 8 per step to leave room for
    # pre-asymptotic behaviour, until the error reaches the FE solve's rounding (~1e-12)
    for coarse, fine in zip(errors[:-1], errors[1:]):
        assert fine <= coarse / 8 or fine < 1e-10, errors
    assert errors[-1] < 1e-6, errors  # 32 elements: well inside the asymptotic range


def test_scalar_gives_matrix_and_array_gives_stacked_matrices() -> None:
    chain, sensors, actuators = exact_model()
    sensors = [*sensors, fa.Sensor("slope", 0, L / 2)]
    actuators = [*actuators, fa.Actuator("point_force", 0, L / 3)]
    g = fa.transfer_function(chain, sensors, actuators, 1j)
    assert g.shape == (2, 2)
    assert g.dtype == np.complex128
    s = (np.linspace(0.1, 5.0, 12) * 1j - 0.05).reshape(3, 4)
    stacked = fa.transfer_function(chain, sensors, actuators, s)
    assert stacked.shape == (3, 4, 2, 2)
    for index in np.ndindex(s.shape):
        # the same C++ call per point: bit-identical
        np.testing.assert_array_equal(stacked[index], fa.transfer_function(chain, sensors, actuators, s[index]))
    # real and integer arrays are accepted
    assert fa.transfer_function(chain, sensors, actuators, [0, 1, 2]).shape == (3, 2, 2)
    # reciprocity (Maxwell-Betti): force at a, deflection at b == force at b, deflection at a
    ab = fa.transfer_function(chain, [fa.Sensor("deflection", 0, L)], [fa.Actuator("point_force", 0, L / 3)], 0.7j)
    ba = fa.transfer_function(chain, [fa.Sensor("deflection", 0, L / 3)], [fa.Actuator("point_force", 0, L)], 0.7j)
    assert ab[0, 0] == pytest.approx(ba[0, 0], rel=1e-10)  # two different linear solves: rounding


def test_modal_model_matches_exact_near_its_poles() -> None:
    chain, sensors, actuators = exact_model()
    roots = fa.find_eigenvalues(chain, count=4).values()
    model = fa.build_modal_model(chain, sensors, actuators, roots)
    # Near a pole lambda_1, G = r_1 / (s - lambda_1) + R(s), R analytic there (the conjugate and
    # the higher modes). The 4-root model has the pole exactly and its residue up to the fit's
    # error e0; it misses part of R. So at s = lambda_1 + delta |lambda_1| e^(0.3i) the relative
    # error is d(delta) = e0 + c delta + O(delta^2): linear in delta, with e0 the error of the
    # fitted residue. Two distances separate the two (measured |e0| = 4.7e-9, |c| = 8.4e-4).
    def relative_error(delta: float) -> complex:
        s = roots[1] + delta * abs(roots[1]) * np.exp(0.3j)
        exact = fa.transfer_function(chain, sensors, actuators, s)[0, 0]
        return complex((model.transfer_function(s)[0, 0] - exact) / exact)

    d1, d2 = relative_error(1e-3), relative_error(1e-2)
    e0 = (10 * d1 - d2) / 9  # the delta^2 term leaves ~c2 delta1 delta2 ~ 1e-9 in it
    c = (d2 - d1) / 9e-3
    # the residue is fitted far better than the fit's overall residual (1.3e-6, which is the
    # truncated R at the sample points, a fraction 1e-3 = FitOptions.offset away from the
    # poles: |c| offset = 8.4e-7); a wrong residue (e.g. B off by 1e-6) shows in e0 at once
    assert abs(e0) <= 5e-8, (e0, c)
    assert model.fit_residual <= 3 * abs(c) * fa.FitOptions().offset, (model.fit_residual, c)
    # and the smooth part is small: the missing modes are >= 7 times farther away (|c| ~ 1e-3)
    assert abs(c) <= 1e-2
    # the real form has the same transfer function
    real = model.to_real_form()
    w = 0.9 * abs(roots[0])
    g_real = real.C @ np.linalg.solve(1j * w * np.eye(real.A.shape[0]) - real.A, real.B)
    np.testing.assert_allclose(g_real, model.transfer_function(1j * w), rtol=1e-10)  # a change of basis


def test_at_an_eigenvalue_raises_naming_s() -> None:
    chain, sensors, actuators = exact_model()
    root = fa.find_eigenvalues(chain, count=2).values()[1]
    with pytest.raises(ValueError, match=r"^s: G\(s\) is evaluated at an eigenvalue"):
        fa.transfer_function(chain, sensors, actuators, [0.5j, root])


@pytest.mark.parametrize("bad", [complex(np.nan, 0), complex(0, np.nan), complex(np.inf, 0), complex(0, -np.inf)])
def test_non_finite_s_inside_an_array_raises_naming_s(bad: complex) -> None:
    """A NaN or inf anywhere in an array of s raises ValueError naming s (a NaN must never
    come back as a number of G), whatever the array's shape, and the finite points around it
    are not what the error is about."""
    chain, sensors, actuators = exact_model()
    s = np.array([[0.5j, 1.0j], [2.0j, bad]])
    with pytest.raises(ValueError, match=r"^s: ") as error:
        fa.transfer_function(chain, sensors, actuators, s)
    assert "nan" in str(error.value) or "inf" in str(error.value), str(error.value)
    # the same array without the bad point evaluates, and every value is finite
    s[1, 1] = 3.0j
    assert np.all(np.isfinite(fa.transfer_function(chain, sensors, actuators, s)))


def test_bad_ports_raise_value_error_naming_the_field() -> None:
    chain, sensors, actuators = exact_model()
    with pytest.raises(ValueError, match=r"^sensors/0/position: must not exceed"):
        fa.transfer_function(chain, [fa.Sensor("deflection", 0, 2 * L)], actuators, 1j)
    with pytest.raises(ValueError, match=r"^actuators/0/element: element 5 does not exist"):
        fa.transfer_function(chain, sensors, [fa.Actuator("point_force", 5)], 1j)
    with pytest.raises(ValueError, match="unknown sensor kind"):
        fa.Sensor("strain", 0)


def test_vectorised_call_releases_the_gil() -> None:
    chain, sensors, actuators = exact_model()
    s = 1j * np.linspace(0.1, 50.0, 4000)
    during, elapsed = ticks_during(lambda: fa.transfer_function(chain, sensors, actuators, s))
    # with the GIL held the counting thread could not run at all during the call; released,
    # it runs freely (thousands of ticks); a handful leaves room for scheduling at the edges
    assert elapsed > 0.005
    assert during > 20, f"{during} ticks in {elapsed:.3f} s: the GIL was held"
