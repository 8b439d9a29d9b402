"""place_poles agrees with scipy.signal.place_poles on random controllable systems."""

from __future__ import annotations

import numpy as np
import pytest

import pyflexarm as fa

signal = pytest.importorskip("scipy.signal")


def random_system(rng: np.random.Generator, n: int, m: int) -> tuple[np.ndarray, np.ndarray]:
    """A random real (A, B), redrawn until comfortably controllable."""
    while True:
        a = rng.standard_normal((n, n))
        b = rng.standard_normal((n, m))
        ctrb = np.hstack([np.linalg.matrix_power(a, k) @ b for k in range(n)])
        if np.linalg.cond(ctrb) < 1e6:
            return a, b


def random_poles(rng: np.random.Generator, n: int) -> np.ndarray:
    """n distinct stable poles, closed under conjugation: pairs and (for odd n) one real pole."""
    poles: list[complex] = []
    while len(poles) + 2 <= n:
        p = complex(-rng.uniform(0.5, 3.0), rng.uniform(0.5, 3.0))
        poles += [p, p.conjugate()]
    if len(poles) < n:
        poles.append(complex(-rng.uniform(0.5, 3.0), 0.0))
    return np.array(poles)


def achieved(a: np.ndarray, b: np.ndarray, k: np.ndarray) -> np.ndarray:
    return np.sort_complex(np.linalg.eigvals(a - b @ k))


def relative_error(got: np.ndarray, want: np.ndarray) -> float:
    return float(np.max(np.abs(got - want)) / np.max(np.abs(want)))


# Placed poles move by about cond(X) * eps * ||A|| under rounding; for these small, well
# conditioned random systems cond(X) stays below ~1e4, so 1e-8 leaves a margin of ~1e3 while
# still catching a wrong gain (which moves poles by O(1)).
POLE_TOLERANCE = 1e-8

SINGLE = [(seed, n) for seed in range(6) for n in (2, 3, 4, 6)]
MULTI = [(seed, n, m) for seed in range(6) for n, m in ((3, 2), (4, 2), (5, 2), (6, 3))]


@pytest.mark.parametrize(("seed", "n"), SINGLE)
def test_single_input_matches_scipy(seed: int, n: int) -> None:
    rng = np.random.default_rng(1000 + seed)
    a, b = random_system(rng, n, 1)
    poles = random_poles(rng, n)
    ours = fa.place_poles(a, b, poles)
    assert ours.status == fa.Status.converged, ours.warning
    assert ours.K.shape == (1, n)
    # real data, conjugate-closed poles: the gain is real (to rounding)
    assert np.max(np.abs(ours.K.imag)) <= 1e-9 * np.max(np.abs(ours.K))
    theirs = signal.place_poles(a, b, poles)
    want = np.sort_complex(poles)
    assert relative_error(achieved(a, b, ours.K.real), want) <= POLE_TOLERANCE
    assert relative_error(achieved(a, b, ours.K.real), achieved(a, b, theirs.gain_matrix)) <= POLE_TOLERANCE
    # one input: the gain is unique, so the two must agree on K itself
    np.testing.assert_allclose(ours.K.real, theirs.gain_matrix, rtol=1e-6, atol=1e-9 * np.max(np.abs(theirs.gain_matrix)))


@pytest.mark.parametrize(("seed", "n", "m"), MULTI)
def test_multi_input_matches_scipy(seed: int, n: int, m: int) -> None:
    rng = np.random.default_rng(2000 + seed)
    a, b = random_system(rng, n, m)
    poles = random_poles(rng, n)
    ours = fa.place_poles(a, b, poles)
    assert ours.status == fa.Status.converged, ours.warning
    assert ours.K.shape == (m, n)
    assert np.max(np.abs(ours.K.imag)) <= 1e-9 * np.max(np.abs(ours.K))
    theirs = signal.place_poles(a, b, poles)  # Tits-Yang (scipy's KNV0 takes real poles only)
    # several inputs: K is not unique (KNV picks well-conditioned eigenvectors), so compare the
    # achieved closed-loop eigenvalues, ours against the request and against scipy's
    got = achieved(a, b, ours.K.real)
    assert relative_error(got, np.sort_complex(poles)) <= POLE_TOLERANCE
    assert relative_error(got, np.sort_complex(theirs.computed_poles)) <= POLE_TOLERANCE
    # robustness comparable to scipy's: the condition number of the eigenvectors is not worse by
    # more than a small factor (both drive the eigenvectors towards orthogonality)
    x_theirs = np.linalg.eig(a - b @ theirs.gain_matrix)[1]
    assert ours.condition <= 10 * np.linalg.cond(x_theirs)


