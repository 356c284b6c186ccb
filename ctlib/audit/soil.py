"""Audit of the soil-draft chapter: ASABE D497.7 and the co-designed library.

Owns the ledger rows ``lib_*`` (sec:codesign, tab:codesigned-library) and ``drf_*``
(sec:soil).
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from ctlib import soil
from ctlib.audit import (
    ClaimCheck,
    Part,
    diverges,
    input_value,
    ledger_value,
    not_checkable,
    part,
    reproduced,
)
from ctlib.formatting import number_text

PREFIXES = ("lib_", "drf_")

#: Ledger stem of each co-designed implement in the ``lib_<stem>_*`` rows.
_STEMS = {
    "narrow_ripper_1shank": "subsoiler",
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

#: The paper's tab:codesigned-library: (conventional P50 [N], co-designed P50 [N], ratio).
PAPER_LIBRARY = {
    cod_id: tuple(ledger_value(f"lib_{stem}_{k}") for k in ("conv_p50", "codes_p50", "ratio"))
    for cod_id, stem in _STEMS.items()
}

RIPPER = "narrow_ripper_1shank"
#: Closed form of the D497.7 moldboard example, 1.0 (652 + 5.1 · 8²) · 15 per metre. [N/m]
MOLDBOARD_CLOSED_FORM_N_PER_M = (652 + 5.1 * 8**2) * 15


#: Paper values quoted in the chapter's comparison that are not rows of the claims ledger.
PAPER_QUOTES = {
    "sweep_p50_kn": 5.2,
    "ripper_p90_kn": 3.8,
    "cultivator_augers": 5,
    "kheiralla": "±10 %",
}


def paper_values(
    seed: int = soil.DRAFT_SEED,
    *,
    n_samples: int = soil.DEFAULT_SAMPLES,
    texture: str = "medium",
    texture_mode: str = "category",
    moisture_model: str = "quadratic",
) -> dict[str, float | int]:
    """The paper's numbers the chapter quotes (from the ledger), and how close the library is.

    Parameters are those of :func:`ctlib.soil.chapter.summary`.

    Returns
    -------
    dict
        ``paper_speed_lever_pct`` [%], ``paper_ripper_2_kn`` and ``paper_ripper_8_kn`` [kN],
        ``paper_ripper_saving_pct`` [%] (ledger values); ``n_p50`` (the P50s of the paper's
        library table) and ``max_p50_dev_n``, the largest ``|ours − paper|`` over them [N].
    """
    table = soil.library_table(
        seed, n=n_samples, texture=texture, texture_mode=texture_mode, moisture_model=moisture_model
    )
    dev_n = [
        abs(float(table.loc[i, col]) - ref)
        for i, (conv_ref, cod_ref, _) in PAPER_LIBRARY.items()
        for col, ref in (("conventional_p50_n", conv_ref), ("p50_n", cod_ref))
    ]
    return {
        "paper_speed_lever_pct": ledger_value("lib_speed_lever"),
        "paper_ripper_2_kn": ledger_value("drf_ripper_2kmh"),
        "paper_ripper_8_kn": ledger_value("drf_ripper_8kmh"),
        "paper_ripper_saving_pct": ledger_value("drf_ripper_speed_saving"),
        "n_p50": len(dev_n),
        "max_p50_dev_n": max(dev_n),
    }


def _fmt(value: object) -> str:
    return number_text(value) if isinstance(value, float) else str(value)


def comparison_table(v: Mapping[str, float]) -> pd.DataFrame:
    """Our values beside the paper's where the chapter departs from it or had to choose.

    Parameters
    ----------
    v : mapping
        :func:`ctlib.soil.chapter.summary` of the run shown.

    Returns
    -------
    DataFrame
        Indexed by quantity (unit in brackets); columns ``ours``, ``paper`` (text) and
        ``status``.
    """
    q = PAPER_QUOTES
    lo, hi = soil.SPEED_POINTS_KMH
    r2, r8 = ledger_value("drf_ripper_2kmh"), ledger_value("drf_ripper_8kmh")
    rows = [
        ("median ratio co-designed / conventional [-]", v["median_ratio"],
         ledger_value("lib_median_ratio"), "reproduced"),
        ("median co-designed P50 [N]", v["median_cod_p50_n"],
         ledger_value("lib_codes_median_p50"), "reproduced"),
        ("narrow sweep P50 / P90 [kN] (fig:f4 run)",
         f"{v['sweep_p50_kn']:.2f} / {v['sweep_p90_kn']:.2f}",
         f"{q['sweep_p50_kn']:g} / {ledger_value('drf_sweep_p50_p90'):g}", "reproduced"),
        ("ripper P90 [kN] (fig:f4 run)", v["ripper_p90_violin_kn"], q["ripper_p90_kn"],
         "reproduced"),
        ("cultivator augers, loose sand [-]", v["n_cultivator_augers"], q["cultivator_augers"],
         "count formula (D-09)"),
        (f"ripper draft {lo:g} → {hi:g} km/h [kN]",
         f"{v['ripper_2_kn']:.2f} → {v['ripper_8_kn']:.2f}", f"{r2:.2f} → {r8:.2f}",
         "diverges (D-08)"),
        (f"ripper saving {hi:g} → {lo:g} km/h [%]", v["ripper_saving_pct"],
         ledger_value("drf_ripper_speed_saving"), "diverges (D-08)"),
        ("speed lever, speed-dependent term [%]",
         f"{v['speed_lever_linear_pct']:.0f}–{v['speed_lever_quadratic_pct']:.0f}",
         f"≈{ledger_value('lib_speed_lever'):g}", "reproduced (median within ±15 pp)"),
        ("P50 with the stated sampler, ripper / sweep [N]",
         f"{v['stated_ripper_n']:,.0f} / {v['stated_sweep_n']:,.0f}",
         f"{ledger_value('lib_subsoiler_codes_p50'):,.0f} / "
         f"{ledger_value('lib_sweep_codes_p50'):,.0f}", "not used (D-07)"),
        ("agreement with Kheiralla et al. field data", "–", q["kheiralla"],
         "not reproduced (D-48)"),
    ]  # fmt: skip
    out = pd.DataFrame(rows, columns=["quantity", "ours", "paper", "status"]).set_index("quantity")
    out["ours"] = [_fmt(x) for x in out["ours"]]
    out["paper"] = [_fmt(x) for x in out["paper"]]
    return out


def _library_checks() -> list[ClaimCheck]:
    table = soil.library_table()
    out = []
    for cod_id in PAPER_LIBRARY:
        stem = _STEMS[cod_id]
        row = table.loc[cod_id]
        note = "library sampler of decision D-07 (seed 0xCAB1E)"
        out += [
            reproduced(f"lib_{stem}_conv_p50", row["conventional_p50_n"], note=note),
            reproduced(f"lib_{stem}_codes_p50", row["p50_n"], note=note),
            reproduced(f"lib_{stem}_ratio", row["ratio"]),
        ]
    return out


def _regime_parts() -> list[Part]:
    planter, chisel, ripper = (
        soil.implement(i) for i in ("codesign_planter_4row", "narrow_chisel_4tool", RIPPER)
    )
    return [
        part("planter B", float(planter["b"]), low=0.0, high=0.0),
        part("planter C", float(planter["c"]), low=0.0, high=0.0),
        part("narrow chisel B > 0", float(chisel["b"] > 0), low=1.0),
        part("narrow chisel C", float(chisel["c"]), low=0.0, high=0.0),
        part("narrow ripper C > 0", float(ripper["c"] > 0), low=1.0),
    ]


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    v = soil.summary()
    table = soil.library_table()
    planter = table.loc["codesign_planter_4row"]
    return [
        *_library_checks(),
        reproduced(
            "lib_planter_factor",
            planter["conventional_p50_n"] / planter["p50_n"],
            note=f"{planter['conventional_p50_n'] / 1e3:.2f} -> {planter['p50_n'] / 1e3:.2f} kN",
        ),
        input_value(
            "lib_conv_planter_desc",
            planter["conventional_p50_n"] / 1e3,
            note="description of the tractor planter (800 kg, 9 km/h); its draft is the modelled "
            f"conventional P50, {planter['conventional_p50_n'] / 1e3:.2f} kN",
        ),
        reproduced("lib_median_ratio", v["median_ratio"]),
        reproduced("lib_codes_median_p50", v["median_cod_p50_n"]),
        reproduced(
            "lib_conv_median_p50",
            v["median_conv_p50_kn"],
            note="S4 (sec:v-s4) sweeps to 5.25 kN instead (decision D-06)",
        ),
        reproduced("lib_median_factor", v["median_factor_ratio"]),
        reproduced(
            "lib_speed_lever",
            v["speed_lever_median_pct"],
            note="median over the five speed-dependent tools of the drop of the mean of "
            "B v + C v² from U[5, 9] to U[1.5, 2.5] km/h: linear tools "
            f"{v['speed_lever_linear_pct']:.0f} %, quadratic tools "
            f"{v['speed_lever_quadratic_pct']:.0f} %",
        ),
        reproduced(
            "lib_depth_lever",
            v["depth_lever_pct"],
            note="D497 is linear in T; the library's T* are not all 0.85 x the partner's",
        ),
        input_value(
            "lib_depth_extra_pass",
            None,
            note="input of the energy and economics chapters (one extra primary-tillage pass)",
        ),
        input_value(
            "drf_mc_samples",
            soil.DEFAULT_SAMPLES,
            note="count reproduced; the stated v ~ U[1, 4], T*±5 ranges are not used (D-07)",
        ),
        reproduced(
            "drf_sweep_p50_p90",
            v["sweep_p90_kn"],
            note="P90 (violin sampler, D-07)",
            parts=[
                part(
                    "P50 [kN]",
                    v["sweep_p50_kn"],
                    paper=ledger_value("drf_sweep_p50_p90", "paper_low"),
                    rel_tol=ledger_value("drf_sweep_p50_p90", "rel_tol"),
                )
            ],
        ),
        reproduced("drf_hoe_p50", v["hoe_p50_kn"]),
        reproduced("drf_sweep_margin", v["sweep_margin_ratio"]),
        reproduced(
            "drf_f4_zones",
            v["n_restricted"],
            note="number of implements in the loose-sand-restricted zone by auger count "
            "(decision D-10): sweep, chisel, disk, drill; the ripper needs exactly 9 Khand "
            "augers; every P90 fits the 9-auger Magnum anchor",
        ),
        reproduced(
            "drf_moldboard_check",
            100.0 * abs(v["moldboard_n_per_m"] / MOLDBOARD_CLOSED_FORM_N_PER_M - 1.0),
            note="error [%] against the closed form 14 676 N/m of the D497.7 coefficients "
            "(the standard's worked example is not bundled; decision D-48)",
        ),
        not_checkable(
            "drf_kheiralla",
            "the Kheiralla et al. field data are not bundled, so the ±10 % agreement is not "
            "reproduced (decision D-48)",
        ),
        diverges(
            "drf_ripper_2kmh",
            v["ripper_2_kn"],
            expected=2.9733,
            reason="D-08: the ripper's D497 coefficients at T* = 15 cm, θ = 0.20 give 2.97 kN",
            basis="paper_inconsistent",
        ),
        diverges(
            "drf_ripper_8kmh",
            v["ripper_8_kn"],
            expected=4.3503,
            reason="D-08: the ripper's D497 coefficients at T* = 15 cm, θ = 0.20 give 4.35 kN",
            basis="paper_inconsistent",
        ),
        diverges(
            "drf_ripper_speed_saving",
            v["ripper_saving_pct"],
            expected=31.652,
            reason="D-08: C/A = 0.008 gives a 32 % drop; 41 % would need C/A ≈ 0.012",
            basis="paper_inconsistent",
        ),
        reproduced(
            "drf_regimes",
            None,
            note="the speed coefficients B, C of the three tools (soil.implement)",
            parts=_regime_parts(),
        ),
    ]
