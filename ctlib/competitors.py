"""The competitor table (paper sec:competitor, tab:competitor; spec models.md §19).

The six competing machines are static rows of ``data/competitors.csv`` (manufacturer and
press figures as the paper cites them; their paybacks are the makers' own scenarios, kept as
text ranges). The CableTract row is computed from the reference design every time:

* energy per hectare = screening energy per decare × 10 / 1000 [kWh/ha] (8.89);
* capex = the parameter set's ``capex_eur`` (35 870 EUR);
* payback = the replacement-frame discounted payback at the reference farm size
  (:func:`ctlib.economics.discounted_payback_yr`, 1.3 yr at 25 ha/yr);
* power = the 5 kW charge/discharge limit of the battery, the system's largest electrical
  power (decision D-31; the motor rating 2.0 / 3.0 kW is reported beside it).

>>> from ctlib import competitors
>>> t = competitors.table()
>>> round(float(t.loc["CableTract codesigned", "energy_kwh_per_ha"]), 2)
8.89
"""

from __future__ import annotations

from functools import cache

import numpy as np
import pandas as pd

from ctlib import economics, params, screening
from ctlib.constants import DECARES_PER_HA, HA_PER_DECARE
from ctlib.data import read_table
from ctlib.errors import DataFileError
from ctlib.params import ReferenceParams
from ctlib.validation import guard_params

__all__ = [
    "CABLETRACT",
    "CABLETRACT_POWER_KW",
    "COMPETITOR_FILE",
    "DIESEL",
    "DIESEL_DRAWBAR_SHARE",
    "DIESEL_KWH_PER_L",
    "HEADLINE",
    "OFF_REFERENCE_DESIGNS",
    "cabletract_row",
    "diesel_fuel_kwh_per_ha",
    "diesel_useful_kwh_per_ha",
    "off_reference",
    "shown_table",
    "static_rows",
    "summary",
    "table",
]

COMPETITOR_FILE = "competitors.csv"
_COLUMNS = (
    "vehicle",
    "form_factor",
    "powertrain",
    "kw",
    "energy_kwh_per_ha",
    "energy_basis",
    "capex_eur",
    "payback_yr",
    "off_grid",
    "computed",
    "source",
)
#: Row name of the computed CableTract row.
CABLETRACT = "CableTract codesigned"
#: Row name of the diesel reference.
DIESEL = "Conventional 80 hp diesel"
#: Battery charge/discharge power limit shown as CableTract's power (D-31; spec data.md §12). [kW]
CABLETRACT_POWER_KW = 5.0
#: Lower heating value of diesel used by the paper (≈10 kWh/L). [kWh/L]
DIESEL_KWH_PER_L = 10.0
#: Share of the fuel energy reaching the drawbar (paper: 30–35 %; the lower end gives ≈36). [-]
DIESEL_DRAWBAR_SHARE = 0.30
#: Column order of the paper's tab:competitor.
PAPER_ORDER = (
    "form_factor",
    "powertrain",
    "kw",
    "energy_kwh_per_ha",
    "capex_eur",
    "payback_yr",
    "off_grid",
)


@cache
def _static() -> pd.DataFrame:
    table = read_table(COMPETITOR_FILE, required_columns=_COLUMNS)
    if table["vehicle"].duplicated().any():
        raise DataFileError(f"{COMPETITOR_FILE}: duplicated vehicle rows")
    if CABLETRACT not in set(table["vehicle"]):
        raise DataFileError(f"{COMPETITOR_FILE}: the {CABLETRACT!r} row is missing")
    bad_flag = ~table["off_grid"].isin(["yes", "no", "partial"])
    if bad_flag.any():
        raise DataFileError(
            f"{COMPETITOR_FILE}: off_grid must be yes / no / partial, got "
            f"{table.loc[bad_flag, 'off_grid'].tolist()}"
        )
    static = table[table["computed"] == "no"]
    for column in ("kw", "energy_kwh_per_ha", "capex_eur"):
        values = pd.to_numeric(static[column], errors="coerce")
        if values.isna().any() or (values < 0).any():
            raise DataFileError(
                f"{COMPETITOR_FILE}: {column} must be a non-negative number in every static row"
            )
    return table.set_index("vehicle")


