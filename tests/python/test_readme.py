"""The README's code snippets are true: the C++ one is the compiled example of the consumer test
(tests/consumer/readme_example.cpp, built against the installed library and run by ctest), and
the Python one runs here and designs case 2 of Table 4-1."""

from __future__ import annotations

import contextlib
import io
import os
import re

import pytest

from conftest import ROOT

FENCE = re.compile(r"^```(\w+)\n(.*?)^```", re.MULTILINE | re.DOTALL)


def readme_blocks(language: str) -> list[str]:
    return [body for lang, body in FENCE.findall((ROOT / "README.md").read_text()) if lang == language]


def test_the_cpp_snippet_is_the_compiled_example() -> None:
    source = (ROOT / "tests" / "consumer" / "readme_example.cpp").read_text()
    marked = source.split("// README snippet begin\n", 1)[1].split("// README snippet end\n", 1)[0]
    assert marked in readme_blocks("cpp"), "README's C++ snippet differs from tests/consumer/readme_example.cpp"


def test_the_python_snippet_runs_and_designs_case_2() -> None:
    (snippet,) = [b for b in readme_blocks("python") if "import pyflexarm" in b]
    printed = io.StringIO()
    cwd = os.getcwd()
    namespace: dict[str, object] = {}
    try:
        os.chdir(ROOT)  # the snippet loads examples/specs/... relative to the checkout
        with contextlib.redirect_stdout(printed):
            exec(compile(snippet, "README.md", "exec"), namespace)
    finally:
        os.chdir(cwd)
    result = namespace["result"]
    # Table 4-2, case 2: five iterations to -1.36 + 1.36j within the spec's tolerance (1e-6)
    assert str(result.status) == "converged"  # type: ignore[attr-defined]
    assert len(result.iterations) - 1 == 5  # type: ignore[attr-defined]
    assert result.iterations[-1].true_poles[-1] == pytest.approx(-1.36 + 1.36j, abs=1e-6)  # type: ignore[attr-defined]
    assert printed.getvalue().startswith("converged ")
