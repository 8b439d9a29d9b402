#!/usr/bin/env python3
"""Fails when a header of include/flexarm includes one from a later step of the method.

The steps, in order (a header may include headers of its own step or an earlier one):
  base (types, errors, the numeric detail/ helpers) -> elements -> chain -> roots -> plant
  -> modes/response -> modal -> control -> design/sizing -> io -> the umbrella flexarm.hpp.
Usage: check_layering.py [INCLUDE_DIR]; prints every edge that runs upward and exits 1 if any.
"""
from __future__ import annotations

import re
import sys
from pathlib import Path

STEPS = ["base", "elements", "chain", "roots", "plant", "modes", "modal", "control", "design", "io", "umbrella"]
FOLDER_STEP = {
    "elements": "elements",
    "chain": "chain",
    "roots": "roots",
    "plant": "plant",
    "modes": "modes",
    "response": "modes",  # the same step as modes: both solve the block system at one s
    "analysis": "modes",  # eigenvalues and mode shapes of a chain, the analyze command's runner
    "modal": "modal",
    "control": "control",
    "design": "design",
    "sizing": "design",  # sec. 2 stands beside the design loop, over the root search
    "io": "io",
}
# detail/ holds helpers of several steps; each is placed where what it needs lives
DETAIL_STEP = {"block_system.hpp": "chain"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"flexarm/([^"]+)"', re.MULTILINE)


def step_of(relative: str) -> str:
    parts = relative.split("/")
    if len(parts) == 1:
        return "umbrella" if parts[0] == "flexarm.hpp" else "base"
    if parts[0] == "detail":
        return DETAIL_STEP.get(parts[1], "base")
    if parts[0] not in FOLDER_STEP:
        raise SystemExit(f"check_layering: no step for folder {parts[0]!r} (add it to FOLDER_STEP)")
    return FOLDER_STEP[parts[0]]


def upward_edges(root: Path) -> list[str]:
    bad = []
    for header in sorted(root.rglob("*.hpp")):
        relative = header.relative_to(root).as_posix()
        own = STEPS.index(step_of(relative))
        for target in INCLUDE.findall(header.read_text()):
            if not (root / target).exists():
                bad.append(f"{relative} includes flexarm/{target}, which does not exist")
            elif STEPS.index(step_of(target)) > own:
                bad.append(f"{relative} ({STEPS[own]}) includes flexarm/{target} ({step_of(target)}): an upward edge")
    return bad


def main() -> int:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent / "include") / "flexarm"
    bad = upward_edges(root)
    for line in bad:
        print(line)
    headers = len(list(root.rglob("*.hpp")))
    print(f"check_layering: {headers} headers, {len(bad)} upward edges")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
