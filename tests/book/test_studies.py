"""Tests of the notebook/study runner (ctlib.book.studies)."""

from __future__ import annotations

import textwrap

import pandas as pd
import pytest

from ctlib.book import studies
from ctlib.errors import DataFileError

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
    report.glue_many({"dec_offgrid": r.decares_per_day_offgrid, "checked": check_reference,
                      "label": "ok"})
    """
)


@pytest.fixture
def tiny_notebook(tmp_path):
    path = tmp_path / "tiny.py"
    path.write_text(NOTEBOOK)
    return path


def test_study_file_validation(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("studies: []\n")
    with pytest.raises(DataFileError, match="needs 'notebook' and 'studies'"):
        studies.load_study_file(bad)
    dup = tmp_path / "dup.yaml"
    dup.write_text("notebook: x.py\nstudies:\n  - name: a\n  - name: a\n")
    with pytest.raises(DataFileError, match="unique non-empty 'name'"):
        studies.load_study_file(dup)
    typ = tmp_path / "typ.yaml"
    typ.write_text("notebook: x.py\nstudies:\n  - name: a\n    parameters: [1, 2]\n")
    with pytest.raises(DataFileError, match="'parameters' must be a mapping"):
        studies.load_study_file(typ)


def test_missing_notebook_is_a_clear_error(tmp_path):
    with pytest.raises(DataFileError, match="does not exist"):
        studies.execute(tmp_path / "nope.py", tmp_path)


def test_bundled_study_files_are_valid():
    from pathlib import Path

    files = sorted(Path(__file__).resolve().parents[2].glob("studies/*.yaml"))
    assert files
    for f in files:
        spec = studies.load_study_file(f)
        assert (f.parents[1] / spec["notebook"]).exists()


def test_run_studies_collects_glue_and_disables_reference_checks(tiny_notebook, tmp_path):
    matrix = tmp_path / "matrix.yaml"
    matrix.write_text(
        f"notebook: {tiny_notebook}\nstudies:\n"
        "  - name: ref\n    parameters: {}\n"
        "  - name: wide\n    parameters: {overrides: {strip_width_m: 3.0}}\n"
    )
    # the default engine (an embedded cluster, one worker per study up to the cores), in-process
    frame = studies.run_studies([matrix], tmp_path / "out")
    assert (tmp_path / "out" / "headlines.csv").exists()
    # the rows follow the study file, whichever of the two parallel studies finished first
    assert list(frame["study"].drop_duplicates()) == ["ref", "wide"]
    table = frame.pivot(index="study", columns="name", values="value")
    assert float(table.loc["ref", "dec_offgrid"]) == pytest.approx(11.5958, rel=1e-4)
    # doubling the strip width doubles the off-grid area of the screening model
    assert float(table.loc["wide", "dec_offgrid"]) == pytest.approx(2 * 11.5958, rel=1e-4)
    assert table.loc["ref", "checked"] in (True, "True")
    assert table.loc["wide", "checked"] in (False, "False")
    assert table.loc["ref", "label"] == "ok"
    on_disk = pd.read_csv(tmp_path / "out" / "headlines.csv")
    assert list(on_disk.columns) == ["study_file", "study", "notebook", "name", "value"]


# --- runs that lose nothing (issue 14) --------------------------------------------------------

import json  # noqa: E402
import os  # noqa: E402
import signal  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

# A purpose-built notebook that runs, fails or takes long enough to be interrupted. It imports
# no model (ctlib is not needed to run, fail or be stopped): each run costs a kernel start, not
# the import of the library. It glues with myst-nb directly, as ``report.glue_many`` does.
SLEEPY = textwrap.dedent(
    """\
    # %% tags=["parameters"]
    sleep_s = 0.0
    pid_file = ""
    fail = False

    # %%
    import os
    import time
    from pathlib import Path

    from myst_nb import glue

    if pid_file:
        Path(pid_file).write_text(str(os.getpid()))
    if fail:
        raise ValueError("this study fails on purpose")
    time.sleep(sleep_s)
    glue("slept_s", sleep_s, display=False)
    """
)

#: Worker processes of the embedded cluster of the in-process runs below: what they check (the
#: run folder, the manifest, the files kept) does not depend on how many studies run at once,
#: and each worker process costs a start. The default engine is run by
#: ``test_run_studies_collects_glue_and_disables_reference_checks`` and the SIGKILL test.
ONE_WORKER = 1


def _matrix(tmp_path, studies_yaml: str, name="matrix") -> Path:
    nb = tmp_path / "sleepy.py"
    nb.write_text(SLEEPY)
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"notebook: {nb}\nstudies:\n{textwrap.indent(studies_yaml, '  ')}")
    return path


def _alive(pid: int) -> bool:
    """Whether a process exists and is not a zombie."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _wait(predicate, timeout_s: float) -> bool:
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.1)
    return predicate()


