"""Small vertical-axis wind turbine (paper sec:pvwindbat; spec models §9)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ctlib.errors import ParameterError
from ctlib.validation import check_nonnegative, check_scalar

#: Betz limit, the largest power coefficient a rotor can reach [-].
_BETZ = 16 / 27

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
        Wind speed [m/s], ≥ 0.
    rated_power_w : float
        Nameplate power [W], ≥ 0.
    swept_area_m2 : float
        Rotor swept area [m²], > 0.
    power_coeff : float
        Power coefficient C_p [-], in [0, 16/27] (Betz limit).
    cut_in_m_s, cut_out_m_s : float
        Operating window [m/s], ``0 ≤ cut_in_m_s ≤ cut_out_m_s``, cut-out > 0.
    air_density_kg_m3 : float
        Air density ρ [kg/m³], > 0.

    The turbine's parameters are one number each (one turbine); ``wind_m_s`` may be an array.
    """
    v = check_nonnegative("wind_m_s", wind_m_s, "m/s")
    rated = check_scalar("rated_power_w", rated_power_w, 0.0, unit="W")
    rho = check_scalar(
        "air_density_kg_m3", air_density_kg_m3, 0.0, lower_inclusive=False, unit="kg/m3"
    )
    area = check_scalar("swept_area_m2", swept_area_m2, 0.0, lower_inclusive=False, unit="m2")
    cp = check_scalar("power_coeff", power_coeff, 0.0, _BETZ)
    cut_out = check_scalar("cut_out_m_s", cut_out_m_s, 0.0, lower_inclusive=False, unit="m/s")
    cut_in = check_scalar("cut_in_m_s", cut_in_m_s, 0.0, unit="m/s")
    if cut_in > cut_out:
        raise ParameterError(
            f"cut_in_m_s, cut_out_m_s: cut-in {cut_in:g} m/s is above cut-out {cut_out:g} m/s; "
            "need 0 <= cut_in_m_s <= cut_out_m_s"
        )
    p = np.minimum(0.5 * rho * area * v**3 * cp, rated)
    return np.where((v >= cut_in) & (v <= cut_out), p, 0.0)


def rated_speed_m_s(
    *,
    rated_power_w: float = RATED_POWER_W,
    swept_area_m2: float = SWEPT_AREA_M2,
    power_coeff: float = POWER_COEFF,
    air_density_kg_m3: float = AIR_DENSITY_KG_M3,
) -> float:
    """Wind speed at which the cubic curve reaches the nameplate [m/s] (paper ≈ 12 m/s).

    ``v_rated = (2 P_rated / (ρ A C_p))^(1/3)``; the arguments are one number each, with the
    ranges of :func:`wind_power_w` (here ``C_p > 0``).
    """
    rated = check_scalar("rated_power_w", rated_power_w, 0.0, unit="W")
    area = check_scalar("swept_area_m2", swept_area_m2, 0.0, lower_inclusive=False, unit="m2")
    cp = check_scalar("power_coeff", power_coeff, 0.0, _BETZ, lower_inclusive=False)
    rho = check_scalar(
        "air_density_kg_m3", air_density_kg_m3, 0.0, lower_inclusive=False, unit="kg/m3"
    )
    return float((2 * rated / (rho * area * cp)) ** (1 / 3))
