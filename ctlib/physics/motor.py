"""Continuous and peak motor power of the Main Unit winch (sec:motor, tab:motor, fig:f3).

The motor has to absorb the peak pull, not the day-averaged one: eq:power sizes a
continuous rating from the P50 draft and a peak rating from the P90 draft, both at the
loaded carriage speed and through the one-way drivetrain chain.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from ctlib.constants import KMH_PER_MS
from ctlib.errors import ParameterError
from ctlib.physics.drivetrain import PRESETS, one_way_efficiency
from ctlib.validation import as_scalar, check_nonnegative, check_unit_interval

__all__ = [
    "KMH_PER_MS",
    "MOTOR_SPEED_KMH",
    "REFERENCE_P50_DRAFT_N",
    "REFERENCE_P90_DRAFT_N",
    "implement_motor_power",
    "motor_power_w",
    "motor_table",
]

#: Loaded carriage speed for motor sizing and fig:f3 (tab:motor; decision D-50). [km/h]
MOTOR_SPEED_KMH = 1.5
#: Codesigned reference draft: P50 sizes the continuous rating, P90 the peak (tab:motor). [N]
REFERENCE_P50_DRAFT_N = 1800.0
REFERENCE_P90_DRAFT_N = 3000.0


def motor_power_w(
    force_n: ArrayLike, speed_kmh: ArrayLike, efficiency: ArrayLike
) -> NDArray[np.float64] | float:
    """Electrical motor power to pull a force at a speed through the drivetrain, P = F v / eta.

    Implements eq:power (continuous with the P50 draft, peak with the P90 draft).

    Parameters
    ----------
    force_n : array_like
        Cable pull (implement draft), >= 0. [N]
    speed_kmh : array_like
        Carriage speed, >= 0. [km/h]
    efficiency : array_like
        One-way drivetrain efficiency, in (0, 1]. [-]

    Returns
    -------
    float or numpy.ndarray
        P. [W]
    """
    f = check_nonnegative("force_n", force_n, unit="N")
    v = check_nonnegative("speed_kmh", speed_kmh, unit="km/h")
    eta = check_unit_interval("efficiency", efficiency)
    p = f * (v / KMH_PER_MS) / eta
    return float(p) if np.ndim(p) == 0 else p


def _efficiencies(presets: tuple[str, ...], printed: bool) -> dict[str, float]:
    if not presets:
        raise ParameterError("presets: at least one drivetrain preset is required")
    return {p: one_way_efficiency(p, printed=printed) for p in presets}


def _speed(speed_kmh: float) -> float:
    """The one carriage speed of a table, a single number >= 0 [km/h]."""
    return as_scalar("speed_kmh", check_nonnegative("speed_kmh", speed_kmh, unit="km/h"))


def motor_table(
    continuous_force_n: float = REFERENCE_P50_DRAFT_N,
    peak_force_n: float = REFERENCE_P90_DRAFT_N,
    speed_kmh: float = MOTOR_SPEED_KMH,
    presets: tuple[str, ...] = PRESETS,
    *,
    printed: bool = True,
) -> pd.DataFrame:
    """tab:motor: continuous and peak motor power of the reference at each drivetrain preset.

    Parameters
    ----------
    continuous_force_n, peak_force_n : float
        Draft for the continuous (P50, 1800 N) and the peak (P90, 3000 N) rating, single
        numbers >= 0. [N]
    speed_kmh : float
        Carriage speed, a single number >= 0; default 1.5 km/h. [km/h]
    presets : tuple of str
        Drivetrain presets.
    printed : bool
        Use the printed chain products 0.50 / 0.74 (default, as the paper) or the exact ones.

    Returns
    -------
    pandas.DataFrame
        Index preset; columns ``eta``, ``continuous_kw``, ``peak_kw``.
    """
    cont_n = as_scalar(
        "continuous_force_n", check_nonnegative("continuous_force_n", continuous_force_n, unit="N")
    )
    peak_n = as_scalar("peak_force_n", check_nonnegative("peak_force_n", peak_force_n, unit="N"))
    v_kmh = _speed(speed_kmh)
    eta = _efficiencies(presets, printed)
    etas = np.array(list(eta.values()))
    return pd.DataFrame(
        {
            "eta": etas,
            "continuous_kw": np.asarray(motor_power_w(cont_n, v_kmh, etas)) / 1e3,
            "peak_kw": np.asarray(motor_power_w(peak_n, v_kmh, etas)) / 1e3,
        },
        index=pd.Index(list(eta), name="preset"),
    )


def implement_motor_power(
    drafts: pd.DataFrame,
    speed_kmh: float = MOTOR_SPEED_KMH,
    presets: tuple[str, ...] = PRESETS,
    *,
    printed: bool = True,
) -> pd.DataFrame:
    """Continuous (P50) and peak (P90) motor power of each implement at each preset (fig:f3).

    Parameters
    ----------
    drafts : pandas.DataFrame
        Indexed by implement, with columns ``p50_n`` and ``p90_n`` (e.g.
        ``ctlib.soil.draft_percentiles(sampler="violin")``). [N]
    speed_kmh : float
        Carriage speed, the same for both ratings, a single number >= 0 (decision D-50). [km/h]
    presets : tuple of str
        Drivetrain presets.
    printed : bool
        Printed (0.50 / 0.74, default) or exact chain products.

    Returns
    -------
    pandas.DataFrame
        Long table: columns ``implement``, ``preset``, ``eta``, ``continuous_kw``, ``peak_kw``.
    """
    if not isinstance(drafts, pd.DataFrame):
        raise ParameterError(
            f"drafts: expected a DataFrame with columns p50_n and p90_n in N, "
            f"got {type(drafts).__name__}"
        )
    missing = [c for c in ("p50_n", "p90_n") if c not in drafts.columns]
    if missing:
        raise ParameterError(f"drafts: missing column(s) {missing}; need p50_n and p90_n in N")
    v_kmh = _speed(speed_kmh)
    eta = _efficiencies(presets, printed)
    etas = np.array(list(eta.values()))[None, :]  # presets along the second axis
    p50 = check_nonnegative("drafts['p50_n']", drafts["p50_n"].to_numpy(), unit="N")[:, None]
    p90 = check_nonnegative("drafts['p90_n']", drafts["p90_n"].to_numpy(), unit="N")[:, None]
    cont = np.asarray(motor_power_w(p50, v_kmh, etas)) / 1e3
    peak = np.asarray(motor_power_w(p90, v_kmh, etas)) / 1e3
    n_imp, n_pre = cont.shape
    return pd.DataFrame(
        {
            "implement": np.repeat(drafts.index.to_numpy(), n_pre),
            "preset": np.tile(list(eta), n_imp),
            "eta": np.tile(etas[0], n_imp),
            "continuous_kw": cont.ravel(),
            "peak_kw": peak.ravel(),
        }
    )