def _start_run(tmp_path, out, *extra):
    """Start ``ctlib studies`` on a quick and a stuck study; return when the quick one is done."""
    pid_file = tmp_path / "kernel.pid"
    matrix = _matrix(
        tmp_path,
        "- name: quick\n  parameters: {}\n"
        f"- name: stuck\n  parameters: {{sleep_s: 300, pid_file: '{pid_file}'}}\n",
    )
    proc = subprocess.Popen(
        [sys.executable, "-m", "ctlib", "studies", str(matrix), "--out", str(out), *extra],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert _wait(pid_file.exists, 120), proc.communicate(timeout=5)

    def quick_done() -> bool:
        manifest = studies.read_manifest(out) or {}
        return any(
            s["name"] == "quick" and s["status"] == "complete" for s in manifest.get("studies", [])
        )

    assert _wait(quick_done, 60)  # with two workers they run in parallel: wait for the quick one
    time.sleep(0.5)
    return proc, int(pid_file.read_text())


def _final_notebooks(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.glob("*.ipynb") if not p.name.startswith("."))


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc").is_dir(), reason="needs /proc to find the kernel")
def test_sigkill_midway_leaves_an_incomplete_folder_and_no_kernel(tmp_path, capsys):
    out = tmp_path / "run"
    proc, kernel = _start_run(tmp_path, out)
    assert _alive(kernel)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=10)
    # the kernel notices its parent is gone (ipykernel's parent poller) and exits
    assert _wait(lambda: not _alive(kernel), 15), "orphan kernel still running"
    manifest = json.loads((out / "run.json").read_text())
    assert manifest["complete"] is False and manifest["status"] == "running"
    by_name = {s["name"]: s for s in manifest["studies"]}
    assert by_name["quick"]["status"] == "complete"
    assert by_name["stuck"]["status"] == "running"
    assert manifest["git_revision"] and manifest["ctlib_version"]
    # the finished study is at its final name; the half-run one is not; no headlines
    assert _final_notebooks(out / "matrix") == ["quick.ipynb"]
    assert not (out / "headlines.csv").exists()
    # the worker executes in its own folder: nothing half-written is in the run folder
    assert manifest["partials"] == []
    assert sorted(p.name for p in (out / "matrix").iterdir()) == ["quick.ipynb"]
    assert by_name["stuck"]["worker"].startswith("tcp://127.0.0.1:")
    # a rerun into the folder refuses, in one line, unless --force (the command line in this
    # process: its exit status in a real process is checked by test_bad_study_file_in_a_real_process)
    from ctlib.cli import main

    capsys.readouterr()
    assert main(["studies", str(tmp_path / "matrix.yaml"), "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "pass --force" in err and "holds a running run" in err
    assert "Traceback" not in err
    assert json.loads((out / "run.json").read_text()) == manifest  # the refusal touched nothing


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc").is_dir(), reason="needs /proc to find the kernel")
@pytest.mark.parametrize(("sig", "code"), [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_sigterm_and_sigint_mark_the_run_interrupted_and_stop_the_kernel(tmp_path, sig, code):
    out = tmp_path / "run"
    # one worker: the quick study completes, then the stuck one runs when the signal comes (the
    # SIGKILL test runs the default two workers, the two studies at once)
    proc, kernel = _start_run(tmp_path, out, "--workers", str(ONE_WORKER))
    os.kill(proc.pid, sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == code, err
    assert err.strip().splitlines()[-1].startswith("ctlib studies: interrupted")
    assert "Traceback" not in err
    assert _wait(lambda: not _alive(kernel), 10), "kernel still running"
    manifest = json.loads((out / "run.json").read_text())
    assert manifest["status"] == "interrupted" and manifest["complete"] is False
    assert manifest["ended_utc"]
    assert {s["name"]: s["status"] for s in manifest["studies"]} == {
        "quick": "complete",
        "stuck": "interrupted",
    }
    assert sorted(p.name for p in (out / "matrix").iterdir()) == ["quick.ipynb"]


def test_failed_study_is_kept_under_a_failed_name(tmp_path, one_worker_scheduler):
    matrix = _matrix(
        tmp_path, "- name: ok\n  parameters: {}\n- name: bad\n  parameters: {fail: true}\n"
    )
    out = tmp_path / "run"
    with pytest.raises(studies.StudyRunError, match=r"1 of 2 studies failed.*ValueError: this"):
        studies.run_studies([matrix], out, scheduler=one_worker_scheduler)
    manifest = studies.read_manifest(out)
    assert manifest["status"] == "failed" and not manifest["complete"]
    assert _final_notebooks(out / "matrix") == ["bad.failed.ipynb", "ok.ipynb"]
    assert not (out / "headlines.csv").exists()
    assert not list((out / "matrix").glob(".*"))


def test_rerun_refused_unless_force_and_force_keeps_foreign_files(tmp_path, one_worker_scheduler):
    matrix = _matrix(tmp_path, "- name: a\n  parameters: {}\n- name: b\n  parameters: {}\n")
    out = tmp_path / "run"
    studies.run_studies([matrix], out, scheduler=one_worker_scheduler)
    manifest = studies.read_manifest(out)
    assert manifest["complete"] is True and manifest["status"] == "complete"
    assert manifest["outputs"] == ["matrix/a.ipynb", "matrix/b.ipynb", "headlines.csv"]
    assert manifest["parameters"]["study_files"] == [str(matrix)]
    assert manifest["started_utc"] <= manifest["ended_utc"]
    with pytest.raises(DataFileError, match=r"holds a complete run of ctlib.book.studies.*--force"):
        studies.run_studies([matrix], out)
    (out / "mine.txt").write_text("my notes")
    (out / "matrix" / "mine.ipynb").write_text("{}")
    smaller = _matrix(tmp_path, "- name: a\n  parameters: {}\n")
    studies.run_studies([smaller], out, force=True, scheduler=one_worker_scheduler)
    assert (out / "mine.txt").read_text() == "my notes"
    assert sorted(p.name for p in (out / "matrix").iterdir()) == ["a.ipynb", "mine.ipynb"]


def test_foreign_folder_refused_without_force(tmp_path):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "thesis.tex").write_text("x")
    matrix = _matrix(tmp_path, "- name: a\n  parameters: {}\n")
    with pytest.raises(DataFileError, match=r"is not empty \(1 entries, e.g. 'thesis.tex'\)"):
        studies.run_studies([matrix], out)
    assert sorted(p.name for p in out.iterdir()) == ["thesis.tex"]


@pytest.mark.parametrize("name", ["../../escaped", "a/b", "..", ".hidden", "a\\b", "", "x" * 101])
def test_unsafe_study_names_refused(tmp_path, name):
    matrix = _matrix(tmp_path, f"- name: {json.dumps(name)}\n  parameters: {{}}\n")
    with pytest.raises(DataFileError, match=r"unique non-empty|not a safe file name"):
        studies.run_studies([matrix], tmp_path / "out")
    assert not (tmp_path / "out").exists() and not (tmp_path.parent / "escaped").exists()


BAD_STUDY_FILES = [
    (None, "does not exist"),
    ("notebook: x.py\nstudies: [\n", r"not valid YAML at line 3"),
    ("- 1\n- 2\n", "needs 'notebook' and 'studies'"),
    ("notebook: x.py\nstudies: 5\n", "'studies' must be a non-empty list"),
    ("notebook: x.py\nstudies: [7]\n", "study 1 must be a mapping"),
    ("notebook: 3\nstudies: [{name: a}]\n", "'notebook' must be a path"),
]


@pytest.mark.parametrize(("text", "match"), BAD_STUDY_FILES)
def test_bad_study_files_are_one_line_errors(tmp_path, capsys, text, match):
    from ctlib.cli import main

    path = tmp_path / "s.yaml"
    if text is not None:
        path.write_text(text)
    with pytest.raises(DataFileError, match=match) as info:
        studies.load_study_file(path)
    assert "\n" not in str(info.value)
    # the command line, in this process (the console script's own process is checked below)
    capsys.readouterr()
    code = main(["studies", str(path), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 1 and err.count("\n") == 1 and "Traceback" not in err
    assert err.startswith("ctlib studies: error: ") and str(info.value) in err
    assert not (tmp_path / "o").exists()
    # --debug lets the exception through (the interpreter prints its traceback)
    with pytest.raises(DataFileError, match=match):
        main(["studies", str(path), "--out", str(tmp_path / "o"), "--debug"])


def test_bad_study_file_in_a_real_process(tmp_path):
    """``python -m ctlib studies``: one line and status 1; with --debug, the traceback."""
    path = tmp_path / "s.yaml"
    path.write_text(BAD_STUDY_FILES[1][0])
    cli = subprocess.run(
        [sys.executable, "-m", "ctlib", "studies", str(path), "--out", str(tmp_path / "o")],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert cli.returncode == 1 and cli.stderr.count("\n") == 1 and "Traceback" not in cli.stderr
    assert "not valid YAML at line 3" in cli.stderr
    debug = subprocess.run(
        [sys.executable, "-m", "ctlib", "studies", str(path), "--debug"],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=tmp_path,
    )
    assert debug.returncode == 1 and "Traceback" in debug.stderr
    assert "DataFileError" in debug.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.yaml"]


def test_write_atomic_leaves_no_partial(tmp_path):
    target = tmp_path / "x.csv"
    target.write_text("old")
    studies.write_atomic(target, "new")
    assert target.read_text() == "new"
    assert [p.name for p in tmp_path.iterdir()] == ["x.csv"]


def test_write_atomic_keeps_permissions(tmp_path):
    target = tmp_path / "x.csv"
    target.write_text("old")
    target.chmod(0o640)
    studies.write_atomic(target, "new")
    assert target.stat().st_mode & 0o777 == 0o640
    fresh = studies.write_atomic(tmp_path / "y.csv", "y")
    umask = os.umask(0)
    os.umask(umask)
    assert fresh.stat().st_mode & 0o777 == 0o666 & ~umask
