"""``ctlib assess``: one weather file and one fields file in, one self-contained report out.

:func:`run_assess` executes the report template ``studies/assess_report.py`` (a jupytext
notebook that calls :func:`ctlib.farm.assess` and the figures of :mod:`ctlib.figures.assess`)
with papermill, then writes into the output folder

* ``report.html``: one page that opens from the file system with no server and no network:
  the figures embedded as PNG data, the styles inline, no script, no math renderer, and no
  ``src`` or ``href`` pointing outside the page (:func:`render_html`);
* ``summary.json`` and ``summary.csv``: every value the page quotes (the notebook's glued
  values, floats at 10 significant digits);
* ``report.ipynb``: the executed notebook;
* ``report.pdf`` with ``pdf=True`` when xelatex and latexmk are on the path (the executed
  notebook built as a one-page Jupyter Book with the LaTeX builder);
* ``run.json``: the manifest (tool, inputs, parameters, ctlib version, git revision, files).

The ``{glue:text}`` roles of the template's markdown are substituted here from the executed
notebook's glued values (:func:`substitute_glue`); the markdown is rendered with
markdown-it-py with raw HTML disabled, so text from a user's file (a station name) cannot
inject markup.

Nothing in the output folder changes until the whole report is built: the files are made in
a staging folder beside it and renamed into place. A folder that holds anything the assess
runner did not write (no ``run.json`` of this tool) is refused unless ``force``; even then
only the report's own file names are replaced.
"""

from __future__ import annotations

import base64
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import pandas as pd
from tqdm import tqdm

from ctlib.book.studies import (
    GLUE_PREFIX,
    RUN_MANIFEST,
    _read,
    glued_values,
    provenance,
    read_manifest,
    write_atomic,
)
from ctlib.errors import DataFileError, ParameterError

__all__ = [
    "OUTPUT_FILES",
    "TEMPLATE",
    "TOOL",
    "AssessOutputs",
    "check_out_dir",
    "render_html",
    "run_assess",
    "substitute_glue",
    "template_path",
]

#: ``tool`` of the manifest the runner writes into its output folder.
TOOL = "ctlib.book.assess"
#: The report template, relative to the repository root.
TEMPLATE = "studies/assess_report.py"
#: Files the runner writes (and only these are ever replaced in an output folder).
OUTPUT_FILES = ("report.html", "summary.json", "summary.csv", "report.ipynb", "report.pdf")
_GLUE = re.compile(r"\{glue(?::text|:)?\}`([A-Za-z_][A-Za-z0-9_]*)(?::([^`]*))?`")
_HIDDEN_TAGS = {"parameters", "injected-parameters", "remove-cell"}
_CSS = """
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: #1d1d1d;
  max-width: 60rem; margin: 2rem auto; padding: 0 1.5rem; line-height: 1.5; font-size: 15px; }
h1 { font-size: 1.7rem; border-bottom: 3px solid #009E73; padding-bottom: .3rem; }
h2 { font-size: 1.3rem; margin-top: 2.2rem; border-bottom: 1px solid #ccc; }
blockquote { margin: 1rem 0; padding: .8rem 1.2rem; background: #eef8f4;
  border-left: 6px solid #009E73; border-radius: 4px; }
blockquote.verdict-no { background: #fdf0ea; border-left-color: #D55E00; }
blockquote p { margin: .4rem 0; }
table { border-collapse: collapse; margin: .8rem 0; font-size: .92rem; display: block;
  overflow-x: auto; border: none; }
th, td { border-bottom: 1px solid #ddd; padding: .25rem .7rem; text-align: left; }
th { background: #f4f4f4; }
table.dataframe th, table.dataframe td { border: none; border-bottom: 1px solid #ddd; }
td:not(:first-child) { font-variant-numeric: tabular-nums; }
img { max-width: 100%; height: auto; display: block; margin: 1rem auto .2rem; }
figure { margin: 0; }
.caption { font-size: .9rem; color: #444; margin-top: 0; }
code { font-size: .9em; background: #f4f4f4; padding: 0 .2em; border-radius: 3px; }
footer { margin-top: 3rem; font-size: .8rem; color: #666; border-top: 1px solid #ddd; }
"""

#: Environment for Sphinx's LaTeX Makefile, as ``make pdf`` sets it: ``LATEXMKOPTS=-xelatex``
#: (every xelatex pass writes only an .xdv and xdvipdfmx makes the PDF once, at the end, instead
#: of embedding every figure on each pass: the book's PDF 27 CPU-s -> 15) and, where the
#: checkout's ``book/_latex/latexmkrc`` is present, that file as latexmk's system rc file
#: (xdvipdfmx at compression level 1).
LATEXMK_ENV = {"LATEXMKOPTS": "-xelatex"}
_LATEXMKRC = Path(__file__).resolve().parents[2] / "book" / "_latex" / "latexmkrc"
if _LATEXMKRC.is_file():
    LATEXMK_ENV["LATEXMKRCSYS"] = str(_LATEXMKRC)


