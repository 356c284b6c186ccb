"""Benchmark of the hourly battery dispatch: the compiled kernel against the numpy reference.

Run with ``.venv/bin/python benchmarks/bench_dispatch.py``. Two workloads: the fig:f8 sweep
(6 sites x 10 batteries x 10 PV areas = 600 scenario-years over 8 760 h) and one site-year
(one cell). Each is timed ``repeats`` times after a warm-up call (the warm-up pays numba's
compilation, or loads it from numba's cache); the median is printed as cell-hours per second.
The last line times the public ``battery.dispatch`` on the site-year, boundary checks
included, against the bare compiled kernel: the checks run once per site-year in the sweeps,
so their share must stay small.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from ctlib.energy import analysis, battery, sites, weather

LIMITS = (0.96, 0.96, 5000.0, 5000.0)


def _rate(kernel, net, cap, repeats: int) -> float:
    cells = np.broadcast_shapes(net.shape[1:], cap.shape)
    args = (net, cap, cells, 0.5, 0.10, 0.95, LIMITS, False)
    kernel(*args)  # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        kernel(*args)
        times.append(time.perf_counter() - t0)
    return net.shape[0] * int(np.prod(cells)) / statistics.median(times)


def _checks_share(net, cap, rounds: int = 20, calls: int = 20) -> tuple[float, float]:
    """Seconds per call of the bare compiled kernel and of ``battery.dispatch`` (checks included).

    Timed in alternating rounds and the fastest round of each kept, so that the load of a
    shared machine falls on both alike.
    """
    compiled = battery._dispatch_compiled()
    cells = np.broadcast_shapes(net.shape[1:], cap.shape)
    calls_of = {
        "kernel": lambda: compiled(net, cap, cells, 0.5, 0.10, 0.95, LIMITS, False),
        "public": lambda: battery.dispatch(net, cap),
    }
    best = dict.fromkeys(calls_of, float("inf"))
    for _ in range(rounds):
        for name, call in calls_of.items():
            t0 = time.perf_counter()
            for _ in range(calls):
                call()
            best[name] = min(best[name], (time.perf_counter() - t0) / calls)
    return best["kernel"], best["public"]


def main(repeats: int = 5) -> dict[str, float]:
    ws = [weather.synthesise(sites.load_site(s)) for s in sites.site_ids()]
    areas = np.linspace(2.0, 12.0, 10)
    caps = np.linspace(2000.0, 20000.0, 10)
    net = np.stack(
        [analysis.net_power_w(w, areas[None, :]) for w in ws], axis=1
    )  # (hours, site, area)
    sweep_net = net[:, :, None, :]  # (hours, site, battery, area)
    sweep_cap = caps[None, :, None]
    one_net = analysis.net_power_w(ws[0], analysis.REFERENCE_PV_AREA_M2)
    one_cap = np.asarray(battery_wh := 10000.0)
    compiled = battery._dispatch_compiled()
    out = {
        "sweep_numpy": _rate(battery._dispatch_loop_numpy, sweep_net, sweep_cap, repeats),
        "sweep_compiled": _rate(compiled, sweep_net, sweep_cap, repeats),
        "one_numpy": _rate(battery._dispatch_loop_numpy, one_net, one_cap, repeats),
        "one_compiled": _rate(compiled, one_net, one_cap, repeats),
    }
    kernel_s, public_s = _checks_share(one_net, one_cap)
    out["one_kernel_us"], out["one_public_us"] = kernel_s * 1e6, public_s * 1e6
    print(f"dispatch, median of {repeats} (cell-hours per second; battery {battery_wh:.0f} Wh):")
    for workload, label in (("sweep", "600-cell sweep"), ("one", "one site-year")):
        a, b = out[f"{workload}_numpy"], out[f"{workload}_compiled"]
        print(f"  {label:<15} numpy loop {a:12,.0f}   compiled {b:14,.0f}   x{b / a:,.0f}")
    print(
        f"  one site-year, fastest round: bare kernel {out['one_kernel_us']:,.0f} us, "
        f"battery.dispatch (checks included) {out['one_public_us']:,.0f} us"
    )
    return out


if __name__ == "__main__":
    main()
