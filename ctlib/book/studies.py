"""Executing chapter notebooks: one-off runs, nbval baselines and papermill study matrices.

Command line (used by the Makefile)::

    python -m ctlib studies execute notebooks/01_reference_design.py --out _build/nb
    python -m ctlib studies baseline notebooks/01_reference_design.py
    python -m ctlib studies studies/reference_design.yaml --out _build/studies [--force]
    python -m ctlib studies studies/*.yaml --workers 2              # embedded cluster, 2 processes
    python -m ctlib studies studies/*.yaml --scheduler tcp://host:8786   # an existing cluster

A study file declares a notebook and a list of named parameter sets::

    notebook: notebooks/01_reference_design.py
    studies:
      - name: reference
        parameters: {}
      - name: wide_strip
        parameters: {overrides: {strip_width_m: 2.0}}

Each study is executed with papermill (parameters injected after the cell tagged
``parameters``); studies that change anything run with ``check_reference = False`` so the
paper's reference-value assertions never run on overridden parameters. All glued scalars of
all executed studies are collected into one tidy CSV (``headlines.csv``: study file, study,
notebook, name, value).

The studies run on Dask (:mod:`ctlib.engine`): by default an embedded ``LocalCluster`` of one
single-thread worker process per core (at most one per study), started and closed by the run;
``--scheduler ADDRESS`` or ``$CTLIB_DASK_SCHEDULER`` sends them to an existing cluster. A worker
receives the notebook itself, executes it in a private folder in a child process that owns the
kernel (``python -m ctlib.book._notebook_task``) and returns the executed notebook; this process writes
it. So the workers need no shared file system, only their own installation of the same ctlib
version (checked before anything runs), and the outputs do not depend on the cluster.

A run loses nothing and leaves nothing that looks complete when it is not:

* every study file is validated before anything runs; study names are safe file names
  (:func:`check_name`: no path separators, no ``..``);
* the run folder gets a manifest ``run.json`` (tool, parameters, ctlib version, git revision,
  the engine: scheduler address, kind and every worker's host and ctlib version; start and
  end time, status and worker per study, the files written); ``complete`` is true only
  when every study ran;
* each executed notebook is written atomically to ``<file>/<study>.ipynb`` when every cell
  ran; a failing study is kept as ``<study>.failed.ipynb``; ``headlines.csv`` (rows in the
  order of the study files, whatever order the studies finished in) is written only after all
  studies completed;
* SIGINT or SIGTERM sets the run's stop event: every worker stops its notebook's kernel; the
  studies that completed are kept, the running ones are marked ``interrupted`` and so is the
  run (exit status 130 / 143); after a SIGKILL the manifest still says ``running`` /
  incomplete, the embedded workers exit with their parent and take the kernels with them;
* a folder that already holds anything is refused unless ``--force``; with ``--force`` only
  the files the previous run listed in its manifest are replaced or removed.

``execute`` (``make nb``) writes atomically too but overwrites its own output in
``_build/nb``, as a build step should.
"""

from __future__ import annotations

import ast
import contextlib
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterable
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from ctlib.cache import check_name, write_atomic
from ctlib.errors import DataFileError

if TYPE_CHECKING:  # pandas only for the results table: every kernel's child imports this
    import pandas as pd

__all__ = [
    "RUN_MANIFEST",
    "RunInterrupted",
    "StudyRunError",
    "baseline",
    "check_name",
    "execute",
    "glued_values",
    "load_study_file",
    "prepare_run_folder",
    "provenance",
    "read_manifest",
    "run_studies",
    "run_study_task",
    "write_atomic",
]

KERNEL = "python3"
#: Manifest of a run folder.
RUN_MANIFEST = "run.json"
GLUE_PREFIX = "application/papermill.record/"


def _read(path: Path) -> Any:
    import jupytext

    if not path.exists():
        raise DataFileError(f"notebook {path} does not exist")
    nb = jupytext.read(path)
    # A bare py:percent file has no kernel metadata; papermill needs a kernel and a language.
    nb.metadata.setdefault(
        "kernelspec", {"name": KERNEL, "display_name": "Python 3 (ctlib)", "language": "python"}
    )
    nb.metadata.setdefault("language_info", {"name": "python"})
    return nb


