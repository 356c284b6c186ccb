"""Anchor reaction envelope: how many helical augers hold a given cable load (sec:anchor)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ctlib.validation import check_in_range, check_nonnegative, check_positive

__all__ = ["AUGER_SAFETY_FACTOR", "augers_required"]

#: Working safety factor on the anchor load (paper sec:anchor).
AUGER_SAFETY_FACTOR = 1.15


def augers_required(
    load_n: ArrayLike, capacity_n: ArrayLike, safety_factor: ArrayLike = AUGER_SAFETY_FACTOR
) -> NDArray[np.int64]:
    """Number of helical augers needed to hold an anchor load.

    Implements n = max(1, ceil(SF * T / c)) of sec:anchor (spec decision D-09).

    Parameters
    ----------
    load_n : array_like
        Anchor load T (cable tension at the anchor, or the draft). [N]
    capacity_n : array_like
        Lateral working capacity of one auger c (400 N loose sand, 2000 N medium-dense). [N]
    safety_factor : array_like
        Working safety factor SF, at least 1. [-]

    Returns
    -------
    numpy.ndarray of int
        Auger count, broadcast over the inputs.
    """
    load = check_nonnegative("load_n", load_n, unit="N")
    cap = check_positive("capacity_n", capacity_n, unit="N")
    sf = check_in_range("safety_factor", safety_factor, 1.0, None)
    # A tiny relative guard keeps exact multiples (e.g. 9 x 400 N / 1.15) from rounding up
    # through floating-point noise.
    ratio = sf * load / cap
    return np.maximum(1, np.ceil(ratio * (1 - 1e-12))).astype(np.int64)
