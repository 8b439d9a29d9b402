#!/usr/bin/env python3
"""The cost of calling flexarm from Python, against the same work in C++.

Prints one figure per line, ``name: value unit`` (each the median over repeated samples), or
with --json one JSON object ``{"name": {"value": v, "unit": "u"}, ...}`` like flexarm_bench.

  g_vectorised_*        G(s) of the Fig. 4-1 arm at 10 000 points of s = j*omega, one call
                        (the loop runs in C++ with the GIL released)
  g_python_loop_*       the same 10 000 points, one Python call each
  g_low_frequency_*     one cheap G(s) (omega = 0.3), per point in one call and per call
  g_call_overhead       what a Python call adds to one G(s) evaluation (their difference)
  g_*_cpp, *_to_cpp     flexarm_bench's C++ loop over the same 10 000 points, and the ratios
  characteristic_*      one evaluation of D(s) from Python, and flexarm_bench's C++ figure
  search_fig41_10*      the eigenvalue search of flexarm_bench (10 modes), Python and C++
  design_*              one design run (Table 4-1, case 2), from Python, in C++ (flexarm_bench,
                        in process) and by the CLI process
  step_case2_50_poles_* pyflexarm.step_response of the case-2 design (joint angle and rate, tip
                        deflection, root moment; a torque step, 10 000 times over [0, 20] s) from
                        50 poles and the remainder: the expansion and the evaluation, from Python
                        and flexarm_bench's C++ figures (issue 14)
  g_three_joint_*       pyflexarm.frequency_response of a three-joint arm (4 x 3 G) at 10 000
                        frequencies: evaluations per second, Python and C++ (issue 14)
  sweep_*               pyflexarm.sweep: the fixed-gain closed-loop check of the Table 4-2 arm
                        (case 2's designed gains) over --sweep-points payloads (default 10 000,
                        --quick 200) in-process, on a ProcessPoolExecutor and on a Dask
                        LocalCluster (when distributed is installed), each with one worker per
                        core; points per second and the parallel efficiency (rate / (workers x
                        in-process rate))

The C++ figures come from flexarm_bench ($FLEXARM_BENCH, or build/release/apps/flexarm_bench/
flexarm_bench) and flexarm_design ($FLEXARM_DESIGN, or build/release/apps/flexarm_design)
when they exist; without them only the Python figures are printed.

usage: python bindings/python/benchmark.py [--quick] [--json] [--points N] [--sweep-points N]
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Callable

import numpy as np

# this script sits next to the package's sources (bindings/python/pyflexarm, without the built
# _core): drop its directory from the path so that the installed package is imported
_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]

import pyflexarm as fa  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


def median_seconds(work: Callable[[], object], samples: int, min_seconds: float) -> float:
    """Median over `samples` of the time per call, each sample repeating the call for at least
    `min_seconds` (so that short calls are not dominated by the clock)."""
    times = []
    for _ in range(samples):
        repeats = 0
        start = time.perf_counter()
        while True:
            work()
            repeats += 1
            elapsed = time.perf_counter() - start
            if elapsed >= min_seconds:
                break
        times.append(elapsed / repeats)
    return statistics.median(times)


def find_binary(env: str, *relative: str) -> Path | None:
    value = os.environ.get(env)
    candidates = [Path(value)] if value else [ROOT / r for r in relative]
    return next((p for p in candidates if p.is_file()), None)


def current_cli(cli: Path) -> bool:
    """Whether `cli` is a flexarm_design of this version (not a stale or partial build)."""
    try:
        done = subprocess.run([str(cli), "--version"], capture_output=True, text=True, timeout=60, check=False)
    except OSError:
        return False
    return done.stdout.split() == ["flexarm_design", fa.__version__]


def cpp_bench_figures(quick: bool) -> dict[str, dict]:
    bench = find_binary("FLEXARM_BENCH", "build/release/apps/flexarm_bench/flexarm_bench")
    if bench is None:
        return {}
    args = [str(bench), "--json"] + (["--quick"] if quick else [])
    done = subprocess.run(args, capture_output=True, text=True, timeout=1200, check=False)
    return json.loads(done.stdout) if done.returncode == 0 else {}


def sweep_figures(args: argparse.Namespace, add: Callable[[str, float, str], None]) -> None:
    """Points per second of pyflexarm.sweep on the three executors, and the parallel efficiency."""
    spec_file = ROOT / "examples" / "specs" / "case2_robustness.json"
    if not spec_file.exists():
        return
    n = args.sweep_points if args.sweep_points is not None else (200 if args.quick else 10_000)
    workers = os.cpu_count() or 1
    study = fa.Study.from_spec(spec_file, kind="check", gains="design")
    points = fa.Grid({"/chain/3/mass": np.linspace(0.0, 0.5, n)})

    def timed(executor: cf.Executor | None) -> float:
        start = time.perf_counter()
        result = fa.sweep(study, points, executor)
        elapsed = time.perf_counter() - start
        if result.errors:
            raise RuntimeError(f"sweep benchmark: {len(result.errors)} points failed: {result.errors[0].error}")
        return n / elapsed

    serial = timed(None)
    add(f"sweep_check_{n}_in_process", serial, "points/s")
    with cf.ProcessPoolExecutor(max_workers=workers) as pool:
        pool.submit(int).result()  # the workers' start-up is not the sweep's
        rate = timed(pool)
    add(f"sweep_check_{n}_process_pool_{workers}", rate, "points/s")
    add("sweep_process_pool_efficiency", 100.0 * rate / (workers * serial), "%")
    try:
        import distributed
    except ImportError:
        return
    with distributed.LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        client.submit(int).result()
        rate = timed(client.get_executor())
    add(f"sweep_check_{n}_dask_{workers}", rate, "points/s")
    add("sweep_dask_efficiency", 100.0 * rate / (workers * serial), "%")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Python-call overhead of pyflexarm")
    parser.add_argument("--quick", action="store_true", help="fewer, shorter samples (a smoke run)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--points", type=int, default=10_000, help="points of s for G(s) (default 10000)")
    parser.add_argument(
        "--sweep-points", type=int, default=None, help="payloads of the sweep figures (default 10000, --quick 200)"
    )
    args = parser.parse_args(argv)
    samples, min_seconds = (3, 0.02) if args.quick else (7, 0.3)

    figures: list[tuple[str, float, str]] = []

    def add(name: str, value: float, unit: str) -> None:
        figures.append((name, value, unit))

    # ---- G(s) of the Fig. 4-1 arm (joint angle and rate per joint torque), s = j omega
    fig41 = fa.Chain([fa.Beam(0.5, 1, 1), fa.RotaryJoint(1e-6, 0, 0, 0, True), fa.Beam(0.5, 1, 1)], "clamped", "free")
    sensors = [fa.Sensor("joint_angle", 1), fa.Sensor("joint_rate", 1)]
    actuators = [fa.Actuator("joint_torque", 1)]
    n = args.points
    # log-spaced from 0.01 to 1000 rad/s, nudged off the (undamped) eigenvalues
    s = 1j * np.logspace(-2, 3, n) * (1 + 1e-7)
    points = list(s)

    vectorised = median_seconds(lambda: fa.transfer_function(fig41, sensors, actuators, s), samples, min_seconds)

    def python_loop() -> None:
        for sk in points:
            fa.transfer_function(fig41, sensors, actuators, sk)

    loop = median_seconds(python_loop, samples, min_seconds)
    add(f"g_vectorised_{n}_points", 1e3 * vectorised, "ms")
    add("g_vectorised_per_point", 1e6 * vectorised / n, "us")
    add(f"g_python_loop_{n}_calls", 1e3 * loop, "ms")
    add("g_python_loop_per_call", 1e6 * loop / n, "us")
    add("g_python_loop_to_vectorised", loop / vectorised, "x")

    # the overhead itself, where the C++ work is smallest (one low frequency: the fewest beam
    # pieces), so that timing noise in the work does not hide it: n calls against one call on
    # n copies of the same s
    cheap = 1j * 0.3
    same = np.full(n, cheap)
    cheap_vectorised = median_seconds(lambda: fa.transfer_function(fig41, sensors, actuators, same), samples, min_seconds)

    def cheap_loop() -> None:
        for _ in range(n):
            fa.transfer_function(fig41, sensors, actuators, cheap)

    cheap_calls = median_seconds(cheap_loop, samples, min_seconds)
    add("g_low_frequency_per_point", 1e6 * cheap_vectorised / n, "us")
    add("g_low_frequency_per_call", 1e6 * cheap_calls / n, "us")
    add("g_call_overhead", 1e6 * (cheap_calls - cheap_vectorised) / n, "us")

    # ---- one characteristic function evaluation and the eigenvalue search, as flexarm_bench
    ws = np.logspace(np.log10(5.0), np.log10(1500.0), 64)
    sample = [complex(-0.01 * w, w) for w in ws]
    index = [0]

    def characteristic() -> None:
        index[0] = (index[0] + 1) % len(sample)
        fa.characteristic(fig41, sample[index[0]])

    py_characteristic = median_seconds(characteristic, samples, min_seconds)
    add("characteristic_fig41_python", 1e9 * py_characteristic, "ns")
    search = fa.RootSearchOptions(count=20)  # 10 modes with their conjugates
    py_search = median_seconds(lambda: fa.find_eigenvalues(fig41, search), max(3, samples // 2), min_seconds)
    add("search_fig41_10_python", 1e6 * py_search, "us")

    cpp = cpp_bench_figures(args.quick)
    if "characteristic_fig41" in cpp:
        cpp_ns = cpp["characteristic_fig41"]["value"]
        add("characteristic_fig41_cpp", cpp_ns, "ns")
        add("characteristic_fig41_call_overhead", 1e9 * py_characteristic - cpp_ns, "ns")
    if "search_fig41_10" in cpp:
        cpp_us = cpp["search_fig41_10"]["value"]
        add("search_fig41_10_cpp", cpp_us, "us")
        add("search_fig41_10_python_to_cpp", 1e6 * py_search / cpp_us, "x")
    # the C++ loop does the work of the vectorised call (n = 10 000 there)
    if "g_fig41_10000_points" in cpp and n == 10_000:
        cpp_ms = cpp["g_fig41_10000_points"]["value"]
        add("g_cpp_10000_points", cpp_ms, "ms")
        add("g_vectorised_to_cpp", 1e3 * vectorised / cpp_ms, "x")
        add("g_python_loop_to_cpp", 1e3 * loop / cpp_ms, "x")

    # ---- one design run (Table 4-1, case 2: 5 iterations)
    spec_file = ROOT / "examples" / "specs" / "case2_flexible.json"
    if spec_file.exists():
        spec = fa.load_spec(spec_file)
        design_samples = 3 if args.quick else 5
        py_design = median_seconds(
            lambda: fa.design(spec.chain, spec.sensors, spec.actuators, spec.design), design_samples, 0.0
        )
        add("design_case2_python", 1e3 * py_design, "ms")
        cli = find_binary(
            "FLEXARM_DESIGN", "build/release/apps/flexarm_design", "build/release/apps/flexarm_design/flexarm_design"
        )
        if "design_case2" in cpp:
            cpp_ms = cpp["design_case2"]["value"]
            add("design_case2_cpp", cpp_ms, "ms")
            add("design_case2_python_to_cpp", 1e3 * py_design / cpp_ms, "x")
        if cli is not None and current_cli(cli):

            def run_cli() -> None:
                subprocess.run([str(cli), "design", str(spec_file), "--quiet"], capture_output=True, check=False)

            cli_design = median_seconds(run_cli, design_samples, 0.0)
            # the process: start-up, spec parsing, the same loop, the JSON report
            add("design_case2_cli_process", 1e3 * cli_design, "ms")
            add("design_case2_python_to_cli", py_design / cli_design, "x")

    # ---- exact time and frequency responses (issue 14), the work of flexarm_bench's lines
    if spec_file.exists():
        result = fa.design(spec.chain, spec.sensors, spec.actuators, spec.design)
        loop_plant = fa.Plant(
            result.closed_loop,
            [fa.Sensor("joint_angle", 1), fa.Sensor("joint_rate", 1), fa.Sensor("deflection", 2, 0.5),
             fa.Sensor("moment", 0, 0.0)],
            [fa.Actuator("joint_torque", 1)],
        )
        times = np.linspace(0.0, 20.0, 10_000)
        slow = max(3, samples // 2)
        expansion_s = median_seconds(lambda: fa.pole_expansion(loop_plant, count=50), slow, min_seconds)
        expansion = fa.pole_expansion(loop_plant, count=50)
        evaluation_s = median_seconds(lambda: fa.step_response(loop_plant, 0, times, expansion=expansion), slow, min_seconds)
        add("step_case2_50_poles_expansion_python", 1e3 * expansion_s, "ms")
        add("step_case2_50_poles_10000_points_python", 1e3 * evaluation_s, "ms")
        for name, value in (("expansion", expansion_s), ("10000_points", evaluation_s)):
            if f"step_case2_50_poles_{name}" in cpp:
                add(f"step_case2_50_poles_{name}_python_to_cpp", 1e3 * value / cpp[f"step_case2_50_poles_{name}"]["value"], "x")
    link, joint = fa.Beam(0.5, 1, 1), fa.RotaryJoint(0.0, 0.0, 2.0, 1.0, True)
    three = fa.Plant(
        fa.Chain([link, joint, link, joint, link, joint, link], "clamped", "free"),
        [fa.Sensor("joint_angle", 1), fa.Sensor("joint_angle", 3), fa.Sensor("joint_angle", 5), fa.Sensor("deflection", 6, 0.5)],
        [fa.Actuator("joint_torque", 1), fa.Actuator("joint_torque", 3), fa.Actuator("joint_torque", 5)],
    )
    omega = np.logspace(-2, 3, n)
    three_s = median_seconds(lambda: fa.frequency_response(three, omega), max(3, samples // 2), min_seconds)
    add(f"g_three_joint_{n}_frequencies_python", 1e3 * three_s, "ms")
    add("g_three_joint_evaluations_per_second_python", n / three_s, "1/s")
    if "g_three_joint_evaluations_per_second" in cpp:
        add("g_three_joint_evaluations_per_second_cpp", cpp["g_three_joint_evaluations_per_second"]["value"], "1/s")

    sweep_figures(args, add)

    if args.json:
        print(json.dumps({name: {"value": float(f"{v:.6g}"), "unit": u} for name, v, u in figures}, indent=2))
    else:
        for name, value, unit in figures:
            print(f"{name}: {value:.6g} {unit}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
