"""Rope properties of the three 8 mm cables compared in sec:catenary (``data/cable_properties.csv``)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
import pandas as pd

from ctlib.constants import GRAVITY_M_S2
from ctlib.data import read_table
from ctlib.errors import DataFileError, ParameterError

__all__ = [
    "CABLE_FILE",
    "DESIGN_CABLE",
    "GRAVITY_M_S2",
    "Cable",
    "cable",
    "cable_ids",
    "cable_table",
]

#: Standard gravity used for rope self-weight and the regen slope term. [m/s2]

#: Rope used by the design everywhere (spec decision D-14); the others are comparators.
DESIGN_CABLE = "dyneema_sk78_8mm_12strand"

CABLE_FILE = "cable_properties.csv"
_COLUMNS = (
    "id",
    "material",
    "label",
    "diameter_mm",
    "mass_kg_per_m",
    "youngs_modulus_pa",
    "area_m2",
    "mbl_n",
    "rated_working_load_n",
    "role",
    "source",
)
_POSITIVE = (
    "diameter_mm",
    "mass_kg_per_m",
    "youngs_modulus_pa",
    "area_m2",
    "mbl_n",
    "rated_working_load_n",
)


@dataclass(frozen=True)
class Cable:
    """One rope of ``data/cable_properties.csv``.

    Attributes
    ----------
    id, material, label : str
        Identifier, material description and short label for legends.
    diameter_mm : float
        Nominal diameter. [mm]
    mass_kg_per_m : float
        Linear mass. [kg/m]
    youngs_modulus_pa : float
        Young's modulus of the load-bearing section. [Pa]
    area_m2 : float
        Metallic or fibre (load-bearing) cross-section. [m2]
    mbl_n : float
        Minimum breaking load. [N]
    rated_working_load_n : float
        Rated working load, 20 % of the MBL. [N]
    """

    id: str
    material: str
    label: str
    diameter_mm: float
    mass_kg_per_m: float
    youngs_modulus_pa: float
    area_m2: float
    mbl_n: float
    rated_working_load_n: float

    @property
    def weight_n_per_m(self) -> float:
        """Self-weight per metre, w = m g [N/m]."""
        return self.mass_kg_per_m * GRAVITY_M_S2

    @property
    def axial_stiffness_n(self) -> float:
        """Axial stiffness EA [N]."""
        return self.youngs_modulus_pa * self.area_m2


@cache
def _table() -> pd.DataFrame:
    table = read_table(CABLE_FILE, required_columns=_COLUMNS)
    if table["id"].duplicated().any():
        raise DataFileError(
            f"{CABLE_FILE}: duplicated rope id(s) {table['id'][table['id'].duplicated()].tolist()}"
        )
    for col in _POSITIVE:
        values = pd.to_numeric(table[col], errors="coerce")
        bad = ~np.isfinite(values) | (values <= 0)
        if bad.any():
            row = table.loc[bad.idxmax()]
            raise DataFileError(
                f"{CABLE_FILE}: {row['id']}: {col} = {row[col]}; a positive number is required"
            )
        table[col] = values.astype(float)
    if DESIGN_CABLE not in set(table["id"]):
        raise DataFileError(f"{CABLE_FILE}: the design rope {DESIGN_CABLE!r} is missing")
    return table.set_index("id")


def cable_table() -> pd.DataFrame:
    """All ropes with their properties plus derived weight [N/m] and EA [N], indexed by id."""
    table = _table().copy()
    table["weight_n_per_m"] = table["mass_kg_per_m"] * GRAVITY_M_S2
    table["axial_stiffness_n"] = table["youngs_modulus_pa"] * table["area_m2"]
    return table


def cable_ids() -> tuple[str, ...]:
    """Rope ids in file order (steel, Dyneema, Spectra)."""
    return tuple(_table().index)


def cable(cable_id: str = DESIGN_CABLE) -> Cable:
    """Properties of one rope.

    Parameters
    ----------
    cable_id : str
        Row id of ``data/cable_properties.csv``; default the design rope (8 mm Dyneema SK78).

    Raises
    ------
    ctlib.errors.ParameterError
        Unknown id (the message lists the known ones).
    """
    table = _table()
    if cable_id not in table.index:
        raise ParameterError(
            f"cable_id: unknown rope {cable_id!r}; known ropes are {list(table.index)}"
        )
    row = table.loc[cable_id]
    return Cable(
        id=cable_id,
        material=str(row["material"]),
        label=str(row["label"]),
        diameter_mm=float(row["diameter_mm"]),
        mass_kg_per_m=float(row["mass_kg_per_m"]),
        youngs_modulus_pa=float(row["youngs_modulus_pa"]),
        area_m2=float(row["area_m2"]),
        mbl_n=float(row["mbl_n"]),
        rated_working_load_n=float(row["rated_working_load_n"]),
    )
