"""Architectural variants as transformations of the reference parameter set (paper sec:ml).

A variant is not a second model: it is a function ``ReferenceParams -> ReferenceParams``
applied to the co-designed reference, and every variant is then evaluated by the one
screening model (decision D-01). :func:`evaluate_variants` stacks the transformed sets into
array-valued parameters so that all variants are a single :func:`ctlib.screening.evaluate`
call. The catalogue (names, descriptions, status) is ``data/variants.csv``; the transforms
and their constants live here (spec models.md §17):

* ``baseline`` — unchanged (the four-quadrant regen drive is the default).
* ``plus`` (CableTract+) — draft × 0.707 (two orthogonal cables share the draft), setup
  × (1 − 0.6) (no Anchor reset), strip width × 1.5 (2-D servoing), capex = round(2.28 ×
  capex) = 81 784 EUR (decision D-22; the itemised bill, 81 770 EUR, is
  :func:`plus_itemised_capex_eur`).
* ``unidirectional`` — ``regen_drive_fitted = 0``: ``eta_effective`` → the one-way 0.50, capex − 300 EUR.
* ``circular_pulley`` and ``drone_alignment`` — setup-side variants of the original study
  (setup × 0.55 and +600 EUR; setup − 10.2 s and +1200 EUR); implemented but *excluded*
  from the comparison, as in the paper.

>>> from ctlib import variants
>>> t = variants.compare()
>>> t.loc["plus", "throughput_dec_per_day"].round(1), t.loc["plus", "capex_eur"]
(np.float64(30.2), np.float64(81784.0))
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from functools import cache
from typing import Literal

import numpy as np
import pandas as pd

from ctlib import economics, params, screening
from ctlib.constants import DECARES_PER_HA
from ctlib.data import read_table
from ctlib.errors import DataFileError, ParameterError
from ctlib.params import ReferenceParams
from ctlib.validation import (
    as_scalar,
    check_in_range,
    check_nonnegative,
    check_positive,
    guard_params,
)

__all__ = [
    "COMPARED",
    "DRONE_EXTRA_EUR",
    "DRONE_SETUP_SAVING_S",
    "HEADLINE",
    "OBJECTIVES",
    "OFF_REFERENCE_BASE",
    "PLUS_CAPEX_MULTIPLIER",
    "PLUS_LOAD_SPLIT",
    "PLUS_MAIN_UNITS",
    "PLUS_SETUP_REDUCTION",
    "PLUS_WIDTH_MULTIPLIER",
    "PULLEY_EXTRA_EUR",
    "PULLEY_MAX_ANGLE_DEG",
    "PULLEY_SETUP_FACTOR",
    "TRANSFORMS",
    "Variant",
    "baseline",
    "cabletract_plus",
    "catalogue",
    "circular_pulley",
    "compare",
    "drone_alignment",
    "evaluate_variants",
    "non_dominated",
    "off_reference",
    "plus_itemised_capex_eur",
    "replacement_capex_delta_eur",
    "shown_table",
    "stacked_params",
    "status_table",
    "summary",
    "tension_relief_pct",
    "unidirectional",
]

#: Share of the draft each of the two pulling cables of CableTract+ carries (1/sqrt 2,
#: the original study's ``geometric_load_split``). [-]
PLUS_LOAD_SPLIT = 0.707
#: Share of the per-round setup removed when no Anchor has to be reset
#: (``setup_overhead_reduction``). [-]
PLUS_SETUP_REDUCTION = 0.6
#: Strip-width multiplier of the 2-D servoed carriage. [-]
PLUS_WIDTH_MULTIPLIER = 1.5
#: Capex multiplier over the baseline (paper tab:variants-numbers, decision D-22). [-]
PLUS_CAPEX_MULTIPLIER = 2.28
#: Corner Main Units of CableTract+.
PLUS_MAIN_UNITS = 4
#: Setup multiplier of the circular-pulley variant (original study). [-]
PULLEY_SETUP_FACTOR = 0.55
#: Extra cost of the swivelling pulley (original study). [EUR]
PULLEY_EXTRA_EUR = 600.0
#: Largest cable take-off angle of the swivelling pulley, either side (paper tab:variants). [deg]
PULLEY_MAX_ANGLE_DEG = 25.0
#: Setup time saved per round by drone-placed alignment markers (original study). [s]
DRONE_SETUP_SAVING_S = 10.2
#: Extra cost of the alignment drone (original study). [EUR]
DRONE_EXTRA_EUR = 1200.0

#: Variants of the paper's comparison (tab:variants-numbers, fig:f20), in its order.
COMPARED = ("baseline", "plus", "unidirectional")


def _scalar(p: ReferenceParams) -> None:
    if p.shape != ():
        raise ParameterError(
            f"variants: the parameter set has array fields of shape {p.shape}; variants are "
            "transformations of one scalar design"
        )


def baseline(p: ReferenceParams) -> ReferenceParams:
    """The co-designed baseline (regen default): the parameter set unchanged."""
    return p


def cabletract_plus(
    p: ReferenceParams,
    *,
    load_split: float = PLUS_LOAD_SPLIT,
    setup_reduction: float = PLUS_SETUP_REDUCTION,
    width_multiplier: float = PLUS_WIDTH_MULTIPLIER,
    capex_multiplier: float = PLUS_CAPEX_MULTIPLIER,
) -> ReferenceParams:
    """CableTract+, the four-Main-Unit planar cable robot (sec:variant-plus).

    Parameters
    ----------
    p : ReferenceParams
        Design to transform.
    load_split : float
        Draft share carried per pulling cable, ``F_d -> load_split F_d``. [-]
    setup_reduction : float
        Share of the setup time removed, ``t_s -> (1 - setup_reduction) t_s``. [-]
    width_multiplier : float
        ``w -> width_multiplier w``. [-]
    capex_multiplier : float
        ``capex -> round(capex_multiplier capex)`` (decision D-22). [-]
    """
    check_in_range("load_split", load_split, 0.0, 1.0, lower_inclusive=False)
    check_in_range("setup_reduction", setup_reduction, 0.0, 1.0, upper_inclusive=False)
    check_positive("width_multiplier", width_multiplier)
    check_positive("capex_multiplier", capex_multiplier)
    return p.replace(
        draft_n=p.draft_n * load_split,
        setup_time_s=p.setup_time_s * (1.0 - setup_reduction),
        strip_width_m=p.strip_width_m * width_multiplier,
        capex_eur=np.round(capex_multiplier * p.capex_eur),
        pin=("capex_eur",),  # D-22: the variant's capex is a multiple, not an itemised bill
    )


def unidirectional(p: ReferenceParams) -> ReferenceParams:
    """The baseline with a one-way drive (sec:variant-norering).

    The single input ``regen_drive_fitted = 0``, so that the derived ``eta_effective`` becomes
    ``eta_one_way`` and the derived capex loses the four-quadrant drive premium
    ``regen_drive_eur``. A parameter set whose capex or efficiency is pinned keeps the old
    book-keeping: the pinned value is moved by the same amount.
    """
    q = p.replace(regen_drive_fitted=0)
    if "capex_eur" in p.pinned:
        q = q.replace(capex_eur=p.capex_eur - p.regen_drive_eur)
    if "eta_effective" in p.pinned:
        q = q.replace(eta_effective=p.eta_one_way)
    return q


def circular_pulley(
    p: ReferenceParams,
    *,
    setup_factor: float = PULLEY_SETUP_FACTOR,
    extra_eur: float = PULLEY_EXTRA_EUR,
) -> ReferenceParams:
    """Swivelling output pulley (excluded, setup-side): setup × 0.55, capex + 600 EUR."""
    check_in_range("setup_factor", setup_factor, 0.0, 1.0)
    check_nonnegative("extra_eur", extra_eur, unit="EUR")
    return p.replace(
        setup_time_s=p.setup_time_s * setup_factor,
        capex_eur=p.capex_eur + extra_eur,
        pin=("capex_eur",),  # an add-on priced on top of the bill
    )


def drone_alignment(
    p: ReferenceParams,
    *,
    setup_saving_s: float = DRONE_SETUP_SAVING_S,
    extra_eur: float = DRONE_EXTRA_EUR,
) -> ReferenceParams:
    """Drone-placed alignment markers (excluded, setup-side): setup − 10.2 s, capex + 1200 EUR.

    The setup time is floored at zero.
    """
    check_nonnegative("setup_saving_s", setup_saving_s, unit="s")
    check_nonnegative("extra_eur", extra_eur, unit="EUR")
    return p.replace(
        setup_time_s=np.maximum(p.setup_time_s - setup_saving_s, 0.0),
        capex_eur=p.capex_eur + extra_eur,
        pin=("capex_eur",),  # an add-on priced on top of the bill
    )


#: Parameter transformation of each modelled variant (deferred variants have none).
TRANSFORMS: dict[str, Callable[[ReferenceParams], ReferenceParams]] = {
    "baseline": baseline,
    "plus": cabletract_plus,
    "unidirectional": unidirectional,
    "circular_pulley": circular_pulley,
    "drone_alignment": drone_alignment,
}

_STATUSES = ("default", "compared", "excluded", "deferred")


@dataclass(frozen=True)
class Variant:
    """One entry of the variant catalogue (paper tab:variants)."""

    key: str
    name: str
    status: str
    """``default``, ``compared``, ``excluded`` (implemented, not compared) or ``deferred``."""
    description: str
    source: str

    @property
    def transform(self) -> Callable[[ReferenceParams], ReferenceParams] | None:
        """Its parameter transformation, or None for a deferred variant."""
        return TRANSFORMS.get(self.key)


@cache
def _catalogue() -> tuple[Variant, ...]:
    name = "variants.csv"
    table = read_table(name, required_columns=("key", "name", "status", "description", "source"))
    out = []
    for row in table.itertuples(index=False):
        if row.status not in _STATUSES:
            raise DataFileError(f"{name}: {row.key}: status must be one of {_STATUSES}")
        if row.status != "deferred" and row.key not in TRANSFORMS:
            raise DataFileError(f"{name}: {row.key}: a {row.status} variant needs a transform")
        out.append(Variant(row.key, row.name, row.status, row.description, row.source))
    return tuple(out)


def catalogue() -> dict[str, Variant]:
    """All variants of the paper's tab:variants, keyed by ``key``, in table order."""
    return {v.key: v for v in _catalogue()}


