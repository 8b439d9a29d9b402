"""Shared fixtures of the pyflexarm tests: paths, the shipped specs, cached design runs."""

from __future__ import annotations

import os
import shutil
import subprocess
import threading
import time
from collections.abc import Callable
from pathlib import Path

import pytest

import pyflexarm as fa

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "examples" / "specs"
CASES = ("case1_stiff", "case2_flexible", "case3_floppy")


def spec_path(name: str) -> Path:
    path = SPECS / f"{name}.json"
    if not path.exists():
        pytest.skip(f"{path.relative_to(ROOT)} is not in this checkout")
    return path


def shipped_specs() -> list[Path]:
    return sorted(SPECS.glob("*.json")) if SPECS.is_dir() else []


def flexarm_design_binary() -> tuple[Path | None, str]:
    """The CLI to compare against, and where it was looked for: $FLEXARM_DESIGN, the release
    build (apps/CMakeLists.txt puts the executable at build/release/apps/flexarm_design; the
    brief of issue 4 named build/release/apps/flexarm_design/flexarm_design, so both are tried),
    then flexarm_design on PATH."""
    candidates = []
    env = os.environ.get("FLEXARM_DESIGN")
    if env:
        candidates.append(Path(env))
    candidates += [ROOT / "build/release/apps/flexarm_design", ROOT / "build/release/apps/flexarm_design/flexarm_design"]
    for path in candidates:
        if path.is_file():
            return path, ""
    found = shutil.which("flexarm_design")
    if found:
        return Path(found), ""
    return None, ", ".join(str(c) for c in candidates) + " or PATH"


@pytest.fixture(scope="session")
def cli() -> Path:
    binary, tried = flexarm_design_binary()
    if binary is None:
        pytest.skip(f"flexarm_design not found (tried {tried}): set FLEXARM_DESIGN or build it in build/release")
    # a stale or partial build must not pass for the current one
    try:
        done = subprocess.run([str(binary), "--version"], capture_output=True, text=True, timeout=60)
    except OSError as error:
        pytest.skip(f"{binary} does not run: {error}")
    if done.stdout.split() != ["flexarm_design", fa.__version__]:
        pytest.skip(f"{binary} --version printed {done.stdout.strip()!r}, not 'flexarm_design {fa.__version__}'")
    return binary


def ticks_during(call: Callable[[], object]) -> tuple[int, float]:
    """How often a second Python thread runs while `call` runs in this one, and how long the
    call takes. The counter yields the GIL on every tick (time.sleep(0)), so it runs freely
    (thousands of ticks in 10 ms) when `call` releases the GIL and not at all when it holds it:
    a function that holds the GIL blocks every other thread until it returns."""
    ticks = 0
    running = True

    def count() -> None:
        nonlocal ticks
        while running:
            ticks += 1
            time.sleep(0)

    t = threading.Thread(target=count)
    t.start()
    try:
        time.sleep(0.01)
        before = ticks
        start = time.perf_counter()
        call()
        elapsed = time.perf_counter() - start
        during = ticks - before
    finally:
        running = False
        t.join()
    return during, elapsed


_designs: dict[str, fa.DesignResult] = {}


def designed(name: str) -> tuple[fa.ArmSpec, fa.DesignResult]:
    """The design run of a shipped spec, computed once per test session (each takes seconds)."""
    spec = fa.load_spec(spec_path(name))
    if name not in _designs:
        _designs[name] = fa.design(spec.chain, spec.sensors, spec.actuators, spec.design)
    return spec, _designs[name]


# --- No silent skips -------------------------------------------------------------------------
# With FLEXARM_NO_SKIPS=1 (scripts/test.sh sets it) a skipped test fails the run: every test
# dependency (matplotlib, python-control, scipy, the flexarm_design CLI, the shipped specs) is
# installed or built by the test command, so a skip means something it claims to run did not run.
# FLEXARM_ALLOW_SKIPS="text,text" lets through the skips whose test id or reason contains one of
# the texts (for a machine that is known to lack something; say why where it is set).
_skips: list[tuple[str, str]] = []


def _skip_reason(report: pytest.TestReport | pytest.CollectReport) -> str:
    longrepr = report.longrepr
    if isinstance(longrepr, tuple) and len(longrepr) == 3:
        return str(longrepr[2])
    return str(longrepr)


def pytest_runtest_logreport(report: pytest.TestReport) -> None:
    if report.skipped and not hasattr(report, "wasxfail"):
        _skips.append((report.nodeid, _skip_reason(report)))


def pytest_collectreport(report: pytest.CollectReport) -> None:
    if report.skipped:
        _skips.append((report.nodeid, _skip_reason(report)))


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    if os.environ.get("FLEXARM_NO_SKIPS", "") not in ("1", "true", "yes"):
        return
    allowed = [a.strip() for a in os.environ.get("FLEXARM_ALLOW_SKIPS", "").split(",") if a.strip()]
    unexpected = [(n, r) for n, r in _skips if not any(a in n or a in r for a in allowed)]
    if unexpected:
        reporter = session.config.pluginmanager.get_plugin("terminalreporter")
        lines = [f"FLEXARM_NO_SKIPS: {len(unexpected)} unexpected skip(s) (FLEXARM_ALLOW_SKIPS lets named ones through):"]
        lines += [f"  {n}: {r}" for n, r in unexpected]
        if reporter is not None:
            reporter.write("\n")
            reporter.write_line("\n".join(lines), red=True)
        if session.exitstatus == 0:
            session.exitstatus = 1
