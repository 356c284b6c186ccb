"""pytest plugin for the nbval run: the checkout's ctlib, cells executed with history on, and
a mode that compares the book build's executed notebooks instead of executing them again.

nbval sends cells with ``store_history=False``; IPython then cannot see a cell's trailing
semicolon and prints the repr that Jupyter (and the stored baselines) suppress, e.g.
``<matplotlib.legend.Legend at 0x...>``. Executing with history makes nbval see exactly what
the book and ``make baseline`` see. Loaded by ``make nbval`` with ``-p nbval_history``.

``--nbval-executed DIR`` (``make nbval-built``, part of ``make test``): the notebooks were
just executed by the book build, into its execution cache ``DIR`` (jupyter-cache, the build's
``_build/.jupyter_cache``, from which Sphinx rendered every page). nbval then starts no
kernel: each cell of a stored baseline ``notebooks/NN_x.ipynb`` is compared with the same cell
of the cached execution of ``notebooks/NN_x.py`` by nbval's own comparison
(``compare_outputs``, the same sanitizers, the same ``nbval-*`` cell options), so a changed
number fails exactly as it does when nbval executes. It refuses a chapter the cache does not
hold, a baseline whose code differs from the chapter's, and a build made from another
library, data or environment than the checkout's (the key ``DIR/../.execution-key`` that
``scripts/cache_key.py`` stores with the build).
"""

from __future__ import annotations

import copy
import os
from pathlib import Path

import nbval.kernel
import nbval.plugin
import pytest

ROOT = Path(__file__).resolve().parents[1]


def _execute_cell_input(self, cell_input, allow_stdin=None):
    return self.kc.execute(cell_input, store_history=True, allow_stdin=False, stop_on_error=False)


nbval.kernel.RunningKernel.execute_cell_input = _execute_cell_input


def pytest_addoption(parser):
    """``--nbval-executed DIR``: compare with the build's executed notebooks in ``DIR``."""
    parser.getgroup("nbval").addoption(
        "--nbval-executed",
        default=None,
        metavar="DIR",
        help="compare the baselines with the book build's executions in its jupyter-cache DIR "
        "(_build/.jupyter_cache) instead of executing them",
    )


def pytest_configure(config):
    """Kernels started by nbval import the ctlib of this checkout, or fail loudly.

    nbval's kernels inherit this process's environment: the checkout goes first on their path
    (the caller's path is kept after it) and ``CTLIB_CHECKOUT`` makes ``import ctlib`` refuse
    any other copy, so a shared or foreign environment cannot test the wrong code.
    """
    root = str(ROOT)
    os.environ["CTLIB_CHECKOUT"] = root
    path = os.environ.get("PYTHONPATH", "")
    if path.split(os.pathsep)[0] != root:
        os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (root, path) if p)
    executed = config.getoption("nbval_executed", None)
    if executed is not None:
        _check_build_key(Path(executed))


def _check_build_key(executed: Path) -> None:
    """Fail unless the build in ``executed/..`` was made from this checkout's code and data."""
    from ctlib.book.cache import source_key

    if not executed.is_dir():
        raise pytest.UsageError(f"--nbval-executed {executed}: no such cache (run make book)")
    stamp = executed.parent / ".execution-key"
    stored = stamp.read_text().strip() if stamp.is_file() else ""
    if stored != source_key(ROOT):
        raise pytest.UsageError(
            f"--nbval-executed {executed}: the build was made from another library, data or "
            f"environment than this checkout's ({stamp} differs); run make book first"
        )


def _code_cells(nb) -> list:
    return [c for c in nb.cells if c.cell_type == "code"]


_setup = nbval.plugin.IPyNbFile.setup
_runtest = nbval.plugin.IPyNbCell.runtest


def _file_setup(self):
    cache_dir = self.parent.config.getoption("nbval_executed", None)
    if cache_dir is None:
        return _setup(self)
    import jupytext
    from jupyter_cache import get_cache

    baseline = Path(str(self.fspath))
    source = baseline.with_suffix(".py")
    if not source.is_file():
        pytest.fail(f"{baseline}: no chapter {source.name} beside it")
    chapter = jupytext.reads(source.read_text(encoding="utf-8"), fmt="py:percent")
    stored = _code_cells(self.nb)
    if [c.source.strip() for c in _code_cells(chapter)] != [c.source.strip() for c in stored]:
        pytest.fail(
            f"{baseline.name} holds other code than {source.name}: the baseline is stale "
            f"(make baseline NB={source})"
        )
    cache = get_cache(str(cache_dir))
    try:
        record = cache.match_cache_notebook(chapter)
    except KeyError:
        pytest.fail(f"{source}: not in the build's execution cache {cache_dir} (run make book)")
    self.executed_cells = _code_cells(cache.get_cache_bundle(record.pk).nb)
    self.setup_sanitize_files()


def _cell_runtest(self):
    cells = getattr(self.parent, "executed_cells", None)
    if cells is None:
        return _runtest(self)
    if self.options["skip"]:
        pytest.skip()
    outs = [copy.deepcopy(o) for o in cells[self.cell_num].get("outputs", [])]
    for out in outs:
        if out.output_type == "error" and not self.options["check_exception"]:
            self.raise_cell_error(
                "Cell execution caused an exception (in the book build)",
                "\n" + "\n".join(out.get("traceback", [])),
            )
    self.test_outputs = outs
    outs[:] = nbval.plugin.coalesce_streams(outs)
    unrun = self.cell.execution_count is None
    if unrun and self.cell.outputs:
        self.raise_cell_error("Unrun reference cell has outputs")
    if self.options["check"] and not unrun:
        if not self.compare_outputs(outs, nbval.plugin.coalesce_streams(self.cell.outputs)):
            self.raise_cell_error("Cell outputs differ", "\n".join(self.comparison_traceback))


nbval.plugin.IPyNbFile.setup = _file_setup
nbval.plugin.IPyNbCell.runtest = _cell_runtest