def _check_keys(keys: Sequence[str]) -> list[str]:
    cat = catalogue()
    keys = list(keys)
    if not keys:
        raise ParameterError("keys: need at least one variant")
    for k in keys:
        if k not in cat:
            raise ParameterError(f"variant: got {k!r}; known variants are {list(cat)}")
        if cat[k].transform is None:
            raise ParameterError(f"variant {k!r} is {cat[k].status}: it has no transform")
    return keys


def stacked_params(
    keys: Sequence[str] = COMPARED, p: ReferenceParams | None = None
) -> ReferenceParams:
    """One parameter set holding every variant along axis 0 (shape ``(len(keys),)``)."""
    p = params.reference() if p is None else p
    _scalar(p)
    keys = _check_keys(keys)
    designs = [TRANSFORMS[k](p) for k in keys]  # a handful of variants, not samples
    overrides = {}
    for f in fields(ReferenceParams):
        values = np.array([float(getattr(d, f.name)) for d in designs])
        if np.any(values != values[0]):
            overrides[f.name] = values
    # the variants' derived entries are what their transforms made them: pinned in the stack
    pin = tuple(name for name in overrides if name in params.DERIVED)
    return p.replace(pin=pin, **overrides) if overrides else p


def evaluate_variants(
    keys: Sequence[str] = COMPARED,
    p: ReferenceParams | None = None,
    throughput_mode: Literal["energy", "min"] = "energy",
) -> tuple[ReferenceParams, screening.ScreeningResult]:
    """Transformed parameter sets and their screening outputs, in one vectorised call.

    Returns
    -------
    (ReferenceParams, ScreeningResult)
        The stacked parameters and the outputs, both with one entry per key along axis 0.
    """
    stacked = stacked_params(keys, p)
    result = screening.evaluate(stacked, throughput_mode=throughput_mode)
    n = len(keys)
    if result.decares_per_day.shape != (n,):
        # All variants identical (no array field): broadcast the single evaluation.
        result = screening.ScreeningResult(
            **{k: np.broadcast_to(v, (n,)) for k, v in result.to_dict().items()}
        )
    return stacked, result