def test_complex_data_places_complex_poles() -> None:
    rng = np.random.default_rng(7)
    a = rng.standard_normal((4, 4)) + 1j * rng.standard_normal((4, 4))
    b = rng.standard_normal((4, 2)) + 1j * rng.standard_normal((4, 2))
    poles = [-1 + 0.5j, -2 + 0j, -0.5 - 1j, -1.5 + 2j]
    got = fa.place_poles(a, b, poles)
    assert got.status == fa.Status.converged
    assert relative_error(achieved(a, b, got.K), np.sort_complex(poles)) <= POLE_TOLERANCE


def test_single_input_function_is_ackermann() -> None:
    a = np.array([[0.0, 1.0], [-2.0, -0.1]])
    b = np.array([0.0, 1.0])
    got = fa.place_poles_single_input(a, b, [-1 + 1j, -1 - 1j])
    # companion form: K = [a_c0 - a_0, a_c1 - a_1] = [2 - 2, 2 - 0.1]
    np.testing.assert_allclose(got.K.real, [[0.0, 1.9]], atol=1e-14)  # a 2x2 solve: rounding only
    assert got.iterations == 1


def test_uncontrollable_is_a_status_not_an_exception() -> None:
    a = np.diag([-1.0, -2.0, -3.0])
    b = np.array([[1.0], [0.0], [0.0]])  # only the first mode is reached: [b, Ab, A^2 b] has rank 1
    got = fa.place_poles(a, b, [-4, -5, -6])
    assert got.status == fa.Status.failed
    assert "controllable" in got.warning
    # uncontrollable only to rounding (the third mode is missed, the controllability matrix is
    # singular to ~1e-32): the C++ reports the gains with a warning rather than a failure
    b = np.array([[1.0], [1.0], [0.0]])
    got = fa.place_poles(a, b, [-4, -5, -6])
    assert got.condition > 1e8
    assert "condition number" in got.warning


def test_bad_shapes_raise_value_error() -> None:
    a = np.eye(3)
    with pytest.raises(ValueError, match="poles: need 3 poles, got 2"):
        fa.place_poles(a, np.ones((3, 1)), [-1, -2])
    with pytest.raises(ValueError, match="A, B"):
        fa.place_poles(a, np.ones((2, 1)), [-1, -2, -3])


@pytest.mark.parametrize(
    ("a", "b"),
    [
        ([["x", "y"], ["z", "w"]], [[1.0], [0.0]]),  # strings
        (np.eye(2), [[object()], [1.0]]),  # arbitrary objects
        (np.zeros((2, 2, 2)), np.ones((2, 1))),  # a 3-D "matrix"
    ],
    ids=["strings", "objects", "3-D"],
)
def test_non_numeric_or_non_matrix_arrays_raise_type_error(a: object, b: object) -> None:
    """What cannot be read as a complex matrix never reaches the C++: pybind11 rejects it with a
    TypeError naming the signature, rather than a crash or a silently converted value."""
    with pytest.raises(TypeError):
        fa.place_poles(a, b, [-1.0, -2.0])


@pytest.mark.parametrize(
    ("a", "b", "poles", "field"),
    [
        (np.ones((3, 2)), np.ones((3, 1)), [-1, -2, -3], "A, B"),  # A not square
        (np.eye(3), np.ones((4, 1)), [-1, -2, -3], "A, B"),  # B with the wrong number of rows
        (np.eye(3), np.ones((3, 0)), [-1, -2, -3], "B"),  # no input at all
        (np.eye(3), np.ones((3, 1)), [-1, -2, -3, -4], "poles"),  # one pole too many
    ],
    ids=["A-not-square", "B-rows", "B-empty", "poles-count"],
)
def test_wrongly_shaped_arrays_raise_value_error_naming_the_field(a: np.ndarray, b: np.ndarray, poles: list, field: str) -> None:
    with pytest.raises(ValueError, match=rf"^{field}: "):
        fa.place_poles(a, b, poles)


def test_more_inputs_than_states_are_placed_through_their_independent_combinations() -> None:
    """Four inputs on three states (B of rank 2) are not an error: the placement uses the two
    independent combinations of B's columns. numpy's eigenvalues of A - B K are the requested
    poles to 1e-10 relative (a well-conditioned 3-state loop: rounding of |A - B K| ~ 1e2 eps)."""
    rng = np.random.default_rng(3)
    a = rng.standard_normal((3, 3))
    b0 = rng.standard_normal((3, 2))
    b = np.hstack([b0, b0 @ rng.standard_normal((2, 2))])
    poles = [-1.0, -2.0, -3.0]
    placed = fa.place_poles(a, b, poles)
    assert placed.status == fa.Status.converged, placed.warning
    assert "2 independent combinations of the 4 inputs" in placed.method
    achieved = np.sort_complex(np.linalg.eigvals(a - b @ placed.K))
    np.testing.assert_allclose(achieved, np.sort_complex(np.array(poles, dtype=complex)), rtol=1e-10, atol=0)