def static_rows() -> pd.DataFrame:
    """The competitor rows as bundled (CableTract's numeric cells empty), indexed by vehicle."""
    return _static().copy()


def cabletract_row(p: ReferenceParams | None = None) -> dict[str, float | str]:
    """The computed CableTract row of tab:competitor for a (scalar) design.

    Returns
    -------
    dict
        ``kw`` [kW], ``energy_kwh_per_ha`` [kWh/ha], ``capex_eur`` [EUR], ``payback_yr``
        (replacement-frame discounted payback at ``farm_area_ha_per_yr``) [yr], the motor
        ratings ``motor_continuous_kw`` / ``motor_peak_kw`` [kW].
    """
    p = params.reference() if p is None else p
    r = screening.evaluate(p)
    payback = economics.discounted_payback_yr(p, frame="replacement")
    return {
        "kw": CABLETRACT_POWER_KW,
        "energy_kwh_per_ha": float(r.energy_wh_per_decare) / HA_PER_DECARE / 1000.0,
        "capex_eur": float(p.capex_eur),
        "payback_yr": float(np.asarray(payback)),
        "motor_continuous_kw": float(p.motor_continuous_w) / 1000.0,
        "motor_peak_kw": float(p.motor_peak_w) / 1000.0,
    }


def table(p: ReferenceParams | None = None) -> pd.DataFrame:
    """tab:competitor: the static rows with the CableTract row computed, in the paper's columns.

    Numeric columns ``kw``, ``energy_kwh_per_ha``, ``capex_eur`` are floats; ``payback_yr`` is
    the CableTract payback (float) or the maker's range (text); ``energy_basis`` says whether
    the energy is delivered electricity or primary fuel.
    """
    out = static_rows()
    row = cabletract_row(p)
    for column in ("kw", "energy_kwh_per_ha", "capex_eur"):
        out[column] = pd.to_numeric(out[column], errors="coerce").astype(float)
        out.loc[CABLETRACT, column] = row[column]
    out["payback_yr"] = out["payback_yr"].astype(object)
    out.loc[CABLETRACT, "payback_yr"] = row["payback_yr"]
    return out[[*PAPER_ORDER, "energy_basis", "source"]]


def diesel_fuel_kwh_per_ha(p: ReferenceParams | None = None) -> float:
    """Primary fuel energy of the diesel reference, 10 L/ha per L/dec × ≈10 kWh/L [kWh/ha]."""
    p = params.reference() if p is None else p
    return float(p.diesel_l_per_decare / HA_PER_DECARE * DIESEL_KWH_PER_L)


def diesel_useful_kwh_per_ha(
    p: ReferenceParams | None = None, drawbar_share: float = DIESEL_DRAWBAR_SHARE
) -> float:
    """Useful (drawbar) energy of the diesel reference, fuel energy × drawbar share [kWh/ha]."""
    from ctlib.validation import check_unit_interval

    check_unit_interval("drawbar_share", drawbar_share)
    return diesel_fuel_kwh_per_ha(p) * drawbar_share


