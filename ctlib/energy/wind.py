"""Small vertical-axis wind turbine (paper sec:pvwindbat; spec models §9)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ctlib.validation import check_in_range, check_nonnegative, check_positive

__all__ = [
    "AIR_DENSITY_KG_M3",
    "CUT_IN_M_S",
    "CUT_OUT_M_S",
    "POWER_COEFF",
    "RATED_POWER_W",
    "SWEPT_AREA_M2",
    "rated_speed_m_s",
    "wind_power_w",
]

RATED_POWER_W = 600.0
SWEPT_AREA_M2 = 2.0
POWER_COEFF = 0.30
CUT_IN_M_S = 2.5
CUT_OUT_M_S = 25.0
#: Air density [kg/m³]; the paper does not state it, ISA sea level chosen (D-18).
AIR_DENSITY_KG_M3 = 1.225


def wind_power_w(
    wind_m_s: ArrayLike,
    *,
    rated_power_w: float = RATED_POWER_W,
    swept_area_m2: float = SWEPT_AREA_M2,
    power_coeff: float = POWER_COEFF,
    cut_in_m_s: float = CUT_IN_M_S,
    cut_out_m_s: float = CUT_OUT_M_S,
    air_density_kg_m3: float = AIR_DENSITY_KG_M3,
) -> NDArray[np.float64]:
    """Electrical power of the turbine [W]: ``min(½ ρ A v³ C_p, P_rated)``.

    Inside [cut-in, cut-out], zero outside (paper sec:pvwindbat). Hub height = measurement height.

    Parameters
    ----------
    wind_m_s : array_like
        Wind speed [m/s].
    """
    v = check_nonnegative("wind_m_s", wind_m_s, "m/s")
    check_nonnegative("rated_power_w", rated_power_w, "W")
    check_positive("air_density_kg_m3", air_density_kg_m3, "kg/m3")
    check_positive("swept_area_m2", swept_area_m2, "m2")
    check_in_range("power_coeff", power_coeff, 0.0, 16 / 27)  # Betz limit
    check_in_range("cut_in_m_s", cut_in_m_s, 0.0, cut_out_m_s)
    p = np.minimum(0.5 * air_density_kg_m3 * swept_area_m2 * v**3 * power_coeff, rated_power_w)
    return np.where((v >= cut_in_m_s) & (v <= cut_out_m_s), p, 0.0)


def rated_speed_m_s(
    *,
    rated_power_w: float = RATED_POWER_W,
    swept_area_m2: float = SWEPT_AREA_M2,
    power_coeff: float = POWER_COEFF,
    air_density_kg_m3: float = AIR_DENSITY_KG_M3,
) -> float:
    """Wind speed at which the cubic curve reaches the nameplate [m/s] (paper ≈ 12 m/s)."""
    check_nonnegative("rated_power_w", rated_power_w, "W")
    check_positive("swept_area_m2", swept_area_m2, "m2")
    check_in_range("power_coeff", power_coeff, 0.0, 16 / 27, lower_inclusive=False)
    check_positive("air_density_kg_m3", air_density_kg_m3, "kg/m3")
    return float((2 * rated_power_w / (air_density_kg_m3 * swept_area_m2 * power_coeff)) ** (1 / 3))
