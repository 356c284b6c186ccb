"""The studies runner on a separately started Dask cluster (a scheduler and two workers on
127.0.0.1, started by the test): the same results as the embedded cluster."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import nbformat
import pandas as pd
import pytest

from ctlib.book import studies

distributed = pytest.importorskip("distributed")

NOTEBOOK = textwrap.dedent(
    """\
    # %% tags=["parameters"]
    overrides = {}
    check_reference = True

    # %%
    from ctlib import params, screening
    from ctlib.book import report

    p = params.reference(**overrides)
    r = screening.evaluate(p)
    report.glue_many({"dec_offgrid": r.decares_per_day_offgrid,
                      "energy_wh_per_decare": r.energy_wh_per_decare})
    """
)

# For a test of where a study runs, not of what it computes: a notebook that imports no model
# (one kernel start, not the library's import).
BARE = textwrap.dedent(
    """\
    # %% tags=["parameters"]
    x = 0

    # %%
    from myst_nb import glue

    glue("x", x, display=False)
    """
)


@pytest.fixture(scope="module")
def cluster(make_cluster):
    """A scheduler and two single-thread worker processes, localhost only."""
    with make_cluster(2) as c:
        yield c


def _glue(folder):
    return {
        p.relative_to(folder).as_posix(): studies.glued_values(p)
        for p in sorted(folder.glob("*/*.ipynb"))
    }


def _outputs(path):
    nb = nbformat.read(path, as_version=4)
    return [c.get("outputs", []) for c in nb.cells if c.cell_type == "code"]


def test_a_study_on_an_external_scheduler_equals_the_embedded_run(tmp_path, cluster):
    nb = tmp_path / "tiny.py"
    nb.write_text(NOTEBOOK)
    matrix = tmp_path / "matrix.yaml"
    matrix.write_text(
        f"notebook: {nb}\nstudies:\n"
        "  - name: ref\n    parameters: {}\n"
        "  - name: wide\n    parameters: {overrides: {strip_width_m: 3.0}}\n"
    )
    embedded = tmp_path / "embedded"
    studies.run_studies([matrix], embedded, workers=1)
    remote = tmp_path / "remote"
    cli = subprocess.run(
        [sys.executable, "-m", "ctlib", "studies", str(matrix), "--out", str(remote),
         "--scheduler", cluster.scheduler_address],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert cli.returncode == 0, cli.stderr
    # identical results: the table, every glued value, every cell output
    assert (remote / "headlines.csv").read_bytes() == (embedded / "headlines.csv").read_bytes()
    assert _glue(remote) == _glue(embedded)
    for name in ("ref", "wide"):
        assert _outputs(remote / "matrix" / f"{name}.ipynb") == _outputs(
            embedded / "matrix" / f"{name}.ipynb"
        )
    table = pd.read_csv(remote / "headlines.csv").pivot(index="study", columns="name")
    assert table.loc["wide", ("value", "dec_offgrid")] == pytest.approx(
        2 * table.loc["ref", ("value", "dec_offgrid")], rel=1e-9
    )
    # the manifest says which scheduler ran it, and which worker ran each study
    manifest = json.loads((remote / "run.json").read_text())
    assert manifest["complete"] is True
    assert manifest["engine"]["kind"] == "scheduler"
    assert manifest["engine"]["scheduler"] == cluster.scheduler_address
    assert manifest["engine"]["n_workers"] == 2
    workers = set(cluster.scheduler_info["workers"])
    assert set(manifest["engine"]["workers"]) == workers
    assert {s["worker"] for s in manifest["studies"]} <= workers
    assert all(s["status"] == "complete" for s in manifest["studies"])
    local = json.loads((embedded / "run.json").read_text())
    assert local["engine"]["kind"] == "embedded" and local["engine"]["n_workers"] == 1


def test_the_environment_names_the_scheduler(tmp_path, cluster, monkeypatch):
    nb = tmp_path / "bare.py"
    nb.write_text(BARE)
    matrix = tmp_path / "m.yaml"
    matrix.write_text(f"notebook: {nb}\nstudies:\n  - name: ref\n    parameters: {{}}\n")
    monkeypatch.setenv("CTLIB_DASK_SCHEDULER", cluster.scheduler_address)
    studies.run_studies([matrix], tmp_path / "out")
    manifest = studies.read_manifest(tmp_path / "out")
    assert manifest["engine"]["scheduler"] == cluster.scheduler_address
    assert manifest["engine"]["kind"] == "scheduler"
    assert manifest["complete"] is True
    assert manifest["studies"][0]["worker"] in set(cluster.scheduler_info["workers"])
