"""FitOptions.method (issue 12 item 4): the residue route to B through Python, against the SVD fit
as its offset goes to 0, and through the design loop (Table 4-2, case 2)."""

from __future__ import annotations

import numpy as np
import pytest

import pyflexarm as fa


def fig_4_1() -> tuple[fa.Chain, list[fa.Sensor], list[fa.Actuator]]:
    chain = fa.Chain(
        [fa.Beam(0.5, 1.0, 1.0), fa.RotaryJoint(stiffness=1e-6, actuated=True), fa.Beam(0.5, 1.0, 1.0)],
        fa.Boundary.clamped,
        "free",
    )
    return chain, [fa.Sensor("joint_angle", 1), fa.Sensor("joint_rate", 1)], [fa.Actuator("joint_torque", 1)]


def test_the_method_is_a_name_and_bad_names_are_refused() -> None:
    assert fa.FitOptions().method == "svd"
    fit = fa.FitOptions(method="residue", contour_points=12)
    assert fit.method == "residue" and fit.contour_points == 12
    with pytest.raises(ValueError, match=r"^fit/method: unknown fit method \"contour\" \(expected svd, residue\)$"):
        fa.FitOptions(method="contour")
    with pytest.raises(ValueError, match=r"^fit/method"):
        fit.method = "x"


def test_residue_b_is_the_limit_of_the_svd_fit() -> None:
    # C_j b_j^T of the SVD fit tends to the residue like offset^2 of the largest residue (the C++
    # test measures c <= 14.2 on this arm); at offset 1e-4 the bound 20 offset^2 + 1e-10 = 2e-7.
    chain, sensors, actuators = fig_4_1()
    lam = fa.find_eigenvalues(chain, count=4).values()
    exact = fa.build_modal_model(chain, sensors, actuators, lam, fa.FitOptions(method="residue"))
    svd = fa.build_modal_model(chain, sensors, actuators, lam, fa.FitOptions(offset=1e-4))
    r_exact = [np.outer(exact.C[:, j], exact.B[j, :]) for j in range(4)]
    r_svd = [np.outer(svd.C[:, j], svd.B[j, :]) for j in range(4)]
    largest = max(np.linalg.norm(r) for r in r_exact)
    for a, b in zip(r_svd, r_exact):
        assert np.linalg.norm(a - b) <= (20 * 1e-8 + 1e-10) * largest
    # the route's own check: a lone pole explains each contour (measured ~1e-12; the C++ bound 1e-7)
    assert exact.fit_residual <= 1e-7


def test_table_4_2_case_2_with_residues() -> None:
    # the paper's 5 iterations; the iterates within the C++ test's 5e-4 of the paper's
    chain, sensors, actuators = fig_4_1()
    spec = fa.DesignSpec(targets=[complex(-1.36, 1.36)], fit=fa.FitOptions(method="residue"))
    result = fa.design(fa.Plant(chain, sensors, actuators), spec)
    assert result.status == fa.Status.converged
    assert len(result.iterations) == 6
    paper = [complex(-1.107136, 1.819500), complex(-1.486605, 1.200199), complex(-1.377007, 1.351059),
             complex(-1.359996, 1.360271), complex(-1.36, 1.36)]
    for it, p in zip(result.iterations[1:], paper):
        assert abs(it.true_poles[-1] - p) <= 5e-4