def summary(p: ReferenceParams | None = None) -> dict[str, float | int | str]:
    """Every number the competitor chapter quotes, units in the keys.

    Parameters
    ----------
    p : ReferenceParams, optional
        A scalar design (default: the reference).

    Returns
    -------
    dict
        The computed CableTract row: ``ct_energy_kwh_per_ha`` [kWh/ha], ``ct_capex_eur``
        [EUR], ``ct_payback_yr`` (replacement frame at ``farm_area_ha_per_yr``) [yr],
        ``ct_power_kw`` (battery limit, D-31), ``motor_cont_kw`` / ``motor_peak_kw`` [kW].
        The diesel reference: ``diesel_l_per_ha`` [L/ha], ``diesel_kwh_per_l`` [kWh/L],
        ``diesel_fuel_kwh_per_ha`` (primary fuel) and ``diesel_useful_kwh_per_ha`` (at the
        drawbar) [kWh/ha], ``drawbar_pct`` [%]; the ratios of the diesel's useful work and of
        its fuel to CableTract's energy, ``useful_energy_ratio`` and ``fuel_energy_ratio``
        [-]. The table: ``lowest_name`` (the vehicle of lowest energy per hectare) with
        ``lowest_energy_kwh_per_ha`` [kWh/ha], ``n_rows`` (rows of tab:competitor).
    """
    p = params.reference() if p is None else p
    t = table(p)
    ct = cabletract_row(p)
    fuel = diesel_fuel_kwh_per_ha(p)
    useful = diesel_useful_kwh_per_ha(p)
    lowest = t["energy_kwh_per_ha"].idxmin()
    return {
        "ct_energy_kwh_per_ha": ct["energy_kwh_per_ha"],
        "ct_capex_eur": ct["capex_eur"],
        "ct_payback_yr": ct["payback_yr"],
        "ct_power_kw": ct["kw"],
        "motor_cont_kw": ct["motor_continuous_kw"],
        "motor_peak_kw": ct["motor_peak_kw"],
        "farm_area_ha_per_yr": p.farm_area_ha_per_yr,
        "diesel_l_per_ha": DECARES_PER_HA * p.diesel_l_per_decare,
        "diesel_kwh_per_l": DIESEL_KWH_PER_L,
        "diesel_fuel_kwh_per_ha": fuel,
        "diesel_useful_kwh_per_ha": useful,
        "drawbar_pct": 100 * DIESEL_DRAWBAR_SHARE,
        "useful_energy_ratio": useful / ct["energy_kwh_per_ha"],
        "fuel_energy_ratio": fuel / ct["energy_kwh_per_ha"],
        "lowest_name": lowest,
        "lowest_energy_kwh_per_ha": t.loc[lowest, "energy_kwh_per_ha"],
        "n_rows": len(t),
    }


#: Headline table of the chapter (the nbval baseline pins it): row name -> summary key.
HEADLINE = {
    "cabletract_energy_kwh_per_ha": "ct_energy_kwh_per_ha",
    "cabletract_capex_eur": "ct_capex_eur",
    "cabletract_payback_yr": "ct_payback_yr",
    "cabletract_power_kw": "ct_power_kw",
    "diesel_useful_kwh_per_ha": "diesel_useful_kwh_per_ha",
    "ratio_useful_work": "useful_energy_ratio",
}


def shown_table(p: ReferenceParams | None = None) -> pd.DataFrame:
    """tab:competitor as the book shows it, units in the column names.

    Text cells at the paper's precision; the CableTract row's power and energy carry more
    digits.
    """
    t = table(p)

    def number(column: str, digits: str) -> list[str]:
        return [f"{v:{digits}}" if k == CABLETRACT else f"{v:g}" for k, v in t[column].items()]

    return pd.DataFrame(
        {
            "form factor": t["form_factor"],
            "powertrain": t["powertrain"],
            "kW": number("kw", ".1f"),
            "energy [kWh/ha]": number("energy_kwh_per_ha", ".2f"),
            "capex [EUR]": [f"{v:,.0f}" for v in t["capex_eur"]],
            "payback [yr]": [v if isinstance(v, str) else f"{v:.2f}" for v in t["payback_yr"]],
            "off grid": t["off_grid"],
        },
        index=t.index,
    )


#: Fixed designs of the chapter's off-reference regression table (inputs that differ from
#: the reference).
OFF_REFERENCE_DESIGNS = {
    "span_m": (30.0, 80.0, 120.0),
    "draft_n": (2500.0, 1200.0, 4000.0),
    "battery_wh": (4000.0, 9000.0, 20000.0),
}


def off_reference() -> tuple[pd.DataFrame, pd.DataFrame]:
    """CableTract's row at :data:`OFF_REFERENCE_DESIGNS`: (inputs, outputs) frames.

    The outputs are ``kw`` [kW], ``energy_kwh_per_ha`` [kWh/ha], ``capex_eur`` [EUR] and
    ``payback_yr`` [yr], one row per design; the chapter's regression table joins the two.
    """
    inputs = pd.DataFrame({k: list(v) for k, v in OFF_REFERENCE_DESIGNS.items()})
    rows = [cabletract_row(params.reference(**r)) for r in inputs.to_dict("records")]
    return inputs, pd.DataFrame(rows)[["kw", "energy_kwh_per_ha", "capex_eur", "payback_yr"]]


guard_params(globals())
