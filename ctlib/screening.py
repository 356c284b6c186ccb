"""The screening model: the one atomic evaluation of a CableTract design.

:func:`evaluate` (the spec's ``run_single``) turns a :class:`~ctlib.params.ReferenceParams` into
a :class:`ScreeningResult`: the work of one round and its three terms (paper eq:pass), energy
per decare, the flat daily harvest, the energy-limited and off-grid daily area, the time budget
of eq:time, the implied speeds and powers, the surplus power, the battery requirement and the
simple payback. Every parameter may be an array; the whole chain is numpy arithmetic, so a
million designs are one call.

The throughput reported by the paper is the *energy-limited, off-grid* area (decision D-02):
the day's harvest fixes how many decares the energy allows, the hours of the work window
outside the solar hours must come from the battery, which only the instantaneous solar surplus
recharges, and any shortfall (virtual grid import) is removed from the off-grid area. The
10-h window then fixes the implied loaded speed. The time-limited area of eq:time (at the
nominal 1.5 km/h) and the power-limited area (motor peak) are always computed too, and the
binding constraint of the three is named per evaluation; ``throughput_mode="min"`` applies
the minimum of the three as eq:time's wording suggests.

Every evaluation also carries feasibility flags (:data:`FLAGS`), each with a reason: a loaded or
return speed beyond the carriage, pulling power beyond the motor's peak rating, a winch-side rope
tension beyond the design rope's rated working load, a rope that sags beyond its budget at the
draft tension, a work window exhausted by setup, a battery below its overnight need. A flag
never changes a number; it says which numbers describe a machine that cannot be built as
specified. Degenerate but legal inputs give explicit infinities, never NaN: no work per round
makes the energy-limited area ``inf``, no fuel savings make the payback ``inf`` ("never").
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields
from typing import Literal

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from ctlib.constants import KMH_PER_MS, M2_PER_DECARE, SECONDS_PER_HOUR
from ctlib.errors import ParameterError
from ctlib.formatting import number_text
from ctlib.params import ReferenceParams, diesel_fuel_eur_per_decare, reference, specs
from ctlib.physics import cables, tension
from ctlib.physics.work import work_split
from ctlib.validation import check_params

__all__ = [
    "AREA_SWEEP_DRAFT_N",
    "BINDING_CONSTRAINTS",
    "FLAGS",
    "FLAG_MAP_DRAFT_N",
    "FLAG_MAP_SPAN_M",
    "OFF_REFERENCE_OUTPUTS",
    "UNITS",
    "ScreeningResult",
    "evaluate",
    "flag_map",
    "flag_shares",
    "headline",
    "off_reference",
    "parameter_frame",
    "summary",
    "variant_rows",
    "work_split",
]

#: Names used in :attr:`ScreeningResult.binding_constraint`, in the order of the paper's eq:time.
BINDING_CONSTRAINTS = ("time", "energy", "power")
#: Unit of every numeric field of :class:`ScreeningResult` ("-" = dimensionless or a flag).
UNITS: dict[str, str] = {
    "rounds_per_decare": "1/dec",
    "work_draft_j": "J",
    "work_transport_j": "J",
    "work_reposition_j": "J",
    "work_round_j": "J",
    "energy_wh_per_round": "Wh",
    "energy_wh_per_decare": "Wh/dec",
    "harvest_wh_per_day": "Wh/day",
    "harvest_power_w": "W",
    "decares_per_day_energy": "dec/day",
    "rounds_per_day": "1/day",
    "usable_time_s": "s",
    "operating_time_s": "s",
    "travel_time_s": "s",
    "loaded_speed_kmh": "km/h",
    "travel_speed_kmh": "km/h",
    "pulling_power_w": "W",
    "surplus_power_w": "W",
    "battery_charge_wh_per_day": "Wh/day",
    "battery_need_wh_per_day": "Wh/day",
    "grid_wh_per_day": "Wh/day",
    "battery_ok": "-",
    "decares_per_day_offgrid": "dec/day",
    "decares_per_day_time": "dec/day",
    "decares_per_day_power": "dec/day",
    "decares_per_day": "dec/day",
    "binding_constraint": "-",
    "time_feasible": "-",
    "decares_per_year": "dec/yr",
    "fuel_savings_eur_per_year": "EUR/yr",
    "simple_payback_months": "months",
    "rope_tension_n": "N",
    "rope_rated_load_n": "N",
    "rope_sag_m": "m",
    "rope_sag_budget_m": "m",
    "n_flags": "-",
}
#: Feasibility flags of :class:`ScreeningResult` (field ``flag_<name>``) and what each means.
FLAGS: dict[str, str] = {
    "loaded_speed": "implied loaded speed above the carriage's speed window speed_max_kmh",
    "travel_speed": "implied return-and-step speed above travel_speed_max_kmh",
    "motor_power": "electrical pulling power above the motor's peak rating motor_peak_w",
    "rope_tension": "winch-side rope tension above the design rope's rated working load",
    "sag": "at the draft tension the rope sags beyond its budget (winch must over-tension)",
    "time_budget": "setup of the day's rounds exhausts the work window",
    "battery": "battery capacity below the energy the hours outside the solar hours need",
}

Array = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class ScreeningResult:
    """Outputs of :func:`evaluate`; every field is an array of the parameters' broadcast shape.

    Units are in the field names (``_j`` joule, ``_wh`` watt-hour, ``_w`` watt, ``_s`` second,
    ``_kmh`` km/h, ``_per_day`` per day, ``decares`` = 1000 m²).
    """

    rounds_per_decare: Array
    """Rounds (one loaded pull over the span) needed per decare. [1/dec]"""
    work_draft_j: Array
    """Draft work of one round, F_d L (paper eq. pass). [J]"""
    work_transport_j: Array
    """Transport work of one round, F_i L (paper eq. pass). [J]"""
    work_reposition_j: Array
    """Headland repositioning work of one round, F_s W (paper eq. pass). [J]"""
    work_round_j: Array
    """Total mechanical work of one round (paper eq. pass). [J]"""
    energy_wh_per_round: Array
    """Electrical energy drawn per round, work / eta_effective. [Wh]"""
    energy_wh_per_decare: Array
    """Electrical energy per decare at the battery terminals. [Wh/dec]"""
    harvest_wh_per_day: Array
    """Flat PV + wind harvest of the screening representation. [Wh/day]"""
    harvest_power_w: Array
    """Flat harvest power while the sun shines (PV + wind). [W]"""
    decares_per_day_energy: Array
    """Energy-limited daily area: harvest / energy per decare. [dec/day]"""
    rounds_per_day: Array
    """Rounds per day at the energy-limited area. [1/day]"""
    usable_time_s: Array
    """Work window less setup time of all rounds (paper eq. time), floored at 1 s. [s]"""
    operating_time_s: Array
    """Loaded-pull share r_o of the usable time (paper eq. time). [s]"""
    travel_time_s: Array
    """Unloaded travel share 1 - r_o of the usable time (paper eq. time). [s]"""
    loaded_speed_kmh: Array
    """Loaded speed implied by pulling the energy-limited rounds in the operating time. [km/h]"""
    travel_speed_kmh: Array
    """Return-and-step speed implied by the travel time. [km/h]"""
    pulling_power_w: Array
    """Electrical draw while pulling, F_d v / eta_effective. [W]"""
    surplus_power_w: Array
    """Harvest power minus pulling draw (no idle term, decision D-19). [W]"""
    battery_charge_wh_per_day: Array
    """Energy the solar-hour surplus can put into the battery. [Wh/day]"""
    battery_need_wh_per_day: Array
    """Energy the hours of the window outside the solar hours draw from the battery. [Wh/day]"""
    grid_wh_per_day: Array
    """Shortfall of the battery (virtual grid import). [Wh/day]"""
    battery_ok: NDArray[np.bool_]
    """Battery capacity exceeds the overnight-window need."""
    decares_per_day_offgrid: Array
    """Off-grid daily area: energy-limited area less the grid shortfall. [dec/day]"""
    decares_per_day_time: Array
    """Time-limited daily area of paper eq. time at the nominal speed speed_ref_kmh. [dec/day]"""
    decares_per_day_power: Array
    """Area of paper eq. time at the fastest speed the motor peak power allows. [dec/day]"""
    decares_per_day: Array
    """Throughput in the chosen mode (default: the off-grid area). [dec/day]"""
    binding_constraint: NDArray[np.str_]
    """Which of ``time``, ``energy`` (off-grid) and ``power`` gives the smallest area."""
    time_feasible: NDArray[np.bool_]
    """Window not exhausted by setup and implied loaded speed within speed_max_kmh."""
    decares_per_year: Array
    """Energy-limited area over the operating days. [dec/yr]"""
    fuel_savings_eur_per_year: Array
    """Diesel the reference tractor would burn on that area, at the diesel price. [EUR/yr]"""
    simple_payback_months: Array
    """Capex with sales margin over the fuel savings (decision D-05); ``inf`` = never. [months]"""
    rope_tension_n: Array
    """Winch-side end tension of the design rope (sec:tension-balance, fig:f2 inputs). [N]"""
    rope_rated_load_n: Array
    """Rated working load of the design rope (20 % of its MBL). [N]"""
    rope_sag_m: Array
    """Mid-span sag of the design rope at its Anchor-side tension (at most the budget). [m]"""
    rope_sag_budget_m: Array
    """Sag budget h_p - c_min of sec:tension-balance. [m]"""
    flag_loaded_speed: NDArray[np.bool_]
    """Flag: loaded_speed_kmh > speed_max_kmh."""
    flag_travel_speed: NDArray[np.bool_]
    """Flag: travel_speed_kmh > travel_speed_max_kmh."""
    flag_motor_power: NDArray[np.bool_]
    """Flag: pulling_power_w > motor_peak_w."""
    flag_rope_tension: NDArray[np.bool_]
    """Flag: rope_tension_n > rope_rated_load_n."""
    flag_sag: NDArray[np.bool_]
    """Flag: the draft alone would let the rope sag beyond rope_sag_budget_m (sag-bound)."""
    flag_time_budget: NDArray[np.bool_]
    """Flag: setup of the rounds leaves no operating time in the window."""
    flag_battery: NDArray[np.bool_]
    """Flag: not battery_ok."""
    n_flags: NDArray[np.int64]
    """Number of raised feasibility flags (0 = nothing flagged)."""

    def to_dict(self) -> dict[str, NDArray]:
        """Fields keyed by name."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def to_frame(self) -> pd.DataFrame:
        """One row per evaluation (the broadcast arrays flattened in C order).

        Besides every field (the ``flag_*`` booleans and ``n_flags`` included) the frame has a
        text column ``flags``: the names of the raised flags, comma-separated ("" = none).
        """
        frame = pd.DataFrame({k: np.ravel(v) for k, v in self.to_dict().items()})
        text = np.full(len(frame), "", dtype=object)
        for name in FLAGS:
            raised = frame[f"flag_{name}"].to_numpy()
            sep = np.where(text == "", "", ",")
            text = np.where(raised, text + sep + name, text)
        frame["flags"] = text
        return frame

    def flag_reasons(self) -> dict[str, str]:
        """Raised flags of a single (0-d) evaluation, each with its reason and the numbers."""
        s = self.scalar()
        reasons = {
            "loaded_speed": f"implied loaded speed {s['loaded_speed_kmh']:.4g} km/h exceeds the "
            f"carriage's speed window {self._limits['speed_max_kmh']:.4g} km/h (speed_max_kmh)",
            "travel_speed": f"implied return-and-step speed {s['travel_speed_kmh']:.4g} km/h "
            f"exceeds travel_speed_max_kmh = {self._limits['travel_speed_max_kmh']:.4g} km/h",
            "motor_power": f"pulling power {s['pulling_power_w']:.4g} W exceeds the motor's peak "
            f"rating {self._limits['motor_peak_w']:.4g} W (motor_peak_w)",
            "rope_tension": f"winch-side rope tension {s['rope_tension_n']:.4g} N exceeds the "
            f"design rope's rated working load {s['rope_rated_load_n']:.4g} N",
            "sag": "tensioned by the draft alone the rope would sag beyond its budget "
            f"{s['rope_sag_budget_m']:.4g} m (support height less clearance); the winch must "
            f"over-tension it to {s['rope_tension_n']:.4g} N",
            "time_budget": f"setup of {s['rounds_per_day']:.4g} rounds x "
            f"{self._limits['setup_time_s']:.4g} s exhausts the "
            f"{self._limits['op_window_h']:.4g} h work window",
            "battery": f"battery {self._limits['battery_wh']:.4g} Wh below the "
            f"{s['battery_need_wh_per_day']:.4g} Wh the hours outside the solar hours need",
        }
        return {name: reasons[name] for name in FLAGS if s[f"flag_{name}"]}

    def scalar(self) -> dict[str, float | bool | str]:
        """Fields as Python scalars; only for a single (0-d) evaluation."""
        out: dict[str, float | bool | str] = {}
        for k, v in self.to_dict().items():
            if np.ndim(v) != 0:
                raise ParameterError(
                    f"scalar(): result has shape {np.shape(v)}, not a single point"
                )
            out[k] = v.item()
        return out


