"""The site atlas: one executed site-report page per site, for the book.

``studies/site_atlas.yaml`` lists the sites (a ``data/sites.csv`` row or a typical-year
file each); ``studies/site_report.py`` is the page template. ``build_atlas`` runs the
study matrix with papermill (through ``ctlib.studies``) and writes each executed notebook,
titled with its site's name and labelled ``atlas-<site>``, into the book's atlas folder
(git-ignored, rebuilt by ``make atlas`` before every ``make book``). The book renders these
notebooks without executing them again.

Command line::

    python -m ctlib.energy.atlas studies/site_atlas.yaml --out book/atlas/generated
"""

from __future__ import annotations

import argparse
import re
import shutil
import sys
from collections.abc import Sequence
from pathlib import Path

from ctlib.errors import DataFileError

__all__ = ["ATLAS_STUDY", "build_atlas", "title_page"]

ATLAS_STUDY = "studies/site_atlas.yaml"
_TITLE = re.compile(r"^# Site report[ \t]*$", re.MULTILINE)


def _label(site: str) -> str:
    return "atlas-" + re.sub(r"[^a-z0-9]+", "-", site.lower()).strip("-")


def title_page(executed: str | Path, out: str | Path) -> Path:
    """Copy an executed site report to ``out``, its title replaced by the site's name and its
    parameter cells hidden.

    The site id and name are read from the notebook's glued ``site_id`` and ``site_name``.
    """
    import nbformat

    from ctlib.studies import glued_values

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
    nbformat.write(nb, out)
    return out


def build_atlas(
    study_file: str | Path = ATLAS_STUDY,
    out_dir: str | Path = "book/atlas/generated",
    work_dir: str | Path = "_build/atlas",
) -> list[Path]:
    """Execute the atlas study matrix and write one titled page per site into ``out_dir``.

    ``out_dir`` is emptied first, so a site removed from the matrix leaves no stale page.
    """
    from ctlib.studies import run_studies

    study_file = Path(study_file)
    run_studies([study_file], work_dir)
    executed_dir = Path(work_dir) / study_file.stem
    out_dir = Path(out_dir)
    if out_dir.exists():
        shutil.rmtree(out_dir)
    out_dir.mkdir(parents=True)
    pages = [title_page(nb, out_dir / nb.name) for nb in sorted(executed_dir.glob("*.ipynb"))]
    print(f"[atlas] {len(pages)} site pages -> {out_dir}", flush=True)
    return pages


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m ctlib.energy.atlas")
    parser.add_argument("study_file", nargs="?", default=ATLAS_STUDY)
    parser.add_argument("--out", default="book/atlas/generated")
    parser.add_argument("--work", default="_build/atlas")
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    build_atlas(args.study_file, args.out, args.work)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
