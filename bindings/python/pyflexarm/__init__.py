"""Controller design for flexible arms after Book & Majette (1983).

pyflexarm is a thin layer over the C++ library flexarm: exact transfer-matrix models of arms
made of Bernoulli-Euler beams, joints and lumped elements; their eigenvalues (certified by an
argument-principle count), mode shapes and exact transfer functions G(s); the modal model
``dx/dt = Lambda x + B u, y = C x`` with B fitted by SVD; pole placement; and the model-update
design loop of sec. 4. Names match the C++ ones (``flexarm::find_eigenvalues`` is
``pyflexarm.find_eigenvalues``).

Quick start::

    import pyflexarm as fa
    spec = fa.load_spec("examples/specs/case2_flexible.json")
    result = fa.design(spec.chain, spec.sensors, spec.actuators, spec.design)
    print(result.status, result.position_gain, result.velocity_gain)

    # sec. 2: strength- versus stiffness-limited sizing of the Fig. 2-1 arm
    sizing = fa.size_arm(fa.SizingProblem(fa.Arm(1.4, 10.0), servo_bandwidth=2 * 3.1416 * 10))
    print(sizing.strength.radius, sizing.stiffness.radius, sizing.angle_stiffness)

Conventions: the state at a station is ``[-w, psi, M, V]`` (include/flexarm/types.hpp);
``s`` is the Laplace variable (1/time). Bad input raises ``ValueError`` (``InvalidArgument``)
naming the field; non-convergence is a ``Status`` on the result. ``pyflexarm.plot`` draws
the paper's figures (needs matplotlib).

Studies at scale: ``pyflexarm.sweep`` runs ``analyze``, ``design`` or a fixed-gain closed-loop
check over a grid or random samples of spec numbers (JSON pointers), in-process or on any
``concurrent.futures.Executor`` (Dask too); ``pyflexarm.robustness`` judges a design's gains
over the payload and parameter ranges of the spec's "robustness" object.

Responses (``pyflexarm.response``, issue 14): ``step_response``, ``impulse_response`` and
``initial_response`` give the exact y(t) of a closed loop from its certified poles, exact
residues and the exact quasi-static remainder; ``frequency_response`` the exact G(j omega);
``to_statespace`` a modal model's real block form (or a python-control ``StateSpace``).
"""

from __future__ import annotations

import json
import math
import os
from typing import Any, Mapping

from . import _core
from ._core import *  # noqa: F403  (re-export: names match the C++ API one for one)
from ._core import __version__

__all__ = sorted(
    [name for name in dir(_core) if not name.startswith("_")]
    + ["load_spec", "spec_from_dict", "load_sizing_spec", "sizing_spec_from_dict", "plot"]
    + ["sweep", "Study", "Grid", "Samples", "Uniform", "Normal", "LogUniform", "SweepRecord", "SweepResult"]
    + ["robustness", "RobustnessReport"]
    + ["response", "step_response", "impulse_response", "initial_response", "frequency_response", "to_statespace"]
    + ["step_summary", "StepSummary", "sensors_along"]
)


def load_spec(path: str | os.PathLike[str]) -> ArmSpec:  # noqa: F405
    """Read and parse a JSON spec file, as ``flexarm_design`` does.

    Parameters
    ----------
    path : str or os.PathLike
        The spec file (the schema of docs/spec_schema.md); "-" reads standard input.

    Returns
    -------
    ArmSpec
        The validated spec: chain, sensors, actuators, analysis options, design section.

    Raises
    ------
    ValueError
        For an unreadable path, or with a JSON pointer to the offending field
        (``/chain/2/EI: must be positive``).
    """
    return _core.load_spec(os.fspath(path))


def _to_json(value: Any) -> Any:
    """JSON stand-ins for what ``json`` cannot write: complex -> [re, im], numpy -> Python."""
    if isinstance(value, complex):
        return [value.real, value.imag]
    tolist = getattr(value, "tolist", None)  # numpy arrays and scalars
    if callable(tolist):
        return tolist()
    msg = f"{type(value).__name__} is not JSON serializable"
    raise TypeError(msg)


