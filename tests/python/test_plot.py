"""pyflexarm.plot and the example script (skipped without matplotlib)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT, designed, spec_path

import pyflexarm as fa

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from pyflexarm import plot  # noqa: E402


def test_modes_are_the_first_upper_half_plane_eigenvalues() -> None:
    spec = fa.load_spec(spec_path("book_majette_fig4_1"))
    shapes = plot.modes(spec.chain, 3)
    values = [m.eigenvalue for m in shapes]
    assert all(v.imag >= 0 for v in values)
    assert np.all(np.diff(np.abs(values)) > 0)
    assert abs(values[0]) == pytest.approx(0.004899, abs=1e-6)  # Fig. 4-3's first mode


def test_figures_draw(tmp_path: Path) -> None:
    spec, result = designed("case2_flexible")
    ax = plot.mode_shapes(result.closed_loop, 3, title="flexible")
    assert len(ax.get_legend().get_texts()) == 3
    assert "rad/s" in ax.get_legend().get_texts()[0].get_text()
    ax.figure.savefig(tmp_path / "modes.png")

    ax = plot.pole_convergence({"flexible": result})
    line = ax.get_lines()[0]
    assert len(line.get_xdata()) == len(result.iterations)
    assert line.get_xdata()[-1] == pytest.approx(-1.36, abs=1e-5)
    ax.figure.savefig(tmp_path / "poles.png")
    plot.pole_convergence(result)  # a single run

    model = fa.build_modal_model(result.closed_loop, spec.sensors, spec.actuators, result.iterations[-1].true_poles)
    mag, phase = plot.bode(result.closed_loop, spec.sensors, spec.actuators, model, title="flexible")
    omega = mag.get_lines()[0].get_xdata()
    exact, modal = (line.get_ydata() for line in mag.get_lines()[:2])
    # the curves are the two models' |G(j omega)| in dB (angle per torque)
    s = 1j * omega
    g = fa.transfer_function(result.closed_loop, spec.sensors, spec.actuators, s)[:, 0, 0]
    np.testing.assert_allclose(exact, 20 * np.log10(np.abs(g)), rtol=1e-12)
    np.testing.assert_allclose(modal, 20 * np.log10(np.abs(model.transfer_function(s)[:, 0, 0])), rtol=1e-12)
    assert omega[0] < abs(result.targets[0]) < omega[-1]
    assert len(phase.get_lines()) == 2
    mag.figure.savefig(tmp_path / "bode.png")
    for name in ("modes.png", "poles.png", "bode.png"):
        assert (tmp_path / name).stat().st_size > 1000
    plt.close("all")


def test_bode_survives_an_undamped_pole_on_the_grid() -> None:
    spec = fa.load_spec(spec_path("book_majette_fig4_1"))
    poles = fa.find_eigenvalues(spec.chain, count=4).values()
    model = fa.build_modal_model(spec.chain, spec.sensors, spec.actuators, poles)
    omega = np.array([0.001, abs(poles[1]), 1.0])  # exactly on the first (undamped) mode
    mag, _ = plot.bode(spec.chain, spec.sensors, spec.actuators, model, omega)
    assert np.isnan(mag.get_lines()[0].get_ydata()[1])
    plt.close("all")


@pytest.mark.slow
def test_example_script_renders_every_figure(tmp_path: Path) -> None:
    script = ROOT / "examples" / "python" / "render_figures.py"
    done = subprocess.run([sys.executable, str(script), "--out", str(tmp_path)], capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr
    expected = [
        "fig4_2_dominant_pole_convergence.png",
        "fig4_3_modes_uncontrolled.png",
        "fig4_4_modes_stiff.png",
        "fig4_5_modes_flexible.png",
        "fig4_6_modes_floppy.png",
        "bode_case1_stiff.png",
        "bode_case2_flexible.png",
        "bode_case3_floppy.png",
    ]
    # issue 14: the exact step response, the deflected shape (strip and GIF) of each case
    for case in ("case1_stiff", "case2_flexible", "case3_floppy"):
        expected += [f"step_{case}.png", f"deflection_{case}.png"]
    for name in expected:
        assert (tmp_path / name).stat().st_size > 1000, name
    for name in expected[-6:]:
        assert_not_blank(tmp_path / name)
    for case in ("case1_stiff", "case2_flexible", "case3_floppy"):
        assert_animated(tmp_path / f"deflection_{case}.gif")


def assert_not_blank(path: Path) -> None:
    """A drawn figure, not an empty canvas: its pixels vary (a white page has variance 0; the
    axes frame alone gives ~1e-3 of the [0, 1] scale, curves and text well above 5e-3)."""
    import matplotlib.image

    pixels = matplotlib.image.imread(str(path))[..., :3]
    assert float(np.var(pixels)) > 5e-3, path.name
    # and a curve is there: coloured pixels (not grey, white or black), which the frames and
    # the text never give; a thin curve over a panel is ~0.5 % of the pixels
    coloured = np.ptp(pixels, axis=-1) > 0.2
    assert coloured.mean() > 0.002, path.name


def assert_animated(path: Path) -> None:
    """A GIF of several distinct frames."""
    from PIL import Image, ImageSequence

    assert path.stat().st_size > 10000, path.name
    with Image.open(path) as image:
        frames = [np.asarray(f.convert("L"), dtype=float) for f in ImageSequence.Iterator(image)]
    assert len(frames) >= 10, path.name
    assert np.var(frames[0]) > 10  # 0..255 scale: a drawn frame
    assert np.abs(frames[-1] - frames[1]).mean() > 0.1  # the arm moves between frames


def test_step_response_and_deflected_shape_draw_the_exact_responses(tmp_path: Path) -> None:
    spec, result = designed("case2_flexible")
    loop = result.closed_loop
    axes = plot.step_response(loop, title="flexible")
    assert len(axes) == 4
    t, angle = axes[0].get_lines()[0].get_data()
    # the drawn angle is pyflexarm.step_response of the same plant and command (same code path;
    # to rounding) and ends at the commanded angle kp / (k + kp) (the lightly damped modes
    # still ring at t = 5.9 s: within 2 %)
    joint = loop.joint(1)
    plant = fa.Plant(loop, [fa.Sensor("joint_angle", 1)], [fa.Actuator("joint_torque", 1)])
    y = fa.step_response(plant, 0, t, command="position_reference")
    np.testing.assert_allclose(angle, y.outputs[0], rtol=1e-10, atol=1e-12)
    assert angle[-1] == pytest.approx(joint.position_gain / (joint.stiffness + joint.position_gain), rel=2e-2)
    # the torque panel is u - kp theta - kv theta': kp at t = 0+ ... 0 at the end (the spring
    # k = 1e-6 holds nothing); checked where it has settled
    _, torque = axes[3].get_lines()[0].get_data()
    assert abs(torque[-1]) < 1e-2 * joint.position_gain
    axes[0].figure.savefig(tmp_path / "step.png", dpi=80)
    axes = plot.deflection_strip(loop, snapshots=5, title="flexible")
    assert len(axes) == 5
    # the last panel's tip (the outer link's end) against the tip deflection sensor's response
    solid = [line for line in axes[-1].get_lines() if line.get_linestyle() == "-" and line.get_linewidth() == 1.8]
    z, w = solid[-1].get_data()  # the outer beam's shape (the dashed lines are the static one)
    tip = fa.Plant(loop, [fa.Sensor("deflection", 2, 0.5)], [fa.Actuator("joint_torque", 1)])
    t_last = float(axes[-1].get_title().split("= ")[1].split(" s")[0])
    assert z[-1] == pytest.approx(1.0)
    assert w[-1] == pytest.approx(fa.step_response(tip, 0, [t_last], command="position_reference").outputs[0, 0], rel=1e-3)
    axes[0].figure.savefig(tmp_path / "strip.png", dpi=80)
    gif = plot.deflection_animation(loop, str(tmp_path / "shape.gif"), frames=12)
    for name in ("step.png", "strip.png"):
        assert_not_blank(tmp_path / name)
    assert_animated(Path(gif))
    plt.close("all")


def test_modes_give_a_rigid_body_motion_once() -> None:
    # the free joint's double root at 0 is one motion: the outer link turning about the hinge
    spec = fa.load_spec(spec_path("case2_free_joint"))
    shapes = plot.modes(spec.chain, 2)
    assert [m.eigenvalue for m in shapes][0] == 0
    assert shapes[1].eigenvalue.imag == pytest.approx(9.869604401089358, rel=1e-13)  # pi^2: the hinged outer link's first
    outer = [s for s in shapes[0].samples if s.element == 2]
    # w = theta (z - 0.5), normalised to tip deflection 1: theta = 2 (rounding of the null vector)
    np.testing.assert_allclose([-s.state[0].real for s in outer], [2 * (s.z - 0.5) for s in outer], atol=1e-13)
