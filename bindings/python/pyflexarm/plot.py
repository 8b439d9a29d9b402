"""Pictures of Book & Majette (1983) sec. 4.3 from pyflexarm results (needs matplotlib).

- `mode_shapes`: the position modes along the arm, each labelled with its eigenvalue and
  natural frequency (Figs. 4-3 to 4-6: uncontrolled, stiff, flexible, floppy).
- `pole_convergence`: the dominant pole over the design iterations in the complex plane
  (Fig. 4-2).
- `bode`: magnitude and phase of the exact ``G(j omega)`` against the modal model's.
- `speed_penalty`: the sizing sweep of sec. 2 (Fig. 2-2): the speed ratio of the
  stiffness-limited arm against arm length, one curve per material and payload.
- `robustness_locus`: a root-locus style picture of a robustness run: the dominant poles of the
  fixed-gain closed loop as the payload (or another scanned parameter) moves over its range.
- `step_response`: the exact step response of a closed loop (joint angle, tip deflection, root
  bending moment, joint torque) with its step summary marked (rise time, overshoot, settling
  time, peaks), from `pyflexarm.step_response` (certified poles + exact remainder).
- `deflection_strip`: the arm's deflected shape w(z) at a row of instants after the step (the
  exact time responses of deflection sensors along every beam); `deflection_animation` writes
  the same as a GIF.

Every function draws into given axes or new ones and returns them; nothing is shown or saved
(call ``fig.savefig``). matplotlib is imported when a function is called, so importing this
module never fails.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, Mapping, Sequence

import numpy as np

from . import _core

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = [
    "bode",
    "deflection_animation",
    "deflection_strip",
    "mode_shapes",
    "modes",
    "pole_convergence",
    "robustness_locus",
    "speed_penalty",
    "step_response",
]


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError as error:  # pragma: no cover - depends on the environment
        msg = "pyflexarm.plot needs matplotlib (pip install matplotlib)"
        raise ImportError(msg) from error
    return plt


def _axes(ax: Axes | None) -> Axes:
    if ax is not None:
        return ax
    _, ax = _pyplot().subplots(figsize=(7.0, 4.5), layout="constrained")
    return ax


def _pole_text(s: complex) -> str:
    if s.imag == 0:
        return f"{s.real:.4g}"
    return f"{s.real:.4g} ± {abs(s.imag):.4g}j"


def modes(chain: _core.Chain, count: int = 3, points_per_beam: int = 41) -> list[_core.ModeShape]:
    """The first modes of a chain: one mode shape per eigenvalue with Im s >= 0, by |s|.

    A repeated eigenvalue gives its independent shapes once each (`mode_shapes`): the double
    root at 0 of a free joint is one rigid-body motion, one shape.

    Parameters
    ----------
    chain : Chain
        The arm (with its joint gains: a closed-loop chain gives the controlled modes).
    count : int, optional
        Number of modes (default 3, as in Figs. 4-3 to 4-6).
    points_per_beam : int, optional
        Samples along each beam (default 41).

    Returns
    -------
    list of ModeShape
        Normalised so that the largest |w| at the element ends is 1 (ModeShape).
    """
    roots = _core.find_eigenvalues(chain, count=2 * count + 2)
    shapes: list[_core.ModeShape] = []
    previous = None
    for s in roots.values():
        if s.imag < 0 or s == previous:
            continue  # a conjugate, or a repeated root whose shapes are all taken already
        previous = s
        shapes += _core.mode_shapes(chain, s, points_per_beam)
    return shapes[:count]


def mode_shapes(
    chain: _core.Chain,
    count: int = 3,
    *,
    points_per_beam: int = 41,
    ax: Axes | None = None,
    title: str | None = None,
    imaginary: bool = True,
) -> Axes:
    """Position mode shapes w(z) along the arm (Figs. 4-3 to 4-6).

    Parameters
    ----------
    chain : Chain
        The arm; pass ``DesignResult.closed_loop`` for the controlled modes.
    count : int, optional
        Number of modes (default 3).
    points_per_beam : int, optional
        Samples along each beam (default 41).
    ax : matplotlib.axes.Axes, optional
        Where to draw (default: a new figure).
    title : str, optional
        Axes title.
    imaginary : bool, optional
        Also draw Im w dashed: damped modes are complex (the paper notes their "substantial
        imaginary part"). Default True.

    Returns
    -------
    matplotlib.axes.Axes
        The position z (length) on the x axis, the normalised deflection w on the y axis; the
        legend gives each mode's eigenvalue s (1/time) and natural frequency |s| (rad/time).
    """
    ax = _axes(ax)
    for k, shape in enumerate(modes(chain, count, points_per_beam)):
        s = complex(shape.eigenvalue)
        label = f"mode {k + 1}: s = {_pole_text(s)}, |s| = {abs(s):.4g} rad/s"
        # samples come beam by beam: break the line between beams (a joint or lumped element)
        z, w, element = shape.z, shape.w, shape.element
        breaks = np.flatnonzero(np.diff(element)) + 1
        colour = f"C{k}"
        for i, (zs, ws) in enumerate(zip(np.split(z, breaks), np.split(w, breaks))):
            ax.plot(zs, ws.real, color=colour, label=label if i == 0 else None)
            if imaginary and np.max(np.abs(ws.imag)) > 1e-6:
                ax.plot(zs, ws.imag, color=colour, linestyle="--", linewidth=0.8)
    ax.axhline(0.0, color="0.6", linewidth=0.5)
    ax.set_xlabel("position along the arm z")
    ax.set_ylabel("deflection w (normalised; dashed: Im w)" if imaginary else "deflection w (normalised)")
    if title:
        ax.set_title(title)
    ax.legend(fontsize="small")
    return ax


def _dominant(poles: np.ndarray) -> complex:
    return complex(poles[np.argmax(poles.imag)])


def pole_convergence(
    results: _core.DesignResult | Mapping[str, _core.DesignResult],
    *,
    ax: Axes | None = None,
    annotate: bool = True,
) -> Axes:
    """The dominant pole at each design iteration in the complex plane (Fig. 4-2).

    Parameters
    ----------
    results : DesignResult or mapping of str to DesignResult
        One run, or several keyed by a label (e.g. {"stiff": ..., "flexible": ...}).
    ax : matplotlib.axes.Axes, optional
        Where to draw (default: a new figure).
    annotate : bool, optional
        Number the iterates (default True).

    Returns
    -------
    matplotlib.axes.Axes
        Re s and Im s (1/time) of the member with Im s > 0 of the dominant pair; crosses mark
        the targets.
    """
    ax = _axes(ax)
    runs = {"design": results} if isinstance(results, _core.DesignResult) else dict(results)
    for k, (label, result) in enumerate(runs.items()):
        poles = np.array([_dominant(it.true_poles) for it in result.iterations])
        colour = f"C{k}"
        ax.plot(poles.real, poles.imag, "o-", color=colour, markersize=4, label=f"{label} ({len(poles) - 1} iterations)")
        target = _dominant(result.targets)
        ax.plot([target.real], [target.imag], "x", color=colour, markersize=10, markeredgewidth=2)
        if annotate:
            for i, p in enumerate(poles):
                ax.annotate(str(i), (p.real, p.imag), textcoords="offset points", xytext=(4, 4), fontsize="x-small")
    ax.axvline(0.0, color="0.6", linewidth=0.5)
    ax.set_xlabel("Re s (1/s)")
    ax.set_ylabel("Im s (rad/s)")
    ax.set_title("dominant pole over the design iterations (x: target)")
    ax.legend(fontsize="small")
    return ax


def _exact_response(
    chain: _core.Chain, sensors: Sequence[_core.Sensor], actuators: Sequence[_core.Actuator], s: np.ndarray
) -> np.ndarray:
    try:
        return _core.transfer_function(chain, sensors, actuators, s)
    except ValueError:
        # some s hit an undamped pole to rounding: evaluate point by point, NaN there
        out = np.full(s.shape + (len(sensors), len(actuators)), np.nan, dtype=complex)
        for i, sk in enumerate(s):
            try:
                out[i] = _core.transfer_function(chain, sensors, actuators, sk)
            except ValueError:
                pass
        return out


def bode(
    chain: _core.Chain,
    sensors: Sequence[_core.Sensor],
    actuators: Sequence[_core.Actuator],
    model: _core.ModalModel | Sequence[_core.ModalModel],
    omega: np.ndarray | None = None,
    *,
    output: int = 0,
    input: int = 0,  # noqa: A002  (the control-engineering name)
    axes: tuple[Axes, Axes] | None = None,
    title: str | None = None,
) -> tuple[Axes, Axes]:
    """Bode plot of the exact ``G(j omega)`` (sec. 3.3.4) against the modal model's (eq. 5).

    Parameters
    ----------
    chain, sensors, actuators
        The exact model, as for `transfer_function`.
    model : ModalModel or sequence of ModalModel
        E.g. from `build_modal_model` on the same chain; several models (of different orders)
        are drawn together.
    omega : array_like, optional
        Frequencies (rad/time); default: 600 points log-spaced a decade either side of the
        eigenvalue magnitudes of the models.
    output, input : int, optional
        Which sensor and actuator (default 0, 0).
    axes : (Axes, Axes), optional
        Magnitude and phase axes (default: a new figure).
    title : str, optional
        Figure title.

    Returns
    -------
    (matplotlib.axes.Axes, matplotlib.axes.Axes)
        Magnitude (dB of the sensor's unit per actuator unit) and phase (degrees) over omega.
    """
    models = [model] if isinstance(model, _core.ModalModel) else list(model)
    if omega is None:
        magnitudes = np.abs(np.concatenate([m.eigenvalues for m in models]))
        magnitudes = magnitudes[magnitudes > 0]
        low = np.log10(magnitudes.min()) - 1 if magnitudes.size else -2
        high = np.log10(magnitudes.max()) + 1 if magnitudes.size else 2
        omega = np.logspace(low, high, 600)
    omega = np.asarray(omega, dtype=float)
    s = 1j * omega
    curves = [(_exact_response(chain, sensors, actuators, s)[:, output, input], "exact G(jω) (transfer matrices)", "-")]
    for m in models:
        curves.append((m.transfer_function(s)[:, output, input], f"modal model, n = {len(m.eigenvalues)}", "--"))
    if axes is None:
        _, axes = _pyplot().subplots(2, 1, sharex=True, figsize=(7.0, 6.0), layout="constrained")
    mag, phase = axes
    for g, label, style in curves:
        mag.semilogx(omega, 20 * np.log10(np.abs(g)), style, label=label)
        phase.semilogx(omega, np.degrees(np.unwrap(np.angle(g))), style, label=label)
    mag.set_ylabel("magnitude (dB)")
    phase.set_ylabel("phase (deg)")
    phase.set_xlabel("ω (rad/s)")
    mag.legend(fontsize="small")
    names = f"{sensors[output].kind} / {actuators[input].kind}"
    mag.set_title(f"{title}: {names}" if title else names)
    return mag, phase


def speed_penalty(
    sweep: _core.SizingStudy | Sequence[_core.SweepPoint],
    *,
    ax: Axes | None = None,
    title: str | None = None,
) -> Axes:
    """The speed penalty of stiffness over strength sizing against arm length (Fig. 2-2).

    Parameters
    ----------
    sweep : SizingStudy or sequence of SweepPoint
        From `run_sizing_study` (all its materials) or `sizing_sweep`. Points whose sizing did
        not converge are left out.
    ax : matplotlib.axes.Axes, optional
        Where to draw (default: a new figure).
    title : str, optional
        Axes title.

    Returns
    -------
    matplotlib.axes.Axes
        theta/T^2 of the stiffness-limited arm over that of the strength-limited one (the
        actuator sized for the latter; dimensionless) against L (m), one line per
        (material, payload); 1 means stiffness costs nothing.
    """
    points = [p for family in sweep.sweep for p in family] if isinstance(sweep, _core.SizingStudy) else list(sweep)
    curves: dict[tuple[str, float], list[tuple[float, float]]] = {}
    for p in points:
        if p.result.status == _core.Status.converged:
            curves.setdefault((p.material, p.payload_mass), []).append((p.length, p.result.speed_ratio))
    ax = _axes(ax)
    materials = sorted({m for m, _ in curves})
    styles = ["-", "--", ":", "-."]
    for (material, payload), pts in sorted(curves.items()):
        pts.sort()
        lengths, ratios = zip(*pts)
        style = styles[materials.index(material) % len(styles)]
        ax.plot(lengths, ratios, style, marker="o", markersize=3, label=f"{material}, {payload:g} kg")
    ax.axhline(1.0, color="0.6", linewidth=0.5)
    ax.set_xlabel("arm length L (m)")
    ax.set_ylabel("speed ratio (stiffness / strength limited)")
    ax.set_ylim(bottom=0.0)
    ax.set_title(title or "speed penalty of stiffness sizing (Fig. 2-2)")
    ax.legend(fontsize="small")
    return ax


def robustness_locus(
    report: Any,
    scan: str = "payload",
    *,
    ax: Axes | None = None,
    all_poles: bool = True,
) -> Axes:
    """The dominant closed-loop poles over a robustness scan (root-locus style).

    Parameters
    ----------
    report : pyflexarm.RobustnessReport
        A `pyflexarm.robustness` run.
    scan : str, optional
        The scan to draw (default ``"payload"``; or a tolerance's pointer).
    ax : matplotlib.axes.Axes, optional
        Where to draw (default: a new figure).
    all_poles : bool, optional
        Also the other closed-loop roots found, as small grey dots (default True).

    Returns
    -------
    matplotlib.axes.Axes
        Re s and Im s (1/time): one line per target (conjugates included) through its dominant
        pole at each grid point, filled markers where the verdict holds and open ones where it
        does not, crosses at the targets, and a star at each change of the verdict.
    """
    ax = _axes(ax)
    locus = report.locus(scan)
    result = report.result
    dominant = locus["dominant"]
    met = locus["specification_met"]
    first = report.scan(scan)
    if all_poles:
        poles = locus["poles"][np.isfinite(locus["poles"])]
        ax.plot(poles.real, poles.imag, ".", color="0.7", markersize=3, label="other closed-loop roots")
    for k in range(dominant.shape[1]):
        colour = f"C{k % 10}"
        track = dominant[:, k]
        ax.plot(track.real, track.imag, "-", color=colour, linewidth=1)
        ax.plot(track.real[met], track.imag[met], "o", color=colour, markersize=4,
                label="verdict holds" if k == 0 else None)
        ax.plot(track.real[~met], track.imag[~met], "o", color=colour, markersize=4, markerfacecolor="none",
                label="verdict fails" if k == 0 else None)
    targets = np.asarray(result.targets)
    ax.plot(targets.real, targets.imag, "kx", markersize=10, markeredgewidth=2, label="targets")
    names = [p.pointer() for p in first.parameters]
    for change in first.changes:
        check = _core.check_closed_loop(
            _scan_chain(report, first, change.u), list(targets), result.verdict_options, len(first.points[0].check.roots.roots)
        )
        d = np.asarray(check.dominant)
        ax.plot(d.real, d.imag, "*", color="k", markersize=9)
        text = ", ".join(f"{n.rsplit('/', 1)[-1]} = {v:.4g}" for n, v in zip(names, change.values))
        ax.annotate(text, (d.real[0], d.imag[0]), textcoords="offset points", xytext=(6, 6), fontsize="x-small")
    ax.axvline(0.0, color="0.6", linewidth=0.5)
    lo = ", ".join(f"{n} {p.low:.4g}..{p.high:.4g}" for n, p in zip(names, first.parameters))
    ax.set_xlabel("Re s (1/s)")
    ax.set_ylabel("Im s (rad/s)")
    ax.set_title(f"dominant poles over {scan} ({lo})", fontsize="small")
    ax.legend(fontsize="small")
    return ax


def _scan_chain(report: Any, scan: _core.RobustnessScan, u: float) -> _core.Chain:
    chain = report.design.closed_loop
    for p in scan.parameters:
        value = p.high if u == 1.0 else p.low + u * (p.high - p.low)
        chain = _core.with_element_parameter(chain, p.element, p.field, value)
    return chain


# --- time responses (issue 14) ----------------------------------------------------------------


def _actuated_joint(chain: _core.Chain, joint: int | None) -> int:
    if joint is not None:
        chain.joint(joint)  # ValueError naming "joint" unless it is a rotary joint
        return joint
    for index, element in enumerate(chain.elements()):
        if isinstance(element, _core.RotaryJoint) and element.actuated:
            return index
    raise _core.InvalidArgument("joint: the chain has no actuated rotary joint")


def _beams(chain: _core.Chain) -> list[int]:
    return [i for i, e in enumerate(chain.elements()) if isinstance(e, _core.Beam)]


def _input_text(amplitude: float, command: str, duration: float) -> str:
    what = {
        "torque": f"joint torque {amplitude:g}",
        "position_reference": f"joint reference angle r = {amplitude:g} rad (u = kp (r − θ) − kv θ')",
        "reference": f"joint reference angle r = {amplitude:g} rad (u = kp (r − θ) + kv (r' − θ'))",
    }.get(command, command)
    return f"{'quintic move' if duration > 0 else 'step'} of the {what}" + (f" over {duration:g} s" if duration > 0 else "")


def step_response(
    chain: _core.Chain,
    joint: int | None = None,
    *,
    t: np.ndarray | None = None,
    amplitude: float = 1.0,
    command: str = "position_reference",
    duration: float = 0.0,
    poles: int = 40,
    axes: Sequence[Axes] | None = None,
    title: str | None = None,
    summary: bool = True,
) -> list[Axes]:
    """The exact step response of a closed loop: joint angle, tip deflection, root moment, torque.

    The plant is `chain` (with its joint gains kp, kv: e.g. ``DesignResult.closed_loop``) with
    the joint's angle and rate, the deflection at the end of the last beam and the bending
    moment at the start of the first beam as sensors, and the joint torque as the input. The
    response is `pyflexarm.step_response` (certified poles + exact remainder); the torque is the
    motor's, ``u(t) - kp theta - kv theta'`` (u the command's added torque; the impulse ``kv r``
    at t = 0 of ``command="reference"`` is not drawn).

    Parameters
    ----------
    chain : Chain
        The closed loop (joint gains in the chain).
    joint : int, optional
        Element index of the joint (default: the first actuated rotary joint).
    t : array_like, optional
        Times (time; default: 8 time constants of the dominant mode, 1001 points).
    amplitude : float, optional
        Size of the step (rad for a reference, torque otherwise; default 1).
    command : str, optional
        "position_reference" (default): a step of the joint's reference angle r in
        ``u = kp (r - theta) - kv theta'`` (a commanded move, derivative on the measurement);
        "reference": ``u = kp (r - theta) + kv (r' - theta')`` (a step then holds the impulse
        ``kv r`` at t = 0, whose collocated response converges slowly in N); "torque": a torque
        step at the joint (see `pyflexarm.step_response`).
    duration : float, optional
        0 (default): a step; > 0: the smooth quintic move over [0, duration] (time).
    poles : int, optional
        N, the poles used (default 40).
    axes : sequence of 4 Axes, optional
        Where to draw (default: a new 2 x 2 figure).
    title : str, optional
        Figure title (the input is named after it).
    summary : bool, optional
        Mark the step summary (default True): on the angle the final value (exact, G(0)) with its
        2 % band, the 10-90 % rise time, the overshoot and the settling time; on the others the
        peak |value|.

    Returns
    -------
    list of matplotlib.axes.Axes
        Angle (rad), tip deflection (length), root moment (force x length), torque, over time.
    """
    from . import response as r

    joint = _actuated_joint(chain, joint)
    beams = _beams(chain)
    if not beams:
        raise _core.InvalidArgument("chain: has no beam (no tip deflection or root moment to draw)")
    last = chain.element(beams[-1])
    assert isinstance(last, _core.Beam)
    sensors = [
        _core.Sensor("joint_angle", joint, name="angle"),
        _core.Sensor("joint_rate", joint, name="rate"),
        _core.Sensor("deflection", beams[-1], float(last.length), name="tip"),
        _core.Sensor("moment", beams[0], 0.0, name="root moment"),
    ]
    plant = _core.Plant(chain, sensors, [_core.Actuator("joint_torque", joint)])
    expansion = _core.pole_expansion(plant, count=poles)
    signal = r.command_input(plant, 0, amplitude, command, duration)
    y = r.step_response(plant, 0, t, amplitude=amplitude, command=command, duration=duration, expansion=expansion)
    times = y.times
    gains = chain.joint(joint)
    u = signal.value(times)
    torque = u - gains.position_gain * y.outputs[0] - gains.velocity_gain * y.outputs[1]
    g0 = expansion.static_gain().real[:, 0]
    u_final = float(signal.value(np.array([times[-1] + 1.0 + (duration or 0.0)]))[0])
    finals = [g0[0] * u_final, g0[2] * u_final, g0[3] * u_final,
              u_final - gains.position_gain * g0[0] * u_final]
    if axes is None:
        fig, grid = _pyplot().subplots(2, 2, sharex=True, figsize=(10.0, 6.5), layout="constrained")
        axes = list(grid.ravel())
        fig.suptitle((f"{title}: " if title else "") + _input_text(amplitude, command, duration), fontsize="medium")
    axes = list(axes)
    curves = [
        (y.outputs[0], "θ", "joint angle θ (rad)", y.error_estimate[0]),
        (y.outputs[2], "w", f"tip deflection w (element {beams[-1]} end)", y.error_estimate[2]),
        (y.outputs[3], "M", f"root bending moment M (element {beams[0]} start)", y.error_estimate[3]),
        (torque, "τ", "motor torque τ = u − kp θ − kv θ'", gains.position_gain * y.error_estimate[0]
         + gains.velocity_gain * y.error_estimate[1]),
    ]
    for k, (ax, (values, short, label, err), final) in enumerate(zip(axes, curves, finals)):
        # the torque's estimate takes the rate's, which counts the rate's feedthrough 1 / kv at
        # t = 0+ (G_rate(inf) != 0) as ringing: pessimistic
        note = ", pessimistic" if k == 3 else ""
        ax.plot(times, values, color=f"C{k}", label=f"exact ({y.poles_used} poles + remainder; est. error {err:.1e}{note})")
        ax.set_ylabel(label, fontsize="small")
        ax.axhline(0.0, color="0.7", linewidth=0.5)
        if summary:
            kk = int(np.argmax(np.abs(values)))
            ax.plot([times[kk]], [values[kk]], "v", color="k", markersize=6,
                    label=f"peak |{short}| = {abs(values[kk]):.4g} at t = {times[kk]:.3g}")
            if k == 0 and final != 0:
                s = r.step_summary(times, values, final)
                ax.axhline(final, color="0.3", linestyle="--", linewidth=0.8, label=f"final G(0): {final:.6g}")
                ax.axhspan(final * 0.98, final * 1.02, color="0.85", zorder=0, label="±2 % band")
                t10 = times[np.argmax(values / final >= 0.1)]
                t90 = times[np.argmax(values / final >= 0.9)]
                ax.axvspan(t10, t90, color="C2", alpha=0.15, label=f"rise 10–90 %: {s.rise_time:.3g} s")
                if math.isfinite(s.settling_time):
                    ax.axvline(s.settling_time, color="C3", linestyle=":", label=f"settling (2 %): {s.settling_time:.3g} s")
                ax.set_title(f"overshoot {100 * s.overshoot:.2f} %", fontsize="small")
        ax.legend(fontsize="x-small", loc="best")
    for ax in axes[-2:]:
        ax.set_xlabel("time t (s)")
    return axes


def _shapes(
    chain: _core.Chain,
    joint: int | None,
    times: np.ndarray | None,
    amplitude: float,
    command: str,
    duration: float,
    points_per_beam: int,
    poles: int,
    snapshots: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(times, z, element of each z, w[z, t], static w[z]) of deflection sensors along the arm."""
    from . import response as r

    joint = _actuated_joint(chain, joint)
    sensors, z = r.sensors_along(chain, points_per_beam)
    plant = _core.Plant(chain, sensors, [_core.Actuator("joint_torque", joint)])
    expansion = _core.pole_expansion(plant, count=poles)
    if times is None:
        # 0.6 of the horizon, at most 1.25 periods of the dominant mode (where the arm moves)
        horizon = 0.6 * r.default_times(expansion)[-1]
        values = expansion.poles()
        first = values[values != 0][np.argmin(np.abs(values[values != 0]))] if np.any(values != 0) else 0j
        if first.imag != 0:
            horizon = min(horizon, 1.25 * 2 * math.pi / abs(first.imag))
        times = np.linspace(0.0, horizon, snapshots)
    y = r.step_response(plant, 0, times, amplitude=amplitude, command=command, duration=duration, expansion=expansion)
    signal = r.command_input(plant, 0, amplitude, command, duration)
    u_final = float(signal.value(np.array([float(np.max(times)) + 1.0 + duration]))[0])
    static = expansion.static_gain().real[:, 0] * u_final
    element = np.array([s.element for s in sensors])
    return np.asarray(times, dtype=float), z, element, y.outputs, static


def deflection_strip(
    chain: _core.Chain,
    joint: int | None = None,
    *,
    times: np.ndarray | None = None,
    snapshots: int = 8,
    amplitude: float = 1.0,
    command: str = "position_reference",
    duration: float = 0.0,
    points_per_beam: int = 11,
    poles: int = 40,
    title: str | None = None,
) -> list[Axes]:
    """The arm's deflected shape w(z) at a row of instants after a step (a strip of panels).

    Each panel is the deflection at `points_per_beam` points of every beam (deflection sensors,
    their exact time responses: `pyflexarm.step_response`), with the final static shape dashed.

    Parameters
    ----------
    chain : Chain
        The closed loop (joint gains in the chain), e.g. ``DesignResult.closed_loop``.
    joint : int, optional
        The actuated joint (default: the first).
    times : array_like, optional
        The instants (time; default `snapshots` instants over 0.6 of `default_times`' horizon
        or 1.25 periods of the dominant mode, whichever is shorter).
    snapshots : int, optional
        Panels when `times` is not given (default 8).
    amplitude, command, duration, poles
        The input, as for `step_response`.
    points_per_beam : int, optional
        Sensors per beam (default 11).
    title : str, optional
        Figure title.

    Returns
    -------
    list of matplotlib.axes.Axes
        One per instant: z (length) against w (length), the same limits in all.
    """
    t, z, element, w, static = _shapes(chain, joint, times, amplitude, command, duration, points_per_beam, poles, snapshots)
    fig, grid = _pyplot().subplots(1, len(t), sharey=True, figsize=(1.6 * len(t) + 1.0, 3.0), layout="constrained")
    axes = list(np.atleast_1d(grid))
    breaks = np.flatnonzero(np.diff(element)) + 1
    for k, ax in enumerate(axes):
        for zs, ws, st in zip(np.split(z, breaks), np.split(w[:, k], breaks), np.split(static, breaks)):
            ax.plot(zs, ws, color="C0", linewidth=1.8)
            ax.plot(zs, st, color="0.5", linestyle="--", linewidth=0.8)
        ax.axhline(0.0, color="0.8", linewidth=0.5)
        ax.set_title(f"t = {t[k]:.3g} s", fontsize="small")
        ax.set_xlabel("z", fontsize="small")
        ax.tick_params(labelsize="x-small")
    axes[0].set_ylabel("deflection w (dashed: final)", fontsize="small")
    fig.suptitle((f"{title}: " if title else "") + "deflected shape after a " + _input_text(amplitude, command, duration),
                 fontsize="medium")
    return axes


def deflection_animation(
    chain: _core.Chain,
    path: str,
    joint: int | None = None,
    *,
    frames: int = 60,
    horizon: float | None = None,
    amplitude: float = 1.0,
    command: str = "position_reference",
    duration: float = 0.0,
    points_per_beam: int = 11,
    poles: int = 40,
    fps: int = 15,
    title: str | None = None,
) -> str:
    """The deflected shape w(z, t) after a step as an animated GIF (matplotlib + Pillow).

    Parameters
    ----------
    chain : Chain
        The closed loop (joint gains in the chain).
    path : str
        The GIF file to write.
    joint : int, optional
        The actuated joint (default: the first).
    frames : int, optional
        Frames, evenly spaced in time over [0, horizon] (default 60).
    horizon : float, optional
        Last instant (time; default as for `deflection_strip`).
    amplitude, command, duration, points_per_beam, poles
        As for `deflection_strip`.
    fps : int, optional
        Frames per second of the GIF (default 15).
    title : str, optional
        Title.

    Returns
    -------
    str
        The path written.
    """
    from matplotlib.animation import FuncAnimation, PillowWriter

    times = None if horizon is None else np.linspace(0.0, horizon, frames)
    t, z, element, w, static = _shapes(chain, joint, times, amplitude, command, duration, points_per_beam, poles, frames)
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(5.0, 3.2), layout="constrained")
    breaks = np.flatnonzero(np.diff(element)) + 1
    pieces = list(zip(np.split(z, breaks), np.split(np.arange(z.size), breaks)))
    lines = [ax.plot(zs, w[idx, 0], color="C0", linewidth=2)[0] for zs, idx in pieces]
    for zs, idx in pieces:
        ax.plot(zs, static[idx], color="0.5", linestyle="--", linewidth=0.8)
    low, high = float(min(w.min(), static.min())), float(max(w.max(), static.max()))
    pad = 0.05 * (high - low or 1.0)
    ax.set_ylim(low - pad, high + pad)
    ax.set_xlabel("z")
    ax.set_ylabel("deflection w (dashed: final)")
    label = ax.set_title("")

    def draw(k: int) -> list[Any]:
        for line, (_, idx) in zip(lines, pieces):
            line.set_ydata(w[idx, k])
        label.set_text((f"{title}: " if title else "") + f"t = {t[k]:.3g} s")
        return [*lines, label]

    FuncAnimation(fig, draw, frames=len(t), blit=False).save(path, writer=PillowWriter(fps=fps))
    plt.close(fig)
    return path