def _time_limited_area(speed_ms: Array, width_m: Array, p: ReferenceParams) -> Array:
    """Daily area of eq:time when pulling at ``speed_ms``, in decares.

    A round of loaded distance L takes L/v of operation and t_s of setup; operation is r_o of
    the usable time, so the area is v W r_o T_d / (1 + v r_o t_s / L).
    """
    window_s = p.op_window_h * SECONDS_PER_HOUR
    area_m2 = (
        speed_ms
        * width_m
        * p.op_time_ratio
        * window_s
        / (1.0 + speed_ms * p.op_time_ratio * p.setup_time_s / p.span_m)
    )
    return area_m2 / M2_PER_DECARE


def evaluate(
    params: ReferenceParams,
    *,
    throughput_mode: Literal["energy", "min"] = "energy",
) -> ScreeningResult:
    """Evaluate the screening model (the paper's ``run_single``) for one or many designs.

    Implements eq:pass (round work), the flat PV/wind harvest of sec:pvwindbat's screening
    representation, eq:time (time budget) and the battery/grid correction that reproduces
    tab:variants-numbers (spec models §2.1).

    Parameters
    ----------
    params : ReferenceParams
        Parameter set; any field may be an array and all of them broadcast.
    throughput_mode : {"energy", "min"}
        ``"energy"`` (default, reproduces the paper): throughput is the off-grid energy-limited
        area. ``"min"``: the minimum of the off-grid, time-limited and power-limited areas.

    Returns
    -------
    ScreeningResult
        Every output as an array of the parameters' broadcast shape.

    Examples
    --------
    >>> from ctlib import params, screening
    >>> r = screening.evaluate(params.reference())
    >>> round(float(r.decares_per_day_offgrid), 2), round(float(r.energy_wh_per_decare), 1)
    (11.6, 889.5)
    """
    check_params("params", params)
    if throughput_mode not in ("energy", "min"):
        raise ParameterError(
            f"throughput_mode: got {throughput_mode!r}; allowed values are 'energy' and 'min'"
        )
    p = params
    shape = p.shape

    def b(x: object) -> Array:
        return np.broadcast_to(np.asarray(x, dtype=float), shape)

    eta = p.eta_effective
    width_m = p.strip_width_m * p.shape_efficiency
    rounds_per_dec = M2_PER_DECARE / (p.span_m * width_m)

    work = work_split(p)
    energy_round_wh = work["total_j"] / SECONDS_PER_HOUR / eta
    energy_dec_wh = energy_round_wh * rounds_per_dec

    harvest_day_wh = (
        p.pv_specific_w_m2 * p.pv_area_m2 * p.solar_hours_h + p.wind_power_w * p.wind_hours_h
    )
    # No work per round (all three forces zero) needs no energy: the energy-limited area is an
    # explicit inf, and every quantity below keeps its limit instead of turning NaN.
    needs_energy = energy_dec_wh > 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        dec_energy = np.where(needs_energy, harvest_day_wh / energy_dec_wh, np.inf)
    rounds_day = dec_energy * rounds_per_dec
    with np.errstate(invalid="ignore"):
        setup_day_s = np.where(p.setup_time_s > 0.0, rounds_day * p.setup_time_s, 0.0)

    # eq:time: setup of every round comes off the window; the floor keeps speeds finite when
    # setup alone would exhaust the window (flagged by time_feasible).
    window_s = p.op_window_h * SECONDS_PER_HOUR
    usable_s = np.maximum(window_s - setup_day_s, 1.0)
    t_op_s = p.op_time_ratio * usable_s
    t_tr_s = usable_s - t_op_s
    dist_op_m = rounds_day * p.span_m
    dist_tr_m = rounds_day * p.span_m + dec_energy * p.strip_width_m * rounds_per_dec
    v_op = dist_op_m / np.maximum(t_op_s, 1.0)
    v_tr = dist_tr_m / np.maximum(t_tr_s, 1.0)

    with np.errstate(invalid="ignore"):
        pulling_w = np.where(p.draft_n > 0.0, p.draft_n * v_op / eta, 0.0)
    harvest_w = p.pv_specific_w_m2 * p.pv_area_m2 + p.wind_power_w
    surplus_w = harvest_w - pulling_w

    # Hours of the window outside the solar hours run on the battery, which only the
    # solar-hour surplus recharges; what it cannot supply is a (virtual) grid import.
    charge_wh = np.maximum(surplus_w, 0.0) * p.solar_hours_h
    night_share = np.maximum(p.op_window_h - p.solar_hours_h, 0.0) / p.op_window_h
    with np.errstate(invalid="ignore"):
        need_wh = np.where(needs_energy, night_share * dec_energy * energy_dec_wh, 0.0)
    grid_wh = np.maximum(need_wh - charge_wh, 0.0)
    battery_ok = p.battery_wh > need_wh
    with np.errstate(divide="ignore", invalid="ignore"):
        grid_dec = np.where(grid_wh > 0.0, grid_wh / energy_dec_wh, 0.0)
    dec_offgrid = np.maximum(dec_energy - grid_dec, 0.0)

    dec_time = _time_limited_area(p.speed_ref_kmh / KMH_PER_MS, width_m, p)
    # Fastest loaded speed the motor peak allows, capped by the cable-robot speed window.
    v_power = np.minimum(
        p.motor_peak_w * eta / np.maximum(p.draft_n, 1e-9), p.speed_max_kmh / KMH_PER_MS
    )
    dec_power = _time_limited_area(v_power, width_m, p)

    areas = np.stack(np.broadcast_arrays(b(dec_time), b(dec_offgrid), b(dec_power)))
    binding = np.asarray(BINDING_CONSTRAINTS)[np.argmin(areas, axis=0)]
    throughput = b(dec_offgrid) if throughput_mode == "energy" else areas.min(axis=0)

    time_ok = window_s - setup_day_s > 1.0
    time_feasible = time_ok & (v_op * KMH_PER_MS <= p.speed_max_kmh)

    dec_year = dec_energy * p.op_days_per_year
    fuel_per_dec_eur = diesel_fuel_eur_per_decare(p)
    with np.errstate(invalid="ignore"):
        fuel_sav = np.where(fuel_per_dec_eur > 0.0, dec_year * fuel_per_dec_eur, 0.0)
    to_recover_eur = p.capex_eur * (1.0 + p.sales_margin_pct / 100.0)
    # "never pays back" is an explicit inf; nothing to recover pays back at once
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        payback_months = np.where(
            to_recover_eur > 0.0,
            np.where(fuel_sav > 0.0, 12.0 * to_recover_eur / fuel_sav, np.inf),
            0.0,
        )

    # rope: the winch-side tension and the sag at the draft tension (sec:tension-balance with
    # fig:f2's support height, clearance and cable-borne weight) against the design rope
    rope = cables.cable()
    balance = tension.tension_balance(p.draft_n, rope.weight_n_per_m, p.span_m)
    sag_budget_m = tension.SUPPORT_HEIGHT_M - tension.MIN_CLEARANCE_M

    loaded_kmh = v_op * KMH_PER_MS
    travel_kmh = v_tr * KMH_PER_MS
    flags = {
        "loaded_speed": loaded_kmh > p.speed_max_kmh,
        "travel_speed": travel_kmh > p.travel_speed_max_kmh,
        "motor_power": pulling_w > p.motor_peak_w,
        "rope_tension": balance.tension_winch_n > rope.rated_working_load_n,
        "sag": np.asarray(balance.sag_bound),
        "time_budget": ~time_ok,
        "battery": ~battery_ok,
    }
    n_flags = sum(np.broadcast_to(v, shape).astype(np.int64) for v in flags.values())

    result = ScreeningResult(
        rounds_per_decare=b(rounds_per_dec),
        work_draft_j=b(work["draft_j"]),
        work_transport_j=b(work["transport_j"]),
        work_reposition_j=b(work["reposition_j"]),
        work_round_j=b(work["total_j"]),
        energy_wh_per_round=b(energy_round_wh),
        energy_wh_per_decare=b(energy_dec_wh),
        harvest_wh_per_day=b(harvest_day_wh),
        harvest_power_w=b(harvest_w),
        decares_per_day_energy=b(dec_energy),
        rounds_per_day=b(rounds_day),
        usable_time_s=b(usable_s),
        operating_time_s=b(t_op_s),
        travel_time_s=b(t_tr_s),
        loaded_speed_kmh=b(loaded_kmh),
        travel_speed_kmh=b(travel_kmh),
        pulling_power_w=b(pulling_w),
        surplus_power_w=b(surplus_w),
        battery_charge_wh_per_day=b(charge_wh),
        battery_need_wh_per_day=b(need_wh),
        grid_wh_per_day=b(grid_wh),
        battery_ok=np.broadcast_to(battery_ok, shape),
        decares_per_day_offgrid=b(dec_offgrid),
        decares_per_day_time=b(dec_time),
        decares_per_day_power=b(dec_power),
        decares_per_day=throughput,
        binding_constraint=binding,
        time_feasible=np.broadcast_to(time_feasible, shape),
        decares_per_year=b(dec_year),
        fuel_savings_eur_per_year=b(fuel_sav),
        simple_payback_months=b(payback_months),
        rope_tension_n=b(balance.tension_winch_n),
        rope_rated_load_n=b(rope.rated_working_load_n),
        rope_sag_m=b(balance.sag_m),
        rope_sag_budget_m=b(sag_budget_m),
        **{f"flag_{k}": np.broadcast_to(v, shape) for k, v in flags.items()},
        n_flags=np.broadcast_to(n_flags, shape),
    )
    limits = ("speed_max_kmh", "travel_speed_max_kmh", "motor_peak_w", "setup_time_s")
    limits += ("op_window_h", "battery_wh")
    object.__setattr__(result, "_limits", {k: getattr(p, k) for k in limits})
    return result


