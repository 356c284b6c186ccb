"""The site atlas: one executed site-report page per site, for the book.

``studies/site_atlas.yaml`` lists the sites (a ``data/sites.csv`` row or a typical-year
file each); ``studies/site_report.py`` is the page template. ``build_atlas`` runs the
study matrix with papermill (through ``ctlib.book.studies``) and writes each executed notebook,
titled with its site's name and labelled ``atlas-<site>``, into the book's atlas folder
(git-ignored, rebuilt by ``make atlas`` before every ``make book``). The book renders these
notebooks without executing them again.

Command line::

    python -m ctlib atlas studies/site_atlas.yaml --out book/atlas/generated [--workers N]
    python -m ctlib atlas studies/site_atlas.yaml --scheduler tcp://host:8786
"""

from __future__ import annotations

import json
import os
import re
import shutil
import tempfile
from datetime import UTC, datetime
from pathlib import Path

from ctlib.book.studies import RUN_MANIFEST, _nb_text, provenance, read_manifest, write_atomic
from ctlib.errors import DataFileError

__all__ = ["ATLAS_STUDY", "build_atlas", "title_page"]

ATLAS_STUDY = "studies/site_atlas.yaml"
#: ``tool`` of the atlas's manifest in its output folder.
TOOL = "ctlib.book.atlas"
#: Tool ids this atlas recognises as its own in a run.json: its id, and the ids it had before
#: ctlib 0.1.0 moved the atlas and the study runner into ctlib.book (so earlier runs stay ours).
ATLAS_TOOL_IDS = (TOOL, "ctlib.energy.atlas")
STUDIES_TOOL_IDS = ("ctlib.book.studies", "ctlib.studies")
_TITLE = re.compile(r"^# Site report[ \t]*$", re.MULTILINE)


def _label(site: str) -> str:
    return "atlas-" + re.sub(r"[^a-z0-9]+", "-", site.lower()).strip("-")


def title_page(executed: str | Path, out: str | Path) -> Path:
    """Copy an executed site report to ``out`` under the site's name, parameter cells hidden.

    The title becomes the site's name.
    The site id and name are read from the notebook's glued ``site_id`` and ``site_name``.
    """
    import nbformat

    from ctlib.book.studies import glued_values

    values = glued_values(executed)
    if "site_id" not in values or "site_name" not in values:
        raise DataFileError(f"{executed}: not a site report (no glued site_id / site_name)")
    nb = nbformat.read(executed, as_version=4)
    first = next((c for c in nb.cells if c.cell_type == "markdown"), None)
    if first is None or not _TITLE.search(first.source):
        raise DataFileError(f"{executed}: first markdown cell has no '# Site report' title")
    first.source = _TITLE.sub(
        f"({_label(str(values['site_id']))})=\n# {values['site_name']}", first.source, count=1
    )
    for cell in nb.cells:  # the page shows results, not the papermill parameters
        tags = cell.metadata.get("tags", [])
        if {"parameters", "injected-parameters"} & set(tags) and "remove-cell" not in tags:
            cell.metadata["tags"] = [*tags, "remove-cell"]
    out = Path(out)
    write_atomic(out, _nb_text(nb))
    return out


def _owned(
    folder: Path, tools: tuple[str, ...], legacy: set[str] | frozenset[str] = frozenset()
) -> bool:
    """Whether the atlas may write into ``folder``.

    True when it is absent, empty, holds a manifest written by one of ``tools``, or holds nothing but
    the ``legacy`` entries (what a run of an older ctlib, before manifests, left).
    """
    if not folder.exists():
        return True
    if not folder.is_dir():
        raise DataFileError(f"{folder} exists and is not a folder")
    manifest = read_manifest(folder)
    if manifest is not None:
        return manifest.get("tool") in tools
    return {p.name for p in folder.iterdir()} <= set(legacy)


def _is_atlas_page(path: Path) -> bool:
    """Whether ``path`` is a page :func:`title_page` wrote (papermill-executed, atlas label)."""
    try:
        nb = json.loads(path.read_text())
        first = next(c for c in nb["cells"] if c.get("cell_type") == "markdown")
        source = "".join(first["source"]) if isinstance(first["source"], list) else first["source"]
        return "papermill" in nb.get("metadata", {}) and source.startswith("(atlas-")
    except (OSError, ValueError, KeyError, TypeError, StopIteration, AttributeError):
        return False


