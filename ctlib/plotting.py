"""One plotting style for the whole book: colours, fonts, sizes, reference markers, saving.

Every figure of every chapter goes through this module, so an object keeps its colour across
the book (the carriage is always green, the tractor always red, each site and each rope has
its own colour) and axes, fonts and sizes look the same everywhere.

>>> from ctlib import plotting
>>> fig, ax = plotting.figure()              # doctest: +SKIP
>>> ax.plot(x, y, color=plotting.COLORS["carriage"])   # doctest: +SKIP
>>> plotting.mark_reference(ax, 1800, 11.6, "reference")  # doctest: +SKIP
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ctlib.errors import ParameterError
from ctlib.validation import as_scalar, check_finite, check_integer

__all__ = [
    "COLORS",
    "LINESTYLES",
    "MAX_PANELS_PER_SIDE",
    "SITE_COLORS",
    "SIZES",
    "annotate_value",
    "apply_style",
    "figure",
    "label",
    "mark_reference",
    "save",
    "style",
]

#: Colours of the objects that recur across chapters (colour-blind-safe Okabe-Ito base).
COLORS: dict[str, str] = {
    "cabletract": "#009E73",
    "carriage": "#009E73",
    "main_unit": "#0072B2",
    "anchor": "#56B4E9",
    "tractor": "#D55E00",
    "diesel": "#D55E00",
    "electric": "#CC79A7",
    "reference": "#000000",
    "limit": "#7F7F7F",
    "pv": "#E69F00",
    "wind": "#56B4E9",
    "battery": "#0072B2",
    "grid": "#D55E00",
    "soc": "#000000",
    "draft": "#0072B2",
    "transport": "#E69F00",
    "reposition": "#CC79A7",
    "losses": "#BBBBBB",
    "khand": "#D62728",
    "magnum": "#1F4E9C",
    "steel": "#555555",
    "dyneema": "#009E73",
    "spectra": "#E69F00",
    "baseline": "#0072B2",
    "premium": "#009E73",
    "codesigned": "#009E73",
    "conventional": "#D55E00",
    "embodied": "#7F7F7F",
    "operational": "#E69F00",
}

#: One colour per climate site, fixed for the whole book.
SITE_COLORS: dict[str, str] = {
    "Konya_TR": "#E69F00",
    "Palencia_ES": "#D55E00",
    "Beauce_FR": "#0072B2",
    "DesMoines_US": "#56B4E9",
    "Ludhiana_IN": "#CC79A7",
    "SaoPaulo_BR": "#009E73",
}

#: Line styles for recurring categories (e.g. cable spans in fig:f1).
LINESTYLES: dict[str, Any] = {
    "exact": "-",
    "approx": ":",
    "limit": "--",
    "span_50": "-",
    "span_75": "--",
    "span_100": "-.",
}

#: Most panels along one side of a figure grid (a larger grid is refused before it is built).
MAX_PANELS_PER_SIDE = 12

#: Figure sizes in inches: single column, wide, a row of panels, a 2 x 3 grid.
SIZES: dict[str, tuple[float, float]] = {
    "single": (6.4, 4.0),
    "wide": (9.0, 4.2),
    "tall": (6.4, 6.4),
    "row": (11.0, 3.8),
    "grid": (11.0, 6.6),
}

_RC: dict[str, Any] = {
    "figure.dpi": 110,
    "savefig.dpi": 150,
    "savefig.bbox": "tight",
    "font.size": 10,
    "axes.titlesize": 10.5,
    "axes.labelsize": 10,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.6,
    "legend.frameon": False,
    "legend.fontsize": 9,
    "lines.linewidth": 1.6,
    "image.cmap": "viridis",
    "figure.constrained_layout.use": True,
    "svg.hashsalt": "cabletract",  # deterministic SVG ids
}


def apply_style() -> None:
    """Set the book's matplotlib style for the rest of the session (notebooks call this once)."""
    mpl.rcParams.update(_RC)


@contextmanager
def style() -> Iterator[None]:
    """Context manager applying the book's style temporarily."""
    with mpl.rc_context(_RC):
        yield


def figure(
    kind: str = "single", nrows: int = 1, ncols: int = 1, **kwargs: Any
) -> tuple[Figure, Any]:
    """New figure in the book's style.

    Parameters
    ----------
    kind : {"single", "wide", "tall", "row", "grid"}
        Size preset from :data:`SIZES`.
    nrows, ncols : int
        Panel grid, as in :func:`matplotlib.pyplot.subplots`; each in
        [1, :data:`MAX_PANELS_PER_SIDE`].
    **kwargs
        Passed to :func:`~matplotlib.pyplot.subplots` (e.g. ``sharey=True``).

    Raises
    ------
    ParameterError
        For an unknown ``kind`` or a grid size that is not an integer in range.
    """
    if not isinstance(kind, str) or kind not in SIZES:
        raise ParameterError(f"kind: got {kind!r}; allowed are {sorted(SIZES)}")
    nrows = check_integer("nrows", nrows, 1, MAX_PANELS_PER_SIDE)
    ncols = check_integer("ncols", ncols, 1, MAX_PANELS_PER_SIDE)
    apply_style()
    return plt.subplots(nrows, ncols, figsize=kwargs.pop("figsize", SIZES[kind]), **kwargs)


def label(ax: Axes, xlabel: str, ylabel: str, title: str | None = None) -> Axes:
    """Label axes (always with units, e.g. ``"Draft [N]"``) and optionally title them."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    return ax


def _point(x: float, y: float) -> tuple[float, float]:
    """``x``, ``y`` as Python floats (a one-element pandas object passes, as numpy scalars do)."""
    out = []
    for name, value in (("x", x), ("y", y)):
        if hasattr(value, "__array__") and not isinstance(value, np.ndarray | np.generic):
            value = np.asarray(value)
        out.append(as_scalar(name, check_finite(name, value)))
    return out[0], out[1]


def mark_reference(
    ax: Axes,
    x: float,
    y: float,
    text: str = "reference",
    *,
    color: str | None = None,
    **kwargs: Any,
) -> None:
    """Mark the co-designed reference point with a star and a short label.

    ``x`` and ``y`` are single finite numbers in data units (a NaN or an infinite position
    would silently draw nothing); a :class:`ParameterError` names the bad one.
    """
    x, y = _point(x, y)
    c = color or COLORS["reference"]
    ax.plot(
        [x],
        [y],
        marker="*",
        ms=kwargs.pop("ms", 14),
        color=c,
        mec="white",
        mew=0.8,
        zorder=5,
        linestyle="none",
        **kwargs,
    )
    if text:
        ax.annotate(text, (x, y), xytext=(6, 6), textcoords="offset points", fontsize=9, color=c)


def annotate_value(ax: Axes, x: float, y: float, text: str, **kwargs: Any) -> None:
    """Small text label next to a data point (``x``, ``y`` single finite numbers)."""
    x, y = _point(x, y)
    ax.annotate(
        text,
        (x, y),
        xytext=kwargs.pop("xytext", (4, 4)),
        textcoords="offset points",
        fontsize=kwargs.pop("fontsize", 8.5),
        **kwargs,
    )


def save(
    fig: Figure,
    name: str,
    folder: str | Path = "_build/figures",
    formats: tuple[str, ...] = ("png",),
) -> list[Path]:
    """Save a figure under ``folder`` (created if needed) in each format; return the paths."""
    out_dir = Path(folder)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for fmt in formats:
        path = out_dir / f"{name}.{fmt}"
        fig.savefig(path, metadata={"Software": None} if fmt == "png" else None)
        paths.append(path)
    return paths