#: Span and draft grids of the chapter's feasibility-flag map (fig-flag-map). [m], [N]
FLAG_MAP_SPAN_M = np.linspace(10.0, 200.0, 96)
FLAG_MAP_DRAFT_N = np.linspace(200.0, 6000.0, 88)
#: Draft sweep of the chapter's daily-area limits figure (fig-area-limits). [N]
AREA_SWEEP_DRAFT_N = np.linspace(200.0, 6000.0, 300)
#: Outputs of the chapter's off-reference regression table, in its column order.
OFF_REFERENCE_OUTPUTS = (
    "energy_wh_per_decare",
    "decares_per_day_offgrid",
    "decares_per_day_time",
    "decares_per_day_power",
    "simple_payback_months",
    "n_flags",
)


def _scalar_params(name: str, p: ReferenceParams | None) -> ReferenceParams:
    if p is None:
        return reference()
    check_params(name, p)
    if p.shape != ():
        raise ParameterError(
            f"{name}: the parameter set has array fields of shape {p.shape}; "
            "allowed: a scalar parameter set (shape ())"
        )
    return p


def summary(
    p: ReferenceParams | None = None, *, unidirectional: ReferenceParams | None = None
) -> dict[str, float | int | str | bool]:
    """Every number the reference-design chapter quotes, units in the keys.

    Parameters
    ----------
    p : ReferenceParams, optional
        Scalar parameter set (default: :func:`ctlib.params.reference`).
    unidirectional : ReferenceParams, optional
        Parameter set of the unidirectional comparison row, usually
        ``ctlib.variants.unidirectional(p)`` (that transformation lives in
        :mod:`ctlib.variants`, which builds on this module). When given, the ``uni_*`` keys,
        ``energy_uni_wh_per_decare`` and ``regen_saving_pct`` are added.

    Returns
    -------
    dict
        Inputs quoted by the prose: ``span_m``, ``strip_width_m``, ``draft_n``,
        ``transport_load_n``, ``reposition_force_n``, ``lateral_travel_m``, ``speed_ref_kmh``,
        ``speed_max_kmh``, ``capex_eur``, ``regen_drive_eur``, ``sales_margin_pct``, the
        efficiencies ``eta_effective_frac`` and ``eta_one_way_frac`` [-] and ``n_params`` (entries
        of the parameter set).
        The round (eq:pass): ``round_area_m2``, ``rounds_per_decare`` [1/dec], the work terms
        ``work_draft_kj``, ``work_transport_kj``, ``work_reposition_kj``, ``work_round_kj`` [kJ]
        and their shares ``share_*_pct`` [%] (``share_infield_pct`` = draft + transport).
        The day: ``energy_wh_per_decare``, ``harvest_kwh_per_day``, the daily areas
        ``decares_per_day_energy``, ``decares_per_day_offgrid``, ``decares_per_day_time``,
        ``decares_per_day_power`` [dec/day], ``loaded_speed_kmh``, the powers
        ``pulling_power_w``, ``harvest_power_w``, ``surplus_w`` [W], the battery book-keeping
        ``battery_need_kwh``, ``battery_charge_kwh``, ``grid_kwh`` [kWh/day], ``binding`` (the
        binding constraint's name).
        Money: ``payback_months`` (simple payback) and ``fuel_savings_eur`` [EUR/yr].
        Flags: ``n_flags``, ``flags`` (comma-separated names or "none") and ``flag_<name>``.
    """
    p = _scalar_params("p", p)
    result = evaluate(p)
    r = result.scalar()
    total_j = float(work_split(p)["total_j"])
    out: dict[str, float | int | str | bool] = {
        "span_m": float(p.span_m),
        "strip_width_m": float(p.strip_width_m),
        "round_area_m2": float(p.span_m * p.strip_width_m),
        "rounds_per_decare": r["rounds_per_decare"],
        "draft_n": float(p.draft_n),
        "transport_load_n": float(p.transport_load_n),
        "reposition_force_n": float(p.reposition_force_n),
        "lateral_travel_m": float(p.lateral_travel_m),
        "work_draft_kj": r["work_draft_j"] / 1e3,
        "work_transport_kj": r["work_transport_j"] / 1e3,
        "work_reposition_kj": r["work_reposition_j"] / 1e3,
        "work_round_kj": total_j / 1e3,
        "share_draft_pct": 100 * r["work_draft_j"] / total_j,
        "share_transport_pct": 100 * r["work_transport_j"] / total_j,
        "share_reposition_pct": 100 * r["work_reposition_j"] / total_j,
        "share_infield_pct": 100 * (r["work_draft_j"] + r["work_transport_j"]) / total_j,
        "eta_effective_frac": float(p.eta_effective),
        "eta_one_way_frac": float(p.eta_one_way),
        "energy_wh_per_decare": r["energy_wh_per_decare"],
        "harvest_kwh_per_day": r["harvest_wh_per_day"] / 1e3,
        "decares_per_day_energy": r["decares_per_day_energy"],
        "decares_per_day_offgrid": r["decares_per_day_offgrid"],
        "decares_per_day_time": r["decares_per_day_time"],
        "decares_per_day_power": r["decares_per_day_power"],
        "speed_ref_kmh": float(p.speed_ref_kmh),
        "speed_max_kmh": float(p.speed_max_kmh),
        "loaded_speed_kmh": r["loaded_speed_kmh"],
        "pulling_power_w": r["pulling_power_w"],
        "harvest_power_w": r["harvest_power_w"],
        "surplus_w": r["surplus_power_w"],
        "battery_need_kwh": r["battery_need_wh_per_day"] / 1e3,
        "battery_charge_kwh": r["battery_charge_wh_per_day"] / 1e3,
        "grid_kwh": r["grid_wh_per_day"] / 1e3,
        "payback_months": r["simple_payback_months"],
        "fuel_savings_eur": r["fuel_savings_eur_per_year"],
        "capex_eur": float(p.capex_eur),
        "regen_drive_eur": float(p.regen_drive_eur),
        "binding": r["binding_constraint"],
        "n_flags": r["n_flags"],
        "flags": ", ".join(result.flag_reasons()) or "none",
        **{f"flag_{k}": r[f"flag_{k}"] for k in FLAGS},
        "n_params": len(specs()),
        "sales_margin_pct": float(p.sales_margin_pct),
    }
    if unidirectional is not None:
        uni = evaluate(_scalar_params("unidirectional", unidirectional)).scalar()
        out["energy_uni_wh_per_decare"] = uni["energy_wh_per_decare"]
        out["regen_saving_pct"] = 100 * (
            uni["energy_wh_per_decare"] / r["energy_wh_per_decare"] - 1
        )
        out["uni_decares_per_day_offgrid"] = uni["decares_per_day_offgrid"]
        out["uni_payback_months"] = uni["simple_payback_months"]
        out["uni_surplus_w"] = uni["surplus_power_w"]
    return out


