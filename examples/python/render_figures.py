#!/usr/bin/env python3
"""Renders the pictures of Book & Majette (1983) sec. 4.3 to PNG files, for the three cases of
Table 4-1 (stiff, flexible, floppy):

  fig4_2_dominant_pole_convergence.png   Fig. 4-2: the dominant pole over the iterations
  fig4_3_modes_uncontrolled.png          Fig. 4-3: the first three modes without control
  fig4_4_modes_stiff.png                 Fig. 4-4: ... with the stiff design
  fig4_5_modes_flexible.png              Fig. 4-5: ... with the flexible design
  fig4_6_modes_floppy.png                Fig. 4-6: ... with the floppy design
  bode_<case>.png                        exact G(jw) of the closed loop vs its modal model
  step_<case>.png                        exact step response of the closed loop (joint angle, tip
                                         deflection, root moment, torque) with its step summary
  deflection_<case>.png                  the arm's deflected shape at eight instants after the step
  deflection_<case>.gif                  the same as an animation

usage: python examples/python/render_figures.py [--out DIR] [--specs DIR]
Needs pyflexarm (pip install .) and matplotlib (with Pillow for the GIFs).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt

import pyflexarm as fa
from pyflexarm import plot

HERE = Path(__file__).resolve().parent
CASES = {"stiff": "case1_stiff", "flexible": "case2_flexible", "floppy": "case3_floppy"}
FIGURE = {"stiff": "fig4_4", "flexible": "fig4_5", "floppy": "fig4_6"}


def save(fig: plt.Figure, path: Path) -> None:
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {path}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("figures"), help="output directory (default: ./figures)")
    parser.add_argument("--specs", type=Path, default=HERE.parent / "specs", help="directory of the case specs")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    results = {}
    for label, name in CASES.items():
        spec = fa.load_spec(args.specs / f"{name}.json")
        result = fa.design(spec.chain, spec.sensors, spec.actuators, spec.design)
        print(f"{name}: {result.status} after {len(result.iterations) - 1} iterations: {result.message}")
        results[label] = (spec, result)

    fig, ax = plt.subplots(figsize=(7.0, 5.0), layout="constrained")
    plot.pole_convergence({label: r for label, (_, r) in results.items()}, ax=ax)
    save(fig, args.out / "fig4_2_dominant_pole_convergence.png")

    uncontrolled = args.specs / "book_majette_fig4_1.json"
    chain = fa.load_spec(uncontrolled).chain if uncontrolled.exists() else results["stiff"][0].chain
    fig, ax = plt.subplots(figsize=(7.0, 4.5), layout="constrained")
    plot.mode_shapes(chain, 3, ax=ax, title="Fig. 4-3: position modes without control")
    save(fig, args.out / "fig4_3_modes_uncontrolled.png")

    for label, (spec, result) in results.items():
        fig, ax = plt.subplots(figsize=(7.0, 4.5), layout="constrained")
        plot.mode_shapes(result.closed_loop, 3, ax=ax, title=f"position modes, {label} case")
        save(fig, args.out / f"{FIGURE[label]}_modes_{label}.png")

        # the exact closed loop against modal models: of the dominant poles alone (what the
        # loop designs on: accurate near them only) and of the first eight eigenvalues
        loop = result.closed_loop
        dominant = fa.build_modal_model(loop, spec.sensors, spec.actuators, result.iterations[-1].true_poles, spec.design.fit)
        first = fa.find_eigenvalues(loop, count=8).values()
        eight = fa.build_modal_model(loop, spec.sensors, spec.actuators, first, spec.design.fit)
        fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7.0, 6.0), layout="constrained")
        plot.bode(loop, spec.sensors, spec.actuators, [dominant, eight], axes=tuple(axes), title=f"{label} case")
        save(fig, args.out / f"bode_{CASES[label]}.png")

        # the exact closed-loop responses to a 1 rad step of the joint's reference angle
        # (u = kp (r - theta) - kv theta'): certified poles + exact remainder (issue 14)
        axes = plot.step_response(loop, title=f"{label} case")
        save(axes[0].figure, args.out / f"step_{CASES[label]}.png")
        axes = plot.deflection_strip(loop, title=f"{label} case")
        save(axes[0].figure, args.out / f"deflection_{CASES[label]}.png")
        path = plot.deflection_animation(loop, str(args.out / f"deflection_{CASES[label]}.gif"), title=label)
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
