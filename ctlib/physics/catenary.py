"""Catenary of a cable hung between two supports: sag, arc length, end tension, stretch (sec:catenary).

A perfectly flexible cable of self-weight ``w`` [N/m] hung at horizontal tension ``T_h`` [N]
between supports a horizontal distance ``L`` [m] apart takes the shape
``y(x) = a (cosh(x/a) - 1)`` with ``a = T_h / w`` (eq:catenary). Everything here is written in
the dimensionless load ``u = w L / (2 T_h)``, which keeps the weightless limit ``w -> 0``
finite (zero sag, arc length ``L``, end tension ``T_h``) instead of dividing by zero.

All functions broadcast over numpy arrays.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ctlib.validation import check_finite, check_nonnegative, check_positive

__all__ = [
    "FIG_F1_CLEARANCE_M",
    "FIG_F1_SAG_LIMIT_M",
    "FIG_F1_SUPPORT_HEIGHT_M",
    "arc_length_m",
    "catenary_height_m",
    "elastic_stretch_m",
    "end_tension_n",
    "load_parameter",
    "sag_exact_m",
    "sag_floor_tension_n",
    "sag_parabolic_m",
    "taut_string_frequency_hz",
    "tension_for_sag_n",
]

#: Cable support height of the fig:f1 sag budget (paper fig:f1 caption). [m]
FIG_F1_SUPPORT_HEIGHT_M = 0.8
#: Ground-clearance budget below the cable in fig:f1 (paper fig:f1 caption). [m]
FIG_F1_CLEARANCE_M = 0.3
#: Sag limit of fig:f1, support height minus clearance. [m]
FIG_F1_SAG_LIMIT_M = FIG_F1_SUPPORT_HEIGHT_M - FIG_F1_CLEARANCE_M

# Bisection halvings of the inverse solver. The bracket [0, 4 s/L] is at most a factor
# ~2 s/L / ln(s/L) wider than the root, so 2**-80 leaves it at machine accuracy for any sag
# below 1e4 spans (far beyond any cable that clears the ground).
_BISECTIONS = 80


def _inputs(
    tension_h_n: ArrayLike, weight_n_per_m: ArrayLike, span_m: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    t = check_positive("tension_h_n", tension_h_n, unit="N")
    w = check_nonnegative("weight_n_per_m", weight_n_per_m, unit="N/m")
    span = check_positive("span_m", span_m, unit="m")
    return t, w, span


def _out(x: NDArray[np.float64]) -> NDArray[np.float64] | float:
    return float(x) if np.ndim(x) == 0 else x


def load_parameter(
    tension_h_n: ArrayLike, weight_n_per_m: ArrayLike, span_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Dimensionless load u = w L / (2 T_h), the half-span over the catenary parameter.

    The parabolic sag is accurate to about ``u**2 / 12``; the paper quotes it as good to 1 %
    for ``u < 0.3``.

    Parameters
    ----------
    tension_h_n : array_like
        Horizontal cable tension T_h, > 0. [N]
    weight_n_per_m : array_like
        Cable self-weight per metre w, >= 0. [N/m]
    span_m : array_like
        Horizontal distance between the supports L, > 0. [m]

    Returns
    -------
    float or numpy.ndarray
        u. [-]
    """
    t, w, span = _inputs(tension_h_n, weight_n_per_m, span_m)
    return _out(w * span / (2 * t))


def _sag_ratio(u: NDArray[np.float64]) -> NDArray[np.float64]:
    # Exact over parabolic sag, 2 (cosh u - 1) / u^2 = 4 sinh^2(u/2) / u^2 (>= 1). Below
    # u = 1e-3 its series 1 + u^2/12 is exact to double precision, which also covers the
    # removable singularity at u = 0 (weightless cable) and tiny weights that would underflow.
    small = u < 1e-3
    safe = np.where(small, 1.0, u)
    with np.errstate(over="ignore"):
        ratio = (2 * np.sinh(safe / 2) / safe) ** 2
    return np.where(small, 1 + u**2 / 12, ratio)


def _sag_over_half_span(u: NDArray[np.float64]) -> NDArray[np.float64]:
    # s / (L/2) = (cosh u - 1) / u as a function of u = L / (2a): the inverse solver's map
    return 0.5 * u * _sag_ratio(u)


