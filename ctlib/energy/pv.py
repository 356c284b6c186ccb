"""Photovoltaic power of a horizontal array (paper sec:pvwindbat; spec models §9).

``pv_power_w`` is the paper's one-line model. ``ctlib.energy.pvchain.weather_pv_w`` runs either it or the
physical chain of ``ctlib.energy.pvchain`` on a weather year, chosen by ``pv_model``
(``"paper"``, the default, or ``"pvlib"``); the hourly analyses pass the switch through.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ctlib.errors import ParameterError
from ctlib.validation import check_finite, check_in_range, check_nonnegative

__all__ = [
    "CELL_OFFSET_K",
    "INVERTER_EFF",
    "MODULE_EFF",
    "PV_MODELS",
    "SOILING_FACTOR",
    "TEMP_COEFF_PER_K",
    "cell_efficiency",
    "check_pv_model",
    "pv_power_w",
]

#: Module efficiency at 25 °C [-], temperature coefficient [1/K] (paper sec:pvwindbat).
MODULE_EFF = 0.20
TEMP_COEFF_PER_K = 0.004
#: Soiling and inverter factors [-] (paper).
SOILING_FACTOR = 0.95
INVERTER_EFF = 0.96
#: Cell temperature above air temperature [K] (original study: a constant offset, D-18).
CELL_OFFSET_K = 25.0
#: The PV models of the switch: the paper's one line, or the pvlib physical chain.
PV_MODELS = ("paper", "pvlib")


def cell_efficiency(
    temp_air_c: ArrayLike,
    module_eff: float = MODULE_EFF,
    temp_coeff_per_k: float = TEMP_COEFF_PER_K,
    cell_offset_k: float = CELL_OFFSET_K,
) -> NDArray[np.float64]:
    """Temperature-corrected cell efficiency ``max(0, η(1 − γ(T_cell − 25)))`` [-].

    ``T_cell = T_air + cell_offset_k`` [°C].
    """
    t_air = check_in_range("temp_air_c", temp_air_c, -80.0, 70.0)
    check_in_range("module_eff", module_eff, 0.0, 1.0)
    check_in_range("temp_coeff_per_k", temp_coeff_per_k, 0.0, 0.1, unit="1/K")
    check_in_range("cell_offset_k", cell_offset_k, -10.0, 80.0, unit="K")
    t_cell = t_air + cell_offset_k
    return np.maximum(0.0, module_eff * (1.0 - temp_coeff_per_k * (t_cell - 25.0)))


def pv_power_w(
    ghi_w_m2: ArrayLike,
    temp_air_c: ArrayLike,
    area_m2: ArrayLike,
    *,
    module_eff: float = MODULE_EFF,
    temp_coeff_per_k: float = TEMP_COEFF_PER_K,
    soiling: float = SOILING_FACTOR,
    inverter_eff: float = INVERTER_EFF,
    cell_offset_k: float = CELL_OFFSET_K,
) -> NDArray[np.float64]:
    """AC power of a horizontal PV array [W] (paper eq. in sec:pvwindbat).

    ``P_PV = G · A · η_c(T) · 0.95 · 0.96`` with ``η_c = 0.20 (1 − 0.004 (T_cell − 25))``.

    Parameters
    ----------
    ghi_w_m2 : array_like
        Global horizontal irradiance [W/m²] (horizontal array, no transposition).
    temp_air_c : array_like
        Air temperature [°C].
    area_m2 : array_like
        Array area [m²]; broadcasts against the weather arrays.
    """
    ghi = check_nonnegative("ghi_w_m2", ghi_w_m2, "W/m2")
    area = check_nonnegative("area_m2", area_m2, "m2")
    check_finite("ghi_w_m2", ghi)
    check_in_range("soiling", soiling, 0.0, 1.0)
    check_in_range("inverter_eff", inverter_eff, 0.0, 1.0)
    eta = cell_efficiency(temp_air_c, module_eff, temp_coeff_per_k, cell_offset_k)
    return ghi * area * eta * soiling * inverter_eff


def check_pv_model(pv_model: str) -> str:
    """Check the PV-model switch; return it.

    Raises
    ------
    ParameterError
        If ``pv_model`` is not one of ``PV_MODELS``.
    """
    if not isinstance(pv_model, str) or pv_model not in PV_MODELS:
        raise ParameterError(f"pv_model: got {pv_model!r}; allowed {PV_MODELS}")
    return pv_model
