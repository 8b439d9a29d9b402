#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Plot the speed penalty of Book & Majette (1983) Fig. 2-2 from `flexarm_design sizing --csv`.

usage: scripts/plot_sizing.py SWEEP.csv [-o OUT.png] [--material NAME]

For each material in the CSV (or the one named), one panel: theta/T^2 of the stiffness-limited
arm against arm length L, one curve per payload, with the strength-limited target (the
actuator is sized for it) as a dashed line; a second panel gives the speed ratio. Needs
matplotlib; without it the script says so and exits 0 (plotting is optional).
"""
import argparse
import csv
import sys
from collections import defaultdict


def read_sweep(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no sweep rows")
    needed = {"material", "length", "payload_mass", "theta_over_T2_strength", "theta_over_T2_stiffness", "speed_ratio"}
    missing = needed - set(rows[0].keys())
    if missing:
        raise SystemExit(f"{path}: missing columns {sorted(missing)} (is this flexarm_design sizing --csv output?)")
    families = defaultdict(lambda: defaultdict(list))
    for r in rows:
        if r.get("status", "converged") != "converged" or not r["speed_ratio"]:
            continue
        families[r["material"]][float(r["payload_mass"])].append(
            (float(r["length"]), float(r["theta_over_T2_strength"]), float(r["theta_over_T2_stiffness"]),
             float(r["speed_ratio"])))
    for curves in families.values():
        for pts in curves.values():
            pts.sort()
    return families


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", help="CSV written by flexarm_design sizing --csv")
    ap.add_argument("-o", "--output", help="PNG file (default: the CSV name with .png)")
    ap.add_argument("--material", help="plot only this material")
    args = ap.parse_args(argv)

    families = read_sweep(args.csv)
    if args.material:
        if args.material not in families:
            raise SystemExit(f"{args.csv}: no material {args.material!r} (have {', '.join(sorted(families))})")
        families = {args.material: families[args.material]}
    out = args.output or (args.csv[:-4] if args.csv.endswith(".csv") else args.csv) + ".png"

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_sizing.py: matplotlib is not installed; no plot written (pip install matplotlib)")
        return 0

    n = len(families)
    fig, axes = plt.subplots(2, n, figsize=(5.5 * n, 8), squeeze=False, sharex="col")
    for col, (material, curves) in enumerate(sorted(families.items())):
        top, bottom = axes[0][col], axes[1][col]
        target = None
        for payload in sorted(curves):
            pts = curves[payload]
            L = [p[0] for p in pts]
            target = pts[0][1]
            line, = top.plot(L, [p[2] for p in pts], marker="o", ms=3, label=f"{payload:g} kg")
            bottom.plot(L, [p[3] for p in pts], marker="o", ms=3, color=line.get_color(), label=f"{payload:g} kg")
        if target is not None:
            top.axhline(target, color="k", ls="--", lw=1, label="strength-limited")
        top.set_title(f"Speed penalty, {material} arm (cf. Fig. 2-2)")
        top.set_ylabel(r"$\theta/T^2$ with the same actuator (rad/s$^2$)")
        top.set_ylim(bottom=0)
        top.grid(True, alpha=0.3)
        top.legend(title="payload", fontsize=8)
        bottom.set_xlabel("arm length L (m)")
        bottom.set_ylabel("speed ratio (stiffness / strength limited)")
        bottom.set_ylim(0, 1.05)
        bottom.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"plot_sizing.py: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
