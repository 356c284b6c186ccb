"""Numbers and small tables of the narrative chapters (concept, results, discussion, appendix).

The narrative pages compute nothing of their own: every number comes from another chapter's
model, either through its public API or through the value its audit module checks against the
paper (:func:`computed`). This module gathers those values in one cached place, plus the two
small tables the paper gives only in prose: the notional split of the per-round setup time
(sec:open-risks) and the acronym glossary (sec:acronyms, without the entries the book does not
use, decision D-36).
"""

from __future__ import annotations

import importlib
from functools import cache
from types import ModuleType

import numpy as np
import pandas as pd

from ctlib import economics, params, soil, variants
from ctlib.audit import ClaimCheck, owned_ids
from ctlib.errors import ParameterError
from ctlib.physics import anchor

__all__ = [
    "ACRONYMS",
    "HEAVY_CODESIGNED",
    "SETUP_STEPS_S",
    "SOURCE_AUDITS",
    "acronym_table",
    "computed",
    "loose_sand_heavy_augers",
    "magnum_margins",
    "payback_one_year_area_ha_per_yr",
    "setup_decomposition",
    "variant_table",
]

#: Notional split of the 60 s setup budget of one round (paper sec:open-risks). [s]
SETUP_STEPS_S: tuple[tuple[str, float], ...] = (
    ("Nine Anchor augers in and out, all drives in parallel", 30.0),
    ("Anchor steps one strip width on its wheels", 5.0),
    ("Cable slack taken up", 5.0),
    ("New strip line re-surveyed by GNSS", 5.0),
    ("Cable re-tensioned", 5.0),
)

#: Acronyms used in the book (paper sec:acronyms less GBR/GBT, NSGA-II, RMSE, R², D-36).
ACRONYMS: tuple[tuple[str, str], ...] = (
    ("4WD", "four-wheel drive"),
    ("ASABE", "American Society of Agricultural and Biological Engineers"),
    ("BLDC", "brushless DC motor"),
    ("BMS", "battery management system"),
    ("BoM", "bill of materials"),
    ("CAPEX", "capital expenditure"),
    ("C1–C4", "the four claims: compaction, energy, off-grid, economics and CO2"),
    ("DEM", "discrete element method"),
    ("EV", "electric vehicle"),
    ("FEM", "finite element method"),
    ("GHI", "global horizontal irradiance"),
    ("GNSS", "global navigation satellite system"),
    ("GPS", "global positioning system"),
    ("ICE", "internal combustion engine"),
    ("LCA", "life-cycle assessment"),
    ("LCOE", "levelised cost (here per hectare of work)"),
    ("MU", "Main Unit (winch, motor, battery, harvester)"),
    ("NPV", "net present value"),
    ("OPEX", "operating expenditure"),
    ("P10, P50, P90", "10th, 50th and 90th percentile of a sample"),
    ("PMSM", "permanent-magnet synchronous motor"),
    ("PV", "photovoltaic"),
    ("PVGIS", "EU JRC Photovoltaic Geographical Information System"),
    ("RQ", "research question"),
    ("S1, ST", "Sobol first-order and total-order index"),
    ("SALib", "Sensitivity Analysis Library (Python)"),
    ("SoC", "state of charge"),
    ("TMY", "typical meteorological year"),
    ("VAWT", "vertical-axis wind turbine"),
)

#: The heavy co-designed tools that leave the loose-sand envelope (paper sec:loses).
HEAVY_CODESIGNED = (
    "narrow_sweep_1p5m",
    "narrow_chisel_4tool",
    "narrow_disk_1p5m",
    "codesign_drill_12row",
)


#: Audit modules the narrative borrows values from (model chapters and the S4 study); a
#: fixed list, so an unfinished module elsewhere in ``ctlib.audit`` cannot break the pages.
SOURCE_AUDITS = (
    "reference",
    "physics",
    "soil",
    "energy",
    "economics",
    "layout",
    "compaction",
    "uncertainty",
    "variants",
    "envelope",
    "competitors",
    "codesign_robustness",
)


@cache
def _audit_module(name: str) -> ModuleType:
    return importlib.import_module(f"ctlib.audit.{name}")


