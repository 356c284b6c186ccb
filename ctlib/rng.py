"""Random generators and seeds: the one place a ctlib model turns a seed into randomness.

Every random process of ctlib takes an explicit seed (an ``int``) or a ready
:class:`numpy.random.Generator`; nothing is seeded from the clock or from ``hash()``, so two
builds give identical numbers.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ctlib.errors import ParameterError

__all__ = ["Seed", "check_seed", "generator"]

#: What a model accepts as a seed: a non-negative int, or a Generator it then consumes.
Seed = int | np.integer | np.random.Generator


def check_seed(seed: Any, name: str = "seed") -> int:
    """``seed`` as a Python int, or :class:`~ctlib.errors.ParameterError` naming it.

    Parameters
    ----------
    seed : int
        A non-negative integer (bools are refused).
    name : str
        The field named in the error.
    """
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ParameterError(f"{name}: got {seed!r}; a non-negative integer is required")
    return int(seed)


def generator(seed: Any, name: str = "seed") -> np.random.Generator:
    """A Generator from an int seed (a fresh PCG64 stream) or the Generator itself (consumed).

    Examples
    --------
    >>> generator(7).integers(100) == generator(7).integers(100)
    np.True_
    """
    if isinstance(seed, np.random.Generator):
        return seed
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ParameterError(
            f"{name}: got {seed!r}; a non-negative integer or a numpy.random.Generator is required"
        )
    return np.random.default_rng(int(seed))
