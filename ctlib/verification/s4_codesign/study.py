"""Verification study S4: what is left of the design when the co-design draft reduction falls short.

One face for the study (shape of issue 12): a frozen :class:`Config` holding the numbers the
chapter quotes about the sweep (its end point, the marked shortfall, the number of steps, the
plough band, the cable), :func:`run` pushing the sweep and the chapter's extra points through
the pipeline, and a frozen :class:`Result` whose :meth:`Result.summary` returns every number the
chapter quotes (units in the keys) and whose :meth:`Result.frame` is the sweep table. The chain
itself is :mod:`ctlib.verification.s4_codesign.model` (spec models.md §20, decision D-06).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ctlib import economics
from ctlib.constants import DECARES_PER_HA, WH_PER_KWH
from ctlib.errors import ParameterError
from ctlib.params import ReferenceParams, reference
from ctlib.physics import anchor, cables, drafts
from ctlib.rng import check_seed
from ctlib.validation import check_in_range, check_integer
from ctlib.verification.s4_codesign import model

__all__ = ["CASE_COLUMNS", "CASE_FORMATS", "DEFAULT_SEED", "Config", "Result", "run"]

#: The study is deterministic; the seed is accepted for a uniform face and not used.
DEFAULT_SEED = 0

#: Columns of :meth:`Result.cases_frame`: sweep field -> column shown.
CASE_COLUMNS: dict[str, str] = {
    "draft_kn": "draft [kN]",
    "delivered_fraction": "f [-]",
    "energy_wh_per_decare": "energy [Wh/dec]",
    "decares_per_day_offgrid": "off-grid [dec/day]",
    "annual_capacity_ha": "capacity [ha/yr]",
    "augers_khand_2024": "augers Khand",
    "augers_magnum_2024": "augers Magnum",
    "augers_s7_loose": "augers S7 loose",
    "augers_s7_medium_dense": "augers S7 dense",
    "npv_offgrid_eur": "NPV off-grid [EUR]",
    "npv_grid_backed_eur": "NPV grid-backed [EUR]",
}

#: Text format of each quantity of :meth:`Result.cases_table`; the auger counts are whole numbers.
CASE_FORMATS: dict[str, str] = {
    "draft [kN]": "{:.2f}",
    "f [-]": "{:.2f}",
    "energy [Wh/dec]": "{:.1f}",
    "off-grid [dec/day]": "{:.2f}",
    "capacity [ha/yr]": "{:.0f}",
    "augers Khand": "{:d}",
    "augers Magnum": "{:d}",
    "augers S7 loose": "{:d}",
    "augers S7 dense": "{:d}",
    "NPV off-grid [EUR]": "{:,.0f}",
    "NPV grid-backed [EUR]": "{:,.0f}",
}


@dataclass(frozen=True)
class Config:
    """Set-up of S4 (spec models.md §20; the defaults are the spec's values).

    Attributes
    ----------
    draft_max_n : float
        End of the sweep, the conventional draft as sec:v-s4 states it (5250 N, D-06). [N]
    shortfall_fraction : float
        Delivered fraction of the marked point, the paper's "0.60x" (D-06). [-]
    n_sweep : int
        Evenly spaced sweep points from the reference draft to ``draft_max_n`` (24).
    plough_lo_n, plough_hi_n : float
        The conventional chisel/sweep plough band of sec:codesign-sensitivity (14-15 kN). [N]
    check_draft_n : float
        Draft of the paper's intermediate auger count (3.0 kN, "9 at 3.0 kN"). [N]
    n_dense : int
        Points of the dense copy of the sweep that draws the auger step lines (691).
    cable_id : str
        Rope of ``data/cable_properties.csv`` for the tension balance.
    """

    draft_max_n: float = model.DRAFT_MAX_N
    shortfall_fraction: float = model.SHORTFALL_FRACTION
    n_sweep: int = model.N_SWEEP
    plough_lo_n: float = 14e3
    plough_hi_n: float = 15e3
    check_draft_n: float = 3000.0
    n_dense: int = 691
    cable_id: str = cables.DESIGN_CABLE

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        check_in_range("draft_max_n", self.draft_max_n, 100.0, 1e6, unit="N")
        check_in_range("shortfall_fraction", self.shortfall_fraction, 0.0, 1.0)
        for name in ("n_sweep", "n_dense"):
            check_integer(name, getattr(self, name), 2, model.MAX_SWEEP_POINTS)
        check_in_range("plough_lo_n", self.plough_lo_n, 1.0, 1e6, unit="N")
        check_in_range("plough_hi_n", self.plough_hi_n, self.plough_lo_n, 1e6, unit="N")
        check_in_range("check_draft_n", self.check_draft_n, 1.0, 1e6, unit="N")
        cables.cable(self.cable_id)  # unknown rope: a ParameterError naming it


@dataclass(frozen=True, eq=False)
class Result:
    """The S4 sweep and the chapter's extra points, for one configuration and design.

    Attributes
    ----------
    config : Config
    params : ReferenceParams
        The design; its ``draft_n`` is the co-designed reference draft.
    sweep : CodesignSweep
        The sweep: ``n_sweep`` even steps plus the marked shortfall point.
    conv_median_n : float
        The conventional-library median draft of the soil chapter (an extra point). [N]
    conv, alt, check : dict
        Sweep rows at ``conv_median_n``, at the other reading of the shortfall
        (``shortfall_fraction x draft_max_n``) and at ``check_draft_n``.
    plough : CodesignSweep
        The reference and the two plough drafts.
    """

    config: Config
    params: ReferenceParams
    sweep: model.CodesignSweep
    conv_median_n: float
    conv: dict[str, float]
    alt: dict[str, float]
    check: dict[str, float]
    plough: model.CodesignSweep

    @property
    def mark_draft_n(self) -> float:
        """Draft of the marked shortfall point, D(f) [N]."""
        return float(
            model.shortfall_draft_n(
                self.config.shortfall_fraction, self.params.draft_n, self.config.draft_max_n
            )
        )

    def rows(self) -> dict[str, dict[str, float]]:
        """Sweep rows at the reference, the marked point, the end point and the median."""
        s = self.sweep
        return {
            "ref": s.at(s.draft_ref_n),
            "mark": s.at(self.mark_draft_n),
            "end": s.at(s.draft_max_n),
            "conv": self.conv,
        }

    def dense(self) -> model.CodesignSweep:
        """The sweep on ``n_dense`` even drafts (draws the auger counts at their switch points)."""
        d = np.linspace(self.params.draft_n, self.config.draft_max_n, self.config.n_dense)
        return model.run_sweep(
            d, self.params, draft_max_n=self.config.draft_max_n, cable_id=self.config.cable_id
        )

    def summary(self) -> dict[str, float | int | bool]:
        """Every number the S4 chapter quotes, units in the keys.

        Groups: the sweep (``draft_*_n``/``_kn``, ``n_drafts``, ``n_sweep``, the marked point
        ``f_mark_frac``/``f_mark_pct``/``mark_draft_n`` and the other reading ``alt_draft_n``,
        the median ``conv_median_*``); at the reference (``*_ref``), marked point (``*_mark``),
        end point (``*_end``) and median (``*_conv``): energy ``e_*_wh_per_decare`` and its
        ratios ``e_ratio_*``, off-grid area ``t_*_decares_per_day`` and its losses
        ``t_loss_*_pct``, capacity ``cap_*_ha`` [ha/yr], pulling power ``pull_*_w``, battery
        shortfall ``grid_*_kwh`` [kWh/day]; the Anchor (capacities ``*_cap_n``/``s7_*_n``,
        counts ``n_khand_*``, ``n_magnum_*``, ``n_s7_*``, limits ``khand_limit_*``,
        ``s7_limit_kn``, ``khand_non_decreasing``); the money (``npv_*_eur``,
        ``npv_loss_pct``, ``extra_kwh_end`` [kWh/yr], ``grid_eur_end`` [EUR/yr],
        ``af_ratio``, ``rate_pct``, ``horizon_yr``); the plough band (``plough_*_kn``,
        ``n_*_15kn``, ``t_15kn_*``, ``npv_grid_15kn_eur``); and the farm inputs.
        """
        cfg, p, s = self.config, self.params, self.sweep
        r = self.rows()
        ref, mark, end, conv = r["ref"], r["mark"], r["end"], r["conv"]
        hi = self.plough.at(cfg.plough_hi_n)
        caps = s.capacities_n
        khand_limit_n = float(
            anchor.allowable_load_n(anchor.ANCHOR_AUGERS, caps[anchor.WORST_CASE])
        )
        khand_limit_f = float(model.delivered_fraction(khand_limit_n, p.draft_n, cfg.draft_max_n))
        s7_limit_n = float(anchor.allowable_load_n(anchor.ANCHOR_AUGERS, caps["s7_loose"]))
        npv_loss = end["npv_offgrid_eur"] - end["npv_grid_backed_eur"]
        e_ref, t_ref = ref["energy_wh_per_decare"], ref["decares_per_day_offgrid"]
        return {
            "draft_ref_n": s.draft_ref_n,
            "draft_max_n": s.draft_max_n,
            "draft_ref_kn": s.draft_ref_n / 1e3,
            "draft_max_kn": s.draft_max_n / 1e3,
            "n_drafts": s.draft_n.size,
            "n_sweep": cfg.n_sweep,
            "f_mark_frac": cfg.shortfall_fraction,
            "f_mark_pct": 100 * cfg.shortfall_fraction,
            "mark_draft_n": self.mark_draft_n,
            "alt_draft_n": cfg.shortfall_fraction * cfg.draft_max_n,
            "conv_median_n": self.conv_median_n,
            "conv_median_kn": self.conv_median_n / 1e3,
            "e_ref_wh_per_decare": e_ref,
            "e_mark_wh_per_decare": mark["energy_wh_per_decare"],
            "e_end_wh_per_decare": end["energy_wh_per_decare"],
            "e_conv_wh_per_decare": conv["energy_wh_per_decare"],
            "e_alt_wh_per_decare": self.alt["energy_wh_per_decare"],
            "e_ratio_mark": mark["energy_wh_per_decare"] / e_ref,
            "e_ratio_end": model.energy_penalty_ratio(s),
            "e_ratio_conv": conv["energy_wh_per_decare"] / e_ref,
            "draft_ratio_end": s.draft_max_n / s.draft_ref_n,
            "t_ref_decares_per_day": t_ref,
            "t_mark_decares_per_day": mark["decares_per_day_offgrid"],
            "t_end_decares_per_day": end["decares_per_day_offgrid"],
            "t_conv_decares_per_day": conv["decares_per_day_offgrid"],
            "t_loss_mark_pct": 100 * (1 - mark["decares_per_day_offgrid"] / t_ref),
            "t_loss_end_pct": 100 * (1 - end["decares_per_day_offgrid"] / t_ref),
            "t_naive_mark_decares_per_day": t_ref * e_ref / mark["energy_wh_per_decare"],
            "cap_end_ha": end["annual_capacity_ha"],
            "cap_conv_ha": conv["annual_capacity_ha"],
            "farm_ha": p.farm_area_ha_per_yr,
            "farm_decares": p.farm_area_ha_per_yr * DECARES_PER_HA,
            "op_days_per_yr": p.op_days_per_year,
            "pull_ref_w": ref["pulling_power_w"],
            "pull_end_w": end["pulling_power_w"],
            "grid_ref_kwh": ref["grid_wh_per_day"] / WH_PER_KWH,
            "grid_end_kwh": end["grid_wh_per_day"] / WH_PER_KWH,
            "motor_cont_w": p.motor_continuous_w,
            "sf_ratio": anchor.AUGER_SAFETY_FACTOR,
            "n_installed": anchor.ANCHOR_AUGERS,
            "khand_cap_n": caps[anchor.WORST_CASE],
            "magnum_cap_n": caps[anchor.NOMINAL],
            "s7_loose_n": caps["s7_loose"],
            "s7_dense_n": caps["s7_medium_dense"],
            "n_khand_ref": ref["augers_khand_2024"],
            "n_khand_mark": mark["augers_khand_2024"],
            "n_khand_end": end["augers_khand_2024"],
            "n_khand_conv": conv["augers_khand_2024"],
            "n_khand_3kn": self.check["augers_khand_2024"],
            "khand_non_decreasing": bool(np.all(np.diff(s.augers[anchor.WORST_CASE]) >= 0)),
            "n_magnum_end": end["augers_magnum_2024"],
            "n_s7_end": end["augers_s7_loose"],
            "n_s7_mark": mark["augers_s7_loose"],
            "khand_limit_n": khand_limit_n,
            "khand_limit_f_pct": 100 * khand_limit_f,
            "s7_limit_kn": s7_limit_n / 1e3,
            "npv_off_eur": ref["npv_offgrid_eur"],
            "npv_end_over_ref_ratio": end["npv_offgrid_eur"] / ref["npv_offgrid_eur"],
            "npv_grid_end_eur": end["npv_grid_backed_eur"],
            "npv_grid_conv_eur": conv["npv_grid_backed_eur"],
            "npv_grid_min_eur": float(np.min(s.npv_grid_backed_eur)),
            "npv_loss_end_eur": npv_loss,
            "npv_loss_pct": 100 * npv_loss / end["npv_offgrid_eur"],
            "extra_kwh_end": end["extra_grid_kwh_per_yr"],
            "grid_price_eur_per_kwh": p.grid_price_eur_kwh,
            "grid_eur_end": end["extra_grid_kwh_per_yr"] * p.grid_price_eur_kwh,
            "af_ratio": float(economics.annuity_factor(p.discount_rate, p.horizon_yr)),
            "rate_pct": 100 * p.discount_rate,
            "horizon_yr": p.horizon_yr,
            "plough_lo_kn": cfg.plough_lo_n / 1e3,
            "plough_hi_kn": cfg.plough_hi_n / 1e3,
            "n_khand_14kn": self.plough.at(cfg.plough_lo_n)["augers_khand_2024"],
            "n_khand_15kn": hi["augers_khand_2024"],
            "n_magnum_15kn": hi["augers_magnum_2024"],
            "t_15kn_decares_per_day": hi["decares_per_day_offgrid"],
            "npv_grid_15kn_eur": hi["npv_grid_backed_eur"],
        }

    def frame(self) -> pd.DataFrame:
        """The sweep, one row per draft (:meth:`~ctlib.verification.s4_codesign.model.CodesignSweep.to_frame`; units in the columns)."""
        return self.sweep.to_frame()

    def cases_frame(self) -> pd.DataFrame:
        """The chapter's four cases (reference, marked point, end point, library median).

        Columns of :data:`CASE_COLUMNS` (draft in kN, units in brackets), indexed by case.
        """
        labels = {
            "ref": "co-designed reference",
            "mark": f"{self.config.shortfall_fraction:.2f}x shortfall",
            "end": "no co-design (S4 endpoint)",
            "conv": "conventional library median",
        }
        rows = pd.DataFrame(
            [dict(row, case=labels[k]) for k, row in self.rows().items()]
        ).set_index("case")
        rows["draft_kn"] = rows["draft_n"] / 1e3
        return rows[list(CASE_COLUMNS)].rename(columns=CASE_COLUMNS)

    def cases_table(self) -> pd.DataFrame:
        """The four cases as the chapter shows them: one column per case, one row per quantity.

        :meth:`cases_frame` transposed (eleven quantities by four cases rather than four rows
        of twelve columns, so that it fits the PDF's text width), each quantity as text in its
        format of :data:`CASE_FORMATS` (the auger rows are counts), units in the row labels.
        """
        frame = self.cases_frame()
        text = pd.DataFrame(
            {col: [CASE_FORMATS[col].format(v) for v in frame[col]] for col in frame.columns},
            index=frame.index,
        ).T
        text.index.name = "quantity"
        text.columns.name = None
        return text

    def headline(self) -> dict[str, float]:
        """The chapter's headline numbers (the last table of the chapter)."""
        r = self.rows()
        ref, mark, end = r["ref"], r["mark"], r["end"]
        return {
            "energy_wh_per_decare_ref": ref["energy_wh_per_decare"],
            "energy_wh_per_decare_060": mark["energy_wh_per_decare"],
            "energy_wh_per_decare_end": end["energy_wh_per_decare"],
            "decares_per_day_offgrid_ref": ref["decares_per_day_offgrid"],
            "decares_per_day_offgrid_060": mark["decares_per_day_offgrid"],
            "decares_per_day_offgrid_end": end["decares_per_day_offgrid"],
            "augers_khand_060": mark["augers_khand_2024"],
            "augers_khand_end": end["augers_khand_2024"],
            "npv_offgrid_eur": ref["npv_offgrid_eur"],
            "npv_grid_backed_eur_end": end["npv_grid_backed_eur"],
            "energy_ratio_end": model.energy_penalty_ratio(self.sweep),
        }


def run(
    config: Config | None = None,
    params: ReferenceParams | None = None,
    seed: int = DEFAULT_SEED,
) -> Result:
    """Run the S4 sweep and its extra points through the full pipeline.

    The sweep is :func:`~ctlib.verification.s4_codesign.model.sweep_drafts_n` (``n_sweep`` even
    drafts from the design's ``draft_n`` to ``draft_max_n`` plus the marked point
    D(f) = D_max - f (D_max - D_ref)), evaluated by
    :func:`~ctlib.verification.s4_codesign.model.run_sweep` (screening, tension balance, auger
    counts, replacement-frame NPV off-grid and grid-backed). Extra points: the soil chapter's
    conventional median, the other reading f D_max of the shortfall, the check draft and the
    plough band.

    Parameters
    ----------
    config : Config, optional
        Set-up; default ``Config()`` (the spec's values).
    params : ReferenceParams, optional
        A single design (scalar fields); default the reference.
    seed : int
        Not used: the study is deterministic (kept for a uniform face).

    Returns
    -------
    Result
    """
    check_seed(seed)
    cfg = Config() if config is None else config
    if not isinstance(cfg, Config):
        raise ParameterError(
            f"config: expected a s4_codesign.study.Config, got {type(cfg).__name__}"
        )
    p = reference() if params is None else params
    kw = {"draft_max_n": cfg.draft_max_n, "cable_id": cfg.cable_id}
    drafts_n = model.sweep_drafts_n(
        p.draft_n, cfg.draft_max_n, cfg.n_sweep, (cfg.shortfall_fraction,)
    )
    sweep = model.run_sweep(drafts_n, p, **kw)
    conv_median_n = float(drafts.conventional_median_p50_n()[0])
    alt_draft_n = cfg.shortfall_fraction * cfg.draft_max_n
    return Result(
        config=cfg,
        params=p,
        sweep=sweep,
        conv_median_n=conv_median_n,
        conv=model.run_sweep([p.draft_n, conv_median_n], p, **kw).at(conv_median_n),
        alt=model.run_sweep([alt_draft_n], p, **kw).at(alt_draft_n),
        check=model.run_sweep([cfg.check_draft_n], p, **kw).at(cfg.check_draft_n),
        plough=model.run_sweep([p.draft_n, cfg.plough_lo_n, cfg.plough_hi_n], p, **kw),
    )