def compare(
    keys: Sequence[str] = COMPARED,
    p: ReferenceParams | None = None,
    throughput_mode: Literal["energy", "min"] = "energy",
) -> pd.DataFrame:
    """The variant comparison of tab:variants-numbers, with ratios to the first row.

    Returns
    -------
    DataFrame
        Index: variant keys. Columns ``name``, ``throughput_dec_per_day``,
        ``energy_wh_per_decare``, ``capex_eur``, ``simple_payback_months``, ``surplus_w``,
        their ratios to the first variant (``*_ratio``), and the diagnostics
        ``decares_per_day_time``, ``loaded_speed_kmh``, ``time_feasible``, ``binding``.
    """
    keys = _check_keys(keys)
    stacked, r = evaluate_variants(keys, p, throughput_mode)
    capex = np.broadcast_to(np.asarray(stacked.capex_eur, dtype=float), (len(keys),))
    cat = catalogue()
    out = pd.DataFrame(
        {
            "name": [cat[k].name for k in keys],
            "throughput_dec_per_day": r.decares_per_day,
            "energy_wh_per_decare": r.energy_wh_per_decare,
            "capex_eur": capex,
            "simple_payback_months": r.simple_payback_months,
            "surplus_w": r.surplus_power_w,
        },
        index=pd.Index(keys, name="variant"),
    )
    metrics = [c for c in out.columns if c != "name"]
    for c in metrics:
        out[f"{c}_ratio"] = out[c] / out[c].iloc[0]
    out["decares_per_day_time"] = r.decares_per_day_time
    out["loaded_speed_kmh"] = r.loaded_speed_kmh
    out["time_feasible"] = r.time_feasible
    out["binding"] = r.binding_constraint
    return out


