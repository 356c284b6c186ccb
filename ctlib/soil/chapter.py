"""The numbers and tables of the soil-draft chapter (notebooks/03_soil_draft.py).

:func:`summary` returns every number the chapter quotes, with units in its keys; the table
functions return the DataFrames the chapter shows. They only combine the models of
:mod:`ctlib.soil` (the D497.7 draft, the seeded samplers and the auger counts).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd

from ctlib import params
from ctlib.errors import ParameterError
from ctlib.params import ReferenceParams
from ctlib.physics import AUGER_SAFETY_FACTOR, augers_required
from ctlib.soil.anchor import CAPACITIES_N, ZONES, anchor_feasibility, envelope_n
from ctlib.soil.draft import (
    MOISTURE_MODELS,
    REFERENCE_THETA,
    draft_n,
    moisture_factor,
    speed_term_reduction,
)
from ctlib.soil.library import (
    TEXTURE_MODES,
    TEXTURES,
    agronomic_table,
    codesigned,
    conventional,
    implement,
    texture_factor,
)
from ctlib.soil.sampler import (
    DEFAULT_SAMPLES,
    DRAFT_SEED,
    SAMPLERS,
    draft_percentiles,
    library_summary,
    library_table,
)

__all__ = [
    "DEPTH_FACTOR",
    "LEVER_FAST_KMH",
    "LEVER_SLOW_KMH",
    "MOLDBOARD_DEPTH_CM",
    "MOLDBOARD_SPEED_KMH",
    "REFERENCE_OPTIONS",
    "SPEED_POINTS_KMH",
    "agronomic_view",
    "anchor_view",
    "headline",
    "implement_pairs_view",
    "library_view",
    "off_reference_designs",
    "summary",
    "violin_order",
]

RIPPER, CHISEL, SWEEP = "narrow_ripper_1shank", "narrow_chisel_4tool", "narrow_sweep_1p5m"
PLANTER, HOE, DISK = "codesign_planter_4row", "codesign_rotary_hoe_2m", "narrow_disk_1p5m"
CULTIVATOR, SPRAYER = "narrow_cultivator_6tool", "codesign_sprayer_1m"

#: The paper's slow and fast comparison speeds of the ripper (fig:f5). [km/h]
SPEED_POINTS_KMH = (2.0, 8.0)
#: Slow and fast speed windows of the speed lever (sec:codesign). [km/h]
LEVER_SLOW_KMH, LEVER_FAST_KMH = (1.5, 2.5), (5.0, 9.0)
#: The depth lever of sec:codesign: working at this fraction of a depth. [-]
DEPTH_FACTOR = 0.85
#: The D497.7 worked example of the moldboard plough: speed [km/h] and depth [cm].
MOLDBOARD_SPEED_KMH, MOLDBOARD_DEPTH_CM = 8.0, 15.0
#: The sampler options of the reference run (the paper's values are checked only there).
REFERENCE_OPTIONS: Mapping[str, Any] = {
    "seed": DRAFT_SEED,
    "n_samples": DEFAULT_SAMPLES,
    "texture": "medium",
    "texture_mode": "category",
    "moisture_model": "quadratic",
}


def _check_options(texture: str, texture_mode: str, moisture_model: str) -> None:
    for name, value, allowed in (
        ("texture", texture, TEXTURES),
        ("texture_mode", texture_mode, TEXTURE_MODES),
        ("moisture_model", moisture_model, MOISTURE_MODELS),
    ):
        if value not in allowed:
            raise ParameterError(f"{name}: expected one of {allowed}, got {value!r}")


def _sampled(
    seed: int, n_samples: int, texture: str, texture_mode: str, moisture_model: str
) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """(library table, violin percentiles, stated percentiles, anchor zones) of one setup."""
    _check_options(texture, texture_mode, moisture_model)
    opts = {"n": n_samples, "texture": texture, "texture_mode": texture_mode}
    opts["moisture_model"] = moisture_model
    library = library_table(seed, **opts)
    violin = draft_percentiles("violin", seed, **opts)
    stated = draft_percentiles("stated", seed, **opts)
    return library, violin, stated, anchor_feasibility(violin)


def summary(
    p: ReferenceParams | None = None,
    *,
    seed: int = DRAFT_SEED,
    n_samples: int = DEFAULT_SAMPLES,
    texture: str = "medium",
    texture_mode: str = "category",
    moisture_model: str = "quadratic",
) -> dict[str, float | int]:
    """Every number the soil-draft chapter quotes.

    Parameters
    ----------
    p : ReferenceParams, optional
        Reference parameters (default :func:`ctlib.params.reference`); only the reference
        draft and speed are read from them.
    seed : int
        Seed of the three Monte Carlo runs (default 0xCAB1E).
    n_samples : int
        Samples per implement (default 5000).
    texture, texture_mode, moisture_model : str
        Soil texture (:data:`ctlib.soil.TEXTURES`), texture-factor mode and moisture model.

    Returns
    -------
    dict
        Keys carry their unit (``_n``, ``_kn`` [kN], ``_pct`` [%], ``_kmh`` [km/h], ``_cm``
        [cm], ``_ratio`` dimensionless, ``n_*`` counts). Groups: the library medians and ratios
        (tab:codesigned-library; ``median_*``, ``*_ratio``, ``planter_*``); the draft model's
        factors (``fi_*``, ``fm_*``, ``seeding_row_ratio``, ``moldboard_n_per_m``); the levers
        (``speed_lever_*_pct``, ``depth_lever_pct``); the fig:f4 run (``*_p50_kn``,
        ``*_p90_kn``, ``cultivator_p50_n``) and its auger counts and envelopes
        (``n_*_augers*``, ``khand_*``, ``magnum_*``); the speed curve (``ripper_2_kn``,
        ``ripper_8_kn``, ``chisel_*_n``, ``planter_flat_n``); the sampling boxes
        (``cod_*``, ``conv_*``, ``violin_dt_cm``, ``stated_*``, ``theta_*_pct``) and the
        chapter's fixed operating points (``slow_*``, ``fast_*``, ``mb_*``).
    """
    p = params.reference() if p is None else p
    library, violin, stated, zones = _sampled(
        seed, n_samples, texture, texture_mode, moisture_model
    )
    lib = library_summary(library)
    cod, conv = codesigned(), conventional()
    box = {name: SAMPLERS[name]["codesigned"] for name in SAMPLERS}
    conv_box = SAMPLERS["library"]["conventional"]
    khand_n, magnum_n, sf = CAPACITIES_N["khand"], CAPACITIES_N["magnum"], AUGER_SAFETY_FACTOR
    kw = {"texture": texture, "texture_mode": texture_mode}
    ripper_2, ripper_8 = draft_n(RIPPER, np.array(SPEED_POINTS_KMH), **kw)
    chisel_1, chisel_8 = draft_n(CHISEL, np.array([box["library"].speed_kmh[0], 8.0]), **kw)
    speed_tools = [i for i in cod.index if cod.loc[i, "b"] > 0 or cod.loc[i, "c"] > 0]
    lever = pd.Series(
        {i: speed_term_reduction(i, LEVER_SLOW_KMH, LEVER_FAST_KMH) for i in speed_tools}
    )
    depth_ratio = draft_n(SWEEP, 2.0, DEPTH_FACTOR * 10.0) / draft_n(SWEEP, 2.0, 10.0)
    moldboard_n = draft_n("moldboard_plow", MOLDBOARD_SPEED_KMH, MOLDBOARD_DEPTH_CM, texture="fine")
    conv_magnum = augers_required(library["conventional_p50_n"].to_numpy(), magnum_n)
    conv_magnum = pd.Series(conv_magnum, index=library.index)
    k50, k90 = zones["augers_khand_p50"], zones["augers_khand_p90"]
    return {
        "n_samples": n_samples,
        "n_codesigned": len(cod),
        "n_conventional": len(conv),
        "median_ratio": lib["median_ratio"],
        "median_reduction_pct": lib["median_reduction_pct"],
        "median_cod_p50_n": lib["median_codesigned_p50_n"],
        "median_conv_p50_kn": lib["median_conventional_p50_n"] / 1e3,
        "median_factor_ratio": lib["median_factor"],
        "min_ratio": float(library["ratio"].min()),
        "max_ratio": float(library["ratio"].max()),
        "ripper_ratio": float(library.loc[RIPPER, "ratio"]),
        "ripper_lib_p50_n": float(library.loc[RIPPER, "p50_n"]),
        "subsoiler_lib_p50_n": float(library.loc[RIPPER, "conventional_p50_n"]),
        "sweep_lib_p50_n": float(library.loc[SWEEP, "p50_n"]),
        "sweep_plow_lib_p50_n": float(library.loc[SWEEP, "conventional_p50_n"]),
        "sprayer_ratio": float(library.loc[SPRAYER, "ratio"]),
        "planter_conv_kn": float(library.loc[PLANTER, "conventional_p50_n"]) / 1e3,
        "planter_cod_kn": float(library.loc[PLANTER, "p50_n"]) / 1e3,
        "planter_factor_ratio": float(
            library.loc[PLANTER, "conventional_p50_n"] / library.loc[PLANTER, "p50_n"]
        ),
        "fm_min_ratio": float(moisture_factor(0.20)),
        "fm_max_ratio": float(moisture_factor(0.28)),
        "fi_primary_ratio": texture_factor(RIPPER, texture, texture_mode),
        "fi_seeding_ratio": texture_factor(PLANTER, texture, texture_mode),
        "seeding_row_ratio": float(
            library.loc[PLANTER, "p50_n"]
            / (cod.loc[PLANTER, "a"] * cod.loc[PLANTER, "width_count"])
        ),
        "ripper_depth_cm": float(cod.loc[RIPPER, "typical_depth_cm"]),
        "subsoiler_depth_cm": float(conv.loc[cod.loc[RIPPER, "partner"], "typical_depth_cm"]),
        "speed_lever_linear_pct": 100 * float(lever.min()),
        "speed_lever_quadratic_pct": 100 * float(lever.max()),
        "speed_lever_median_pct": 100 * float(lever.median()),
        "moldboard_n_per_m": float(moldboard_n / implement("moldboard_plow")["width_count"]),
        "sweep_p50_kn": float(violin.loc[SWEEP, "p50_n"]) / 1e3,
        "sweep_p90_kn": float(violin.loc[SWEEP, "p90_n"]) / 1e3,
        "ripper_p50_violin_kn": float(violin.loc[RIPPER, "p50_n"]) / 1e3,
        "ripper_p90_violin_kn": float(violin.loc[RIPPER, "p90_n"]) / 1e3,
        "hoe_p50_kn": float(violin.loc[HOE, "p50_n"]) / 1e3,
        "disk_p50_kn": float(violin.loc[DISK, "p50_n"]) / 1e3,
        "cultivator_p50_n": float(violin.loc[CULTIVATOR, "p50_n"]),
        "n_cultivator_augers": int(k50[CULTIVATOR]),
        "n_ripper_augers": int(k50[RIPPER]),
        "n_ripper_augers_exact": float(sf * violin.loc[RIPPER, "p50_n"] / khand_n),
        "n_ripper_augers_p90": int(k90[RIPPER]),
        "n_sweep_augers_magnum_p90": int(zones.loc[SWEEP, "augers_magnum_p90"]),
        "sweep_margin_ratio": float(envelope_n(magnum_n) / violin.loc[SWEEP, "p90_n"]),
        "n_feasible": int((zones["zone"] == ZONES[0]).sum()),
        "n_restricted": int((zones["zone"] == ZONES[1]).sum()),
        "khand_n": khand_n,
        "magnum_n": magnum_n,
        "khand_kn": envelope_n(khand_n) / 1e3,
        "magnum_kn": envelope_n(magnum_n) / 1e3,
        "khand_sf_kn": envelope_n(khand_n, safety_factor=sf) / 1e3,
        "magnum_sf_kn": envelope_n(magnum_n, safety_factor=sf) / 1e3,
        "auger_sf_ratio": sf,
        "conv_chisel_kn": float(library.loc[CHISEL, "conventional_p50_n"]) / 1e3,
        "conv_sweep_kn": float(library.loc[SWEEP, "conventional_p50_n"]) / 1e3,
        "n_conv_chisel_augers_magnum": int(conv_magnum[CHISEL]),
        "n_conv_sweep_augers_magnum": int(conv_magnum[SWEEP]),
        "ripper_2_kn": float(ripper_2) / 1e3,
        "ripper_8_kn": float(ripper_8) / 1e3,
        "ripper_saving_pct": 100 * float(1 - ripper_2 / ripper_8),
        "chisel_1_n": float(chisel_1),
        "chisel_8_n": float(chisel_8),
        "planter_flat_n": float(draft_n(PLANTER, 0.5, **kw)),
        "ripper_c_over_a_h2_per_km2": float(cod.loc[RIPPER, "c"] / cod.loc[RIPPER, "a"]),
        "stated_ripper_n": float(stated.loc[RIPPER, "p50_n"]),
        "stated_sweep_n": float(stated.loc[SWEEP, "p50_n"]),
        "ref_draft_n": float(p.draft_n),
        "theta_ref_pct": 100 * REFERENCE_THETA,
        "theta_lo_pct": 100 * box["library"].theta[0],
        "theta_hi_pct": 100 * box["library"].theta[1],
        "cod_v_lo_kmh": box["library"].speed_kmh[0],
        "cod_v_hi_kmh": box["library"].speed_kmh[1],
        "cod_dt_cm": box["library"].depth_halfwidth_cm,
        "conv_v_lo_kmh": conv_box.speed_kmh[0],
        "conv_v_hi_kmh": conv_box.speed_kmh[1],
        "conv_dt_cm": conv_box.depth_halfwidth_cm,
        "violin_dt_cm": box["violin"].depth_halfwidth_cm,
        "stated_v_lo_kmh": box["stated"].speed_kmh[0],
        "stated_v_hi_kmh": box["stated"].speed_kmh[1],
        "stated_dt_cm": box["stated"].depth_halfwidth_cm,
        "mb_speed_kmh": MOLDBOARD_SPEED_KMH,
        "mb_depth_cm": MOLDBOARD_DEPTH_CM,
        "depth_factor_ratio": DEPTH_FACTOR,
        "depth_lever_pct": 100 * float(1 - depth_ratio),
        "slow_lo_kmh": LEVER_SLOW_KMH[0],
        "slow_hi_kmh": LEVER_SLOW_KMH[1],
        "fast_lo_kmh": LEVER_FAST_KMH[0],
        "fast_hi_kmh": LEVER_FAST_KMH[1],
        "slow_point_kmh": SPEED_POINTS_KMH[0],
        "fast_point_kmh": SPEED_POINTS_KMH[1],
        "chisel_lo_kmh": box["library"].speed_kmh[0],
        "disk_depth_cut_cm": float(
            conv.loc[cod.loc[DISK, "partner"], "typical_depth_cm"]
            - cod.loc[DISK, "typical_depth_cm"]
        ),
        "speed_max_kmh": float(p.speed_max_kmh),
    }


def _depth_text(x: float) -> str:
    return "–" if pd.isna(x) else f"{x:g}"


def implement_pairs_view() -> pd.DataFrame:
    """The co-designed library beside its conventional partners, as displayed text.

    Returns
    -------
    DataFrame
        Indexed by the co-designed label; the D497.7 coefficients ``A``, ``B``, ``C``, the
        size, the typical depth ``T* [cm]`` and the partner's label, ``A``, size and depth.
    """
    cod, conv = codesigned(), conventional()
    partner = conv.loc[cod["partner"]]
    size = [f"{w:g} {u}" for w, u in zip(cod["width_count"], cod["width_unit"], strict=True)]
    psize = [
        f"{w:g} {u}" for w, u in zip(partner["width_count"], partner["width_unit"], strict=True)
    ]
    view = pd.DataFrame(
        {
            "operation": cod["operation"].to_numpy(),
            "A": [f"{v:g}" for v in cod["a"]],
            "B": [f"{v:g}" for v in cod["b"]],
            "C": [f"{v:g}" for v in cod["c"]],
            "width": size,
            "T* [cm]": [_depth_text(v) for v in cod["typical_depth_cm"]],
            "partner": partner["label"].to_numpy(),
            "partner A": [f"{v:g}" for v in partner["a"]],
            "partner width": psize,
            "partner T* [cm]": [_depth_text(v) for v in partner["typical_depth_cm"]],
        },
        index=pd.Index(cod["label"].to_numpy(), name="co-designed implement"),
    )
    return view


def library_view(
    seed: int = DRAFT_SEED,
    *,
    n_samples: int = DEFAULT_SAMPLES,
    texture: str = "medium",
    texture_mode: str = "category",
    moisture_model: str = "quadratic",
) -> pd.DataFrame:
    """Paper tab:codesigned-library as displayed text, with the median row of the ten.

    Parameters are those of :func:`summary`. Returns one row per operation: the conventional
    implement and its P50 [N], the co-designed implement, its P10/P50/P90 [N] and the ratio.
    """
    library = _sampled(seed, n_samples, texture, texture_mode, moisture_model)[0]
    lib = library_summary(library)
    out = pd.DataFrame(
        {
            "conventional implement": library["conventional"],
            "conv. P50 [N]": [f"{v:,.0f}" for v in library["conventional_p50_n"]],
            "co-designed implement": library["codesigned"],
            "codes. P10 [N]": [f"{v:,.0f}" for v in library["p10_n"]],
            "codes. P50 [N]": [f"{v:,.0f}" for v in library["p50_n"]],
            "codes. P90 [N]": [f"{v:,.0f}" for v in library["p90_n"]],
            "ratio": [f"{v:.2f}×" for v in library["ratio"]],
        }
    )
    out.loc["median of the ten"] = [
        "",
        f"{lib['median_conventional_p50_n']:,.0f}",
        "",
        "",
        f"{lib['median_codesigned_p50_n']:,.0f}",
        "",
        f"{lib['median_ratio']:.2f}×",
    ]
    out.index = pd.Index([*library["operation"], "median of the ten"], name="operation")
    return out


def agronomic_view() -> pd.DataFrame:
    """The paper's agronomic verdict for each operation: source of the saving, equivalence."""
    agro = agronomic_table()
    agro.index = pd.Index(agro["operation"], name="operation (conventional → co-designed)")
    return agro[["reduction_source", "equivalence"]].rename(
        columns={
            "reduction_source": "source of the draft reduction",
            "equivalence": "agronomic equivalence",
        }
    )


