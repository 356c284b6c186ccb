"""Numbers as the book prints them in tables: one convention for every chapter.

* **Thousands separators.** A number whose magnitude is 1,000 or more is printed whole, with a
  comma between groups of three digits (``85,000``, ``-31,425``): the same convention as the
  prose's ``{glue:text}`name:,.0f``` numbers.
* **Never scientific notation.** Smaller numbers are printed positionally with ``digits``
  significant digits, trailing zeros dropped (``0.518``, ``124.4``, ``0.0006543``).
* **Floating-point noise is zero.** A deviation whose size is below :data:`NOISE_REL` times the
  size of the values compared is the rounding of binary arithmetic, not a difference, and is
  printed as ``0`` (e.g. ``-1.153e-14`` % between 3.85 and 3.85).

These helpers only render numbers; they never change a value that is glued or tested.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import partial
from typing import Any

import numpy as np

__all__ = [
    "NOISE_REL",
    "deviation_pct_text",
    "is_noise",
    "number_format",
    "number_text",
    "tolerance_text",
]

#: A difference smaller than this share of the larger magnitude compared is floating-point
#: noise: ``|a - b| < NOISE_REL * max(|a|, |b|)`` prints as 0.
NOISE_REL = 1e-9

#: A tolerance below this (relative, or absolute in the quantity's unit) asserts equality up to
#: floating-point rounding and is printed as such rather than as a tiny number.
ROUNDING_TOL = 1e-6


def _missing(value: Any) -> bool:
    if value is None:
        return True
    try:
        return bool(np.isnan(float(value)))
    except (TypeError, ValueError):
        return False


def number_text(value: Any, digits: int = 4) -> str:
    """``value`` as table text: ``digits`` significant digits, separators from 1,000 up.

    Parameters
    ----------
    value : float, int or None
        The number (None or NaN give an empty string; a non-number is returned as ``str``).
    digits : int
        Significant digits below 1,000 (a number of 1,000 or more is printed whole).

    Returns
    -------
    str
        E.g. ``"85,000"``, ``"3.85"``, ``"0.0006543"``, ``"0"``; never scientific notation.

    Examples
    --------
    >>> number_text(85000.0), number_text(-31424.79), number_text(0.51812), number_text(6.54e-4)
    ('85,000', '-31,425', '0.5181', '0.000654')
    """
    if _missing(value):
        return ""
    if isinstance(value, bool | np.bool_ | str):
        return str(value)
    v = float(value)
    if not math.isfinite(v):
        return str(v)
    if v == 0:
        return "0"
    rounded = float(f"{v:.{digits}g}")
    if abs(rounded) >= 1000:
        return f"{v:,.0f}"
    text = np.format_float_positional(rounded, precision=digits, fractional=False, trim="-")
    return "0" if text in ("-0", "0") else text


def number_format(digits: int = 4) -> Callable[[Any], str]:
    """:func:`number_text` at ``digits`` significant digits, as a one-argument callable.

    For the column formats of :func:`ctlib.book.report.format_table`.

    Examples
    --------
    >>> number_format(3)(3e-6), number_format(3)(144.123)
    ('0.000003', '144')
    """
    return partial(number_text, digits=digits)


def is_noise(ours: float, paper: float) -> bool:
    """Whether ``ours`` and ``paper`` differ by less than :data:`NOISE_REL` of their size."""
    scale = max(abs(float(ours)), abs(float(paper)))
    return abs(float(ours) - float(paper)) <= NOISE_REL * scale


def deviation_pct_text(
    deviation_pct: Any, ours: Any = None, paper: Any = None, digits: int = 3
) -> str:
    """A relative deviation [%] as text, ``0`` where it is floating-point noise.

    Parameters
    ----------
    deviation_pct : float or None
        ``100 (ours - paper) / |paper|`` [%]; None or NaN give an empty string.
    ours, paper : float, optional
        The values compared; when both are given, a difference below :data:`NOISE_REL` of
        their size prints as ``0``. Without them, ``|deviation| < 100 NOISE_REL`` does.
    digits : int
        Significant digits of a real deviation.

    Examples
    --------
    >>> deviation_pct_text(-1.153e-14, 3.85, 3.85), deviation_pct_text(-0.25168), deviation_pct_text(0)
    ('0', '-0.252', '0')
    """
    if _missing(deviation_pct):
        return ""
    dev = float(deviation_pct)
    if not _missing(ours) and not _missing(paper):
        if is_noise(float(ours), float(paper)):
            return "0"
    elif abs(dev) < 100 * NOISE_REL:
        return "0"
    return number_text(dev, digits)


def tolerance_text(rel_tol: float | None, abs_tol: float | None) -> str:
    """A claim's tolerance as text: ``±5 %``, ``±0.02``, both, or ``rounding only``.

    A tolerance below :data:`ROUNDING_TOL` asserts equality up to floating-point rounding and
    is printed as ``rounding only`` (never as ``1e-09``); an empty string when there is none.

    Examples
    --------
    >>> tolerance_text(0.05, None), tolerance_text(None, 0.02), tolerance_text(1e-12, None)
    ('±5 %', '±0.02', 'rounding only')
    """
    parts = []
    if rel_tol is not None:
        if 0 < rel_tol < ROUNDING_TOL:
            parts.append("rounding only")
        else:
            parts.append(f"±{number_text(rel_tol * 100, 6)} %")
    if abs_tol is not None:
        if 0 < abs_tol < ROUNDING_TOL:
            parts.append("rounding only")
        else:
            parts.append(f"±{number_text(abs_tol, 6)}")
    return " / ".join(dict.fromkeys(parts))
