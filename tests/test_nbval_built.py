"""nbval's compare-only mode (tests/nbval_history.py, ``--nbval-executed``, ``make nbval-built``).

It must fail exactly where executing nbval fails: a changed number in any output, an error in
the build; and refuse a baseline of other code, a chapter the build did not execute and a build
made from another library, data or environment. (One pytest run checks the notebook cases:
each run starts Python and nbval.)
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import jupytext
import nbformat
import pytest
from jupyter_cache import get_cache
from jupyter_cache.base import CacheBundleIn

from ctlib.book.cache import source_key

ROOT = Path(__file__).resolve().parents[1]
RESULT = "<A at 0x7f12345678> 1.25"  # the address is sanitized by tests/nbval_sanitize.cfg


def _chapter(name: str) -> str:
    return f'# %%\ncase = "{name}"\nprint(x)\n\n# %%\nx\n'


def _outputs(nb, text="1.25\n", result=RESULT, error=False):
    first, last = [c for c in nb.cells if c.cell_type == "code"]
    first.execution_count, last.execution_count = 1, 2
    first.outputs = [nbformat.v4.new_output("stream", name="stdout", text=text)]
    if error:
        first.outputs.append(
            nbformat.v4.new_output("error", ename="ValueError", evalue="boom", traceback=["boom"])
        )
    last.outputs = [nbformat.v4.new_output("execute_result", data={"text/plain": result})]
    return nb


#: name -> (what the build's execution printed, the outcome of each cell)
CASES = {
    "same": ({"result": "<A at 0x7fabcdef01> 1.25"}, ["PASSED", "PASSED"]),
    "stream_number": ({"text": "1.26\n"}, ["FAILED", "PASSED"]),
    "result_number": ({"result": "<A at 0x7f12345678> 1.26"}, ["PASSED", "FAILED"]),
    "error": ({"error": True}, ["FAILED", "PASSED"]),
    "stale_baseline": ({}, ["ERROR", "ERROR"]),
    "not_executed": ({}, ["ERROR", "ERROR"]),
}


def _run(tmp_path: Path, names: list[str], key: str | None = None):
    folder = tmp_path / "notebooks"
    folder.mkdir(exist_ok=True)
    cache = get_cache(str(tmp_path / "_build" / ".jupyter_cache"))
    for name in names:
        text = _chapter(name)
        (folder / f"{name}.py").write_text(text)
        baseline = _outputs(jupytext.reads(text, fmt="py:percent"))
        if name == "stale_baseline":
            baseline.cells[0].source += " + 0"
        nbformat.write(baseline, folder / f"{name}.ipynb")
        if name != "not_executed":
            executed = _outputs(jupytext.reads(text, fmt="py:percent"), **CASES[name][0])
            bundle = CacheBundleIn(executed, str(folder / f"{name}.py"))
            cache.cache_notebook_bundle(bundle, check_validity=False, overwrite=True)
    (tmp_path / "_build" / ".execution-key").write_text((key or source_key(ROOT)) + "\n")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "tests"), str(ROOT)])}
    cmd = [sys.executable, "-m", "pytest", "-v", "-p", "nbval_history", "--nbval",
           "--nbval-executed", "_build/.jupyter_cache", "--rootdir", str(tmp_path),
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
    assert "not in the build's execution cache" in stdout
    assert "Cell execution caused an exception (in the book build)" in stdout


def test_a_build_of_other_code_is_refused(tmp_path):
    run = _run(tmp_path, ["same"], key="0" * 64)
    assert run.returncode != 0 and "another library" in run.stderr, run.stdout + run.stderr