def violin_order(percentiles: pd.DataFrame) -> list[str]:
    """Implement ids sorted by their P50 draft (the row order of fig:f4 and its table)."""
    return list(percentiles.sort_values("p50_n").index)


def anchor_view(
    seed: int = DRAFT_SEED,
    *,
    n_samples: int = DEFAULT_SAMPLES,
    texture: str = "medium",
    texture_mode: str = "category",
    moisture_model: str = "quadratic",
) -> pd.DataFrame:
    """P50/P90 draft [N] of the fig:f4 run, the augers needed in both soils and the zone.

    Parameters are those of :func:`summary`. Rows are the co-designed labels, by P50.
    """
    violin, zones = _sampled(seed, n_samples, texture, texture_mode, moisture_model)[1::2]
    order = violin_order(violin)

    def pair(ref: str) -> list[str]:
        return [
            f"{a} / {b}"
            for a, b in zip(zones[f"augers_{ref}_p50"], zones[f"augers_{ref}_p90"], strict=True)
        ]

    view = pd.DataFrame(
        {
            "P50 [N]": [f"{v:,.0f}" for v in violin["p50_n"]],
            "P90 [N]": [f"{v:,.0f}" for v in violin["p90_n"]],
            "augers, loose sand (P50 / P90)": pair("khand"),
            "augers, medium-dense (P50 / P90)": pair("magnum"),
            "zone": zones["zone"],
        },
        index=violin.index,
    ).loc[order]
    label = codesigned()["label"]
    view.index = pd.Index([label[i] for i in order], name="co-designed implement")
    return view


