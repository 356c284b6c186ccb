"""The one way ctlib compiles a hot loop: numba, cached on disk, or the caller's numpy reference.

Each compiled kernel keeps its plain-Python/numpy twin as the reference that the tests compare
it with bit for bit; :func:`compiled` returns ``None`` where numba is missing, and the caller
then runs the reference.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any

__all__ = ["compiled"]


@functools.cache
def compiled(func: Callable[..., Any]) -> Callable[..., Any] | None:
    """``numba.njit(cache=True, nogil=True)(func)``, built once per process; None without numba.

    ``cache=True`` keeps the machine code in numba's cache folder, so it is compiled once per
    machine and source version, not once per run; no ``fastmath``, so the result equals the
    reference's operation for operation.
    """
    try:
        import numba
    except ImportError:  # pragma: no cover - numba is a declared dependency
        return None
    return numba.njit(cache=True, nogil=True)(func)
