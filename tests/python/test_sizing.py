"""The sizing study of sec. 2 through Python, each piece against an independent calculation
(hand formulas, a closed-form frequency equation, scipy root finding and integration), the
paper's observations on a sweep, and the same report as ``flexarm_design sizing``."""

from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT, spec_path
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

import pyflexarm as fa

STEEL = fa.material_by_name("steel")
ALUMINIUM = fa.material_by_name("aluminium")
HEADLINE_BANDWIDTH = 2 * math.pi * 10.0  # rad/s: examples/specs/sizing_steel.json's 10 Hz servo


def headline() -> fa.SizingProblem:
    """The paper's example: L = 1.4 m, 10 kg, steel, pi rad in 1 s."""
    return fa.SizingProblem(fa.Arm(1.4, 10.0, STEEL), servo_bandwidth=HEADLINE_BANDWIDTH)


def test_hollow_section_against_hand_formulas() -> None:
    R, q = 0.05, 0.9
    s = fa.HollowSection(R, q)
    r = q * R
    second_moment = math.pi * (R**4 - r**4) / 4
    # 1e-15 relative: the same closed forms, evaluated in a different order
    assert s.area == pytest.approx(math.pi * (R**2 - r**2), rel=1e-15)
    assert s.second_moment == pytest.approx(second_moment, rel=1e-14)
    assert s.section_modulus == pytest.approx(second_moment / R, rel=1e-14)
    assert s.bending_stress(120.0) == pytest.approx(120.0 * R / second_moment, rel=1e-14)
    assert s.mass_per_length(7850.0) == pytest.approx(7850.0 * math.pi * (R**2 - r**2), rel=1e-15)
    # sec. 2.2.1 rounds sigma_max R^3 / M to 3.7 for r = 0.9 R: 3.70235 (0.06 % above)
    assert s.stress_coefficient == pytest.approx(4 / (math.pi * (1 - q**4)), rel=1e-15)
    assert s.stress_coefficient == pytest.approx(3.7, rel=1e-3)


def test_bang_bang_move_against_integration() -> None:
    """theta / T^2 = M / 4J: integrate J theta'' = +M for T/2, then -M, from rest."""
    torque, inertia, T = 37.0, 2.5, 0.8

    def rhs(t: float, y: np.ndarray) -> list[float]:
        return [y[1], (torque if t < T / 2 else -torque) / inertia]

    first = solve_ivp(rhs, (0, T / 2), [0.0, 0.0], rtol=1e-12, atol=1e-14)
    second = solve_ivp(rhs, (T / 2, T), first.y[:, -1], rtol=1e-12, atol=1e-14)
    theta, rate = second.y[:, -1]
    assert abs(rate) < 1e-10  # at rest again: a bang-bang move, not a half one
    # 1e-10: the integrator's tolerance (the motion is piecewise quadratic, so it is nearly exact)
    assert fa.bang_bang_theta_over_T2(torque, inertia) == pytest.approx(theta / T**2, rel=1e-10)


def test_strength_radius_solves_the_stress_condition() -> None:
    """R_strength from an independent scipy root of 3.70 M(R) / R^3 = sigma_allowable."""
    problem = headline()
    arm = problem.arm
    L, m, q = arm.length, arm.payload_mass, arm.inner_ratio
    c = 4 / (math.pi * (1 - q**4))

    def excess_stress(R: float) -> float:
        mu = STEEL.density * math.pi * (1 - q**2) * R**2
        J = mu * L**3 / 3 + m * L**2
        return c * 4 * J * problem.theta_over_T2 / R**3 - STEEL.allowable_stress

    R = brentq(excess_stress, 1e-4, 1.0, xtol=1e-16, rtol=1e-14)
    design = fa.strength_design(problem)
    assert design.status == fa.Status.converged
    # 1e-9: the design's stopping tolerance is 1e-10 relative on R (SizingOptions)
    assert design.radius == pytest.approx(R, rel=1e-9)
    assert design.stress == pytest.approx(STEEL.allowable_stress, rel=1e-9)
    assert design.torque == pytest.approx(4 * arm.joint_inertia(design.radius) * problem.theta_over_T2, rel=1e-14)


def cantilever_tip_mass_beta(mass_ratio: float, branch: int) -> float:
    """beta L of a clamped-free beam with a tip mass m = mass_ratio mu L: the root of
    1 + cos b cosh b + mass_ratio b (cos b sinh b - sin b cosh b) = 0, divided by cosh b."""

    def f(b: float) -> float:
        return 1 / math.cosh(b) + math.cos(b) + mass_ratio * b * (math.cos(b) * math.tanh(b) - math.sin(b))

    # one root in each interval ((k - 1/2) pi, (k + 1/2) pi) after the first, in (0, pi) first
    lo, hi = (1e-6, math.pi) if branch == 0 else ((branch - 0.5) * math.pi, (branch + 0.5) * math.pi)
    return brentq(f, lo, hi, xtol=1e-15, rtol=1e-15)


