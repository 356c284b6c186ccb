"""Helpers for chapter notebooks: glue many numbers at once, format tables for the book.

Tables are returned as pandas DataFrames of formatted strings, so that their text output is
stable (the nbval baselines compare it exactly) and the book shows the precision we chose.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import pandas as pd

__all__ = [
    "GLUE_SIGNIFICANT_DIGITS",
    "OFF_REFERENCE_SCREENING",
    "format_table",
    "frame_to_markdown",
    "glue_many",
    "headline",
    "off_reference_table",
    "round_significant",
]

#: Glued floats are stored with this many significant digits, so that a baseline does not
#: depend on the last bit of a platform's floating-point arithmetic.
GLUE_SIGNIFICANT_DIGITS = 10

#: Fixed off-reference designs of the screening chapter's regression table: each changes a few
#: inputs so that terms which vanish or are capped at the reference (the motor-power limit, the
#: regeneration credit, the time budget, the sag-bound regime) enter the numbers.
OFF_REFERENCE_SCREENING: tuple[dict[str, float], ...] = (
    {"span_m": 30.0, "draft_n": 3000.0, "eta_one_way": 0.6, "strip_width_m": 1.5},
    {"span_m": 80.0, "draft_n": 4500.0, "eta_one_way": 0.5, "strip_width_m": 2.0},
    {"span_m": 120.0, "draft_n": 800.0, "eta_one_way": 0.7, "strip_width_m": 1.0},
    {"span_m": 50.0, "draft_n": 2500.0, "eta_one_way": 0.45, "strip_width_m": 3.0},
)


def round_significant(value: float, digits: int = GLUE_SIGNIFICANT_DIGITS) -> float:
    """``value`` rounded to ``digits`` significant digits (inf and 0 unchanged)."""
    if not np.isfinite(value) or value == 0:
        return float(value)
    return float(f"{value:.{digits}g}")


def glue_many(values: Mapping[str, Any]) -> None:
    """Glue each ``name -> value`` pair for use in the prose with the ``glue:text`` role.

    Numpy scalars are converted to Python numbers first so formats such as ``:,.0f`` work;
    floats are stored at :data:`GLUE_SIGNIFICANT_DIGITS` significant digits.
    """
    from myst_nb import glue  # imported lazily: only the notebooks need myst-nb

    for name, value in values.items():
        if isinstance(value, np.generic | np.ndarray) and np.ndim(value) == 0:
            value = value.item()
        if isinstance(value, float):
            value = round_significant(value)
        glue(name, value, display=False)


def format_table(
    frame: pd.DataFrame, formats: Mapping[str, str | Callable[[Any], str]], default: str = "{}"
) -> pd.DataFrame:
    """Copy of ``frame`` with each column rendered to text by its format.

    Parameters
    ----------
    frame : DataFrame
        Table of numbers.
    formats : mapping
        Column -> format string (``"{:,.0f}"``) or callable.
    default : str
        Format of columns not in ``formats``.
    """
    out = frame.copy()
    for col in out.columns:
        fmt = formats.get(col, default)
        func = fmt if callable(fmt) else fmt.format
        out[col] = [func(v) for v in out[col]]
    return out


def headline(values: Mapping[str, float], digits: int = 4) -> pd.DataFrame:
    """One-column table of a chapter's headline numbers at ``digits`` significant figures.

    The notebook's last output, which the nbval baseline pins. It is a regression pin, not a
    table for readers (the prose quotes every number with its unit): the chapters tag its cell
    ``remove-cell``, so the book never shows it while nbval still compares it.
    """
    rows = {k: float(f"{float(v):.{digits}g}") for k, v in values.items()}
    return pd.DataFrame({"value": rows.values()}, index=pd.Index(list(rows), name="quantity"))


def off_reference_table(
    inputs: pd.DataFrame, outputs: pd.DataFrame, digits: int = 6
) -> pd.DataFrame:
    """Regression table of a model at fixed off-reference designs, at fixed precision.

    Parameters
    ----------
    inputs : DataFrame
        One row per design: the inputs that differ from the reference.
    outputs : DataFrame
        The model's outputs, one row per design (same length as ``inputs``).
    digits : int
        Significant digits of every number (the nbval baseline compares this text).

    Returns
    -------
    DataFrame
        Inputs then outputs, every cell a string with ``digits`` significant digits.
    """
    if len(inputs) != len(outputs):
        raise ValueError(
            f"off_reference_table: {len(inputs)} input rows but {len(outputs)} output rows"
        )
    frame = pd.concat([inputs.reset_index(drop=True), outputs.reset_index(drop=True)], axis=1)

    def cell(v: Any) -> str:
        if isinstance(v, bool | np.bool_ | str) or np.ndim(v) != 0:
            return str(v)
        return f"{float(v):.{digits}g}"

    out = frame.apply(lambda col: [cell(v) for v in col])
    out.index = pd.Index(range(1, len(frame) + 1), name="design")
    return out


def _markdown_cell(value: Any) -> str:
    text = "" if value is None or (isinstance(value, float) and np.isnan(value)) else str(value)
    # keep Markdown and MyST from reading table text as markup or math
    for char in ("\\", "|", "*", "$", "`"):
        text = text.replace(char, "\\" + char)
    return text.replace("\n", " ")


def frame_to_markdown(frame: pd.DataFrame) -> str:
    """A DataFrame as a Markdown (pipe) table, index first.

    Notebooks display DataFrames as HTML in the web book; the PDF builder cannot use HTML, so
    the same table is also offered as Markdown, which becomes a real LaTeX table instead of a
    block of monospaced text. Numeric columns are right-aligned.
    """

    def name(col: Any) -> str:
        return " / ".join(map(str, col)) if isinstance(col, tuple) else str(col)

    index_names = [n for n in frame.index.names if n is not None]
    header = [" / ".join(map(str, index_names))] + [name(c) for c in frame.columns]
    align = ["---"] + [
        "---:" if pd.api.types.is_numeric_dtype(frame[c]) else "---" for c in frame.columns
    ]
    lines = [
        "| " + " | ".join(_markdown_cell(h) for h in header) + " |",
        "| " + " | ".join(align) + " |",
    ]
    for idx, row in zip(frame.index, frame.itertuples(index=False), strict=True):
        cells = [name(idx), *list(row)]
        lines.append("| " + " | ".join(_markdown_cell(c) for c in cells) + " |")
    return "\n".join(lines)


def _register_markdown_tables() -> None:
    """Inside a Jupyter kernel, also display every DataFrame as Markdown (for the PDF).

    Also lifts pandas' 50-character cell limit, so that no table cell of the book ends in "...".
    """
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython ships with the book environment
        return
    shell = get_ipython()
    if shell is None:
        return
    pd.set_option("display.max_colwidth", None)
    formatter = shell.display_formatter.formatters["text/markdown"]
    formatter.for_type(pd.DataFrame, frame_to_markdown)


_register_markdown_tables()
