"""Tension balance between draft and sag: the operating regime of the cable (sec:tension-balance).

The carriage's depth wheel, not the cable, sets the tilling depth; the cable only has to
carry the draft and stay clear of the crop. When the draft alone pulls the cable taut enough
the operation is *draft-bound* and both ends see about the draft. When it does not, the Main
Unit over-tensions the cable until the sag fits the clearance budget (*sag-bound*) and the
Anchor sees that larger tension. The solver follows spec models §5 (decision D-24).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from ctlib.errors import ParameterError
from ctlib.physics.catenary import sag_exact_m, tension_for_sag_n
from ctlib.validation import check_nonnegative, check_positive

__all__ = [
    "CABLE_BORNE_WEIGHT_N",
    "MIN_CLEARANCE_M",
    "SUPPORT_HEIGHT_M",
    "TensionBalance",
    "effective_weight_n_per_m",
    "sag_bound_threshold_n",
    "tension_balance",
]

#: Cable support height of fig:f2 (paper sec:tension-balance). [m]
SUPPORT_HEIGHT_M = 1.5
#: Minimum clearance between the cable and the ground or crop [orig; decision D-24]. [m]
MIN_CLEARANCE_M = 0.10
#: Carriage weight carried by the cable, smeared along the span [orig; decision D-24]. [N]
CABLE_BORNE_WEIGHT_N = 200.0

# A zero draft still leaves the cable under some tension; 1 N keeps the catenary defined.
_MIN_TENSION_N = 1.0


@dataclass(frozen=True)
class TensionBalance:
    """Result of :func:`tension_balance`, one entry per operating point (arrays broadcast).

    Attributes
    ----------
    sag_bound : numpy.ndarray of bool
        True where the sag, not the draft, sets the cable tension.
    tension_h_anchor_n, tension_h_winch_n : numpy.ndarray
        Horizontal tension at the Anchor and at the Main Unit winch. [N]
    tension_anchor_n, tension_winch_n : numpy.ndarray
        Resultant cable tension at each end, hypot(T_h, V). [N]
    vertical_n : numpy.ndarray
        Vertical end reaction V = w_eff L / 2 (half the cable and carriage weight). [N]
    end_angle_deg : numpy.ndarray
        Cable angle below the horizontal at the Anchor, atan2(V, T_h,anchor). [deg]
    sag_m : numpy.ndarray
        Midspan sag at the Anchor's horizontal tension. [m]
    clearance_m : numpy.ndarray
        Height of the cable above the ground at midspan, h_p - sag. [m]
    """

    sag_bound: NDArray[np.bool_]
    tension_h_anchor_n: NDArray[np.float64]
    tension_h_winch_n: NDArray[np.float64]
    tension_anchor_n: NDArray[np.float64]
    tension_winch_n: NDArray[np.float64]
    vertical_n: NDArray[np.float64]
    end_angle_deg: NDArray[np.float64]
    sag_m: NDArray[np.float64]
    clearance_m: NDArray[np.float64]

    @property
    def regime(self) -> NDArray[np.str_]:
        """``"sag-bound"`` or ``"draft-bound"`` per operating point."""
        return np.where(self.sag_bound, "sag-bound", "draft-bound")

    def to_frame(self) -> pd.DataFrame:
        """Flat table of the results (1-d inputs), with the regime as text."""
        data = {f.name: np.ravel(getattr(self, f.name)) for f in fields(self)}
        data["regime"] = np.ravel(self.regime)
        return pd.DataFrame(data)


def effective_weight_n_per_m(
    weight_n_per_m: ArrayLike, span_m: ArrayLike, cable_borne_weight_n: ArrayLike
) -> NDArray[np.float64]:
    """Cable self-weight plus the cable-borne carriage weight smeared over the span, w + F_iw / L.

    Parameters
    ----------
    weight_n_per_m : array_like
        Rope self-weight, >= 0. [N/m]
    span_m : array_like
        Span, > 0. [m]
    cable_borne_weight_n : array_like
        Share of the carriage weight hanging on the cable, >= 0. [N]

    Returns
    -------
    numpy.ndarray
        w_eff. [N/m]
    """
    w = check_nonnegative("weight_n_per_m", weight_n_per_m, unit="N/m")
    span = check_positive("span_m", span_m, unit="m")
    f_iw = check_nonnegative("cable_borne_weight_n", cable_borne_weight_n, unit="N")
    return w + f_iw / span


def _budget(support_height_m: ArrayLike, min_clearance_m: ArrayLike) -> NDArray[np.float64]:
    h_p = check_positive("support_height_m", support_height_m, unit="m")
    c_min = check_nonnegative("min_clearance_m", min_clearance_m, unit="m")
    budget = h_p - c_min
    if np.any(budget <= 0):
        bad = np.broadcast_arrays(h_p, c_min)
        i = np.argmax(np.ravel(budget <= 0))
        raise ParameterError(
            f"min_clearance_m: value {np.ravel(bad[1])[i]:g} m must be below the support height "
            f"{np.ravel(bad[0])[i]:g} m (the sag budget h_p - c_min must be positive)"
        )
    return budget


def sag_bound_threshold_n(
    weight_n_per_m: ArrayLike,
    span_m: ArrayLike,
    support_height_m: ArrayLike = SUPPORT_HEIGHT_M,
    min_clearance_m: ArrayLike = MIN_CLEARANCE_M,
    cable_borne_weight_n: ArrayLike = CABLE_BORNE_WEIGHT_N,
) -> NDArray[np.float64] | float:
    """Draft below which the operation is sag-bound: the tension whose exact sag fills the budget.

    Parameters
    ----------
    weight_n_per_m : array_like
        Rope self-weight. [N/m]
    span_m : array_like
        Span. [m]
    support_height_m, min_clearance_m : array_like
        Cable support height h_p and minimum clearance c_min; budget = h_p - c_min. [m]
    cable_borne_weight_n : array_like
        Carriage weight carried by the cable. [N]

    Returns
    -------
    float or numpy.ndarray
        T_sag(budget). [N]
    """
    w_eff = effective_weight_n_per_m(weight_n_per_m, span_m, cable_borne_weight_n)
    return tension_for_sag_n(_budget(support_height_m, min_clearance_m), w_eff, span_m)


def tension_balance(
    draft_n: ArrayLike,
    weight_n_per_m: ArrayLike,
    span_m: ArrayLike,
    support_height_m: ArrayLike = SUPPORT_HEIGHT_M,
    min_clearance_m: ArrayLike = MIN_CLEARANCE_M,
    cable_borne_weight_n: ArrayLike = CABLE_BORNE_WEIGHT_N,
) -> TensionBalance:
    """Classify each operating point as draft-bound or sag-bound and report both end tensions.

    Implements sec:tension-balance as specified in spec models §5: with
    w_eff = w + F_iw / L, budget = h_p - c_min and T_d = max(F_d, 1 N),

    * draft-bound if sag_exact(T_d, w_eff, L) <= budget: T_h,anchor = T_h,winch = T_d;
    * sag-bound otherwise: T_h,anchor solves sag_exact = budget and the winch additionally
      pulls the draft, T_h,winch = T_h,anchor + F_d.

    The Anchor's tension is continuous across the switch; the winch's is not (it jumps by F_d,
    the spec's book-keeping of the over-tensioning winch).

    Parameters
    ----------
    draft_n : array_like
        Implement draft F_d, >= 0. [N]
    weight_n_per_m : array_like
        Rope self-weight w, >= 0. [N/m]
    span_m : array_like
        Span L, > 0. [m]
    support_height_m : array_like
        Cable support height h_p; default 1.5 m (fig:f2). [m]
    min_clearance_m : array_like
        Minimum clearance c_min, below h_p; default 0.10 m. [m]
    cable_borne_weight_n : array_like
        Carriage weight carried by the cable F_iw; default 200 N. [N]

    Returns
    -------
    TensionBalance
    """
    f_d = check_nonnegative("draft_n", draft_n, unit="N")
    w_eff = effective_weight_n_per_m(weight_n_per_m, span_m, cable_borne_weight_n)
    span = check_positive("span_m", span_m, unit="m")
    budget = _budget(support_height_m, min_clearance_m)
    h_p = np.asarray(support_height_m, dtype=float)
    f_d, w_eff, span, budget, h_p = np.broadcast_arrays(f_d, w_eff, span, budget, h_p)
    t_d = np.maximum(f_d, _MIN_TENSION_N)
    sag_bound = np.asarray(sag_exact_m(t_d, w_eff, span)) > budget
    # the inverse catenary is solved only where the sag, not the draft, sets the tension
    t_sag = np.array(t_d, dtype=float)
    if sag_bound.any():
        t_sag[sag_bound] = tension_for_sag_n(budget[sag_bound], w_eff[sag_bound], span[sag_bound])
    t_h_anchor = np.where(sag_bound, t_sag, t_d)
    t_h_winch = np.where(sag_bound, t_sag + f_d, t_d)
    vertical = 0.5 * w_eff * span
    sag = np.asarray(sag_exact_m(t_h_anchor, w_eff, span))
    return TensionBalance(
        sag_bound=sag_bound,
        tension_h_anchor_n=t_h_anchor,
        tension_h_winch_n=t_h_winch,
        tension_anchor_n=np.hypot(t_h_anchor, vertical),
        tension_winch_n=np.hypot(t_h_winch, vertical),
        vertical_n=vertical,
        end_angle_deg=np.degrees(np.arctan2(vertical, t_h_anchor)),
        sag_m=sag,
        clearance_m=h_p - sag,
    )