def off_reference_designs() -> tuple[pd.DataFrame, pd.DataFrame]:
    """Three fixed designs away from the operating points, and their draft ``draft_n`` [N]."""
    designs = pd.DataFrame(
        {
            "implement": ["narrow_chisel_4tool", "codesign_planter_4row", "codesign_mower_1p5m"],
            "speed_kmh": [3.0, 6.0, 9.0],
            "theta": [0.12, 0.25, 0.32],
        }
    )
    drafts = [float(draft_n(i, s, theta=t)) for i, s, t in designs.itertuples(index=False)]
    return designs, pd.DataFrame({"draft_n": drafts})


def headline(values: Mapping[str, float]) -> dict[str, float]:
    """The chapter's headline numbers (its last output, pinned by nbval) from :func:`summary`.

    Names and units are those of the headline table: draft in N, saving in %.
    """
    return {
        "median_ratio": values["median_ratio"],
        "median_codesigned_p50_n": values["median_cod_p50_n"],
        "median_conventional_p50_n": 1e3 * values["median_conv_p50_kn"],
        "ripper_p50_n": values["ripper_lib_p50_n"],
        "subsoiler_p50_n": values["subsoiler_lib_p50_n"],
        "sweep_p50_n": values["sweep_lib_p50_n"],
        "sweep_plow_p50_n": values["sweep_plow_lib_p50_n"],
        "sweep_p90_violin_n": 1e3 * values["sweep_p90_kn"],
        "hoe_p50_violin_n": 1e3 * values["hoe_p50_kn"],
        "ripper_2kmh_n": 1e3 * values["ripper_2_kn"],
        "ripper_8kmh_n": 1e3 * values["ripper_8_kn"],
        "ripper_speed_saving_pct": values["ripper_saving_pct"],
        "n_loose_sand_feasible": values["n_feasible"],
        "moldboard_n_per_m": values["moldboard_n_per_m"],
    }
