"""Observer-based designs from Python: the shipped joint-angle spec through pyflexarm.design, the
compensator's placed poles checked against det(I + H G) of the open loop (H from Compensator.gain,
G from transfer_function: no bordered determinant involved), and bad compensators refused."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import spec_path

import pyflexarm as fa


def test_observer_design_places_all_poles_of_the_exact_loop() -> None:
    spec = fa.load_spec(spec_path("observer_joint_angle"))
    assert spec.design.feedback == "observer"
    result = fa.design(spec.plant, spec.design)
    assert result.status == fa.Status.converged
    assert result.specification_met
    assert result.feedback == "observer"
    comp = result.compensator
    assert comp is not None and comp.states == 4
    assert result.closed_loop_plant.compensator is not None
    placed = [m.eigenvalue for m in result.higher_modes if m.placed]
    assert len(placed) == 8  # 4 targets and 4 observer targets, conjugates included
    for s in placed:
        h = comp.gain(s)
        g = fa.transfer_function(spec.plant, np.array([s]))[0]
        d = 1.0 + (h @ g)[0, 0]
        # the terms that cancel are of size 1 + |H||G|; the poles are placed to 1e-6 relative
        assert abs(d) <= 1e-5 * (1.0 + abs(h[0, 0]) * abs(g[0, 0]))


def test_bad_compensators_are_refused_naming_the_field() -> None:
    spec = fa.load_spec(spec_path("observer_joint_angle"))
    good = fa.Compensator(np.array([[-1.0]]), np.array([[1.0]]), np.array([[0.5]]))
    closed = spec.plant.with_compensator(good)
    with pytest.raises(ValueError, match="already has a compensator"):
        closed.with_compensator(good)
    with pytest.raises(ValueError, match="compensator/B"):
        spec.plant.with_compensator(fa.Compensator(np.array([[-1.0]]), np.ones((1, 2)), np.array([[0.5]])))
    with pytest.raises(ValueError, match="compensator/A"):
        spec.plant.with_compensator(fa.Compensator(np.array([[np.nan]]), np.array([[1.0]]), np.array([[0.5]])))
    with pytest.raises(ValueError, match="eigenvalue of the compensator"):
        good.gain(-1.0)