class StudyRunError(RuntimeError):
    """A study of a run failed or the run was stopped (the run folder's manifest says which)."""


class RunInterrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM received during a run; ``signum`` says which."""

    def __init__(self, signum: int = signal.SIGINT) -> None:
        super().__init__(f"signal {signum}")
        self.signum = int(signum)


def provenance() -> dict[str, Any]:
    """Version of ctlib and git revision of the working tree (``None`` outside a git checkout)."""
    import ctlib

    root = Path(__file__).resolve().parents[1]
    rev: str | None = None
    dirty: bool | None = None
    try:
        rev = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout.strip()
        status = subprocess.run(
            ["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout
        dirty = bool(status.strip())
    except (OSError, subprocess.SubprocessError):
        pass
    return {"ctlib_version": ctlib.__version__, "git_revision": rev, "git_dirty": dirty}


def _now() -> str:
    return datetime.now(UTC).isoformat(timespec="seconds")


def read_manifest(folder: str | Path) -> dict[str, Any] | None:
    """The ``run.json`` of a folder, or ``None`` if there is none (or it is unreadable)."""
    path = Path(folder) / RUN_MANIFEST
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def _partial(final: Path) -> Path:
    return final.with_name(f".{final.stem}.partial{final.suffix}")


def _failed(final: Path) -> Path:
    return final.with_name(f"{final.stem}.failed{final.suffix}")


def _one_line(exc: BaseException) -> str:
    ename = getattr(exc, "ename", None)
    if ename is not None:  # papermill.PapermillExecutionError
        return f"cell {getattr(exc, 'exec_count', '?')}: {ename}: {getattr(exc, 'evalue', '')}"
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[-1] if text else ''}"[:300]


def _stop_kernels() -> list[int]:
    """Terminate the Jupyter kernels this process started (Linux ``/proc``; else no-op)."""
    me, found = os.getpid(), []
    proc = Path("/proc")
    if not proc.is_dir():
        return found
    for entry in proc.iterdir():
        if not entry.name.isdigit():
            continue
        try:
            ppid = int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1])
            cmd = (entry / "cmdline").read_bytes()
        except (OSError, ValueError, IndexError):
            continue
        if ppid == me and b"ipykernel" in cmd:
            found.append(int(entry.name))
    for pid in found:
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGTERM)
    deadline = time.monotonic() + 5.0
    for pid in found:
        while time.monotonic() < deadline:
            with contextlib.suppress(ChildProcessError, OSError):
                if os.waitpid(pid, os.WNOHANG)[0]:
                    break
            if not Path(f"/proc/{pid}").exists():
                break
            time.sleep(0.05)
        else:
            with contextlib.suppress(OSError):
                os.kill(pid, signal.SIGKILL)
    return found


def _execute_nb(
    nb: Any,
    final: Path,
    parameters: dict[str, Any] | None,
    cwd: str | Path,
    on_partial: Any = None,
    stopped: Any = None,
) -> Path:
    """Execute ``nb`` with papermill into a hidden partial file; rename to ``final`` when complete.

    On a failing cell the executed notebook is kept as ``<stem>.failed.ipynb`` (it shows the
    error) and the error re-raised; on an interrupt the partial file is removed.
    """
    import papermill

    final.parent.mkdir(parents=True, exist_ok=True)
    partial = _partial(final)
    if on_partial is not None:
        on_partial(partial)
    try:
        papermill.execute_notebook(
            nb,
            str(partial),
            parameters=parameters or {},
            kernel_name=KERNEL,
            cwd=str(cwd),
            progress_bar=False,
            log_output=False,
            # nbclient drops a cell's late outputs after 4 s by default, silently: fail instead
            iopub_timeout=120,
            raise_on_iopub_timeout=True,
        )
    except KeyboardInterrupt:
        _stop_kernels()
        partial.unlink(missing_ok=True)
        raise
    except Exception:
        signum = stopped() if stopped is not None else None
        if signum:  # the kernel was stopped by a signal: an interrupt, not a failing cell
            partial.unlink(missing_ok=True)
            raise RunInterrupted(signum) from None
        if partial.exists():
            os.replace(partial, _failed(final))
        raise
    _failed(final).unlink(missing_ok=True)
    os.replace(partial, final)
    return final


def _execute_to(
    path: Path,
    final: Path,
    parameters: dict[str, Any] | None,
    on_partial: Any = None,
    stopped: Any = None,
) -> Path:
    """Execute the notebook at ``path`` (kernel in its folder) into ``final`` (``_execute_nb``)."""
    return _execute_nb(_read(path), final, parameters, path.parent, on_partial, stopped)


def execute(
    path: str | Path,
    out_dir: str | Path,
    parameters: dict[str, Any] | None = None,
    name: str | None = None,
) -> Path:
    """Execute one py:percent notebook with papermill and write the executed ``.ipynb``.

    The notebook is written under a hidden partial name and renamed to
    ``<out_dir>/<name>.ipynb`` only when every cell ran (see ``_execute_to``).

    Parameters
    ----------
    path : path
        Notebook (``.py`` py:percent or ``.ipynb``).
    out_dir : path
        Folder of the executed notebook.
    parameters : dict, optional
        Values injected after the ``parameters`` cell.
    name : str, optional
        Output file stem (default: the notebook's stem); a safe name (:func:`check_name`).
    """
    path = Path(path)
    stem = check_name(name or path.stem, "output name")
    return _execute_to(path, Path(out_dir) / f"{stem}.ipynb", parameters)


def baseline(path: str | Path) -> Path:
    """Execute a notebook and store it, with its outputs, as the paired ``.ipynb`` baseline.

    Uses nbclient directly (no papermill timing metadata) and drops execution timestamps, so
    a baseline changes in git only when an output changes.
    """
    from nbclient import NotebookClient

    path = Path(path)
    nb = _read(path)
    NotebookClient(
        nb, timeout=900, kernel_name=KERNEL, resources={"metadata": {"path": str(path.parent)}}
    ).execute()
    for index, cell in enumerate(nb.cells):
        cell.metadata.pop("execution", None)
        cell.id = f"cell-{index:03d}"  # stable ids: the baseline changes only with its outputs
    nb.metadata.setdefault("jupytext", {})["formats"] = "ipynb,py:percent"
    nb.metadata.pop("widgets", None)
    out = path.with_suffix(".ipynb")
    write_atomic(out, _nb_text(nb))
    return out


def _nb_text(nb: Any) -> str:
    """A notebook as ``nbformat.write`` puts it on disk (so baselines stay byte-identical)."""
    import nbformat

    text = nbformat.writes(nb)
    return text if text.endswith("\n") else text + "\n"


def glued_values(executed: str | Path) -> dict[str, Any]:
    """Scalars glued (``myst_nb.glue``) in an executed notebook, parsed from their text form."""
    import nbformat

    nb = nbformat.read(executed, as_version=4)
    values: dict[str, Any] = {}
    for cell in nb.cells:
        for output in cell.get("outputs", []):
            meta = output.get("metadata", {}).get("scrapbook")
            if not meta:
                continue
            text = output.get("data", {}).get(GLUE_PREFIX + "text/plain")
            if text is None:
                continue
            try:
                value = ast.literal_eval(text)
            except (ValueError, SyntaxError):
                value = text.strip("'\"")
            if isinstance(value, int | float | str | bool):
                values[meta["name"]] = value
    return values


def load_study_file(path: str | Path) -> dict[str, Any]:
    """Read and check a study matrix (YAML with ``notebook`` and ``studies``).

    Raises
    ------
    DataFileError
        Missing or unparsable file, missing keys, a study without a unique safe ``name``
        (:func:`check_name`), ``parameters`` that are not a mapping, or a missing notebook.
    """
    path = Path(path)
    if not path.is_file():
        raise DataFileError(f"study file {path} does not exist (or is not a file)")
    try:
        spec = yaml.safe_load(path.read_text(encoding="utf-8-sig"))
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or type(exc).__name__
        raise DataFileError(f"{path}: not valid YAML{where} ({problem})") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise DataFileError(f"{path}: cannot be read ({exc})") from None
    if not isinstance(spec, dict) or "notebook" not in spec or "studies" not in spec:
        raise DataFileError(f"{path}: a study file needs 'notebook' and 'studies' keys")
    if not isinstance(spec["notebook"], str) or not spec["notebook"]:
        raise DataFileError(f"{path}: 'notebook' must be a path, got {spec['notebook']!r}")
    if not isinstance(spec["studies"], list) or not spec["studies"]:
        raise DataFileError(f"{path}: 'studies' must be a non-empty list of studies")
    for i, s in enumerate(spec["studies"]):
        if not isinstance(s, dict):
            raise DataFileError(f"{path}: study {i + 1} must be a mapping, got {s!r:.60}")
    names = [s.get("name") for s in spec["studies"]]
    if any(not isinstance(n, str) or not n for n in names) or len(set(names)) != len(names):
        raise DataFileError(f"{path}: every study needs a unique non-empty 'name', got {names}")
    for s in spec["studies"]:
        try:
            check_name(s["name"])
        except DataFileError as exc:
            raise DataFileError(f"{path}: {exc}") from None
        if not isinstance(s.get("parameters", {}), dict | None):
            raise DataFileError(f"{path}: study {s['name']!r}: 'parameters' must be a mapping")
    check_name(path.stem, "study file name")
    return spec


def _plan(files: Iterable[str | Path]) -> list[dict[str, Any]]:
    """Every study of every file, validated before anything runs."""
    plan, stems = [], set()
    for file in files:
        spec = load_study_file(file)
        stem = Path(file).stem
        if stem in stems:
            raise DataFileError(f"{file}: two study files named {stem!r} would share a folder")
        stems.add(stem)
        notebook = Path(spec["notebook"])
        if not notebook.is_file():
            raise DataFileError(f"{file}: notebook {notebook} does not exist")
        for study in spec["studies"]:
            params = dict(study.get("parameters") or {})
            if params:
                params["check_reference"] = False  # never assert the paper on changed inputs
            plan.append(
                {
                    "study_file": stem,
                    "study_path": str(file),
                    "name": study["name"],
                    "notebook": spec["notebook"],
                    "parameters": params,
                    "output": f"{stem}/{study['name']}.ipynb",
                    "status": "pending",
                }
            )
    return plan


def prepare_run_folder(out_dir: Path, force: bool, tool: str) -> dict[str, Any] | None:
    """Refuse a folder that already holds anything unless ``force``; return its old manifest.

    With ``force`` the files the previous run listed in its manifest (outputs and partial
    files) are removed; nothing else in the folder is touched.
    """
    old = read_manifest(out_dir)
    entries = sorted(p.name for p in out_dir.iterdir()) if out_dir.is_dir() else []
    if out_dir.exists() and not out_dir.is_dir():
        raise DataFileError(f"--out {out_dir} exists and is not a folder")
    if entries and not force:
        if old is not None:
            what = (
                f"holds a {old.get('status', '?')} run of {old.get('tool', '?')} started "
                f"{old.get('started_utc', '?')}"
            )
        else:
            what = f"is not empty ({len(entries)} entries, e.g. {entries[0]!r}) and has no run.json"
        raise DataFileError(
            f"--out {out_dir} {what}; pass --force to replace that run's outputs (files it did "
            "not write are kept), or choose another --out"
        )
    if force and old is not None:
        root = out_dir.resolve()
        for rel in [*old.get("outputs", []), *old.get("partials", [])]:
            target = (out_dir / str(rel)).resolve()
            if target.is_file() and root in target.parents:
                target.unlink()
    return old


class _Manifest:
    """The ``run.json`` of a run folder, rewritten atomically at every change of status."""

    def __init__(self, out_dir: Path, tool: str, parameters: dict[str, Any], items: list) -> None:
        self.path = out_dir / RUN_MANIFEST
        self.data: dict[str, Any] = {
            "tool": tool,
            "status": "running",
            "complete": False,
            "started_utc": _now(),
            "ended_utc": None,
            "pid": os.getpid(),
            "argv": sys.argv,
            **provenance(),
            "parameters": parameters,
            "studies": items,
            "outputs": [],
            "partials": [],
        }
        self.save()

    def save(self) -> None:
        write_atomic(self.path, json.dumps(self.data, indent=2, default=str) + "\n")

    def finish(self, status: str) -> None:
        self.data.update(status=status, complete=status == "complete", ended_utc=_now())
        self.save()


_POLL_S = 0.25


def run_study_task(
    nb_text: str,
    parameters: dict[str, Any],
    cwd: str,
    stop_event: str,
    topic: str,
    index: int,
) -> dict[str, Any]:
    """Execute one notebook on this worker; return its status and the executed notebook.

    Parameters
    ----------
    nb_text : str
        The notebook (nbformat JSON) with its kernel metadata.
    parameters : dict
        Values injected by papermill after the ``parameters`` cell.
    cwd : str
        Working folder of the kernel if it exists on this worker (else a temporary folder).
    stop_event : str
        Name of the run's :class:`distributed.Event`; when set, the run stops.
    topic : str
        Event topic on which the task announces that it started.
    index : int
        Position of the study in the run's plan.

    Returns
    -------
    dict
        ``index``, ``status`` (``complete``, ``failed`` or ``interrupted``), ``notebook`` (the
        executed notebook's text, or the failed one's, or None), ``error`` (one line or None),
        ``worker``, ``host``, ``ctlib_version``, ``started_utc``, ``ended_utc``.
    """
    import socket

    from distributed import Event, get_worker

    import ctlib

    worker = get_worker()
    out: dict[str, Any] = {
        "index": index,
        "status": "interrupted",
        "notebook": None,
        "error": None,
        "worker": worker.address,
        "host": socket.gethostname(),
        "ctlib_version": ctlib.__version__,
        "started_utc": _now(),
        "ended_utc": None,
    }
    event = Event(stop_event)
    if event.is_set():  # the run was stopped before this task started
        out["ended_utc"] = _now()
        return out
    worker.log_event(topic, {"index": index, "worker": worker.address, "utc": out["started_utc"]})
    with tempfile.TemporaryDirectory(prefix="ctlib-study-") as tmp:
        src, final, err = Path(tmp, "in.ipynb"), Path(tmp, "out.ipynb"), Path(tmp, "error.txt")
        src.write_text(nb_text, encoding="utf-8")
        run_cwd = cwd if os.path.isdir(cwd) else tmp
        command = [sys.executable, "-m", "ctlib.book._notebook_task", str(src), str(final)]
        command += [json.dumps(parameters), run_cwd, str(err)]
        proc = subprocess.Popen(command, stdin=subprocess.DEVNULL)
        stopped = False
        while proc.poll() is None:
            try:
                stopped = bool(event.wait(timeout=_POLL_S))
            except Exception:  # the scheduler is gone: nobody will collect the result
                stopped = True
            if stopped:
                proc.terminate()
                try:
                    proc.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()
        code = proc.returncode
        out["ended_utc"] = _now()
        if stopped:
            return out
        if code == 0 and final.exists():
            out.update(status="complete", notebook=final.read_text(encoding="utf-8"))
            return out
        failed = final.with_name("out.failed.ipynb")
        message = err.read_text(encoding="utf-8").strip() if err.exists() else ""
        out.update(
            status="failed",
            notebook=failed.read_text(encoding="utf-8") if failed.exists() else None,
            error=message or f"the notebook process ended with status {code}",
        )
        return out


def run_studies(
    files: Iterable[str | Path],
    out_dir: str | Path,
    *,
    force: bool = False,
    scheduler: str | None = None,
    workers: int | None = None,
) -> pd.DataFrame:
    """Execute every study of every file on Dask; write ``headlines.csv`` and return it as a frame.

    The studies are submitted to a Dask cluster (:func:`ctlib.engine.dask_client`): an
    embedded ``LocalCluster`` of ``workers`` processes (default: one per core, at most one per
    study), or the existing cluster at ``scheduler`` (default ``$CTLIB_DASK_SCHEDULER``). Each
    worker executes its notebook in a private folder and returns it; this process writes it.
    The results (notebooks, ``headlines.csv``, in the order of the study files) do not depend
    on the cluster or on the number of workers.

    The run folder ``out_dir`` gets a manifest ``run.json`` (parameters, ctlib version and
    git revision, the engine that ran it and its workers, start and end time, status and worker
    per study; ``complete`` is true only when every study ran). Each executed notebook
    ``<file>/<study>.ipynb`` and ``headlines.csv`` appear under their final names only when
    complete. A folder that already holds anything is refused unless ``force`` (then only the
    previous run's own files are replaced).

    Parameters
    ----------
    files : iterable of path
        Study matrices (YAML).
    out_dir : path
        The run folder.
    force : bool
        Replace the previous run's files in an occupied ``out_dir``.
    scheduler : str, optional
        Address of an existing Dask scheduler (every worker needs its own installation of
        the same ctlib version, and the files the studies name).
    workers : int, optional
        Worker processes of the embedded cluster (not with ``scheduler``).

    Raises
    ------
    DataFileError
        Bad study file, or an occupied ``out_dir`` without ``force``.
    ParameterError
        Bad ``workers``; an unreachable scheduler; a worker without ctlib.
    StudyRunError
        One or more studies failed (the others still ran; the manifest lists each), or a
        worker runs another ctlib version than this process.
    KeyboardInterrupt
        SIGINT or SIGTERM (:class:`RunInterrupted`): the manifest says ``interrupted``,
        kernels are stopped, no partial output is left under a final name.
    """
    import ctlib
    from ctlib import engine

    out_dir = Path(out_dir)
    files = [Path(f) for f in files]
    engine.check_workers(workers)
    address = engine.resolve_scheduler(scheduler)
    plan = _plan(files)
    texts = {nb: _nb_text(_read(Path(nb))) for nb in dict.fromkeys(i["notebook"] for i in plan)}
    prepare_run_folder(out_dir, force, "ctlib.book.studies")
    if address is None and workers is None:
        workers = min(engine.default_workers(), len(plan))
    received: list[int] = []

    def on_signal(signum: int, frame: Any) -> None:
        if not received:  # the first signal stops the run; the clean-up below is bounded
            received.append(signum)
            raise RunInterrupted(signum)

    previous = {}
    if _main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            previous[sig] = signal.signal(sig, on_signal)
    # The manifest is rewritten at once: a run stopped while the cluster starts must not
    # leave the previous run's manifest claiming files that --force has just removed.
    out_dir.mkdir(parents=True, exist_ok=True)
    manifest = _Manifest(
        out_dir,
        "ctlib.book.studies",
        {"study_files": [str(f) for f in files], "force": force},
        plan,
    )
    try:
        with engine.dask_client(address, workers) as (client, info):
            versions = engine.worker_versions(client)
            manifest.data["engine"] = {**info.as_dict(), "workers": versions}
            manifest.save()
            other = {a: v["ctlib_version"] for a, v in versions.items()}
            other = {a: v for a, v in other.items() if v != ctlib.__version__}
            if other:
                raise StudyRunError(
                    f"worker(s) {sorted(other)} run ctlib {sorted(set(other.values()))}, this "
                    f"process ctlib {ctlib.__version__}: install the same version on every worker"
                )
            return _run_on(client, plan, texts, out_dir, manifest, received, run_study_task)
    except KeyboardInterrupt as exc:
        if manifest.data["status"] == "running":
            manifest.finish("interrupted")
        if received and not isinstance(exc, RunInterrupted):
            raise RunInterrupted(received[0]) from None
        raise
    except Exception as exc:
        if manifest.data["status"] == "running":  # the engine failed before any study ran
            manifest.data["error"] = _one_line(exc)
            manifest.finish("failed")
        raise
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def _run_on(
    client: Any,
    plan: list[dict[str, Any]],
    texts: dict[str, str],
    out_dir: Path,
    manifest: _Manifest,
    received: list[int],
    task: Any,
) -> pd.DataFrame:
    """Submit every study of ``plan``, write each result as it arrives, then ``headlines.csv``."""
    import queue
    import uuid

    import distributed

    token = uuid.uuid4().hex[:12]
    stop = distributed.Event(f"ctlib-stop-{token}", client=client)
    topic = f"ctlib-started-{token}"
    started: queue.SimpleQueue = queue.SimpleQueue()
    client.subscribe_topic(topic, lambda event: started.put(event[1]))
    futures: dict[Any, int] = {}
    for index, item in enumerate(plan):
        notebook = Path(item["notebook"])
        future = client.submit(
            task,
            texts[item["notebook"]],
            item["parameters"],
            str(notebook.parent.resolve()),
            stop.name,
            topic,
            index,
            key=f"ctlib-study-{token}-{index}",
            pure=False,
        )
        futures[future] = index
    rows: dict[int, list[dict[str, Any]]] = {}
    failures: list[str] = []

    def note_started() -> None:
        changed = False
        while True:
            try:
                msg = started.get_nowait()
            except queue.Empty:
                break
            item = plan[int(msg["index"])]
            if item["status"] == "pending":
                item.update(status="running", started_utc=msg["utc"], worker=msg["worker"])
                print(f"[studies] {item['study_file']}/{item['name']} ...", flush=True)
                changed = True
        if changed:
            manifest.save()

    def collect(future: Any) -> None:
        index = futures.pop(future)
        item = plan[index]
        final = out_dir / item["output"]
        try:
            res = future.result()
        except Exception as exc:  # the task itself failed (a worker died, ...)
            res = {"status": "failed", "error": _one_line(exc), "notebook": None}
        item.setdefault("started_utc", res.get("started_utc"))
        for key in ("worker", "host", "ctlib_version"):
            if res.get(key) is not None:
                item[key] = res[key]
        item["ended_utc"] = res.get("ended_utc") or _now()
        if res["status"] == "complete":
            write_atomic(final, res["notebook"])
            item["status"] = "complete"
            manifest.data["outputs"].append(item["output"])
            rows[index] = [
                {
                    "study_file": item["study_file"],
                    "study": item["name"],
                    "notebook": item["notebook"],
                    "name": key,
                    "value": value,
                }
                for key, value in glued_values(final).items()
            ]
        elif res["status"] == "interrupted" and received:
            item["status"] = "interrupted"
        else:
            item.update(status="failed", error=res.get("error") or "interrupted on the worker")
            if res.get("notebook"):
                failed = _failed(final)
                write_atomic(failed, res["notebook"])
                item["failed_notebook"] = str(failed.relative_to(out_dir))
                manifest.data["outputs"].append(item["failed_notebook"])
            failures.append(f"{item['study_file']}/{item['name']}: {item['error']}")
            print(f"[studies] FAILED {failures[-1]}", file=sys.stderr, flush=True)
        manifest.save()

    try:
        while futures:
            try:
                done = distributed.wait(list(futures), timeout=0.5, return_when="FIRST_COMPLETED")
            except TimeoutError:
                done = None
            note_started()
            for future in list(done.done) if done is not None else []:
                collect(future)
    except KeyboardInterrupt:
        # Stop the kernels on the workers, keep what completed, mark the rest.
        with contextlib.suppress(Exception):
            stop.set()
        end = time.monotonic() + 30.0
        while futures and time.monotonic() < end:
            with contextlib.suppress(TimeoutError, KeyboardInterrupt):
                done = distributed.wait(list(futures), timeout=1.0, return_when="FIRST_COMPLETED")
                for future in list(done.done):
                    with contextlib.suppress(Exception):
                        collect(future)
            with contextlib.suppress(Exception):
                note_started()
            if all(plan[i]["status"] == "pending" for i in futures.values()):
                break  # what is left never started
        with contextlib.suppress(Exception):
            client.cancel(list(futures))
        for index in futures.values():
            if plan[index]["status"] == "running":
                plan[index].update(status="interrupted", ended_utc=_now())
        manifest.finish("interrupted")
        raise
    if failures:
        manifest.finish("failed")
        raise StudyRunError(
            f"{len(failures)} of {len(plan)} studies failed (see {manifest.path}); first: "
            f"{failures[0]}"
        )
    ordered = [row for index in range(len(plan)) for row in rows.get(index, [])]
    import pandas as pd

    frame = pd.DataFrame(ordered, columns=["study_file", "study", "notebook", "name", "value"])
    write_atomic(out_dir / "headlines.csv", frame.to_csv(index=False))
    # in the order of the study files, not the order the studies finished in
    manifest.data["outputs"] = [item["output"] for item in plan] + ["headlines.csv"]
    manifest.finish("complete")
    print(f"[studies] {len(frame)} glued values -> {out_dir / 'headlines.csv'}")
    return frame


def _main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()