def headline(p: ReferenceParams, unidirectional: ReferenceParams) -> dict[str, float]:
    """The reference-design chapter's headline numbers (its last output, pinned by nbval).

    Fields of :class:`ScreeningResult` at ``p`` (``energy_wh_per_decare``,
    ``decares_per_day_offgrid`` ...) and, prefixed ``uni_``, at ``unidirectional``.
    """
    r = evaluate(_scalar_params("p", p)).scalar()
    uni = evaluate(_scalar_params("unidirectional", unidirectional)).scalar()
    keys = ("energy_wh_per_decare", "decares_per_day_offgrid", "decares_per_day_energy")
    keys += ("decares_per_day_time", "surplus_power_w", "simple_payback_months")
    uni_keys = ("energy_wh_per_decare", "decares_per_day_offgrid", "simple_payback_months")
    uni_keys += ("surplus_power_w",)
    out = {k: float(r[k]) for k in keys}
    out.update({f"uni_{k}": float(uni[k]) for k in uni_keys})
    return out


def parameter_frame(p: ReferenceParams, group: str) -> pd.DataFrame:
    """The parameter set of one group as the chapter shows it.

    Columns ``value`` (value and unit as text; an array entry as its shape), ``allowed``
    (range), ``tag`` (provenance) and ``meaning``; indexed by parameter name.
    """
    frame = p.to_frame(group)
    spec = specs()
    return pd.DataFrame(
        {
            "value": [
                f"{number_text(v, 6)} {u}" if np.ndim(v) == 0 else f"array {np.shape(v)}"
                for v, u in zip(frame["value"], frame["unit"], strict=True)
            ],
            "allowed": [
                f"[{number_text(spec[n].lower, 6)}, {number_text(spec[n].upper, 6)}]"
                for n in frame.index
            ],
            "tag": frame["tag"],
            "meaning": frame["description"],
        },
        index=frame.index,
    )


