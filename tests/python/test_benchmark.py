"""The benchmark script runs and prints its figures (a smoke run; the numbers are not judged)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from conftest import ROOT


@pytest.mark.slow
def test_benchmark_prints_figures() -> None:
    script = ROOT / "bindings" / "python" / "benchmark.py"
    done = subprocess.run(
        [sys.executable, str(script), "--quick", "--json", "--points", "200"], capture_output=True, text=True, timeout=900
    )
    assert done.returncode == 0, done.stderr
    figures = json.loads(done.stdout)
    for name in ("g_vectorised_200_points", "g_python_loop_200_calls", "g_call_overhead", "search_fig41_10_python"):
        assert name in figures
        assert figures[name]["unit"] in ("ms", "us", "ns")
    assert figures["g_vectorised_per_point"]["value"] > 0
