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

from dataclasses import dataclass, fields
from typing import Literal

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from ctlib.constants import KMH_PER_MS, M2_PER_DECARE, SECONDS_PER_HOUR
from ctlib.errors import ParameterError
from ctlib.params import ReferenceParams, diesel_fuel_eur_per_decare
from ctlib.physics import cables, tension
from ctlib.validation import check_params

__all__ = ["BINDING_CONSTRAINTS", "FLAGS", "UNITS", "ScreeningResult", "evaluate", "work_split"]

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


def work_split(params: ReferenceParams) -> dict[str, Array]:
    """Mechanical work of one round and its three terms (paper eq:pass).

    Returns
    -------
    dict
        ``draft_j`` = F_d L, ``transport_j`` = F_i L, ``reposition_j`` = F_s W and
        ``total_j``, each in joules.
    """
    draft_j = np.asarray(params.draft_n * params.span_m, dtype=float)
    transport_j = np.asarray(params.transport_load_n * params.span_m, dtype=float)
    reposition_j = np.asarray(params.reposition_force_n * params.lateral_travel_m, dtype=float)
    return {
        "draft_j": draft_j,
        "transport_j": transport_j,
        "reposition_j": reposition_j,
        "total_j": draft_j + transport_j + reposition_j,
    }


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