def template_path() -> Path:
    """The report template of this checkout.

    Raises
    ------
    DataFileError
        If ctlib does not run from a checkout of the repository (the template is not
        installed with the wheel).
    """
    import ctlib

    path = Path(ctlib.__file__).resolve().parents[1] / TEMPLATE
    if not path.is_file():
        raise DataFileError(
            f"report template {path} not found: ctlib assess runs from a checkout of the "
            "CableTract repository (the template is not part of the wheel)"
        )
    return path


def substitute_glue(text: str, values: Mapping[str, Any], where: str = "markdown") -> str:
    """``text`` with every ``{glue:text}`name:fmt``` role replaced by its formatted value.

    Booleans are written "yes" / "no"; the format spec is Python's, as in myst-nb.

    Raises
    ------
    DataFileError
        A role names a value the notebook did not glue, or its format does not apply.
    """

    def one(match: re.Match[str]) -> str:
        name, spec = match.group(1), match.group(2) or ""
        if name not in values:
            raise DataFileError(f"{where}: glue role names {name!r}, which was not glued")
        value = values[name]
        if isinstance(value, bool):
            return "yes" if value else "no"
        try:
            return format(value, spec)
        except (ValueError, TypeError) as exc:
            raise DataFileError(f"{where}: glue {name!r} with format {spec!r}: {exc}") from None

    out = _GLUE.sub(one, text)
    if "{glue" in out:
        role = out[out.index("{glue") :].split("`")[0]
        raise DataFileError(
            f"{where}: unsupported glue role {role!r} (use {{glue:text}}`name:fmt`)"
        )
    return out


def _markdown() -> Any:
    from markdown_it import MarkdownIt

    return MarkdownIt("commonmark", {"html": False, "typographer": False}).enable("table")


def _output_html(output: Mapping[str, Any]) -> str:
    """One code-cell output as HTML: a PNG figure, a table, or preformatted text."""
    if output.get("output_type") not in ("display_data", "execute_result"):
        return ""  # streams (warnings) and errors are not part of the report
    if output.get("metadata", {}).get("scrapbook"):
        return ""  # a glued value: shown through the prose
    data = output.get("data", {})
    if any(k.startswith(GLUE_PREFIX) for k in data):
        return ""
    if "image/png" in data:
        png = data["image/png"]
        png = "".join(png) if isinstance(png, list) else png
        base64.b64decode(png, validate=False)  # a broken output fails here, not in a browser
        return f'<figure><img alt="figure" src="data:image/png;base64,{png.strip()}"></figure>'
    if "text/html" in data:
        text = data["text/html"]
        return "".join(text) if isinstance(text, list) else text
    if "text/plain" in data:
        text = data["text/plain"]
        return f"<pre>{html.escape(''.join(text) if isinstance(text, list) else text)}</pre>"
    return ""


def render_html(executed: str | Path, values: Mapping[str, Any] | None = None) -> str:
    """The executed report as one self-contained HTML page.

    Markdown cells (glue roles substituted) are rendered with markdown-it-py; of the code
    cells only the outputs are shown (figures as embedded PNG, tables as HTML). Cells tagged
    ``parameters``, ``injected-parameters`` or ``remove-cell`` are left out. A markdown cell
    that follows a figure is its caption.
    """
    import nbformat

    executed = Path(executed)
    nb = nbformat.read(executed, as_version=4)
    glued = dict(glued_values(executed) if values is None else values)
    md = _markdown()
    parts: list[str] = []
    title = "Farm assessment"
    after_figure = False
    for index, cell in enumerate(nb.cells):
        if _HIDDEN_TAGS & set(cell.metadata.get("tags", [])):
            continue
        if cell.cell_type == "markdown":
            text = substitute_glue(cell.source, glued, f"{executed.name} cell {index + 1}")
            body = md.render(text)
            if text.lstrip().startswith("# "):
                title = text.lstrip()[2:].splitlines()[0].strip()
            if "> **Can CableTract" in text:
                verdict = "no" if glued.get("verdict") == "no" else "yes"
                body = body.replace("<blockquote>", f'<blockquote class="verdict-{verdict}">', 1)
            if after_figure:
                body = f'<div class="caption">{body}</div>'
            parts.append(body)
            after_figure = False
        elif cell.cell_type == "code":
            shown = [_output_html(o) for o in cell.get("outputs", [])]
            shown = [s for s in shown if s]
            parts.extend(shown)
            after_figure = any(s.startswith("<figure>") for s in shown)
    prov = provenance()
    stamp = datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC")
    footer = (
        f"<footer>Made by ctlib {html.escape(str(prov['ctlib_version']))} "
        f"(revision {html.escape(str(prov['git_revision'] or 'unknown'))[:12]}) on {stamp}, "
        "with <code>ctlib assess</code>.</footer>"
    )
    return (
        '<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
        f"<title>{html.escape(title)}</title>\n<style>{_CSS}</style>\n</head>\n<body>\n"
        + "\n".join(parts)
        + f"\n{footer}\n</body>\n</html>\n"
    )


