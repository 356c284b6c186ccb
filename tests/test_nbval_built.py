"""nbval's compare-only mode (tests/nbval_history.py, ``--nbval-executed``, ``make nbval-built``).

It must fail exactly where executing nbval fails: a changed number in any output, an executed
copy of other code, an error in the build, and a build made from another library, data or
environment. (One pytest run checks the notebook cases: each run starts Python and nbval.)
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from ctlib.book.cache import source_key

ROOT = Path(__file__).resolve().parents[1]


def _notebook(source="print(x)", text="1.25\n", result="<A at 0x7f12345678> 1.25"):
    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell(source, execution_count=1)
    cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text=text)]
    last = nbformat.v4.new_code_cell("x", execution_count=2)
    last.outputs = [nbformat.v4.new_output("execute_result", data={"text/plain": result})]
    nb.cells = [nbformat.v4.new_markdown_cell("# t"), cell, last]
    return nb


def _error() -> nbformat.NotebookNode:
    nb = _notebook()
    nb.cells[1].outputs.append(
        nbformat.v4.new_output("error", ename="ValueError", evalue="boom", traceback=["boom"])
    )
    return nb


#: executed copies of the baseline _notebook(): name -> (executed notebook, outcome per cell)
CASES = {
    # the memory address differs: the sanitizer of tests/nbval_sanitize.cfg removes it
    "same": (_notebook(result="<A at 0x7fabcdef01> 1.25"), ["PASSED", "PASSED"]),
    "stream_number": (_notebook(text="1.26\n"), ["FAILED", "PASSED"]),
    "result_number": (_notebook(result="<A at 0x7f12345678> 1.26"), ["PASSED", "FAILED"]),
    "other_code": (_notebook(source="print(x + 0)"), ["ERROR", "ERROR"]),
    "error": (_error(), ["FAILED", "PASSED"]),
}


def _run(tmp_path: Path, names: list[str], key: str | None = None):
    (tmp_path / "notebooks").mkdir(exist_ok=True)
    out = tmp_path / "_build" / "jupyter_execute" / "notebooks"
    out.mkdir(parents=True, exist_ok=True)
    baseline = _notebook()
    for name in names:
        nbformat.write(baseline, tmp_path / "notebooks" / f"{name}.ipynb")
        nbformat.write(CASES[name][0], out / f"{name}.ipynb")
    (tmp_path / "_build" / ".execution-key").write_text((key or source_key(ROOT)) + "\n")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "tests"), str(ROOT)])}
    cmd = [sys.executable, "-m", "pytest", "-v", "-p", "nbval_history", "--nbval",
           "--nbval-executed", "_build/jupyter_execute", "--rootdir", str(tmp_path),
           "-p", "no:cacheprovider", "--nbval-sanitize-with", str(ROOT / "tests" / "nbval_sanitize.cfg"),
           *[f"notebooks/{n}.ipynb" for n in names]]  # fmt: skip
    return subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    run = _run(tmp_path_factory.mktemp("nbval"), list(CASES))
    found: dict[str, list[str]] = {}
    for line in run.stdout.splitlines():
        match = re.match(r"notebooks/(\w+)\W.*?Cell \d+ (PASSED|FAILED|ERROR)", line)
        if match:
            found.setdefault(match[1], []).append(match[2])
    return found, run.stdout


@pytest.mark.parametrize("name", list(CASES))
def test_outcome(outcomes, name):
    found, stdout = outcomes
    assert found.get(name) == CASES[name][1], stdout


def test_messages(outcomes):
    _, stdout = outcomes
    assert "Cell outputs differ" in stdout
    assert "the baseline is stale" in stdout
    assert "Cell execution caused an exception (in the book build)" in stdout


def test_a_build_of_other_code_is_refused(tmp_path):
    run = _run(tmp_path, ["same"], key="0" * 64)
    assert run.returncode != 0 and "another library" in run.stderr, run.stdout + run.stderr