@pytest.mark.parametrize("payload", [0.0, 1.0, 10.0, 50.0])
def test_rigid_drive_frequency_against_the_cantilever_with_tip_mass(payload: float) -> None:
    arm = fa.Arm(1.4, payload, STEEL)
    R = 0.03
    beam = arm.link_beam(R)
    b = cantilever_tip_mass_beta(payload / (beam.mu * beam.length), 0)
    omega = b**2 / beam.length**2 * math.sqrt(beam.EI / beam.mu)
    f = fa.clamped_frequency(arm.rigid_drive_chain(R))
    assert f.certified
    # 1e-11: brentq to 1e-15 in beta, the search to ~1e-13 relative (MullerOptions)
    assert f.value == pytest.approx(omega, rel=1e-11)
    assert abs(f.root.real) < 1e-12 * omega  # undamped: on the imaginary axis


def drive_area_for(arm: fa.Arm, R: float, omega: float) -> float:
    """The drive area per member whose clamped chain has first frequency omega (scipy)."""
    return brentq(lambda a: fa.clamped_frequency(arm.clamped_chain(R, a)).value - omega, 1e-9, 1e-1, rtol=1e-12)


def test_stiffness_design_meets_the_frequency_at_least_inertia() -> None:
    problem = headline()
    result = fa.size_arm(problem)
    d = result.stiffness
    assert result.status == fa.Status.converged
    assert not d.drive_strength_governs
    omega = problem.required_clamped_frequency
    assert omega == pytest.approx(3 * HEADLINE_BANDWIDTH, rel=1e-15)
    # the design's own drive reaches the frequency: 1e-8 is SizingOptions.frequency_tolerance
    f = fa.clamped_frequency(problem.arm.clamped_chain(d.radius, d.drive_area))
    assert f.value == pytest.approx(omega, rel=1e-8)
    assert d.radius > d.min_radius

    # least inertia: neighbouring radii, each with the drive scipy finds for the frequency,
    # move more inertia (elbow + shoulder, shoulder_weight = 1)
    def objective(R: float) -> float:
        j = problem.arm.actuator_inertia(R, drive_area_for(problem.arm, R, omega))
        return j.elbow + problem.shoulder_weight * j.shoulder

    best = objective(d.radius)
    assert best == pytest.approx(d.objective, rel=1e-8)
    for factor in (0.97, 0.99, 1.01, 1.03):
        assert objective(factor * d.radius) > best


def test_headline_example() -> None:
    """Sec. 2.3: pi rad in 1 s strength-limited drops to "about 1.5" rad stiffness-limited.
    With the spec's documented choices (200 MPa, a 10 Hz servo, alpha = 3) flexarm gives 1.79
    rad; the bounds accept the paper's "about" within the spread its unstated numbers allow
    (docs/sizing.md: +-20 % on the required frequency gives 1.60 to 2.01 rad)."""
    r = fa.size_arm(headline())
    assert r.status == fa.Status.converged
    assert r.strength.radius < r.stiffness.radius
    assert r.stiffness_governs
    assert r.angle_strength == pytest.approx(math.pi, rel=1e-15)
    # the penalty itself is the identity theta/T^2 = M / 4J with the strength design's torque
    assert r.theta_over_T2_stiffness == pytest.approx(r.torque / (4 * r.stiffness.joint_inertia), rel=1e-14)
    # and the ratio is that of the two arms' elbow inertias, by hand from the two radii (a tube
    # of rho pi (1 - q^2) R^2 per length, the payload at L): the same torque accelerates each
    radii = r.strength.radius, r.stiffness.radius
    L, m, q = 1.4, 10.0, 0.9

    def inertia(R: float) -> float:
        return STEEL.density * math.pi * (1 - q**2) * R**2 * L**3 / 3 + m * L**2

    assert r.speed_ratio == pytest.approx(inertia(radii[0]) / inertia(radii[1]), rel=1e-14)  # a few roundings
    assert 1.2 < r.angle_stiffness < 2.1


