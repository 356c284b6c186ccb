"""Life-cycle CO₂ per hectare-year of CableTract, a diesel and an electric tractor.

Paper sec:lca, tab:lca, fig:f17; spec models §13.

Each vehicle's footprint per hectare worked in a year is its embodied emissions spread over the
horizon and the annual area, plus its operational emissions per hectare::

    CO2_ha = Σ_i q_i e_i / (H A)  +  L_ha e_diesel  +  E_ha e_grid

``q_i`` is the quantity of bill-of-materials item i (kg, kWh, m² or one vehicle) and ``e_i`` its
intensity (kg CO₂e per unit), both in ``data/lca_inventory.csv``; the diesel and grid
intensities, the electric tractor's grid energy and the sensitivity constants are in
``data/lca_factors.csv``. The diesel volume, the horizon and the area come from the reference
parameter set; the CableTract battery and PV quantities follow the parameters ``battery_wh`` and
``pv_area_m2``.

>>> from ctlib import lca, params
>>> r = lca.life_cycle_co2(params.reference())
>>> {k: round(float(v.total_kg_per_ha_yr), 1) for k, v in r.items()}
{'cabletract': 14.6, 'diesel_tractor': 32.5, 'electric_tractor': 22.9}

**Public interface**:

``inventory()``, ``factors()``
    The bundled bill of materials and factors.
``embodied_kg_co2e(vehicle, params=None, *, quantities=None)``
    Embodied emissions of one vehicle [kg CO₂e].
``life_cycle_co2(params, *, ev_grid_kwh_per_ha=None, cabletract_grid_kwh_per_ha=None, quantities=None, include_replacement_pack=False)``
    :class:`VehicleCO2` per vehicle (embodied, operational and total per hectare-year).
``life_cycle_table(params, **kwargs)``
    The same as a DataFrame (tab:lca).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from ctlib.constants import HA_PER_DECARE
from ctlib.data import read_table
from ctlib.errors import DataFileError, ParameterError
from ctlib.params import ReferenceParams, reference
from ctlib.validation import check_nonnegative, guard_params

__all__ = [
    "TABLE_FORMATS",
    "TABLE_LABELS",
    "VEHICLES",
    "VEHICLE_LABELS",
    "VehicleCO2",
    "embodied_kg_co2e",
    "factors",
    "inventory",
    "life_cycle_co2",
    "life_cycle_table",
    "summary",
]

Array = NDArray[np.float64]

#: Vehicles of tab:lca, in table order.
VEHICLES: tuple[str, ...] = ("cabletract", "diesel_tractor", "electric_tractor")
#: Display names of the vehicles.
VEHICLE_LABELS: dict[str, str] = {
    "cabletract": "CableTract (co-designed)",
    "diesel_tractor": "Diesel tractor (reference)",
    "electric_tractor": "Electric tractor (Monarch class)",
}

INVENTORY_FILE = "lca_inventory.csv"
FACTORS_FILE = "lca_factors.csv"
_INVENTORY_COLUMNS = ("item", "vehicle", "unit", "quantity", "kg_co2e_per_unit", "source")
_FACTOR_NAMES = (
    "diesel_kg_co2e_per_l",
    "grid_kg_co2e_per_kwh",
    "cabletract_grid_kwh_per_ha",
    "ev_grid_kwh_per_ha",
    "ev_grid_kwh_per_ha_manufacturer",
    "diesel_tractor_mass_kg",
    "steel_module_mass_kg",
)
# CableTract BOM items whose quantity is a design parameter rather than a fixed inventory entry.
_PARAM_QUANTITIES = {
    "Li-ion battery (cell)": lambda p: p.battery_wh / 1000.0,
    "silicon PV module": lambda p: p.pv_area_m2,
}
BATTERY_ITEM = "Li-ion battery (cell)"


@cache
def _inventory() -> pd.DataFrame:
    table = read_table(INVENTORY_FILE, required_columns=_INVENTORY_COLUMNS)
    unknown = sorted(set(table["vehicle"]) - set(VEHICLES))
    if unknown:
        raise DataFileError(f"{INVENTORY_FILE}: unknown vehicle(s) {unknown}; allowed {VEHICLES}")
    for col in ("quantity", "kg_co2e_per_unit"):
        values = pd.to_numeric(table[col], errors="coerce")
        if values.isna().any() or (values < 0).any():
            bad = table.loc[values.isna() | (values < 0), "item"].tolist()
            raise DataFileError(f"{INVENTORY_FILE}: {col} must be a number >= 0 for {bad}")
    if table.duplicated(["vehicle", "item"]).any():
        raise DataFileError(f"{INVENTORY_FILE}: duplicated (vehicle, item) rows")
    return table


@cache
def _factors() -> dict[str, float]:
    table = read_table(FACTORS_FILE, required_columns=("name", "value", "unit", "source"))
    out = dict(zip(table["name"], pd.to_numeric(table["value"], errors="coerce"), strict=True))
    missing = [n for n in _FACTOR_NAMES if n not in out]
    if missing:
        raise DataFileError(f"{FACTORS_FILE}: missing factor(s) {missing}")
    bad = [n for n, v in out.items() if not np.isfinite(v) or v < 0]
    if bad:
        raise DataFileError(f"{FACTORS_FILE}: factor(s) {bad} must be finite numbers >= 0")
    return {str(k): float(v) for k, v in out.items()}


def inventory() -> pd.DataFrame:
    """Bill of materials and intensities of the three vehicles (``data/lca_inventory.csv``)."""
    return _inventory().copy()


def factors() -> dict[str, float]:
    """Diesel and grid intensities, grid energies and sensitivity constants.

    From ``data/lca_factors.csv``, keyed by name (units in the names).
    """
    return dict(_factors())


def _vehicle(vehicle: str) -> str:
    if vehicle not in VEHICLES:
        raise ParameterError(f"vehicle: got {vehicle!r}; allowed values are {', '.join(VEHICLES)}")
    return vehicle


def embodied_kg_co2e(
    vehicle: str,
    params: ReferenceParams | None = None,
    *,
    quantities: Mapping[str, ArrayLike] | None = None,
) -> Array:
    """Embodied emissions of one vehicle, ``Σ_i q_i e_i`` (5 461.8 kg CO₂e for CableTract).

    Parameters
    ----------
    vehicle : {"cabletract", "diesel_tractor", "electric_tractor"}
    params : ReferenceParams, optional
        Sets the CableTract battery (``battery_wh``) and PV (``pv_area_m2``) quantities.
    quantities : mapping, optional
        Item name -> quantity (in the item's unit) replacing the inventory's, e.g.
        ``{"structural steel": 2000}`` (decision D-30) or ``{"traction battery": 40}``; values
        may be arrays.

    Returns
    -------
    numpy.ndarray
        Embodied emissions. [kg CO₂e]
    """
    _vehicle(vehicle)
    p = reference() if params is None else params
    rows = _inventory()[_inventory()["vehicle"] == vehicle]
    overrides = dict(quantities or {})
    unknown = sorted(set(overrides) - set(rows["item"]))
    if unknown:
        raise ParameterError(
            f"quantities: unknown item(s) {unknown} for {vehicle}; items are "
            f"{rows['item'].tolist()}"
        )
    total: Array = np.asarray(0.0)
    for item, qty, intensity in zip(
        rows["item"], rows["quantity"], rows["kg_co2e_per_unit"], strict=True
    ):
        if item in overrides:
            q = check_nonnegative(f"quantities[{item!r}]", overrides[item])
        elif vehicle == "cabletract" and item in _PARAM_QUANTITIES:
            q = np.asarray(_PARAM_QUANTITIES[item](p), dtype=float)
        else:
            q = np.asarray(float(qty))
        total = total + q * float(intensity)
    return total


@dataclass(frozen=True, eq=False)
class VehicleCO2:
    """Life-cycle CO₂ of one vehicle per hectare-year (one row of tab:lca)."""

    embodied_kg: Array
    """Embodied emissions over the life. [kg CO₂e]"""
    embodied_kg_per_ha_yr: Array
    """Embodied emissions spread over horizon x annual area. [kg CO₂e/(ha yr)]"""
    operational_kg_per_ha_yr: Array
    """Fuel or grid emissions per hectare. [kg CO₂e/(ha yr)]"""
    total_kg_per_ha_yr: Array
    """Sum of the two. [kg CO₂e/(ha yr)]"""


def life_cycle_co2(
    params: ReferenceParams | None = None,
    *,
    ev_grid_kwh_per_ha: ArrayLike | None = None,
    cabletract_grid_kwh_per_ha: ArrayLike | None = None,
    quantities: Mapping[str, Mapping[str, ArrayLike]] | None = None,
    include_replacement_pack: bool = False,
) -> dict[str, VehicleCO2]:
    """Life-cycle CO₂ per hectare-year of the three vehicles (paper tab:lca).

    Parameters
    ----------
    params : ReferenceParams, optional
        Horizon, annual area, diesel volume, battery and PV size (arrays broadcast).
    ev_grid_kwh_per_ha : array_like, optional
        Grid energy of the electric tractor; default 22 kWh/ha (decision D-29; 52 is the
        manufacturer's figure). [kWh/ha]
    cabletract_grid_kwh_per_ha : array_like, optional
        Residual grid import of CableTract; default 0 (off grid). [kWh/ha]
    quantities : mapping, optional
        Vehicle -> {item: quantity} overrides of the bill of materials (decision D-30).
    include_replacement_pack : bool
        Add the CableTract battery replaced in ``battery_replacement_year`` (one more pack).

    Returns
    -------
    dict
        Vehicle name -> :class:`VehicleCO2`, in :data:`VEHICLES` order.
    """
    p = reference() if params is None else params
    f = _factors()
    ev_grid = check_nonnegative(
        "ev_grid_kwh_per_ha",
        f["ev_grid_kwh_per_ha"] if ev_grid_kwh_per_ha is None else ev_grid_kwh_per_ha,
        unit="kWh/ha",
    )
    ct_grid = check_nonnegative(
        "cabletract_grid_kwh_per_ha",
        f["cabletract_grid_kwh_per_ha"]
        if cabletract_grid_kwh_per_ha is None
        else cabletract_grid_kwh_per_ha,
        unit="kWh/ha",
    )
    q = dict(quantities or {})
    for vehicle in q:
        _vehicle(vehicle)
    life_ha = p.horizon_yr * p.farm_area_ha_per_yr  # hectares worked over the life
    diesel_l_per_ha = p.diesel_l_per_decare / HA_PER_DECARE
    operational = {
        "cabletract": ct_grid * f["grid_kg_co2e_per_kwh"],
        "diesel_tractor": diesel_l_per_ha * f["diesel_kg_co2e_per_l"],
        "electric_tractor": ev_grid * f["grid_kg_co2e_per_kwh"],
    }
    out = {}
    for vehicle in VEHICLES:
        embodied = embodied_kg_co2e(vehicle, p, quantities=q.get(vehicle))
        if vehicle == "cabletract" and include_replacement_pack:
            rows = _inventory()
            intensity = float(
                rows.loc[
                    (rows["vehicle"] == "cabletract") & (rows["item"] == BATTERY_ITEM),
                    "kg_co2e_per_unit",
                ].iloc[0]
            )
            embodied = embodied + p.battery_wh / 1000.0 * intensity
        per_ha = embodied / life_ha
        oper = np.asarray(operational[vehicle], dtype=float)
        embodied, per_ha, oper = np.broadcast_arrays(np.asarray(embodied, float), per_ha, oper)
        out[vehicle] = VehicleCO2(
            embodied_kg=embodied,
            embodied_kg_per_ha_yr=per_ha,
            operational_kg_per_ha_yr=oper,
            total_kg_per_ha_yr=per_ha + oper,
        )
    return out


def life_cycle_table(params: ReferenceParams | None = None, **kwargs: object) -> pd.DataFrame:
    """tab:lca as numbers: one row per vehicle.

    Embodied, operational and total [kg CO₂e/(ha yr)] and the lifetime embodied total [kg CO₂e];
    scalar parameters only. Keyword arguments go to :func:`life_cycle_co2`.
    """
    result = life_cycle_co2(params, **kwargs)  # type: ignore[arg-type]
    rows = {
        VEHICLE_LABELS[k]: {
            "embodied_kg_per_ha_yr": float(v.embodied_kg_per_ha_yr),
            "operational_kg_per_ha_yr": float(v.operational_kg_per_ha_yr),
            "total_kg_per_ha_yr": float(v.total_kg_per_ha_yr),
            "embodied_kg": float(v.embodied_kg),
        }
        for k, v in result.items()
    }
    return pd.DataFrame.from_dict(rows, orient="index").rename_axis("vehicle")


#: Column labels and number formats of the chapter's life-cycle table (tab:lca).
TABLE_LABELS: dict[str, str] = {
    "embodied_kg_per_ha_yr": "embodied [kg/ha-yr]",
    "operational_kg_per_ha_yr": "fuel/grid [kg/ha-yr]",
    "total_kg_per_ha_yr": "total [kg/ha-yr]",
    "embodied_kg": "embodied over life [kg CO2e]",
}
TABLE_FORMATS: dict[str, str] = {
    "embodied [kg/ha-yr]": "{:.2f}",
    "fuel/grid [kg/ha-yr]": "{:.2f}",
    "total [kg/ha-yr]": "{:.1f}",
    "embodied over life [kg CO2e]": "{:,.0f}",
}


def summary(params: ReferenceParams | None = None) -> dict[str, float | int]:
    """Every life-cycle number the economics chapter quotes, units in the keys.

    Parameters
    ----------
    params : ReferenceParams, optional
        Scalar parameter set (default: the reference).

    Returns
    -------
    dict
        * per vehicle (prefix ``ct_``, ``dt_``, ``ev_``): ``*_embodied_kg_per_ha_yr``,
          operation (``ct_oper``, ``dt_fuel``, ``ev_grid``) ``*_kg_per_ha_yr`` and
          ``*_co2_kg_per_ha_yr`` (the total, eq. CO2_ha = Σ q_i e_i / (H A) + L_ha e_diesel +
          E_ha e_grid) [kg CO₂e/(ha yr)]; ``ct_embodied_kg`` over the life [kg CO₂e];
          ``diesel_co2_ratio``, ``ev_co2_ratio`` (total over the CableTract's) [-];
        * inventory: ``n_bom_items`` of the CableTract, ``chassis_kg`` (per chassis) [kg CO₂e],
          ``ev_pack_kwh``, ``half_pack_kwh`` [kWh], ``bom_steel_kg`` [kg],
          ``diesel_tractor_g_per_kg`` (chassis emissions per tractor mass) [g CO₂e/kg],
          ``li_ion_kg_per_kwh``, ``pv_kg_per_m2`` (intensities) [kg CO₂e/unit];
        * factors: ``diesel_kg_per_l`` [kg CO₂e/L], ``grid_kg_per_kwh`` [kg CO₂e/kWh],
          ``ev_grid_kwh_per_ha``, ``ev_grid_manufacturer_kwh_per_ha`` [kWh/ha], ``steel_kg``
          (the steel-module mass) [kg];
        * sensitivities (D-29, D-30) [kg CO₂e/(ha yr)]: ``co2_pack_kg_per_ha_yr`` (replacement
          pack counted), ``co2_steel_kg_per_ha_yr`` (steel module), ``co2_ev52_kg_per_ha_yr``
          (manufacturer's EV grid energy), ``ev_halfpack_cut_kg_per_ha_yr`` and
          ``ev_halfpack_co2_ratio`` (EV pack halved).
    """
    p = reference() if params is None else params
    if p.shape != ():
        raise ParameterError(f"summary: the parameter set must be scalar, got shape {p.shape}")
    inv = _inventory()
    f = _factors()
    inv_ct = inv[inv["vehicle"] == "cabletract"].set_index("item")
    inv_ev = inv[inv["vehicle"] == "electric_tractor"].set_index("item")
    intensity = dict(zip(inv["item"], inv["kg_co2e_per_unit"], strict=False))
    chassis = float(intensity["chassis (excluding engine)"])
    half_pack = float(inv_ev.loc["traction battery", "quantity"]) / 2
    co2 = life_cycle_co2(p)
    ct, dt, ev = co2["cabletract"], co2["diesel_tractor"], co2["electric_tractor"]
    half = life_cycle_co2(p, quantities={"electric_tractor": {"traction battery": half_pack}})
    steel = life_cycle_co2(
        p, quantities={"cabletract": {"structural steel": f["steel_module_mass_kg"]}}
    )
    return {
        "ct_embodied_kg": float(ct.embodied_kg),
        "ct_embodied_kg_per_ha_yr": float(ct.embodied_kg_per_ha_yr),
        "ct_oper_kg_per_ha_yr": float(ct.operational_kg_per_ha_yr),
        "ct_co2_kg_per_ha_yr": float(ct.total_kg_per_ha_yr),
        "dt_embodied_kg_per_ha_yr": float(dt.embodied_kg_per_ha_yr),
        "dt_fuel_kg_per_ha_yr": float(dt.operational_kg_per_ha_yr),
        "dt_co2_kg_per_ha_yr": float(dt.total_kg_per_ha_yr),
        "ev_embodied_kg_per_ha_yr": float(ev.embodied_kg_per_ha_yr),
        "ev_grid_kg_per_ha_yr": float(ev.operational_kg_per_ha_yr),
        "ev_co2_kg_per_ha_yr": float(ev.total_kg_per_ha_yr),
        "diesel_co2_ratio": float(dt.total_kg_per_ha_yr / ct.total_kg_per_ha_yr),
        "ev_co2_ratio": float(ev.total_kg_per_ha_yr / ct.total_kg_per_ha_yr),
        "n_bom_items": len(inv_ct),
        "chassis_kg": chassis,
        "ev_pack_kwh": inv_ev.loc["traction battery", "quantity"].item(),
        "half_pack_kwh": half_pack,
        "bom_steel_kg": inv_ct.loc["structural steel", "quantity"].item(),
        "diesel_tractor_g_per_kg": 1000 * chassis / f["diesel_tractor_mass_kg"],
        "li_ion_kg_per_kwh": float(intensity[BATTERY_ITEM]),
        "pv_kg_per_m2": float(intensity["silicon PV module"]),
        "diesel_kg_per_l": f["diesel_kg_co2e_per_l"],
        "grid_kg_per_kwh": f["grid_kg_co2e_per_kwh"],
        "ev_grid_kwh_per_ha": f["ev_grid_kwh_per_ha"],
        "ev_grid_manufacturer_kwh_per_ha": f["ev_grid_kwh_per_ha_manufacturer"],
        "steel_kg": f["steel_module_mass_kg"],
        "co2_pack_kg_per_ha_yr": float(
            life_cycle_co2(p, include_replacement_pack=True)["cabletract"].total_kg_per_ha_yr
        ),
        "co2_steel_kg_per_ha_yr": float(steel["cabletract"].total_kg_per_ha_yr),
        "co2_ev52_kg_per_ha_yr": float(
            life_cycle_co2(p, ev_grid_kwh_per_ha=f["ev_grid_kwh_per_ha_manufacturer"])[
                "electric_tractor"
            ].total_kg_per_ha_yr
        ),
        "ev_halfpack_cut_kg_per_ha_yr": float(
            ev.embodied_kg_per_ha_yr - half["electric_tractor"].embodied_kg_per_ha_yr
        ),
        "ev_halfpack_co2_ratio": float(
            half["electric_tractor"].total_kg_per_ha_yr / ct.total_kg_per_ha_yr
        ),
    }


guard_params(globals())