def flag_map(
    p: ReferenceParams,
    span_m: Array = FLAG_MAP_SPAN_M,
    draft_n: Array = FLAG_MAP_DRAFT_N,
) -> ScreeningResult:
    """Screening over a span x draft grid, every other parameter of ``p`` unchanged.

    Returns a result of shape ``(len(draft_n), len(span_m))`` (rows: draft [N], columns:
    span [m]).
    """
    span = np.asarray(span_m, dtype=float)
    draft = np.asarray(draft_n, dtype=float)
    if span.ndim != 1 or draft.ndim != 1:
        raise ParameterError(
            f"flag_map: span_m and draft_n must be 1-D grids; got shapes {span.shape} and "
            f"{draft.shape}"
        )
    return evaluate(p.replace(span_m=span[None, :], draft_n=draft[:, None]))


def flag_shares(grid: ScreeningResult) -> pd.DataFrame:
    """Share of a grid of evaluations on which each feasibility flag is raised.

    Columns ``share of the map [%]`` and ``meaning``; indexed by flag name (:data:`FLAGS`).
    """
    return pd.DataFrame(
        {
            "share of the map [%]": [
                100.0 * float(np.mean(getattr(grid, f"flag_{k}"))) for k in FLAGS
            ],
            "meaning": list(FLAGS.values()),
        },
        index=pd.Index(list(FLAGS), name="flag"),
    )