def check_out_dir(out_dir: str | Path, force: bool = False) -> dict[str, Any] | None:
    """Refuse an output folder that holds files the assess runner did not write.

    Returns the folder's previous manifest of this tool (or ``None``).

    Raises
    ------
    DataFileError
        ``out_dir`` is a file, or a non-empty folder without a ``run.json`` of this tool and
        ``force`` is false.
    """
    out_dir = Path(out_dir)
    if not out_dir.exists():
        return None
    if not out_dir.is_dir():
        raise DataFileError(f"--out {out_dir} exists and is not a folder")
    manifest = read_manifest(out_dir)
    if manifest is not None and manifest.get("tool") == TOOL:
        return manifest
    entries = sorted(p.name for p in out_dir.iterdir())
    if entries and not force:
        raise DataFileError(
            f"--out {out_dir} is not empty ({len(entries)} entries, e.g. {entries[0]!r}) and "
            "was not written by ctlib assess; pass --force to write the report's files there "
            "(nothing else is touched), or choose another --out"
        )
    return None


def _have_latex() -> bool:
    return shutil.which("xelatex") is not None and shutil.which("latexmk") is not None


def _build_pdf(executed: Path, staging: Path) -> Path:
    """The executed report as a PDF: a one-page Jupyter Book with the LaTeX builder."""
    import nbformat

    from ctlib.book.studies import _nb_text

    book = staging / "pdfbook"
    book.mkdir()
    nb = nbformat.read(executed, as_version=4)
    for cell in nb.cells:  # the PDF shows results, not the papermill parameters
        tags = cell.metadata.get("tags", [])
        if _HIDDEN_TAGS & set(tags) and "remove-cell" not in tags:
            cell.metadata["tags"] = [*tags, "remove-cell"]
    (book / "report.ipynb").write_text(_nb_text(nb))
    extra = []
    sty = template_path().parents[1] / "book" / "_latex" / "bbm.sty"  # jupyterbook-latex needs it
    if sty.is_file():
        shutil.copy(sty, book / sty.name)
        extra.append(sty.name)
    config = {
        "title": "Farm assessment",
        "author": "ctlib assess",
        "only_build_toc_files": True,
        "execute": {"execute_notebooks": "off"},
        "latex": {
            "latex_engine": "xelatex",
            "use_jupyterbook_latex": True,
            "latex_documents": {"targetname": "report.tex"},
        },
        "sphinx": {
            "config": {
                "suppress_warnings": ["mystnb.unknown_mime_type"],
                "nb_render_markdown_format": "myst",  # the tables' markdown outputs
                "latex_use_xindy": False,
                "latex_additional_files": extra,
            }
        },
    }
    (book / "_config.yml").write_text(json.dumps(config))
    (book / "_toc.yml").write_text(json.dumps({"format": "jb-book", "root": "report"}))
    jb = Path(sys.executable).with_name("jupyter-book")
    run = subprocess.run(
        [str(jb), "build", str(book), "--builder", "pdflatex"],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
        env={**os.environ, **LATEXMK_ENV},
    )
    pdf = book / "_build" / "latex" / "report.pdf"
    if run.returncode != 0 or not pdf.is_file():
        tail = " ".join((run.stdout + run.stderr).strip().splitlines()[-3:])[:300]
        raise DataFileError(f"PDF build failed (jupyter-book pdflatex): {tail}")
    return pdf


@dataclass(frozen=True)
class AssessOutputs:
    """Files written by :func:`run_assess` (``pdf`` is ``None`` when none was made)."""

    out_dir: Path
    html: Path
    summary_json: Path
    summary_csv: Path
    notebook: Path
    pdf: Path | None
    summary: dict[str, Any]