def build_atlas(
    study_file: str | Path = ATLAS_STUDY,
    out_dir: str | Path = "book/atlas/generated",
    work_dir: str | Path = "_build/atlas",
    *,
    force: bool = False,
    scheduler: str | None = None,
    workers: int | None = None,
) -> list[Path]:
    """Execute the atlas study matrix and write one titled page per site into ``out_dir``.

    The site reports run on Dask like any study (:func:`ctlib.book.studies.run_studies`): an
    embedded cluster of ``workers`` processes, or the existing cluster at ``scheduler``
    (default ``$CTLIB_DASK_SCHEDULER``); the pages do not depend on which.

    Nothing in ``out_dir`` changes until every page has executed and been titled: the pages
    are built in a staging folder beside it and then renamed into place. ``out_dir`` holds a
    manifest (``run.json``, tool ``ctlib.book.atlas``) listing the pages the atlas wrote; a
    rerun replaces those and deletes those of sites no longer in the matrix, and never
    touches any other file. So rerunning into the atlas's own output (``make atlas``) needs
    no ``force``; ``force`` is needed only where a new page would overwrite a file the atlas
    did not write, or the work folder holds something other than an atlas run.

    Raises
    ------
    DataFileError
        Bad study file, or a page name taken by a foreign file without ``force``.
    ctlib.book.studies.StudyRunError
        A site report failed (``out_dir`` is left as it was).
    """
    from ctlib.book.studies import load_study_file, run_studies

    study_file = Path(study_file)
    out_dir, work_dir = Path(out_dir), Path(work_dir)
    spec = load_study_file(study_file)
    names = [f"{s['name']}.ipynb" for s in spec["studies"]]
    if out_dir.exists() and not out_dir.is_dir():
        raise DataFileError(f"--out {out_dir} exists and is not a folder")
    old = read_manifest(out_dir) if out_dir.is_dir() else None
    old = old if old is not None and old.get("tool") in ATLAS_TOOL_IDS else None
    own = set(old.get("pages", [])) if old else set()
    if old is None and out_dir.is_dir():  # pages of an atlas run before manifests existed
        own = {p.name for p in out_dir.glob("*.ipynb") if _is_atlas_page(p)}
    foreign = [n for n in names if (out_dir / n).exists() and n not in own]
    if foreign and not force:
        raise DataFileError(
            f"--out {out_dir}: {foreign[0]!r} exists and was not written by the atlas (not in "
            f"its {RUN_MANIFEST}); pass --force to overwrite it, or choose another --out"
        )
    if (out_dir / RUN_MANIFEST).exists() and old is None and not force:
        raise DataFileError(
            f"--out {out_dir}: its {RUN_MANIFEST} is not an atlas manifest; pass --force or "
            "choose another --out"
        )
    work_force = force or _owned(work_dir, STUDIES_TOOL_IDS, {study_file.stem, "headlines.csv"})
    run_studies([study_file], work_dir, force=work_force, scheduler=scheduler, workers=workers)
    executed_dir = work_dir / study_file.stem
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.staging-", dir=out_dir.parent))
    try:
        staged = [title_page(executed_dir / n, staging / n) for n in names]
        out_dir.mkdir(parents=True, exist_ok=True)
        manifest = {
            "tool": TOOL,
            "status": "complete",
            "complete": True,
            "study_file": str(study_file),
            "work_dir": str(work_dir),
            "ended_utc": datetime.now(UTC).isoformat(timespec="seconds"),
            **provenance(),
            "engine": (read_manifest(work_dir) or {}).get("engine"),
            "pages": names,
        }
        for page in staged:
            os.replace(page, out_dir / page.name)
        for stale in sorted(own - set(names)):
            target = out_dir / stale
            if target.is_file() and target.parent == out_dir:
                target.unlink()
        write_atomic(out_dir / RUN_MANIFEST, json.dumps(manifest, indent=2) + "\n")
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    pages = [out_dir / n for n in names]
    print(f"[atlas] {len(pages)} site pages -> {out_dir}", flush=True)
    return pages