#: Objectives of the non-dominance check (decision D-36): column and sense (+1 = larger is better).
OBJECTIVES = {
    "throughput_dec_per_day": +1,
    "energy_wh_per_decare": -1,
    "capex_eur": -1,
    "simple_payback_months": -1,
}


def non_dominated(table: pd.DataFrame, objectives: dict[str, int] | None = None) -> pd.Series:
    """Whether each row is Pareto non-dominated by another row of ``table`` (D-36, RQ6).

    Row ``j`` dominates row ``i`` when it is at least as good on every objective and better
    on one.
    """
    objectives = OBJECTIVES if objectives is None else objectives
    missing = [c for c in objectives if c not in table.columns]
    if missing:
        raise ParameterError(f"table: missing objective column(s) {missing}")
    # Orient every objective so that larger is better, then compare all pairs at once.
    v = table[list(objectives)].to_numpy(float) * np.array(list(objectives.values()), float)
    ge = (v[None, :, :] >= v[:, None, :]).all(axis=2)  # [i, j]: j at least as good as i
    gt = (v[None, :, :] > v[:, None, :]).any(axis=2)
    dominated = (ge & gt).any(axis=1)
    return pd.Series(~dominated, index=table.index, name="non_dominated")


def plus_itemised_capex_eur(
    p: ReferenceParams | None = None, main_units: int = PLUS_MAIN_UNITS
) -> float:
    """Itemised CableTract+ bill: four Main Units plus one battery, PV, wind and install [EUR].

    81 770 EUR at the reference, against the 81 784 EUR of the 2.28 multiplier (D-22).
    """
    p = params.reference() if p is None else p
    _scalar(p)
    if isinstance(main_units, bool) or not isinstance(main_units, int) or main_units < 1:
        raise ParameterError(f"main_units: got {main_units!r}; expected an integer >= 1")
    return float(
        main_units * p.main_unit_eur
        + p.battery_wh / 1000.0 * p.battery_eur_per_kwh
        + p.pv_area_m2 * p.pv_eur_per_m2
        + p.wind_turbine_eur
        + p.install_eur
    )