def sag_exact_m(
    tension_h_n: ArrayLike, weight_n_per_m: ArrayLike, span_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Exact midspan sag of the catenary.

    Implements eq:sag-exact, s = a (cosh(L / 2a) - 1) with a = T_h / w, evaluated as the
    parabolic sag w L**2 / (8 T_h) times the ratio 2 (cosh u - 1) / u**2, so that ``w = 0``
    gives exactly 0. A sag too large for double precision comes back as ``inf`` (a cable
    that slack lies on the ground anyway).

    Parameters
    ----------
    tension_h_n : array_like
        Horizontal cable tension T_h, > 0. [N]
    weight_n_per_m : array_like
        Cable self-weight per metre w, >= 0. [N/m]
    span_m : array_like
        Support spacing L, > 0. [m]

    Returns
    -------
    float or numpy.ndarray
        Midspan sag s. [m]
    """
    t, w, span = _inputs(tension_h_n, weight_n_per_m, span_m)
    u = w * span / (2 * t)
    # parabolic sag times the exact/parabolic ratio: never below the parabola, 0 for w = 0
    with np.errstate(invalid="ignore"):
        return _out(w * span**2 / (8 * t) * _sag_ratio(u))


def sag_parabolic_m(
    tension_h_n: ArrayLike, weight_n_per_m: ArrayLike, span_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Parabolic (shallow-cable) midspan sag.

    Implements eq:sag-parabolic, s = w L**2 / (8 T_h). It is the first term of the exact sag
    in powers of u and always slightly below it.

    Parameters
    ----------
    tension_h_n, weight_n_per_m, span_m : array_like
        As in :func:`sag_exact_m`. [N], [N/m], [m]

    Returns
    -------
    float or numpy.ndarray
        Midspan sag. [m]
    """
    t, w, span = _inputs(tension_h_n, weight_n_per_m, span_m)
    return _out(w * span**2 / (8 * t))


def catenary_height_m(
    x_m: ArrayLike, tension_h_n: ArrayLike, weight_n_per_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Height of the cable above its lowest point at horizontal distance x from it.

    Implements eq:catenary, y(x) = a (cosh(x/a) - 1), a = T_h / w (0 for a weightless cable).

    Parameters
    ----------
    x_m : array_like
        Horizontal distance from the lowest point (midspan for level supports). [m]
    tension_h_n : array_like
        Horizontal tension T_h, > 0. [N]
    weight_n_per_m : array_like
        Self-weight w, >= 0. [N/m]

    Returns
    -------
    float or numpy.ndarray
        y. [m]
    """
    x = np.abs(check_finite("x_m", x_m))
    t = check_positive("tension_h_n", tension_h_n, unit="N")
    w = check_nonnegative("weight_n_per_m", weight_n_per_m, unit="N/m")
    # y = (w x^2 / 2 T_h) times the same exact/parabolic ratio, with u' = w x / T_h
    u = w * x / t
    return _out(w * x**2 / (2 * t) * _sag_ratio(u))


def arc_length_m(
    tension_h_n: ArrayLike, weight_n_per_m: ArrayLike, span_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Length of cable between the supports, 2 a sinh(L / 2a) = L sinh(u) / u.

    Parameters
    ----------
    tension_h_n, weight_n_per_m, span_m : array_like
        As in :func:`sag_exact_m`. [N], [N/m], [m]

    Returns
    -------
    float or numpy.ndarray
        Arc length, >= L (= L for a weightless cable). [m]
    """
    t, w, span = _inputs(tension_h_n, weight_n_per_m, span_m)
    u = w * span / (2 * t)
    small = u < 1e-3
    with np.errstate(over="ignore"):
        ratio = np.where(small, 1 + u**2 / 6, np.sinh(u) / np.where(small, 1.0, u))
    return _out(span * ratio)


def end_tension_n(
    tension_h_n: ArrayLike, weight_n_per_m: ArrayLike, span_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Cable tension at a support, T_h cosh(L / 2a) = T_h + w s.

    Parameters
    ----------
    tension_h_n, weight_n_per_m, span_m : array_like
        As in :func:`sag_exact_m`. [N], [N/m], [m]

    Returns
    -------
    float or numpy.ndarray
        Tension along the cable at the support, >= T_h. [N]
    """
    t, w, span = _inputs(tension_h_n, weight_n_per_m, span_m)
    with np.errstate(over="ignore"):
        return _out(t * np.cosh(w * span / (2 * t)))


def elastic_stretch_m(
    tension_n: ArrayLike, length_m: ArrayLike, axial_stiffness_n: ArrayLike
) -> NDArray[np.float64] | float:
    """Elastic elongation of a cable length under a tension (Hooke's law), dL = T L / (EA).

    Parameters
    ----------
    tension_n : array_like
        Cable tension, >= 0. [N]
    length_m : array_like
        Unstretched cable length, > 0. [m]
    axial_stiffness_n : array_like
        Axial stiffness EA of the rope, > 0. [N]

    Returns
    -------
    float or numpy.ndarray
        Elongation. [m]
    """
    t = check_nonnegative("tension_n", tension_n, unit="N")
    length = check_positive("length_m", length_m, unit="m")
    ea = check_positive("axial_stiffness_n", axial_stiffness_n, unit="N")
    return _out(t * length / ea)


def sag_floor_tension_n(
    weight_n_per_m: ArrayLike,
    span_m: ArrayLike,
    sag_limit_m: ArrayLike = FIG_F1_SAG_LIMIT_M,
    *,
    exact: bool = False,
) -> NDArray[np.float64] | float:
    """Minimum horizontal tension that keeps the midspan sag within a limit.

    The paper's closed form (fig:f1 caption) inverts the parabolic sag,
    T_min = w L**2 / (8 s_max); ``exact=True`` inverts the exact catenary instead
    (:func:`tension_for_sag_n`), which asks for slightly more tension.

    Parameters
    ----------
    weight_n_per_m : array_like
        Self-weight, >= 0 (0 needs no tension). [N/m]
    span_m : array_like
        Span, > 0. [m]
    sag_limit_m : array_like
        Allowed midspan sag s_max, > 0; default 0.5 m (0.8 m support - 0.3 m clearance). [m]
    exact : bool
        Invert the exact catenary rather than the parabola.

    Returns
    -------
    float or numpy.ndarray
        T_min. [N]
    """
    if exact:
        return tension_for_sag_n(sag_limit_m, weight_n_per_m, span_m)
    w = check_nonnegative("weight_n_per_m", weight_n_per_m, unit="N/m")
    span = check_positive("span_m", span_m, unit="m")
    s = check_positive("sag_limit_m", sag_limit_m, unit="m")
    return _out(w * span**2 / (8 * s))


def tension_for_sag_n(
    sag_m: ArrayLike, weight_n_per_m: ArrayLike, span_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Horizontal tension at which the exact catenary sags by exactly ``sag_m``.

    Inverts eq:sag-exact. With z = L / (2a) the sag reads s = (L/2) (cosh z - 1) / z, an
    increasing function of z bounded below by (L/2) z/2, so the root lies in [0, 4 s / L];
    it is found by vectorised bisection and T_h = w L / (2 z).

    Parameters
    ----------
    sag_m : array_like
        Target midspan sag, > 0. [m]
    weight_n_per_m : array_like
        Self-weight, >= 0 (0 gives 0: a weightless cable needs no tension). [N/m]
    span_m : array_like
        Span, > 0. [m]

    Returns
    -------
    float or numpy.ndarray
        T_h. [N]
    """
    s = check_positive("sag_m", sag_m, unit="m")
    w = check_nonnegative("weight_n_per_m", weight_n_per_m, unit="N/m")
    span = check_positive("span_m", span_m, unit="m")
    s, w, span = np.broadcast_arrays(s, w, span)
    target = 2 * s / span
    lo = np.zeros_like(target)
    hi = 2 * target
    for _ in range(_BISECTIONS):
        mid = 0.5 * (lo + hi)
        above = _sag_over_half_span(mid) > target
        hi = np.where(above, mid, hi)
        lo = np.where(above, lo, mid)
    z = 0.5 * (lo + hi)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(w > 0, w * span / (2 * np.where(z > 0, z, 1.0)), 0.0)
    return _out(t)


def taut_string_frequency_hz(
    tension_n: ArrayLike, mass_kg_per_m: ArrayLike, span_m: ArrayLike, mode: ArrayLike = 1
) -> NDArray[np.float64] | float:
    """Natural frequency of transverse vibration of a taut cable, f_n = n / (2L) sqrt(T / mu).

    Valid when the sag is small (u << 1); used for the galloping and resonance checks.

    Parameters
    ----------
    tension_n : array_like
        Cable tension, > 0. [N]
    mass_kg_per_m : array_like
        Linear mass mu, > 0. [kg/m]
    span_m : array_like
        Span, > 0. [m]
    mode : array_like
        Mode number n, >= 1. [-]

    Returns
    -------
    float or numpy.ndarray
        f_n. [Hz]
    """
    t = check_positive("tension_n", tension_n, unit="N")
    mu = check_positive("mass_kg_per_m", mass_kg_per_m, unit="kg/m")
    span = check_positive("span_m", span_m, unit="m")
    n = check_positive("mode", mode)
    return _out(n / (2 * span) * np.sqrt(t / mu))