def test_sweep_reproduces_the_papers_observations() -> None:
    lengths, payloads = [0.6, 1.2, 1.8], [2.0, 20.0]
    ratios = {}
    for material in (STEEL, ALUMINIUM):
        problem = fa.SizingProblem(fa.Arm(1.0, 1.0, material), servo_bandwidth=HEADLINE_BANDWIDTH)
        points = fa.sizing_sweep(problem, lengths, payloads)
        assert [(p.length, p.payload_mass) for p in points] == [(L, m) for L in lengths for m in payloads]
        for p in points:
            assert p.result.status == fa.Status.converged, p
            assert p.material == material.name
            assert p.result.strength.radius < p.result.stiffness.radius  # stiffness governs
            ratios[material.name, p.length, p.payload_mass] = p.result.speed_ratio
    for name in ("steel", "aluminium"):
        for m in payloads:  # the penalty grows with length (the ratio falls)
            assert ratios[name, 0.6, m] > ratios[name, 1.2, m] > ratios[name, 1.8, m]
        for L in lengths:  # and falls with payload
            assert ratios[name, L, 2.0] < ratios[name, L, 20.0]
    for L in lengths:  # steel (dense, strong for its stiffness) pays more than aluminium
        for m in payloads:
            assert ratios["steel", L, m] < ratios["aluminium", L, m]


def test_study_agrees_with_the_cli(cli: Path, tmp_path: Path) -> None:
    path = spec_path("sizing_steel")
    report, csv = tmp_path / "report.json", tmp_path / "sweep.csv"
    done = subprocess.run(
        [str(cli), "sizing", str(path), "--output", str(report), "--csv", str(csv), "--quiet"],
        capture_output=True, text=True, timeout=600, cwd=ROOT,
    )
    assert done.returncode == 0, done.stderr
    study = fa.run_sizing_study(fa.load_sizing_spec(path))
    assert study.ok()
    # the CLI writes shortest round-trip doubles: equal parsed JSON is equal to the last digit
    cli_report = {k: v for k, v in json.loads(report.read_text()).items() if k not in ("flexarm_version", "command")}
    assert json.loads(fa.sizing_report_json(study)) == cli_report
    assert fa.sizing_sweep_csv(study) == csv.read_text()
    # and the study's design is what size_arm gives for the spec's problem
    direct = fa.size_arm(study.spec.problem)
    assert direct.stiffness.radius == study.design.stiffness.radius
    assert [len(f) for f in study.sweep] == [len(study.spec.sweep.lengths) * len(study.spec.sweep.payload_masses)] * 2


def test_spec_from_dict_and_errors() -> None:
    text = spec_path("sizing_steel").read_text()
    document = json.loads(text)
    spec = fa.sizing_spec_from_dict(document, "steel")
    assert spec.problem.arm.length == 1.4
    assert spec.problem.servo_bandwidth == pytest.approx(HEADLINE_BANDWIDTH, rel=1e-15)
    assert dict(spec.notes)["alpha"].startswith("Sec. 2.2.2")
    problem = fa.sweep_problem(spec, ALUMINIUM, 0.8, 5.0)
    assert (problem.arm.length, problem.arm.payload_mass, problem.arm.link_material.name) == (0.8, 5.0, "aluminium")
    assert problem.arm.drive_material.name == "aluminium"  # the drive follows the link

    bad = json.loads(text)
    bad["arm"]["length"] = -1.0
    with pytest.raises(ValueError, match=r"^/arm/length: must be positive"):
        fa.sizing_spec_from_dict(bad)
    bad["arm"]["length"] = float("nan")
    with pytest.raises(ValueError, match=r"/arm/length: must be a finite number"):
        fa.sizing_spec_from_dict(bad)
    with pytest.raises(ValueError, match="unknown material"):
        fa.material_by_name("unobtainium")
    with pytest.raises(ValueError, match="allowable_stress"):
        fa.Material("rubber", 1e6, 1000.0, 2e6)  # a strain above 1
    with pytest.raises(ValueError, match="servo_bandwidth"):
        fa.SizingProblem(fa.Arm(1.0, 1.0), servo_bandwidth=0.0)
    with pytest.raises(ValueError, match="not-a-file"):
        fa.load_sizing_spec(ROOT / "not-a-file.json")


def test_speed_penalty_plot(tmp_path: Path) -> None:
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    from pyflexarm import plot

    problem = fa.SizingProblem(fa.Arm(1.0, 1.0), servo_bandwidth=HEADLINE_BANDWIDTH)
    points = fa.sizing_sweep(problem, [0.5, 1.0, 1.5], [1.0, 10.0])
    ax = plot.speed_penalty(points)
    assert len(ax.get_lines()) == 2 + 1  # two payloads and the ratio-1 line
    assert list(ax.get_lines()[0].get_ydata()) == [p.result.speed_ratio for p in points if p.payload_mass == 1.0]
    ax.figure.savefig(tmp_path / "fig2_2.png")
