"""Duty-cycle load and hourly battery dispatch (paper sec:pvwindbat; spec models §9).

The hour loop is compiled with numba (``_hour_loop``); ``_dispatch_loop_numpy`` is the
reference it must match bit for bit (tests/energy/test_battery_kernel.py).

The dispatch is vectorised across scenarios: the hourly net power may carry any number of
trailing scenario axes (sites, PV areas, battery sizes, ...) and the battery capacity
broadcasts against them, so a whole PV-area × battery sweep is one pass over the 8 760 hours.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ctlib import _jit
from ctlib.errors import ParameterError
from ctlib.validation import (
    broadcast_shapes_named,
    check_finite,
    check_in_range,
    check_integer,
    check_nonnegative,
    check_scalar,
)

__all__ = [
    "GRID_HOUR_THRESHOLD_WH",
    "DispatchResult",
    "dispatch",
    "duty_load_w",
]

#: An hour counts as a grid hour if its import exceeds this [Wh] (decision D-51).
GRID_HOUR_THRESHOLD_WH = 1e-9


def duty_load_w(
    hour: ArrayLike,
    day_of_year: ArrayLike | None = None,
    *,
    active_w: float = 2000.0,
    idle_w: float = 50.0,
    start_hour: int = 9,
    end_hour: int = 15,
    active_days: ArrayLike | None = None,
) -> NDArray[np.float64]:
    """Hourly electrical load of the duty cycle [W] (paper sec:pvwindbat).

    ``active_w`` in the clock hours ``start_hour ≤ h < end_hour`` (09:00–15:00 by default),
    ``idle_w`` otherwise: 2 kW × 6 h + 50 W × 18 h = 12.9 kWh/day.

    Parameters
    ----------
    hour : array_like of int
        Clock hour 0…23 of each row.
    active_w, idle_w : float
        Operating and idle draw, one number each [W], ≥ 0.
    start_hour, end_hour : int
        Operating window in clock hours, integers with ``0 ≤ start_hour ≤ end_hour ≤ 24``.
    day_of_year : array_like of int, optional
        Day 1…365 of each row; needed only with ``active_days``.
    active_days : array_like of bool, optional
        365 flags: days on which the operating draw runs (default every day, decision D-16;
        pass a seasonal mask for the "operating season" alternative).
    """
    h = check_in_range("hour", hour, 0, 23)
    active = check_scalar("active_w", active_w, 0.0, unit="W")
    idle = check_scalar("idle_w", idle_w, 0.0, unit="W")
    start = check_integer("start_hour", start_hour, 0, 24)
    end = check_integer("end_hour", end_hour, 0, 24)
    if not start <= end:
        raise ParameterError(
            f"start_hour, end_hour: got {start}, {end}; need 0 <= start_hour <= end_hour <= 24"
        )
    working = (h >= start) & (h < end)
    if active_days is not None:
        days = _day_flags(active_days)
        if day_of_year is None:
            raise ParameterError("day_of_year: required when active_days is given")
        d = check_in_range("day_of_year", day_of_year, 1, 365)
        if (d != np.round(d)).any():
            bad = float(d[d != np.round(d)].flat[0])
            raise ParameterError(f"day_of_year: value {bad:g} is not a whole day in [1, 365]")
        broadcast_shapes_named({"hour": h, "day_of_year": d})
        working = working & days[d.astype(int) - 1]
    return np.where(working, active, idle)


def _day_flags(active_days: object) -> NDArray[np.bool_]:
    """``active_days`` as 365 booleans; numbers are accepted only as 0 and 1."""
    if isinstance(active_days, (str, bytes)) or active_days is None:
        raise ParameterError(f"active_days: expected 365 flags (booleans), got {active_days!r}")
    days = np.asarray(active_days)
    if days.shape != (365,):
        raise ParameterError(f"active_days: expected 365 flags, got shape {days.shape}")
    if days.dtype != bool:
        if days.dtype.kind not in "iuf" or not np.isin(days, (0, 1)).all():
            raise ParameterError(
                "active_days: expected 365 flags (booleans, or the numbers 0 and 1), "
                f"got values of dtype {days.dtype} other than 0 and 1"
            )
        days = days.astype(bool)
    return days


@dataclass(frozen=True)
class DispatchResult:
    """Outcome of ``dispatch``; per-cell totals, and hourly series if recorded.

    Attributes
    ----------
    grid_hours : ndarray of int
        Hours with grid import > 1e-9 Wh, per scenario cell.
    grid_wh, curtailed_wh : ndarray
        Total grid import and curtailed surplus [Wh] per cell.
    soc_low_wh, soc_high_wh : ndarray
        Lowest and highest state of charge reached [Wh] per cell.
    soc_wh, grid_import_wh, charge_wh, discharge_wh, curtail_wh : ndarray or None
        Hourly series, shape ``(hours, *cells)``: SoC at the end of each hour, grid import,
        energy taken from the bus into the battery, energy the battery delivers to the bus,
        curtailed surplus [Wh]. ``None`` unless ``record=True``.
    """

    grid_hours: NDArray[np.int64]
    grid_wh: NDArray[np.float64]
    curtailed_wh: NDArray[np.float64]
    soc_low_wh: NDArray[np.float64]
    soc_high_wh: NDArray[np.float64]
    soc_wh: NDArray[np.float64] | None = None
    grid_import_wh: NDArray[np.float64] | None = None
    charge_wh: NDArray[np.float64] | None = None
    discharge_wh: NDArray[np.float64] | None = None
    curtail_wh: NDArray[np.float64] | None = None


def dispatch(
    net_w: ArrayLike,
    capacity_wh: ArrayLike,
    *,
    soc_start_frac: float = 0.5,
    soc_min_frac: float = 0.10,
    soc_max_frac: float = 0.95,
    eta_charge: float = 0.96,
    eta_discharge: float = 0.96,
    max_charge_w: float = 5000.0,
    max_discharge_w: float = 5000.0,
    record: bool = False,
) -> DispatchResult:
    """Hourly battery dispatch with an SoC band, efficiencies and power limits (dt = 1 h).

    Surplus hours charge the battery (at most ``max_charge_w`` from the bus, stored with
    ``eta_charge``) and curtail what does not fit; deficit hours discharge it (at most
    ``max_discharge_w`` to the bus, drawing ``1/eta_discharge`` from storage) and import the
    rest from the grid. The original study's rule (spec models §9): a surplus that would
    overfill the battery fills it exactly to ``soc_max``; a deficit that would empty it below
    ``soc_min`` takes it exactly to ``soc_min``.

    Parameters
    ----------
    net_w : array_like, shape (hours, ...)
        Harvest minus load [W] in each hour; hours on the first axis.
    capacity_wh : array_like
        Battery capacity [Wh]; broadcasts against ``net_w.shape[1:]``.
    soc_start_frac, soc_min_frac, soc_max_frac : float
        Initial state of charge and the allowed band, as fractions of capacity [-], one number
        each with ``0 ≤ soc_min_frac ≤ soc_start_frac ≤ soc_max_frac ≤ 1``.
    eta_charge, eta_discharge : float
        Charge and discharge efficiencies [-], one number each in (0, 1].
    max_charge_w, max_discharge_w : float
        Power limits at the bus [W], one number each, ≥ 0.
    record : bool
        Keep the hourly series (memory ``hours × cells`` per series).

    Returns
    -------
    DispatchResult
    """
    if not isinstance(record, (bool, np.bool_)):
        raise ParameterError(f"record: expected True or False, got {record!r}")
    net = check_finite("net_w", net_w)
    if net.ndim < 1 or net.shape[0] < 1:
        raise ParameterError(f"net_w: expected hours on the first axis, got shape {net.shape}")
    cap = check_nonnegative("capacity_wh", capacity_wh, "Wh")
    # the battery's settings are one number each (both kernels take them as floats)
    limits = (
        check_scalar("eta_charge", eta_charge, 0.0, 1.0, lower_inclusive=False),
        check_scalar("eta_discharge", eta_discharge, 0.0, 1.0, lower_inclusive=False),
        check_scalar("max_charge_w", max_charge_w, 0.0, unit="W"),
        check_scalar("max_discharge_w", max_discharge_w, 0.0, unit="W"),
    )
    soc_min = check_scalar("soc_min_frac", soc_min_frac, 0.0, 1.0)
    soc_max = check_scalar("soc_max_frac", soc_max_frac, soc_min, 1.0)
    soc_start = check_scalar("soc_start_frac", soc_start_frac, soc_min, soc_max)
    cells = broadcast_shapes_named({"net_w[hour]": net[0], "capacity_wh": cap})
    kernel = _dispatch_compiled() or _dispatch_loop_numpy
    return kernel(net, cap, cells, soc_start, soc_min, soc_max, limits, record)


def _pack(grid_hours, grid_total, curtail_total, low, high, series) -> DispatchResult:
    extra = (
        {}
        if series is None
        else {
            "soc_wh": series["soc"],
            "grid_import_wh": series["grid"],
            "charge_wh": series["charge"],
            "discharge_wh": series["discharge"],
            "curtail_wh": series["curtail"],
        }
    )
    return DispatchResult(grid_hours, grid_total, curtail_total, low, high, **extra)


def _dispatch_loop_numpy(
    net, cap, cells, soc_start_frac, soc_min_frac, soc_max_frac, limits, record
):
    """Reference implementation: a Python loop over hours, numpy across the scenario cells.

    The compiled kernel (``_dispatch_compiled``) must give bit-identical results; the tests
    compare the two on random cases.
    """
    eta_charge, eta_discharge, max_charge_w, max_discharge_w = limits
    s_min = np.broadcast_to(soc_min_frac * cap, cells)
    s_max = np.broadcast_to(soc_max_frac * cap, cells)
    soc = np.broadcast_to(soc_start_frac * cap, cells).astype(float)
    grid_hours = np.zeros(cells, dtype=np.int64)
    grid_total = np.zeros(cells)
    curtail_total = np.zeros(cells)
    low = soc.copy()
    high = soc.copy()
    hours = net.shape[0]
    series = (
        {k: np.empty((hours, *cells)) for k in ("soc", "grid", "charge", "discharge", "curtail")}
        if record
        else None
    )
    for t in range(hours):  # the state carries over hour to hour; scenarios are vectorised
        n = np.broadcast_to(net[t], cells)
        surplus = n >= 0.0
        # surplus branch
        req = np.minimum(n, max_charge_w)
        room = s_max - soc
        full = surplus & (req * eta_charge > room)
        charge = np.where(full, room / eta_charge, np.where(surplus, req, 0.0))
        curtail = np.where(surplus, n - charge, 0.0)
        # deficit branch
        need = np.where(surplus, 0.0, -n)
        req_d = np.minimum(need, max_discharge_w)
        avail = soc - s_min
        empty = ~surplus & (req_d / eta_discharge > avail)
        delivered = np.where(empty, avail * eta_discharge, req_d)
        grid = need - delivered
        soc = np.where(
            surplus,
            np.where(full, s_max, soc + req * eta_charge),
            np.where(empty, s_min, soc - req_d / eta_discharge),
        )
        grid_hours += grid > GRID_HOUR_THRESHOLD_WH
        grid_total += grid
        curtail_total += curtail
        np.minimum(low, soc, out=low)
        np.maximum(high, soc, out=high)
        if series is not None:
            series["soc"][t] = soc
            series["grid"][t] = grid
            series["charge"][t] = charge
            series["discharge"][t] = delivered
            series["curtail"][t] = curtail
    return _pack(grid_hours, grid_total, curtail_total, low, high, series)


# ---------------------------------------------------------------- compiled kernel (numba)


def _hour_loop(net, s_min, s_max, soc0, limits, record, out_hours, out_grid, out_curtail, out_low,
               out_high, s_soc, s_grid, s_charge, s_discharge, s_curtail):  # fmt: skip
    """Hour after hour, cell after cell (contiguous in memory).

    The same arithmetic in the same order as the numpy reference, so the results are bit-identical
    (no fastmath).
    """
    eta_c, eta_d, max_c, max_d = limits
    hours, n_cells = net.shape
    soc = soc0.copy()
    out_low[:] = soc
    out_high[:] = soc
    for t in range(hours):
        for c in range(n_cells):
            n = net[t, c]
            s = soc[c]
            charge = 0.0
            curtail = 0.0
            delivered = 0.0
            grid = 0.0
            if n >= 0.0:
                req = min(n, max_c)
                room = s_max[c] - s
                if req * eta_c > room:
                    charge = room / eta_c
                    s = s_max[c]
                else:
                    charge = req
                    s = s + req * eta_c
                curtail = n - charge
            else:
                need = -n
                req_d = min(need, max_d)
                avail = s - s_min[c]
                if req_d / eta_d > avail:
                    delivered = avail * eta_d
                    s = s_min[c]
                else:
                    delivered = req_d
                    s = s - req_d / eta_d
                grid = need - delivered
            soc[c] = s
            if grid > GRID_HOUR_THRESHOLD_WH:
                out_hours[c] += 1
            out_grid[c] += grid
            out_curtail[c] += curtail
            out_low[c] = min(out_low[c], s)
            out_high[c] = max(out_high[c], s)
            if record:
                s_soc[t, c] = s
                s_grid[t, c] = grid
                s_charge[t, c] = charge
                s_discharge[t, c] = delivered
                s_curtail[t, c] = curtail


@functools.cache
def _dispatch_compiled():
    """The numba-compiled dispatch, or ``None`` where numba is not installed."""
    loop = _jit.compiled(_hour_loop)
    return None if loop is None else _make_compiled_dispatch(loop)


def _make_compiled_dispatch(loop):
    def compiled(net, cap, cells, soc_start_frac, soc_min_frac, soc_max_frac, limits, record):
        hours = net.shape[0]
        n_cells = int(np.prod(cells, dtype=np.int64))
        # net's scenario axes align to the right of the cells, as net[t] does in the reference
        lead = (1,) * (len(cells) - (net.ndim - 1))
        aligned = net.reshape((hours, *lead, *net.shape[1:]))
        flat = np.ascontiguousarray(
            np.broadcast_to(aligned, (hours, *cells)).reshape(hours, n_cells), dtype=np.float64
        )
        s_min = np.broadcast_to(soc_min_frac * cap, cells).astype(float).reshape(n_cells)
        s_max = np.broadcast_to(soc_max_frac * cap, cells).astype(float).reshape(n_cells)
        soc0 = np.broadcast_to(soc_start_frac * cap, cells).astype(float).reshape(n_cells)
        out = [np.zeros(n_cells, dtype=np.int64)] + [np.zeros(n_cells) for _ in range(4)]
        shape = (hours, n_cells) if record else (1, 1)
        series = [np.zeros(shape) for _ in range(5)]
        loop(flat, s_min, s_max, soc0, limits, record, *out, *series)
        grid_hours, grid_total, curtail_total, low, high = (a.reshape(cells) for a in out)
        named = None
        if record:
            keys = ("soc", "grid", "charge", "discharge", "curtail")
            named = {k: s.reshape(hours, *cells) for k, s in zip(keys, series, strict=True)}
        return _pack(grid_hours, grid_total, curtail_total, low, high, named)

    return compiled