def replacement_capex_delta_eur(
    variant_capex_eur: float, p: ReferenceParams | None = None
) -> float:
    """Capex of a variant less the like-for-like diesel tractor it replaces [EUR]."""
    p = params.reference() if p is None else p
    capex = as_scalar(
        "variant_capex_eur", check_nonnegative("variant_capex_eur", variant_capex_eur, unit="EUR")
    )
    return float(capex - p.diesel_tractor_eur)


def tension_relief_pct(load_split: float = PLUS_LOAD_SPLIT) -> float:
    """Per-cable tension relief of two cables sharing the draft, 100 (1 − split) [%].

    ``load_split`` is the share of the draft one cable carries, one number in [0, 1].
    """
    split = as_scalar("load_split", check_in_range("load_split", load_split, 0.0, 1.0))
    return float(100.0 * (1.0 - split))


def summary(p: ReferenceParams | None = None) -> dict[str, float | int | str]:
    """Every number the variants chapter quotes, units in the keys.

    Parameters
    ----------
    p : ReferenceParams, optional
        The scalar base design (default: the reference).

    Returns
    -------
    dict
        *The transforms*: ``load_split_frac``, ``tension_relief_pct``, ``setup_reduction_pct``,
        ``width_multiplier``, ``capex_multiplier``; the base design's ``draft_n``,
        ``base_setup_s``, ``base_width_m``, ``eta_effective``, ``eta_one_way``,
        ``regen_drive_eur``, ``main_unit_eur`` and CableTract+'s ``plus_draft_n``,
        ``plus_setup_s``, ``plus_width_m``, ``plus_capex_eur`` (2.28 × capex) and
        ``plus_capex_items_eur`` (itemised). *The comparison* (prefix ``base_``, ``plus_``,
        ``uni_``): throughput ``*_tp_dec_per_day``, energy ``*_energy_wh_per_decare``, capex
        ``*_capex_eur``, simple payback ``*_payback_months``, surplus ``*_surplus_w``, implied
        loaded speed ``*_speed_kmh``; CableTract+'s ratios to the baseline
        ``plus_tp_ratio``, ``plus_energy_ratio``, ``plus_capex_ratio``, ``plus_payback_ratio``;
        the unidirectional energy increase ``uni_energy_pct`` and capex saving
        ``uni_capex_saving_eur``; CableTract+ under the time limit ``plus_tp_min_dec_per_day``
        and ``plus_tp_min_ratio``; ``n_front`` of ``n_rows`` rows non-dominated. *The
        replacement frame* at ``farm_area_ha_per_yr``: ``base_delta_capex_eur``,
        ``plus_delta_capex_eur``, ``npv_base_eur``, ``npv_plus_eur``, ``payback_base_yr``, and
        one unit's yearly off-grid area ``single_unit_area_ha_per_yr``. *The excluded
        variants*: ``pulley_tp_pct``, ``drone_tp_pct`` (throughput change), ``pulley_angle_deg``,
        ``pulley_setup_factor``, ``pulley_extra_eur``, ``drone_saving_s``, ``drone_extra_eur``.
        The speeds ``speed_ref_kmh``, ``speed_max_kmh`` and the ``sales_margin_pct``.
    """
    p = params.reference() if p is None else p
    _scalar(p)
    table = compare(p=p)
    table_min = compare(p=p, throughput_mode="min")
    modelled = [k for k, v in catalogue().items() if v.transform is not None]
    table_all = compare(modelled, p=p)
    base, plus, uni = (table.loc[k] for k in COMPARED)
    p_plus = cabletract_plus(p)
    out: dict[str, float | int | str] = {
        "load_split_frac": PLUS_LOAD_SPLIT,
        "tension_relief_pct": tension_relief_pct(),
        "setup_reduction_pct": 100 * PLUS_SETUP_REDUCTION,
        "width_multiplier": PLUS_WIDTH_MULTIPLIER,
        "capex_multiplier": PLUS_CAPEX_MULTIPLIER,
        "plus_draft_n": p_plus.draft_n,
        "plus_setup_s": p_plus.setup_time_s,
        "plus_width_m": p_plus.strip_width_m,
        "base_setup_s": p.setup_time_s,
        "base_width_m": p.strip_width_m,
        "draft_n": p.draft_n,
        "plus_capex_items_eur": plus_itemised_capex_eur(p),
        "main_unit_eur": p.main_unit_eur,
        "eta_effective": p.eta_effective,
        "eta_one_way": p.eta_one_way,
        "regen_drive_eur": p.regen_drive_eur,
    }
    for prefix, row in (("base", base), ("plus", plus), ("uni", uni)):
        out |= {
            f"{prefix}_tp_dec_per_day": row["throughput_dec_per_day"],
            f"{prefix}_energy_wh_per_decare": row["energy_wh_per_decare"],
            f"{prefix}_capex_eur": row["capex_eur"],
            f"{prefix}_payback_months": row["simple_payback_months"],
            f"{prefix}_surplus_w": row["surplus_w"],
            f"{prefix}_speed_kmh": row["loaded_speed_kmh"],
        }
    out |= {
        "plus_tp_ratio": plus["throughput_dec_per_day_ratio"],
        "plus_energy_ratio": plus["energy_wh_per_decare_ratio"],
        "plus_capex_ratio": plus["capex_eur_ratio"],
        "plus_payback_ratio": plus["simple_payback_months_ratio"],
        "uni_energy_pct": 100 * (uni["energy_wh_per_decare_ratio"] - 1),
        "uni_capex_saving_eur": base["capex_eur"] - uni["capex_eur"],
        "speed_ref_kmh": p.speed_ref_kmh,
        "speed_max_kmh": p.speed_max_kmh,
        "plus_tp_min_dec_per_day": table_min.loc["plus", "throughput_dec_per_day"],
        "plus_tp_min_ratio": table_min.loc["plus", "throughput_dec_per_day_ratio"],
        "n_front": int(non_dominated(table).sum()),
        "plus_delta_capex_eur": replacement_capex_delta_eur(plus["capex_eur"], p),
        "base_delta_capex_eur": replacement_capex_delta_eur(base["capex_eur"], p),
        "npv_base_eur": float(economics.npv_replacement_eur(p)),
        "npv_plus_eur": float(economics.npv_replacement_eur(p_plus)),
        "payback_base_yr": float(economics.discounted_payback_yr(p)),
        "farm_area_ha_per_yr": p.farm_area_ha_per_yr,
        "single_unit_area_ha_per_yr": float(base["throughput_dec_per_day"])
        * p.op_days_per_year
        / DECARES_PER_HA,
        "pulley_tp_pct": 100
        * (table_all.loc["circular_pulley", "throughput_dec_per_day_ratio"] - 1),
        "drone_tp_pct": 100
        * (table_all.loc["drone_alignment", "throughput_dec_per_day_ratio"] - 1),
        "pulley_angle_deg": PULLEY_MAX_ANGLE_DEG,
        "sales_margin_pct": p.sales_margin_pct,
        "n_rows": len(table),
        "pulley_setup_factor": PULLEY_SETUP_FACTOR,
        "pulley_extra_eur": PULLEY_EXTRA_EUR,
        "drone_saving_s": DRONE_SETUP_SAVING_S,
        "drone_extra_eur": DRONE_EXTRA_EUR,
    }
    return out


