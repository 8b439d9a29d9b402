"""Table 4-2 of Book & Majette (1983) through Python: the dominant pole at every iteration of the
model-update design loop, for the three cases of Table 4-1."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import designed, spec_path

import pyflexarm as fa

# (real, imaginary) part of the dominant pole (the member with Im s > 0) at iterations 0, 1, ...
TABLE_4_2 = {
    "case1_stiff": [(0.0, 0.004899), (-0.349898, 0.356381), (-0.350000, 0.349998), (-0.35, 0.35)],
    "case2_flexible": [
        (0.0, 0.004898),
        (-1.107136, 1.819500),
        (-1.486605, 1.200199),
        (-1.377007, 1.351059),
        (-1.359996, 1.360271),
        (-1.36, 1.36),
    ],
    "case3_floppy": [
        (0.0, 0.004898),
        (-0.103217, 2.323519),
        (-0.175495, 2.814143),
        (-0.250249, 2.991617),
        (-0.300973, 3.005031),
        (-0.299966, 2.999983),
        (-0.3, 3.0),
    ],
}

# The paper prints six decimals, and its iterates depend on how B was fitted (eq. 9), which it
# does not fully specify: the C++ loop with the default FitOptions reproduces every entry within
# 4.2e-4 (design_spec.hpp); 5e-4 is that with a margin, still far below the 0.1..1 steps between
# successive iterates, so a wrong iteration cannot pass.
TOLERANCE = 5e-4


def dominant(poles: np.ndarray) -> complex:
    """The member of the dominant conjugate pair with Im s > 0 (the one the paper lists)."""
    return complex(poles[np.argmax(poles.imag)])


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(TABLE_4_2))
def test_dominant_pole_at_every_iteration(case: str) -> None:
    spec, result = designed(case)
    expected = TABLE_4_2[case]
    assert result.status == fa.Status.converged, result.message
    got = [dominant(it.true_poles) for it in result.iterations]
    assert len(got) == len(expected), f"{case}: {len(got) - 1} iterations, the paper needs {len(expected) - 1}"
    for k, ((re, im), pole) in enumerate(zip(expected, got)):
        assert abs(pole - complex(re, im)) <= TOLERANCE, f"{case} iteration {k}: {pole} vs the paper's ({re}, {im})"
    # the final poles meet the spec's tolerance (1e-6, the paper's six decimals)
    target = complex(*expected[-1])
    assert abs(got[-1] - target) <= spec.design.tolerance


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(TABLE_4_2))
def test_result_is_complete(case: str) -> None:
    spec, result = designed(case)
    assert [it.index for it in result.iterations] == list(range(len(result.iterations)))
    assert result.joint == 1
    assert result.iterations[-1].position_gain == result.position_gain
    assert result.iterations[-1].velocity_gain == result.velocity_gain
    # the targets with their conjugates, as the loop used them
    assert len(result.targets) == spec.design.model_order
    np.testing.assert_array_equal(np.sort_complex(result.targets), np.sort_complex(np.conj(result.targets)))
    # the final gains are in the closed-loop chain
    joint = result.closed_loop.joint(result.joint)
    assert joint.position_gain == result.position_gain
    assert joint.velocity_gain == result.velocity_gain
    # higher-mode check (sec. 4.3.3): the placed pair is the dominant one and is flagged as placed
    assert result.dominant_placed
    assert result.higher_modes_certified
    assert result.higher_modes_found == result.higher_modes_counted >= spec.design.check_modes
    # the placed pair and check_modes roots beyond it (DesignSpec.checked_root_count), one more
    # when the count cuts a conjugate pair (the search completes it: these loops have a real root)
    count = spec.design.checked_root_count()
    assert count == spec.design.model_order + spec.design.check_modes
    assert count <= len(result.higher_modes) <= count + 1
    assert sum(m.placed for m in result.higher_modes) == spec.design.model_order
    # every reported higher mode is an eigenvalue of the closed loop: the dimensionless residual
    # of its characteristic function there is at the rounding floor (~16 b^2 eps <= 1e-13 for
    # these |s|, tests/chain/characteristic.test.cpp), against >= 1e-3 half a mode spacing away
    for m in result.higher_modes:
        assert fa.characteristic(result.closed_loop, m.eigenvalue).relative <= 1e-10, m


def test_uncontrolled_arm_matches_iteration_zero() -> None:
    # Fig. 4-1 without control: the soft joint spring puts the first mode at 0.004899 rad/s
    spec = fa.load_spec(spec_path("book_majette_fig4_1"))
    roots = fa.find_eigenvalues(spec.chain, count=4)
    assert roots.certified, roots.message
    first = roots.values()[np.argmin(np.abs(roots.values()))]
    assert abs(abs(first) - 0.004899) <= 1e-6  # the paper's six decimals
