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

Every function draws into given axes or new ones and returns them; nothing is shown or saved
(call ``fig.savefig``). matplotlib is imported when a function is called, so importing this
module never fails.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Mapping, Sequence

import numpy as np

from . import _core

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["bode", "modes", "mode_shapes", "pole_convergence", "robustness_locus", "speed_penalty"]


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