@cache
def _owner(claim_id: str) -> str | None:
    # The chapter whose audit module owns the id (never this one: it calls computed()).
    for name in SOURCE_AUDITS:
        if claim_id in owned_ids(_audit_module(name)):
            return name
    return None


@cache
def _module_checks(name: str) -> dict[str, ClaimCheck]:
    return {c.claim_id: c for c in _audit_module(name).claim_checks()}


def computed(claim_id: str) -> float:
    """Our value of a claim checked by another chapter's audit module.

    Only the owning chapter's checks are evaluated (once per process).

    Parameters
    ----------
    claim_id : str
        Ledger id owned by a model chapter (e.g. ``"cmp_index_ratio"``).

    Returns
    -------
    float
        The ``ours`` value of that chapter's check.

    Raises
    ------
    ParameterError
        If no other chapter owns ``claim_id`` or its check carries no number.
    """
    owner = _owner(claim_id)
    check = None if owner is None else _module_checks(owner).get(claim_id)
    if check is None or check.ours is None:
        raise ParameterError(
            f"claim_id={claim_id!r}: not a numeric claim of a model chapter "
            f"(owner: {owner or 'none'})"
        )
    return float(check.ours)


def setup_decomposition(setup_time_s: float | None = None) -> pd.DataFrame:
    """The per-round setup steps, their total and the margin left in the budget.

    Parameters
    ----------
    setup_time_s : float, optional
        Setup budget of one round [s]; the reference ``setup_time_s`` (60 s) by default.

    Returns
    -------
    pandas.DataFrame
        Columns ``step`` and ``duration_s``; the last two rows are the total and the margin
        (budget − total).
    """
    budget = params.reference().setup_time_s if setup_time_s is None else setup_time_s
    steps = pd.DataFrame(SETUP_STEPS_S, columns=["step", "duration_s"])
    total = float(steps["duration_s"].sum())
    tail = pd.DataFrame(
        {
            "step": ["Total of the steps", "Margin in the budget"],
            "duration_s": [total, budget - total],
        }
    )
    return pd.concat([steps, tail], ignore_index=True)


def acronym_table() -> pd.DataFrame:
    """The acronym glossary as a frame (columns ``acronym``, ``meaning``), sorted."""
    frame = pd.DataFrame(ACRONYMS, columns=["acronym", "meaning"])
    return frame.sort_values("acronym", key=lambda s: s.str.lower(), ignore_index=True)


@cache
def _drafts() -> pd.DataFrame:
    # tab:codesigned-library (seeded), the P50/P90 the paper's discussion quotes.
    return soil.library_table()


def loose_sand_heavy_augers() -> pd.Series:
    """Augers the heavy co-designed tools need at their P50 draft on the loose-sand bound.

    Uses the Khand (2024) per-auger capacity and the working safety factor of
    :func:`ctlib.physics.anchor.augers_required`. Indexed by implement id.
    """
    p50 = _drafts().loc[list(HEAVY_CODESIGNED), "p50_n"]
    cap = anchor.auger_capacity_n("khand_2024")
    return pd.Series(anchor.augers_required(p50.to_numpy(), cap), index=p50.index, name="augers")


def magnum_margins() -> pd.Series:
    """Margin of the 9-auger Anchor on the medium-dense reference, 9 / augers needed at P90.

    One value per co-designed implement; the paper phrases the spread as 2×–10× (D-47).
    """
    p90 = _drafts()["p90_n"]
    need = anchor.augers_required(p90.to_numpy(), anchor.auger_capacity_n("magnum_2024"))
    return pd.Series(anchor.ANCHOR_AUGERS / np.maximum(need, 1), index=p90.index, name="margin")


def variant_table() -> pd.DataFrame:
    """The variant catalogue (paper tab:variants) as a frame: name, status, description."""
    rows = [
        {"variant": v.name, "status": v.status, "description": v.description}
        for v in variants.catalogue().values()
    ]
    return pd.DataFrame(rows)


def payback_one_year_area_ha_per_yr() -> float:
    """Annual area from which the replacement-frame discounted payback is under a year."""
    return float(economics.farm_area_for_payback_ha_per_yr(params.reference(), 1.0))
