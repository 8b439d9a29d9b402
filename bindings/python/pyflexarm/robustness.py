"""Robustness of a design: its gains held fixed over the ranges of the spec's "robustness" object.

`robustness` runs what ``flexarm_design robustness SPEC.json`` runs (design/robustness.hpp):
the design loop on the spec, then the closed loop with those gains at every point of the
payload scan (mass and rotary inertia together) and of each parameter tolerance, the verdict of
design/verdict.hpp at each point (targets met within ``target_tolerance``), the worst damping
ratio, the smallest decay rate and where the verdict changes (bisected between grid points).
``pyflexarm.plot.robustness_locus`` draws the dominant poles over the payload range.
"""

from __future__ import annotations

import dataclasses
import json
import os
from typing import Any, Mapping

import numpy as np

from . import _core

__all__ = ["RobustnessReport", "robustness"]


@dataclasses.dataclass
class RobustnessReport:
    """A robustness run: the study, the design whose gains were judged, and the result.

    Attributes
    ----------
    study : RobustnessStudy
        The spec and its "robustness" object.
    design : DesignResult
        The design run on the spec (its gains are the ones judged).
    result : RobustnessResult
        The scans, their points and verdicts, the changes, the worst values.
    """

    study: _core.RobustnessStudy
    design: _core.DesignResult
    result: _core.RobustnessResult

    @property
    def name(self) -> str:
        """The spec's name."""
        return self.study.spec.name

    def to_json(self, indent: int = 2) -> str:
        """The report as ``flexarm_design robustness`` writes it (without its version lines).

        Parameters
        ----------
        indent : int, optional

        Returns
        -------
        str
        """
        return _core.robustness_report_json(self.result, self.name, self.design, indent)

    def to_dict(self) -> dict[str, Any]:
        """The report as parsed JSON.

        Returns
        -------
        dict
        """
        return json.loads(self.to_json())

    def scan(self, name: str = "payload") -> _core.RobustnessScan:
        """The scan called `name` ("payload" or a parameter's pointer).

        Parameters
        ----------
        name : str, optional

        Returns
        -------
        RobustnessScan

        Raises
        ------
        KeyError
            When there is no such scan.
        """
        for s in self.result.scans:
            if s.name == name:
                return s
        raise KeyError(f"no scan {name!r} (the scans are {[s.name for s in self.result.scans]})")

    def locus(self, name: str = "payload") -> dict[str, np.ndarray]:
        """A scan as arrays, for plots: the parameters, the dominant poles and every pole.

        Parameters
        ----------
        name : str, optional
            The scan (default the payload).

        Returns
        -------
        dict of str to numpy.ndarray
            ``values`` (N, P), ``dominant`` (N, T) complex, ``poles`` (N, K) complex padded with
            NaN, ``specification_met`` (N,) bool, ``worst_damping_ratio`` (N,).
        """
        s = self.scan(name)
        n = len(s.points)
        width = max((len(p.check.roots.roots) for p in s.points), default=0)
        poles = np.full((n, width), np.nan, dtype=complex)
        for i, p in enumerate(s.points):
            row = [r.value for r in p.check.roots.roots]
            poles[i, : len(row)] = row
        return {
            "values": np.array([p.values for p in s.points], dtype=float).reshape(n, len(s.parameters)),
            "dominant": np.array([p.check.dominant for p in s.points], dtype=complex),
            "poles": poles,
            "specification_met": np.array([p.check.verdict.specification_met for p in s.points], dtype=bool),
            "worst_damping_ratio": np.array([p.check.worst_damping_ratio for p in s.points], dtype=float),
        }


def _study(spec: Any) -> _core.RobustnessStudy:
    if isinstance(spec, _core.RobustnessStudy):
        return spec
    if isinstance(spec, Mapping):
        from . import _json_text

        return _core.parse_robustness_study(_json_text(spec), "dict")
    if isinstance(spec, str) and spec.lstrip().startswith("{"):
        return _core.parse_robustness_study(spec, "spec")
    return _core.load_robustness_study(os.fspath(spec))


def robustness(spec: Any, design: _core.DesignResult | None = None) -> RobustnessReport:
    """The robustness of a spec's design over the ranges of its "robustness" object.

    Parameters
    ----------
    spec : str, os.PathLike, Mapping or RobustnessStudy
        A spec file (or its JSON text, or the document as a mapping) with a "design" section and
        a "robustness" object (docs/spec_schema.md).
    design : DesignResult, optional
        Gains to judge; default: the design loop run on the spec (as the CLI does).

    Returns
    -------
    RobustnessReport

    Raises
    ------
    ValueError
        With the JSON pointer of a bad field (``/robustness/payload/element: ...``).
    """
    study = _study(spec)
    if design is None:
        design = _core.design(study.spec.plant, study.spec.design)
    result = _core.analyze_robustness(design, study.spec.design, study.robustness)
    return RobustnessReport(study, design, result)
