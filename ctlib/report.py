"""Helpers for chapter notebooks: glue many numbers at once, format tables for the book.

Tables are returned as pandas DataFrames of formatted strings, so that their text output is
stable (the nbval baselines compare it exactly) and the book shows the precision we chose.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import pandas as pd

__all__ = ["format_table", "frame_to_markdown", "glue_many", "headline"]


def glue_many(values: Mapping[str, Any]) -> None:
    """Glue each ``name -> value`` pair for use in the prose with the ``glue:text`` role.

    Numpy scalars are converted to Python numbers first so formats such as ``:,.0f`` work.
    """
    from myst_nb import glue  # imported lazily: only the notebooks need myst-nb

    for name, value in values.items():
        if isinstance(value, np.generic | np.ndarray) and np.ndim(value) == 0:
            value = value.item()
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
    """One-column table of a chapter's headline numbers, rounded to ``digits`` significant
    figures: the notebook's last output, which the nbval baseline pins."""
    rows = {k: float(f"{float(v):.{digits}g}") for k, v in values.items()}
    return pd.DataFrame({"value": rows.values()}, index=pd.Index(list(rows), name="quantity"))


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
    """Inside a Jupyter kernel, also display every DataFrame as Markdown (for the PDF)."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython ships with the book environment
        return
    shell = get_ipython()
    if shell is None:
        return
    formatter = shell.display_formatter.formatters["text/markdown"]
    formatter.for_type(pd.DataFrame, frame_to_markdown)


_register_markdown_tables()
