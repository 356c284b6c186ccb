"""Implement drafts the physics chapter needs from the soil chapter, with documented fallbacks.

Motor sizing (fig:f3) and the per-implement auger counts (sec:anchor findings) use the
per-implement P50/P90 drafts of the co-designed library, which the soil chapter computes
(``ctlib.soil.draft_percentiles``). This module fetches them when the soil model is
installed and otherwise falls back to the loads the paper prints, so that the physics
chapter never duplicates the draft model.
"""

from __future__ import annotations

import importlib
import importlib.util
from functools import cache

import pandas as pd

from ctlib.physics.motor import REFERENCE_P50_DRAFT_N, REFERENCE_P90_DRAFT_N

__all__ = [
    "CODESIGNED",
    "PAPER_CONVENTIONAL_MEDIAN_P50_N",
    "PAPER_LOADS_N",
    "conventional_median_p50_n",
    "conventional_p50_n",
    "implement_labels",
    "implement_loads",
    "reference_drafts",
    "soil_available",
    "soil_drafts",
]

#: Loads printed in the paper's sec:anchor findings and fig:f2 caption (the inputs of the
#: ledger rows anc_*), used only when the soil chapter is unavailable. [N]
PAPER_LOADS_N: dict[str, float] = {
    "cultivator_p50": 1400.0,
    "planter_p50": 1900.0,
    "hoe_p50": 800.0,
    "sprayer_p50": 140.0,
    "mower_p50": 500.0,
    "ripper_p50": 3000.0,
    "ripper_p90": 3800.0,
    "sweep_p50": 5200.0,
    "chisel_p50": 4200.0,
    "disk_p50": 3200.0,
    "drill_p50": 4600.0,
    "sweep_p90": 7250.0,
    "conventional_low": 8000.0,
    "conventional_chisel_p50": 14200.0,
    "conventional_sweep_p50": 15412.0,
}
#: Median conventional-library P50 draft printed in sec:soil ("about 6.2 kN"). [N]
PAPER_CONVENTIONAL_MEDIAN_P50_N = 6200.0


def soil_available() -> bool:
    """Whether ``ctlib.soil`` exists and exposes ``draft_percentiles``."""
    if importlib.util.find_spec("ctlib.soil") is None:
        return False
    return hasattr(importlib.import_module("ctlib.soil"), "draft_percentiles")


@cache
def _soil_drafts(sampler: str) -> pd.DataFrame | None:
    if not soil_available():
        return None
    soil = importlib.import_module("ctlib.soil")
    frame = soil.draft_percentiles(sampler=sampler)
    if not {"p50_n", "p90_n"} <= set(frame.columns):
        return None
    return frame


def soil_drafts(sampler: str = "violin") -> pd.DataFrame | None:
    """Per-implement draft percentiles from the soil chapter, or None if it is not available.

    Parameters
    ----------
    sampler : str
        Sampler of ``ctlib.soil.draft_percentiles`` (``"violin"``: fig:f4's run, spec §7.3).

    Returns
    -------
    pandas.DataFrame or None
        Indexed by implement with at least ``p50_n`` and ``p90_n``. [N]
    """
    frame = _soil_drafts(sampler)
    return None if frame is None else frame.copy()


def reference_drafts() -> pd.DataFrame:
    """The codesigned reference P50 / P90 (1800 / 3000 N) as a one-row draft table."""
    return pd.DataFrame(
        {"p50_n": [REFERENCE_P50_DRAFT_N], "p90_n": [REFERENCE_P90_DRAFT_N]},
        index=pd.Index(["codesigned reference"], name="implement"),
    )


@cache
def _soil_library() -> pd.DataFrame | None:
    if not soil_available():
        return None
    soil = importlib.import_module("ctlib.soil")
    if not hasattr(soil, "library_table"):
        return None
    table = soil.library_table()
    if not {"conventional_id", "conventional_p50_n"} <= set(table.columns):
        return None
    return table


def conventional_p50_n() -> pd.Series | None:
    """P50 draft of each conventional partner implement from the soil chapter, or None [N].

    Indexed by conventional implement id (e.g. ``chisel_plow_twisted``, ``sweep_plow``).
    """
    table = _soil_library()
    if table is None:
        return None
    return pd.Series(
        table["conventional_p50_n"].to_numpy(dtype=float),
        index=pd.Index(table["conventional_id"], name="implement"),
        name="p50_n",
    )


def conventional_median_p50_n() -> tuple[float, str]:
    """Median P50 draft of the conventional library and where it comes from [N].

    From the soil chapter's library run when available, else the paper's printed 6.2 kN.
    """
    conv = conventional_p50_n()
    if conv is None:
        return PAPER_CONVENTIONAL_MEDIAN_P50_N, "paper's ≈6.2 kN, sec:soil"
    return float(conv.median()), "soil chapter library sampler"


# Soil-chapter implement ids (spec data.md §1.2) -> short names of the ledger rows.
CODESIGNED = {
    "narrow_ripper_1shank": "ripper",
    "narrow_chisel_4tool": "chisel",
    "narrow_disk_1p5m": "disk",
    "narrow_cultivator_6tool": "cultivator",
    "narrow_sweep_1p5m": "sweep",
    "codesign_planter_4row": "planter",
    "codesign_drill_12row": "drill",
    "codesign_rotary_hoe_2m": "hoe",
    "codesign_sprayer_1m": "sprayer",
    "codesign_mower_1p5m": "mower",
}


def implement_loads() -> tuple[dict[str, float], str]:
    """Loads of the anchor findings keyed like :data:`PAPER_LOADS_N`, and their origin [N].

    Codesigned P50/P90 come from ``ctlib.soil.draft_percentiles(sampler="violin")`` when it
    is available, the conventional chisel and sweep plough P50 from its library run; the 8 kN
    lower end of the paper's conventional band and every load missing from the soil tables
    fall back to the paper's printed values.
    """
    loads = dict(PAPER_LOADS_N)
    frame = soil_drafts("violin")
    conv = conventional_p50_n()
    if conv is not None:
        for imp_id, key in (
            ("chisel_plow_twisted", "conventional_chisel_p50"),
            ("sweep_plow", "conventional_sweep_p50"),
        ):
            if imp_id in conv.index:
                loads[key] = float(conv[imp_id])
    if frame is None:
        return loads, "paper-printed loads (soil chapter not available)"
    found = 0
    for imp_id, short in CODESIGNED.items():
        if imp_id in frame.index:
            loads[f"{short}_p50"] = float(frame.loc[imp_id, "p50_n"])
            found += 1
            if f"{short}_p90" in loads:
                loads[f"{short}_p90"] = float(frame.loc[imp_id, "p90_n"])
    if found == 0:
        return loads, "paper-printed loads (soil table without the codesigned ids)"
    return loads, "soil chapter violin sampler (spec §7.3)"


def implement_labels(index: pd.Index) -> pd.Series:
    """Readable label of each implement id of ``index``.

    The soil chapter's label where it has one, else the id itself.
    """
    labels = pd.Series(index, index=index)
    if soil_available():
        soil = importlib.import_module("ctlib.soil")
        if hasattr(soil, "codesigned"):
            known = soil.codesigned()["label"].reindex(index)
            labels = known.fillna(labels)
    return labels
