"""Boundary checks shared by every sub-model.

All public model functions validate their physical inputs with these helpers, so that a bad
value raises :class:`ctlib.errors.ParameterError` naming the argument, the offending value and
the allowed range, instead of propagating a silent NaN or a wrong answer.
"""

from __future__ import annotations

import math
import numbers
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ctlib.errors import ParameterError

__all__ = [
    "as_float_array",
    "broadcast_shapes_named",
    "check_finite",
    "check_in_range",
    "check_integer",
    "check_nonnegative",
    "check_positive",
    "check_scalar",
    "check_unit_interval",
]


def _describe(values: NDArray[np.float64]) -> str:
    """Short text for an offending value or array (first bad entry)."""
    if values.ndim == 0:
        return repr(float(values))
    return f"array of shape {values.shape}"


def _to_float(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Type checks and conversion to float64, without the NaN check (callers do it)."""
    if isinstance(value, (str, bytes, bool, np.bool_)):
        raise ParameterError(f"{name}: expected a number or an array of numbers, got {value!r}")
    if not isinstance(value, (numbers.Number, np.ndarray, list, tuple)):
        raise ParameterError(
            f"{name}: expected a number or an array of numbers, got {type(value).__name__}"
        )
    arr = np.asarray(value)
    if arr.dtype == object or arr.dtype.kind not in "iuf":
        raise ParameterError(f"{name}: expected numeric values, got dtype {arr.dtype}")
    return arr.astype(np.float64, copy=False)


def _raise_if_nan(name: str, arr: NDArray[np.float64]) -> None:
    if np.isnan(arr).any():
        bad = "NaN" if arr.ndim == 0 else f"NaN at index {np.argwhere(np.isnan(arr))[0].tolist()}"
        raise ParameterError(f"{name}: got {bad}; a finite number is required")


def _raise_if_not_finite(name: str, arr: NDArray[np.float64]) -> None:
    _raise_if_nan(name, arr)
    if not np.isfinite(arr).all():
        raise ParameterError(f"{name}: got {_describe(arr)} with infinite entries; must be finite")


def as_float_array(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Convert ``value`` to a float array, rejecting non-numeric input and NaN.

    Parameters
    ----------
    name : str
        Argument name used in the error message.
    value : array_like
        Scalar or array of numbers. Booleans and strings are rejected.

    Returns
    -------
    numpy.ndarray
        ``float64`` array (0-d for a scalar).
    """
    arr = _to_float(name, value)
    _raise_if_nan(name, arr)
    return arr


def check_finite(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Return ``value`` as a float array after checking it is finite (no NaN, no inf)."""
    arr = _to_float(name, value)
    _raise_if_not_finite(name, arr)
    return arr


def check_in_range(
    name: str,
    value: ArrayLike,
    lower: float | None = None,
    upper: float | None = None,
    *,
    lower_inclusive: bool = True,
    upper_inclusive: bool = True,
    unit: str = "",
) -> NDArray[np.float64]:
    """Check every entry of ``value`` is finite and lies in the interval; return it as floats.

    Parameters
    ----------
    name : str
        Argument name for the message.
    value : array_like
        Values to check.
    lower, upper : float, optional
        Interval bounds; ``None`` means unbounded on that side.
    lower_inclusive, upper_inclusive : bool
        Whether the bounds themselves are allowed.
    unit : str
        Unit printed in the message.

    Raises
    ------
    ParameterError
        Naming the argument, the first offending value and the allowed interval.
    """
    arr = _to_float(name, value)
    # One pass in the common case: comparisons are False for NaN, and finite bounds on both
    # sides exclude infinities too; the diagnosis below runs only when something failed.
    if lower is not None and upper is not None and np.isfinite(lower) and np.isfinite(upper):
        ok = (arr >= lower) if lower_inclusive else (arr > lower)
        ok &= (arr <= upper) if upper_inclusive else (arr < upper)
    else:
        ok = np.isfinite(arr)
        if lower is not None:
            ok &= (arr >= lower) if lower_inclusive else (arr > lower)
        if upper is not None:
            ok &= (arr <= upper) if upper_inclusive else (arr < upper)
    if ok.all():
        return arr
    _raise_if_not_finite(name, arr)
    bad = float(arr[~ok].flat[0]) if arr.ndim else float(arr)
    left = "[" if lower_inclusive else "("
    right = "]" if upper_inclusive else ")"
    lo = "-inf" if lower is None else f"{lower:g}"
    hi = "inf" if upper is None else f"{upper:g}"
    u = f" {unit}" if unit and unit != "-" else ""
    where = "" if arr.ndim == 0 else " (in an array)"
    raise ParameterError(
        f"{name}: value {bad:g}{u}{where} is outside the allowed range {left}{lo}, {hi}{right}{u}"
    )


def check_positive(name: str, value: ArrayLike, unit: str = "") -> NDArray[np.float64]:
    """Check ``value > 0`` everywhere."""
    return check_in_range(name, value, 0.0, None, lower_inclusive=False, unit=unit)


def check_nonnegative(name: str, value: ArrayLike, unit: str = "") -> NDArray[np.float64]:
    """Check ``value >= 0`` everywhere."""
    return check_in_range(name, value, 0.0, None, unit=unit)


def check_unit_interval(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Check an efficiency-like quantity lies in (0, 1]."""
    return check_in_range(name, value, 0.0, 1.0, lower_inclusive=False)


def broadcast_shapes_named(arrays: dict[str, NDArray[np.float64]]) -> tuple[int, ...]:
    """Common broadcast shape of named arrays, or a clear error naming the incompatible ones."""
    shapes = {k: np.shape(v) for k, v in arrays.items()}
    try:
        return np.broadcast_shapes(*shapes.values())
    except ValueError:
        non_scalar = {k: s for k, s in shapes.items() if s != ()}
        listing = ", ".join(f"{k} {s}" for k, s in non_scalar.items())
        raise ParameterError(
            f"array parameters have incompatible shapes that do not broadcast: {listing}"
        ) from None


class ParameterSet:
    """Base of :class:`ctlib.params.ReferenceParams`.

    This module recognises a parameter set by it without importing :mod:`ctlib.params`
    (which imports this module).
    """

    __slots__ = ()


def check_params(name: str, value: object) -> None:
    """Raise :class:`ParameterError` unless ``value`` is a :class:`ctlib.params.ReferenceParams`.

    Models read many fields of the parameter set; a dict, a DataFrame or ``None`` would fail deep
    inside with an ``AttributeError`` that does not name the argument.
    """
    if not isinstance(value, ParameterSet):
        raise ParameterError(
            f"{name}: expected a ctlib.params.ReferenceParams (build one with "
            f"ctlib.params.reference(**overrides)), got {type(value).__name__}"
        )


def guard_params(namespace: dict[str, Any]) -> None:
    """Make every public function of a module check its ``params``/``p`` argument.

    Called at the end of a model module with ``globals()``: each function of ``__all__`` that
    takes a ``params`` or ``p`` argument is wrapped so that anything but a
    :class:`ctlib.params.ReferenceParams` (``None`` allowed where it is the default) raises a
    :class:`ParameterError` naming the argument, before any field is read.
    """
    import functools
    import inspect

    wrapped: dict[int, Any] = {}
    for name in namespace.get("__all__", ()):
        func = namespace.get(name)
        if not inspect.isfunction(func) or getattr(func, "__wrapped__", None) is not None:
            continue
        sig = inspect.signature(func)
        guarded = [n for n in ("params", "p") if n in sig.parameters]
        if not guarded:
            continue

        def make(func: Any = func, sig: Any = sig, guarded: list[str] = guarded) -> Any:
            @functools.wraps(func)
            def wrapper(*args: Any, **kwargs: Any) -> Any:
                try:
                    bound = sig.bind_partial(*args, **kwargs)
                except TypeError:
                    return func(*args, **kwargs)  # let Python report the bad call itself
                for arg in guarded:
                    value = bound.arguments.get(arg)
                    if arg in bound.arguments and not (
                        value is None and sig.parameters[arg].default is None
                    ):
                        check_params(arg, value)
                return func(*args, **kwargs)

            return wrapper

        namespace[name] = make()
        wrapped[id(func)] = namespace[name]
    # module-level tables of functions (e.g. variants.TRANSFORMS) point at the guarded ones too
    for value in list(namespace.values()):
        if isinstance(value, dict):
            for key, item in list(value.items()):
                if id(item) in wrapped:
                    value[key] = wrapped[id(item)]


def as_scalar(name: str, value: ArrayLike) -> float:
    """``value`` (already checked) as a Python float.

    A :class:`ParameterError` naming ``name`` when it is an array of another shape than a
    single number (a function that takes one value must not fail inside numpy with "only
    0-dimensional arrays can be converted").
    """
    arr = np.asarray(value)
    if arr.ndim != 0 and arr.size != 1:
        raise ParameterError(f"{name}: expected a single number, got an array of shape {arr.shape}")
    return float(arr.reshape(()))


def check_scalar(
    name: str,
    value: object,
    lower: float,
    upper: float | None = None,
    *,
    lower_inclusive: bool = True,
    unit: str = "",
) -> float:
    """Check ``value`` is one finite number in ``[lower, upper]`` and return it as a float.

    ``(lower, upper]`` when ``lower_inclusive`` is false; no upper bound when ``upper`` is
    None. A plain Python float inside the interval returns at once (the battery dispatch and
    the envelope sweeps call this per site-year); anything else takes the full checks of
    :func:`check_in_range` and ``as_scalar``.

    Raises
    ------
    ParameterError
        Naming ``name``, the value and the allowed range, or the shape of an array (empty
        included) given where one number is expected.
    """
    if type(value) is float and math.isfinite(value):
        above = value >= lower if lower_inclusive else value > lower
        if above and (upper is None or value <= upper):
            return value
    checked = check_in_range(name, value, lower, upper, lower_inclusive=lower_inclusive, unit=unit)
    return as_scalar(name, checked)


def check_integer(
    name: str, value: object, lower: int | None = None, upper: int | None = None
) -> int:
    """Check ``value`` is an integer (a count, an index, a grid size) in ``[lower, upper]``.

    Python and numpy integers (and a 0-d integer array) are accepted; booleans, floats
    (``2.0`` included: a count is not a measurement), strings, ``None`` and arrays of another
    shape are refused. Give ``upper`` wherever the work grows with the value, so that a huge
    count is refused before any work is done.

    Returns
    -------
    int
        ``value`` as a Python int.

    Raises
    ------
    ParameterError
        Naming the argument, the value received and the allowed range.
    """
    lo = "-inf" if lower is None else f"{lower:d}"
    hi = "inf" if upper is None else f"{upper:d}"
    interval = f"[{lo}, {hi}]"
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        if isinstance(value, np.ndarray):
            got = f"an array of shape {value.shape}"
        elif value is None or isinstance(value, (numbers.Number, str)):
            got = repr(value)
        else:
            got = type(value).__name__
        raise ParameterError(f"{name}: expected an integer in {interval}, got {got}")
    n = int(value)
    if (lower is not None and n < lower) or (upper is not None and n > upper):
        shown = f"{n}" if abs(n) < 10**15 else f"about {'-' if n < 0 else ''}2^{n.bit_length() - 1}"
        raise ParameterError(f"{name}: value {shown} is outside the allowed range {interval}")
    return n
