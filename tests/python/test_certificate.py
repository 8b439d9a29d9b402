"""RootSearchOptions.certificate and RootSet.certificate (issue 13, item 1): the Python side of
tests/roots/certificate.test.cpp. A conservative chain is certified by the Wittrick-Williams count
by default and gives the roots of the forced contour; a damped chain keeps the contour; a forced
count on a damped chain raises ValueError naming the field; the analyze report names the method."""

from __future__ import annotations

import json

import pytest

import pyflexarm as fa
from conftest import spec_path


def fig_4_1(damping: float = 0.0) -> fa.Chain:
    return fa.Chain(
        [fa.Beam(0.5, 1.0, 1.0), fa.RotaryJoint(stiffness=1e-6, damping=damping, actuated=True), fa.Beam(0.5, 1.0, 1.0)],
        fa.Boundary.clamped,
        fa.Boundary.free,
    )


def test_default_is_automatic_and_takes_the_count_on_a_conservative_chain() -> None:
    assert fa.RootSearchOptions().certificate == fa.Certificate.automatic
    assert str(fa.Certificate.wittrick_williams) == "wittrick_williams"
    counted = fa.find_eigenvalues(fig_4_1(), count=20)
    contour = fa.find_eigenvalues(fig_4_1(), fa.RootSearchOptions(count=20, certificate=fa.Certificate.argument_principle))
    assert counted.certified and contour.certified
    assert counted.certificate == fa.Certificate.wittrick_williams
    assert contour.certificate == fa.Certificate.argument_principle
    assert "certificate=wittrick_williams" in repr(counted)
    assert counted.found_in_disc == contour.found_in_disc == 20
    assert counted.counted_in_disc == contour.counted_in_disc
    # two independent algorithms on the same D(s): Muller stops at 1e-13 relative steps, the
    # count's bracket at 4 eps, so 1e-12 relative covers both (as in the C++ test)
    assert len(counted) == len(contour)
    for a, b in zip(counted.values(), contour.values()):
        assert abs(a - b) <= 1e-12 * abs(b)
    assert counted.radius == pytest.approx(contour.radius, rel=1e-12)
    assert counted.evaluations < contour.evaluations


def test_a_damped_chain_keeps_the_contour_and_refuses_a_forced_count() -> None:
    damped = fig_4_1(damping=0.05)
    roots = fa.find_eigenvalues(damped, count=8)
    assert roots.certified
    assert roots.certificate == fa.Certificate.argument_principle
    options = fa.RootSearchOptions(count=8)
    options.certificate = fa.Certificate.wittrick_williams
    with pytest.raises(ValueError, match="certificate"):
        fa.find_eigenvalues(damped, options)


def test_the_analyze_report_names_the_method() -> None:
    spec = fa.load_spec(spec_path("book_majette_fig4_1"))
    result = fa.analyze(spec)
    report = json.loads(fa.analysis_report_json(result))
    certificate = report["certificate"]
    assert certificate["method"] == str(result.roots.certificate)
    assert certificate["method"] == "wittrick_williams"  # the shipped Fig. 4-1 arm has no dampers
    assert certificate["certified"] is True