def run_assess(
    weather_file: str | Path,
    fields_file: str | Path,
    out_dir: str | Path,
    *,
    overrides: Mapping[str, float] | None = None,
    season_days: int | None = None,
    hours_per_day: float | None = None,
    season_start_day: int | None = None,
    passes: int = 1,
    accounting: str = "per_round",
    pv_model: str = "paper",
    crs: str | None = None,
    pdf: bool = False,
    force: bool = False,
    progress: bool = True,
) -> AssessOutputs:
    """Execute the report template for one site and one farm and write the report.

    The inputs are read and checked in this process first (:func:`ctlib.farm.read_site`,
    :func:`ctlib.fields_io.read_fields`, the parameters), so a bad file or value fails at
    once with its one-line message, before a kernel starts. Parameters as
    :func:`ctlib.farm.assess`; ``pdf`` asks for ``report.pdf`` (skipped with a note on
    stderr when xelatex or latexmk is missing); ``progress`` shows progress bars on stderr
    (papermill's, over the cells, then one over the files written).

    Raises
    ------
    DataFileError
        A bad input file, an occupied ``out_dir`` (see :func:`check_out_dir`), or a failed
        PDF build.
    ParameterError
        A bad parameter.
    papermill.PapermillExecutionError
        A cell of the report failed (the partial notebook is not kept).
    """
    import papermill

    from ctlib import farm, fields_io

    weather_file, fields_file = Path(weather_file).resolve(), Path(fields_file).resolve()
    out_dir = Path(out_dir)
    old = check_out_dir(out_dir, force)
    farm.read_site(weather_file)
    fields_io.read_fields(fields_file, crs=crs)
    p = farm.farm_params(dict(overrides or {}), season_days, hours_per_day)
    if accounting not in farm.ACCOUNTINGS:
        raise ParameterError(f"accounting: got {accounting!r}; allowed {farm.ACCOUNTINGS}")
    del p
    template = template_path()
    parameters = {
        "weather_file": str(weather_file),
        "fields_file": str(fields_file),
        "overrides": {k: float(v) for k, v in (overrides or {}).items()},
        "season_days": season_days,
        "hours_per_day": hours_per_day,
        "season_start_day": season_start_day,
        "passes": int(passes),
        "accounting": accounting,
        "pv_model": pv_model,
        "crs": crs,
    }
    started = datetime.now(UTC).isoformat(timespec="seconds")
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.staging-", dir=out_dir.parent))
    try:
        executed = staging / "report.ipynb"
        papermill.execute_notebook(
            _read(template),
            str(executed),
            parameters=parameters,
            kernel_name="python3",
            cwd=str(template.parent),
            progress_bar=progress,
            log_output=False,
            # nbclient drops a cell's late outputs after 4 s by default, silently: fail instead
            iopub_timeout=120,
            raise_on_iopub_timeout=True,
        )
        latex = pdf and _have_latex()
        with tqdm(
            total=3 if latex else 2,
            desc="Writing",
            unit="step",
            file=sys.stderr,
            disable=not progress,
        ) as bar:
            values = glued_values(executed)
            bar.set_postfix_str("report.html")
            write_atomic(staging / "report.html", render_html(executed, values))
            bar.update()
            write_atomic(staging / "summary.json", json.dumps(values, indent=2) + "\n")
            frame = pd.DataFrame({"name": list(values), "value": list(values.values())})
            write_atomic(staging / "summary.csv", frame.to_csv(index=False))
            bar.update()
            made = ["report.html", "summary.json", "summary.csv", "report.ipynb"]
            if latex:
                bar.set_postfix_str("report.pdf (LaTeX)")
                shutil.copy(_build_pdf(executed, staging), staging / "report.pdf")
                made.append("report.pdf")
                bar.update()
        if pdf and not latex:
            print("ctlib assess: xelatex or latexmk not found: PDF skipped", file=sys.stderr)
        out_dir.mkdir(parents=True, exist_ok=True)
        for name in made:
            os.replace(staging / name, out_dir / name)
        stale = set(old.get("outputs", [])) - set(made) if old else set()
        for name in sorted(stale & set(OUTPUT_FILES)):
            (out_dir / name).unlink(missing_ok=True)
        manifest = {
            "tool": TOOL,
            "status": "complete",
            "complete": True,
            "started_utc": started,
            "ended_utc": datetime.now(UTC).isoformat(timespec="seconds"),
            **provenance(),
            "template": TEMPLATE,
            "parameters": parameters,
            "outputs": made,
        }
        write_atomic(out_dir / RUN_MANIFEST, json.dumps(manifest, indent=2) + "\n")
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return AssessOutputs(
        out_dir=out_dir,
        html=out_dir / "report.html",
        summary_json=out_dir / "summary.json",
        summary_csv=out_dir / "summary.csv",
        notebook=out_dir / "report.ipynb",
        pdf=out_dir / "report.pdf" if "report.pdf" in made else None,
        summary=values,
    )