def variant_rows(p: ReferenceParams, unidirectional: ReferenceParams) -> pd.DataFrame:
    """The first two rows of the paper's tab:variants-numbers.

    The reference and the unidirectional design (throughput [dec/day], energy [Wh/dec], capex [EUR],
    simple payback [months], surplus [W]).
    """
    rows = [evaluate(_scalar_params(n, q)).scalar() for n, q in (("p", p), ("uni", unidirectional))]
    return pd.DataFrame(
        {
            "throughput [dec/day]": [r["decares_per_day_offgrid"] for r in rows],
            "energy [Wh/dec]": [r["energy_wh_per_decare"] for r in rows],
            "capex [EUR]": [p.capex_eur, unidirectional.capex_eur],
            "simple payback [months]": [r["simple_payback_months"] for r in rows],
            "surplus [W]": [r["surplus_power_w"] for r in rows],
        },
        index=pd.Index(
            ["co-designed baseline (regen)", "unidirectional (no regen)"], name="variant"
        ),
    )


def off_reference(p: ReferenceParams, designs: Sequence[Mapping[str, float]]) -> pd.DataFrame:
    """Outputs :data:`OFF_REFERENCE_OUTPUTS` at fixed designs away from ``p``.

    Parameters
    ----------
    p : ReferenceParams
        Parameter set the designs change.
    designs : sequence of mapping
        One mapping per design, the same parameter names in each (e.g.
        ``ctlib.book.report.OFF_REFERENCE_SCREENING``).
    """
    if not designs:
        raise ParameterError("off_reference: designs is empty; allowed: at least one design")
    names = list(designs[0])
    if any(list(d) != names for d in designs):
        raise ParameterError(f"off_reference: every design must set the same parameters {names}")
    q = p.replace(**{k: np.array([d[k] for d in designs], dtype=float) for k in names})
    return evaluate(q).to_frame()[list(OFF_REFERENCE_OUTPUTS)]