#: Headline table of the chapter (the nbval baseline pins it): row name -> summary key.
HEADLINE = {
    "base_throughput_dec_per_day": "base_tp_dec_per_day",
    "plus_throughput_dec_per_day": "plus_tp_dec_per_day",
    "uni_throughput_dec_per_day": "uni_tp_dec_per_day",
    "plus_energy_wh_per_decare": "plus_energy_wh_per_decare",
    "uni_energy_wh_per_decare": "uni_energy_wh_per_decare",
    "plus_simple_payback_months": "plus_payback_months",
    "uni_simple_payback_months": "uni_payback_months",
    "plus_surplus_w": "plus_surplus_w",
    "uni_surplus_w": "uni_surplus_w",
    "plus_npv_replacement_eur": "npv_plus_eur",
}


def shown_table(p: ReferenceParams | None = None) -> pd.DataFrame:
    """tab:variants-numbers as the book shows it, units in the column names.

    Text cells, each variant's ratio to the baseline in brackets; index: the variant names.
    """
    table = compare(p=p)

    def with_ratio(column: str, fmt: str) -> list[str]:
        return [
            fmt.format(v) if k == "baseline" else f"{fmt.format(v)} ({r:.2f}×)"
            for k, v, r in zip(table.index, table[column], table[f"{column}_ratio"], strict=True)
        ]

    return pd.DataFrame(
        {
            "throughput [dec/day]": with_ratio("throughput_dec_per_day", "{:.1f}"),
            "energy [Wh/dec]": with_ratio("energy_wh_per_decare", "{:.0f}"),
            "capex [EUR]": with_ratio("capex_eur", "{:,.0f}"),
            "simple payback [months]": with_ratio("simple_payback_months", "{:.1f}"),
            "surplus [W]": [f"{v:.0f}" for v in table["surplus_w"]],
        },
        index=pd.Index(table["name"], name="variant"),
    )


