"""Executing chapter notebooks: one-off runs, nbval baselines and papermill study matrices.

Command line (used by the Makefile)::

    python -m ctlib.studies execute notebooks/01_reference_design.py --out _build/nb
    python -m ctlib.studies baseline notebooks/01_reference_design.py
    python -m ctlib.studies studies/reference_design.yaml --out _build/studies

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
"""

from __future__ import annotations

import argparse
import ast
import sys
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from ctlib.errors import DataFileError

__all__ = ["baseline", "execute", "glued_values", "load_study_file", "run_studies"]

KERNEL = "python3"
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


def execute(
    path: str | Path,
    out_dir: str | Path,
    parameters: dict[str, Any] | None = None,
    name: str | None = None,
) -> Path:
    """Execute one py:percent notebook with papermill and write the executed ``.ipynb``.

    Parameters
    ----------
    path : path
        Notebook (``.py`` py:percent or ``.ipynb``).
    out_dir : path
        Folder of the executed notebook.
    parameters : dict, optional
        Values injected after the ``parameters`` cell.
    name : str, optional
        Output file stem (default: the notebook's stem).
    """
    import papermill

    path = Path(path)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    out = out_dir / f"{name or path.stem}.ipynb"
    papermill.execute_notebook(
        _read(path),
        str(out),
        parameters=parameters or {},
        kernel_name=KERNEL,
        cwd=str(path.parent),
        progress_bar=False,
        log_output=False,
    )
    return out


def baseline(path: str | Path) -> Path:
    """Execute a notebook and store it, with its outputs, as the paired ``.ipynb`` baseline.

    Uses nbclient directly (no papermill timing metadata) and drops execution timestamps, so
    a baseline changes in git only when an output changes.
    """
    import nbformat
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
    nbformat.write(nb, out)
    return out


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
    """Read and check a study matrix (YAML with ``notebook`` and ``studies``)."""
    path = Path(path)
    spec = yaml.safe_load(path.read_text())
    if not isinstance(spec, dict) or "notebook" not in spec or "studies" not in spec:
        raise DataFileError(f"{path}: a study file needs 'notebook' and 'studies' keys")
    names = [s.get("name") for s in spec["studies"]]
    if any(not isinstance(n, str) or not n for n in names) or len(set(names)) != len(names):
        raise DataFileError(f"{path}: every study needs a unique non-empty 'name', got {names}")
    for s in spec["studies"]:
        if not isinstance(s.get("parameters", {}), dict):
            raise DataFileError(f"{path}: study {s['name']!r}: 'parameters' must be a mapping")
    return spec


def run_studies(files: Iterable[str | Path], out_dir: str | Path) -> pd.DataFrame:
    """Execute every study of every file; write ``headlines.csv`` and return it as a frame."""
    out_dir = Path(out_dir)
    rows = []
    for file in files:
        spec = load_study_file(file)
        stem = Path(file).stem
        for study in spec["studies"]:
            params = dict(study.get("parameters") or {})
            if params:
                params["check_reference"] = False  # never assert the paper on changed inputs
            print(f"[studies] {stem}/{study['name']} ...", flush=True)
            executed = execute(spec["notebook"], out_dir / stem, params, name=study["name"])
            for key, value in glued_values(executed).items():
                rows.append(
                    {
                        "study_file": stem,
                        "study": study["name"],
                        "notebook": spec["notebook"],
                        "name": key,
                        "value": value,
                    }
                )
    frame = pd.DataFrame(rows, columns=["study_file", "study", "notebook", "name", "value"])
    out_dir.mkdir(parents=True, exist_ok=True)
    frame.to_csv(out_dir / "headlines.csv", index=False)
    print(f"[studies] {len(frame)} glued values -> {out_dir / 'headlines.csv'}")
    return frame


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] in ("execute", "baseline"):
        cmd, rest = argv[0], argv[1:]
        parser = argparse.ArgumentParser(prog=f"python -m ctlib.studies {cmd}")
        parser.add_argument("notebooks", nargs="+")
        parser.add_argument("--out", default="_build/nb")
        args = parser.parse_args(rest)
        for nb in args.notebooks:
            done = baseline(nb) if cmd == "baseline" else execute(nb, args.out)
            print(f"[{cmd}] {nb} -> {done}", flush=True)
        return 0
    parser = argparse.ArgumentParser(prog="python -m ctlib.studies")
    parser.add_argument("files", nargs="+", help="study matrices (YAML)")
    parser.add_argument("--out", default="_build/studies")
    args = parser.parse_args(argv)
    run_studies(args.files, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