def _check_finite(value: Any, pointer: str) -> None:
    """Rejects NaN and infinities with the C++ parser's message (JSON cannot carry them)."""
    if isinstance(value, float) and not math.isfinite(value):
        msg = f"{pointer or '/'}: must be a finite number"
        raise InvalidArgument(msg)  # noqa: F405
    if isinstance(value, complex):
        _check_finite(value.real, pointer + "/0")
        _check_finite(value.imag, pointer + "/1")
    elif isinstance(value, Mapping):
        for key, item in value.items():
            token = str(key).replace("~", "~0").replace("/", "~1")
            _check_finite(item, f"{pointer}/{token}")
    elif isinstance(value, (list, tuple)):
        for i, item in enumerate(value):
            _check_finite(item, f"{pointer}/{i}")


def _json_text(spec: Mapping[str, Any]) -> str:
    """A mapping as JSON text for the C++ parsers: NaN/inf rejected first (JSON cannot carry
    them), complex and numpy values converted."""
    _check_finite(spec, "")
    return json.dumps(spec, default=_to_json)


def spec_from_dict(spec: Mapping[str, Any], origin: str = "dict") -> ArmSpec:  # noqa: F405
    """Parse a spec given as a Python mapping (the JSON document as dicts and lists).

    The mapping goes through ``json.dumps`` and the C++ parser, so it is checked exactly as a
    file would be. Complex numbers may stand for ``[re, im]`` pairs (design targets) and numpy
    arrays or scalars for lists and numbers.

    Parameters
    ----------
    spec : Mapping
        E.g. ``{"chain": [{"type": "beam", "length": 0.5, "EI": 1.0, "mu": 1.0}],
        "boundary": {"left": "clamped", "right": "free"}}`` (lengths, force*length^2,
        mass/length as in the schema).
    origin : str, optional
        Names the source in messages and is the default spec name.

    Returns
    -------
    ArmSpec

    Raises
    ------
    ValueError
        With a JSON pointer to the offending field, e.g. ``/chain/0/EI: must be positive``.
    TypeError
        For values that have no JSON form.
    """
    return _core.parse_spec(_json_text(spec), origin)


def load_sizing_spec(path: str | os.PathLike[str]) -> SizingSpec:  # noqa: F405
    """Read and parse a sizing spec file (sec. 2), as ``flexarm_design sizing`` does.

    Parameters
    ----------
    path : str or os.PathLike
        The spec file (the schema of docs/sizing.md); "-" reads standard input.

    Returns
    -------
    SizingSpec
        The validated spec: the arm, the motion, the stiffness requirement, the sweep.

    Raises
    ------
    ValueError
        For an unreadable path, or with a JSON pointer to the offending field
        (``/arm/length: must be positive``).
    """
    return _core.load_sizing_spec(os.fspath(path))


def sizing_spec_from_dict(spec: Mapping[str, Any], origin: str = "dict") -> SizingSpec:  # noqa: F405
    """Parse a sizing spec given as a Python mapping, checked exactly as a file would be.

    Parameters
    ----------
    spec : Mapping
        The JSON document of docs/sizing.md as dicts and lists (numpy values allowed).
    origin : str, optional
        Names the source in messages and is the default spec name.

    Returns
    -------
    SizingSpec

    Raises
    ------
    ValueError
        With a JSON pointer to the offending field, e.g. ``/arm/length: must be positive``.
    TypeError
        For values that have no JSON form.
    """
    return _core.parse_sizing_spec(_json_text(spec), origin)


from . import response  # noqa: E402
from .response import (  # noqa: E402
    StepSummary,
    frequency_response,
    impulse_response,
    initial_response,
    sensors_along,
    step_response,
    step_summary,
    to_statespace,
)
from .robustness import RobustnessReport, robustness  # noqa: E402  (after the helpers they use)
from .sweep import Grid, LogUniform, Normal, Samples, Study, SweepRecord, SweepResult, Uniform, sweep  # noqa: E402


def __getattr__(name: str) -> Any:
    # `pyflexarm.plot` without an explicit import; matplotlib is needed only when drawing
    if name == "plot":
        import importlib

        return importlib.import_module(".plot", __name__)
    msg = f"module {__name__!r} has no attribute {name!r}"
    raise AttributeError(msg)
