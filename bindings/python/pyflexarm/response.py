"""Exact time and frequency responses of a plant, and its modal model as a state-space system
(issue 14, item 4).

- `step_response`, `impulse_response`, `initial_response`: the sensors' response y(t) from the
  certified poles of the exact G(s) with exact residues plus the exact quasi-static remainder
  (`pole_expansion`, `time_response`, `release_response` of the core; docs/time_response.md).
  Each returns a `TimeResponse`: ``times``, ``outputs`` (p x len(times)), ``error_estimate``
  (per sensor), ``certified``, ``poles_used``, ``status``, ``message``.
- `frequency_response`: the exact ``G(j omega)`` over an array of omega (the core's vectorised
  `transfer_function`, GIL released).
- `to_statespace`: a modal model in real block form, ``(A, B, C, D)`` numpy arrays or a
  python-control ``StateSpace``.
- `step_summary`: rise time, overshoot, settling time and peaks of a step response.

The plant is the closed loop: a chain whose joints carry the feedback gains (e.g.
``DesignResult.closed_loop``, or ``DesignResult.closed_loop_plant``) with any sensors and
actuators; the inputs are the actuators' added inputs.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from . import _core

__all__ = [
    "COMMANDS",
    "StepSummary",
    "command_input",
    "default_times",
    "frequency_response",
    "impulse_response",
    "initial_response",
    "sensors_along",
    "step_response",
    "step_summary",
    "to_statespace",
]

#: N, the poles used by default (conjugates counted): the case-2 design's step response with
#: 40 poles has an error estimate of 3.6e-5 rad (the ringing of the omitted modes, ~1/N).
DEFAULT_POLES = 40


def _invalid(field: str, why: str) -> _core.InvalidArgument:
    return _core.InvalidArgument(f"{field}: {why}")


def _check_plant(plant: Any) -> _core.Plant:
    if not isinstance(plant, _core.Plant):
        raise _invalid("plant", f"must be a Plant, got {type(plant).__name__}")
    return plant


def _expansion(
    plant: _core.Plant,
    poles: int,
    remainder_order: int,
    search: _core.RootSearchOptions | None,
    expansion: _core.PoleExpansion | None,
) -> _core.PoleExpansion:
    if expansion is not None:
        if not isinstance(expansion, _core.PoleExpansion):
            raise _invalid("expansion", f"must be a PoleExpansion, got {type(expansion).__name__}")
        if (expansion.outputs, expansion.inputs) != (len(plant.sensors), len(plant.actuators)):
            raise _invalid("expansion", "is not of this plant (its sensors and actuators differ)")
        return expansion
    if isinstance(poles, bool) or not isinstance(poles, (int, np.integer)) or poles < 1:
        raise _invalid("poles", f"must be an integer >= 1, got {poles!r}")
    options = _core.PoleExpansionOptions(
        count=int(poles), search=search if search is not None else _core.RootSearchOptions(),
        remainder_order=int(remainder_order))
    return _core.pole_expansion(plant, options)


def default_times(expansion: _core.PoleExpansion, points: int = 1001) -> np.ndarray:
    """A time grid that shows the slowest mode settle: ``points`` times on [0, T].

    T is 8 time constants of the pole of smallest nonzero magnitude (lambda_1: the dominant
    mode), at most 50 of its periods; 20 periods when it is undamped or unstable.

    Parameters
    ----------
    expansion : PoleExpansion
        From `pole_expansion`.
    points : int, optional
        Number of times (default 1001).

    Returns
    -------
    numpy.ndarray
        1-D float (time).
    """
    values = expansion.poles()
    values = values[values != 0]
    if values.size == 0 or points < 2:
        raise _invalid("t", "no nonzero pole to choose a horizon from: pass the times")
    first = values[np.argmin(np.abs(values))]
    period = 2 * math.pi / abs(first)
    horizon = min(8.0 / -first.real, 50 * period) if first.real < 0 else 20 * period
    return np.linspace(0.0, horizon, points)


def _times(t: Any, expansion: _core.PoleExpansion) -> np.ndarray:
    if t is None:
        return default_times(expansion)
    try:
        times = np.asarray(t, dtype=float)
    except (TypeError, ValueError) as error:
        raise _invalid("t", f"must be an array of times, got {type(t).__name__}") from error
    if times.ndim != 1 or times.size == 0:
        raise _invalid("t", f"must be a non-empty 1-D array of times, got shape {times.shape}")
    bad = np.flatnonzero(~np.isfinite(times) | (times < 0))
    if bad.size:
        raise _invalid(f"t/{bad[0]}", f"must be finite and >= 0, got {times[bad[0]]!r}")
    return times


COMMANDS = ("torque", "position_reference", "reference")


def command_input(
    plant: _core.Plant, actuator: int = 0, amplitude: float = 1.0, command: str = "torque", duration: float = 0.0
) -> _core.InputSignal:
    """The input signal of a step (or smooth move) of a command, as `step_response` uses it.

    Parameters
    ----------
    plant : Plant
        The closed loop (its joints' gains are kp, kv).
    actuator : int, optional
        Index into ``plant.actuators`` (default 0).
    amplitude : float, optional
        Final value of the command (default 1).
    command : {"torque", "position_reference", "reference"}, optional
        See `step_response`.
    duration : float, optional
        0: a step; > 0: the quintic move over [0, duration] (time).

    Returns
    -------
    InputSignal

    Raises
    ------
    ValueError
        Naming ``command``, ``duration`` or ``actuator``.
    """
    if command not in COMMANDS:
        raise _invalid("command", f"must be one of {', '.join(COMMANDS)}, got {command!r}")
    if not isinstance(duration, (int, float)) or duration < 0 or not math.isfinite(duration):
        raise _invalid("duration", f"must be finite and >= 0, got {duration!r}")
    if command == "reference":
        return _core.joint_command_input(plant, actuator, amplitude, duration)
    scale = 1.0
    if command == "position_reference":
        actuators = plant.actuators
        if not 0 <= actuator < len(actuators):
            raise _invalid("actuator", f"actuator {actuator} does not exist (the plant has {len(actuators)})")
        if actuators[actuator].kind != _core.ActuatorKind.joint_torque:
            raise _invalid("actuator", "a reference command needs a joint torque actuator")
        scale = plant.chain.joint(actuators[actuator].element, "actuator").position_gain
    if duration > 0:
        return _core.smooth_step_input(actuator, scale * amplitude, duration)
    return _core.step_input(actuator, scale * amplitude)


def step_response(
    plant: _core.Plant,
    actuator: int = 0,
    t: Any = None,
    *,
    amplitude: float = 1.0,
    command: str = "torque",
    duration: float = 0.0,
    poles: int = DEFAULT_POLES,
    remainder_order: int = 2,
    search: _core.RootSearchOptions | None = None,
    expansion: _core.PoleExpansion | None = None,
) -> _core.TimeResponse:
    """The sensors' exact response to a step of one input, from zero initial conditions.

    Parameters
    ----------
    plant : Plant
        The closed loop (joint gains in the chain) with its sensors and actuators.
    actuator : int, optional
        Index into ``plant.actuators`` (default 0).
    t : array_like of float, optional
        Times (time, >= 0); default `default_times` (8 time constants of the dominant mode).
    amplitude : float, optional
        Height of the step (actuator units, or rad for a reference command; default 1).
    command : {"torque", "position_reference", "reference"}, optional
        What steps (`command_input`): "torque" (default), the actuator's input itself (a torque
        step at the joint, whose static response is ``G(0) amplitude``, e.g. ``1 / (k + kp)``
        for the joint angle); "position_reference", the joint's reference angle r in
        ``u = kp (r - theta) - kv theta'`` (derivative on the measurement: the added torque is
        ``kp r``); "reference", r in ``u = kp (r - theta) + kv (r' - theta')`` (the added torque
        ``kp r + kv r'``: a step of r gives the impulse ``kv amplitude`` at t = 0). The two
        reference commands need a joint torque actuator.
    duration : float, optional
        0 (default): a step; > 0: the smooth quintic move of the same final value over
        [0, duration] instead.
    poles : int, optional
        N, the poles used (conjugates counted; default 40).
    remainder_order : int, optional
        q, the quasi-static terms of the remainder (0..8; default 2).
    search : RootSearchOptions, optional
        The root search.
    expansion : PoleExpansion, optional
        A `pole_expansion` of this plant to reuse (then poles, remainder_order and search are
        not used).

    Returns
    -------
    TimeResponse
        ``outputs[i, k]`` is sensor i at ``times[k]``; ``error_estimate`` per sensor, the
        certificate, the poles used.

    Raises
    ------
    ValueError
        Naming the field: ``plant``, ``poles``, ``t`` or ``t/<k>``, ``actuator``,
        ``duration``, ``remainder_order``.
    """
    plant = _check_plant(plant)
    signal = command_input(plant, actuator, amplitude, command, duration)
    e = _expansion(plant, poles, remainder_order, search, expansion)
    return _core.time_response(e, signal, _times(t, e))


def impulse_response(
    plant: _core.Plant,
    actuator: int = 0,
    t: Any = None,
    *,
    amplitude: float = 1.0,
    poles: int = DEFAULT_POLES,
    remainder_order: int = 2,
    search: _core.RootSearchOptions | None = None,
    expansion: _core.PoleExpansion | None = None,
) -> _core.TimeResponse:
    """The sensors' exact response to an impulse ``amplitude * delta(t)`` of one input.

    y is taken just after the impulse (t = 0+). Impulse responses converge only as fast as the
    omitted residues fall (a collocated angle's do not fall at all): ``error_estimate`` says
    how far that is.

    Parameters
    ----------
    plant : Plant
        The closed loop with its sensors and actuators.
    actuator : int, optional
        Index into ``plant.actuators`` (default 0).
    t : array_like of float, optional
        Times (time, >= 0); default `default_times`.
    amplitude : float, optional
        Weight of the impulse (actuator units x time; default 1).
    poles, remainder_order, search, expansion
        As for `step_response`.

    Returns
    -------
    TimeResponse

    Raises
    ------
    ValueError
        Naming the field, as `step_response`.
    """
    plant = _check_plant(plant)
    e = _expansion(plant, poles, remainder_order, search, expansion)
    return _core.time_response(e, _core.impulse_input(actuator, amplitude), _times(t, e))


def initial_response(
    plant: _core.Plant,
    actuator: int = 0,
    t: Any = None,
    *,
    amplitude: float = 1.0,
    poles: int = DEFAULT_POLES,
    remainder_order: int = 2,
    search: _core.RootSearchOptions | None = None,
    expansion: _core.PoleExpansion | None = None,
) -> _core.TimeResponse:
    """The free vibration of the arm released from a static deflection.

    The initial condition is the static equilibrium of the plant under the constant input
    ``u = amplitude`` of actuator `actuator`, held for all t < 0: every rate is zero and the
    arm has the static shape ``G(0) amplitude`` (angles, deflections, moments). At t = 0 the
    input drops to 0 and the arm rings freely:
    ``y(t) = G(0) amplitude - (step response)(t)``, starting at ``G(0) amplitude`` (up to
    ``error_estimate``) and decaying to 0 for a stable loop.

    Parameters
    ----------
    plant : Plant
        The closed loop, without a pole at s = 0 (a static equilibrium must exist).
    actuator : int, optional
        The input that held the arm (default 0).
    t : array_like of float, optional
        Times (time, >= 0); default `default_times`.
    amplitude : float, optional
        The held input (actuator units; default 1).
    poles, remainder_order, search, expansion
        As for `step_response`.

    Returns
    -------
    TimeResponse

    Raises
    ------
    ValueError
        Naming the field, as `step_response`, and ``expansion`` when s = 0 is a pole.
    """
    plant = _check_plant(plant)
    e = _expansion(plant, poles, remainder_order, search, expansion)
    return _core.release_response(e, actuator, amplitude, _times(t, e))


def frequency_response(plant: _core.Plant, omega: Any, *, on_pole: str = "raise") -> np.ndarray:
    """The exact frequency response ``G(j omega)`` (sec. 3.3.4), vectorised over omega.

    Parameters
    ----------
    plant : Plant
        The arm (or closed loop) with its p sensors and m actuators.
    omega : array_like of float
        Frequencies (rad/time, finite; any shape).
    on_pole : {"raise", "nan"}, optional
        What an omega on an undamped pole (to rounding) gives: a ``PoleError`` (default) or NaN
        in that entry.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``np.shape(omega) + (p, m)`` (sensor units per actuator unit).

    Raises
    ------
    ValueError
        Naming ``plant``, ``omega`` (not finite real numbers) or ``on_pole``; ``PoleError``
        for an omega on a pole with ``on_pole="raise"``.
    """
    plant = _check_plant(plant)
    if on_pole not in ("raise", "nan"):
        raise _invalid("on_pole", f'must be "raise" or "nan", got {on_pole!r}')
    try:
        w = np.asarray(omega, dtype=float)
    except (TypeError, ValueError) as error:
        raise _invalid("omega", "must be real frequencies (rad/time)") from error
    if not np.all(np.isfinite(w)):
        raise _invalid("omega", "must be finite")
    s = 1j * w
    try:
        return _core.transfer_function(plant, s)
    except _core.PoleError:
        if on_pole == "raise":
            raise
    flat = s.reshape(-1)
    out = np.full(flat.shape + (len(plant.sensors), len(plant.actuators)), np.nan, dtype=complex)
    for k, sk in enumerate(flat):
        try:
            out[k] = _core.transfer_function(plant, sk)
        except _core.PoleError:
            pass
    return out.reshape(s.shape + out.shape[1:])


def to_statespace(model: _core.ModalModel, *, control: bool = False) -> Any:
    """A modal model in real block form: ``dq/dt = A q + B u, y = C q + D u``.

    A has a 2 x 2 block ``[[sigma, omega], [-omega, sigma]]`` per complex pair and 1 x 1 blocks
    for real eigenvalues (rigid-body Jordan blocks kept); D = 0. Its ``C (sI - A)^-1 B`` is the
    modal model's own ``G_n(s)`` (`ModalModel.transfer_function`) up to rounding.

    Parameters
    ----------
    model : ModalModel
        E.g. from `build_modal_model`; eigenvalues real or in adjacent conjugate pairs.
    control : bool, optional
        Return a python-control ``StateSpace`` instead of the arrays (needs python-control).

    Returns
    -------
    tuple of numpy.ndarray or control.StateSpace
        ``(A, B, C, D)`` real arrays (n x n, n x m, p x n, p x m), or ``control.StateSpace(A, B,
        C, D)`` (time in the model's unit).

    Raises
    ------
    ValueError
        Naming ``model`` for anything but a ModalModel, ``eigenvalues`` when they are not in
        adjacent conjugate pairs.
    ImportError
        For ``control=True`` without python-control.
    """
    if not isinstance(model, _core.ModalModel):
        raise _invalid("model", f"must be a ModalModel, got {type(model).__name__}")
    real = model.to_real_form()
    a, b, c = (np.array(x, dtype=float) for x in (real.A, real.B, real.C))
    d = np.zeros((c.shape[0], b.shape[1]))
    if not control:
        return a, b, c, d
    try:
        import control as ct
    except ImportError as error:
        msg = "to_statespace(control=True) needs python-control (pip install control)"
        raise ImportError(msg) from error
    return ct.StateSpace(a, b, c, d)


class StepSummary(NamedTuple):
    """What a step response does, from its samples (times in the response's unit)."""

    final: float  #: the static value G(0) amplitude (exact, from the expansion)
    rise_time: float  #: first time at 90 % of final minus first time at 10 % (nan if never)
    overshoot: float  #: (peak - final) / |final| in the direction of final (>= 0; fraction)
    peak: float  #: the largest |y| on the grid (sensor units)
    peak_time: float  #: where it is
    settling_time: float  #: last time outside final +- band |final| (0 if never outside)


def step_summary(times: Any, y: Any, final: float, band: float = 0.02) -> StepSummary:
    """Rise time (10 % to 90 %), overshoot, peak and settling time of one step response.

    Parameters
    ----------
    times : array_like of float
        Increasing times (time).
    y : array_like of float
        The response at those times (one sensor).
    final : float
        Its static value (``PoleExpansion.static_gain() * amplitude``; exact).
    band : float, optional
        Settling band as a fraction of |final| (default 0.02).

    Returns
    -------
    StepSummary

    Raises
    ------
    ValueError
        Naming ``y`` when its length differs from the times', ``final`` when it is 0 or not
        finite.
    """
    t = np.asarray(times, dtype=float)
    v = np.asarray(y, dtype=float)
    if v.shape != t.shape:
        raise _invalid("y", f"must have the times' shape {t.shape}, got {v.shape}")
    if not math.isfinite(final) or final == 0:
        raise _invalid("final", f"must be finite and nonzero, got {final!r}")
    x = v / final  # normalised: rises from 0 to 1
    def first_at(level: float) -> float:
        hit = np.flatnonzero(x >= level)
        return float(t[hit[0]]) if hit.size else math.nan
    rise = first_at(0.9) - first_at(0.1)
    k = int(np.argmax(np.abs(v)))
    outside = np.flatnonzero(np.abs(x - 1) > band)
    settling = float(t[outside[-1] + 1]) if outside.size and outside[-1] + 1 < t.size else (
        math.nan if outside.size else 0.0)
    return StepSummary(
        final=float(final), rise_time=rise, overshoot=max(0.0, float(np.max(x)) - 1.0),
        peak=float(abs(v[k])), peak_time=float(t[k]), settling_time=settling)


def sensors_along(chain: _core.Chain, points_per_beam: int = 11) -> tuple[list[_core.Sensor], np.ndarray]:
    """Deflection sensors at evenly spaced points of every beam, and their positions along the arm.

    Parameters
    ----------
    chain : Chain
        The arm.
    points_per_beam : int, optional
        Points per beam, both ends included (>= 2; default 11).

    Returns
    -------
    (list of Sensor, numpy.ndarray)
        The sensors (kind "deflection") and the arc length z of each from the left end (length).
    """
    if points_per_beam < 2:
        raise _invalid("points_per_beam", f"must be at least 2, got {points_per_beam}")
    sensors: list[_core.Sensor] = []
    z: list[float] = []
    start = 0.0
    for index, element in enumerate(chain.elements()):
        length = float(getattr(element, "length", 0.0))
        if isinstance(element, _core.Beam):
            for x in np.linspace(0.0, length, points_per_beam):
                sensors.append(_core.Sensor("deflection", index, float(x)))
                z.append(start + float(x))
        start += length
    return sensors, np.array(z)