def status_table(p: ReferenceParams | None = None) -> pd.DataFrame:
    """tab:variants: every variant of the catalogue with its description and status.

    Where a variant has a transform, its screening throughput (text) [dec/day]; index: the
    variant names.
    """
    cat = catalogue()
    table_all = compare([k for k, v in cat.items() if v.transform is not None], p=p)
    return pd.DataFrame(
        {
            "description": [v.description for v in cat.values()],
            "status": [v.status for v in cat.values()],
            "screening [dec/day]": [
                f"{table_all.loc[k, 'throughput_dec_per_day']:.2f}" if k in table_all.index else "–"
                for k in cat
            ],
        },
        index=pd.Index([v.name for v in cat.values()], name="variant"),
    )


#: Base design of the chapter's off-reference regression table (inputs that differ from the
#: reference).
OFF_REFERENCE_BASE = {"span_m": 80.0, "draft_n": 2500.0, "eta_one_way": 0.6}


def off_reference() -> tuple[pd.DataFrame, pd.DataFrame]:
    """The compared variants of :data:`OFF_REFERENCE_BASE`: (inputs, outputs) frames.

    Inputs: the variant keys; outputs: ``throughput_dec_per_day``, ``energy_wh_per_decare``,
    ``capex_eur``, ``simple_payback_months``, one row per variant.
    """
    t = compare(list(COMPARED), params.reference(**OFF_REFERENCE_BASE))
    columns = ["throughput_dec_per_day", "energy_wh_per_decare", "capex_eur"]
    return pd.DataFrame({"variant": list(t.index)}), t[[*columns, "simple_payback_months"]]


guard_params(globals())
