"""Figures of the depth-control chapter (S1, ``notebooks/14_depth_control.py``)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import NDArray

from ctlib import plotting
from ctlib.verification import s1_depth

__all__ = ["envelope_map", "time_histories"]

_STYLES = {
    "carriage PID": dict(color=plotting.COLORS["carriage"]),
    "carriage MPC": dict(color=plotting.COLORS["main_unit"], linestyle="--"),
    "heavy tractor": dict(color=plotting.COLORS["tractor"]),
}


def time_histories(result: s1_depth.Result, t_max_s: float = 2.0) -> Figure:
    """fig:f23: depth error and gauge-wheel force of the three cases.

    Under the stone and the hardpan, with the ±20 mm tolerance band and the PID carriage's lift-off
    shaded.

    Parameters
    ----------
    result : ctlib.verification.s1_depth.Result
        The study's runs.
    t_max_s : float
        End of the time axis. [s]
    """
    labels = [label for label, _ in s1_depth.study.CASES]
    tol_mm = 1e3 * s1_depth.model.DEPTH_TOLERANCE_M
    fig, axes = plotting.figure("grid", 2, 2, sharex=True)
    panels = [("stone", "(a) buried stone, 1.5 kN"), ("hardpan", "(b) hardpan step, 0.8 kN")]
    for col, (kind, title) in enumerate(panels):
        ax_z, ax_n = axes[0, col], axes[1, col]
        ax_z.axhspan(
            -tol_mm, tol_mm, color=plotting.COLORS["limit"], alpha=0.12, lw=0, label="±20 mm"
        )
        for label in labels:
            res = result.runs[label, kind]
            keep = res.t_s <= t_max_s
            ax_z.plot(res.t_s[keep], 1e3 * res.depth_error_m[keep], label=label, **_STYLES[label])
            ax_n.plot(res.t_s[keep], res.contact_n[keep] / 1e3, label=label, **_STYLES[label])
        pid = result.runs["carriage PID", kind]
        off = (pid.contact_n <= 0) & (pid.t_s <= t_max_s)
        for ax in (ax_z, ax_n):
            ax.fill_between(
                pid.t_s,
                0,
                1,
                where=off,
                transform=ax.get_xaxis_transform(),
                color=plotting.COLORS["carriage"],
                alpha=0.25,
                lw=0,
            )
        ax_z.set_ylim(-22, 22)
        plotting.label(ax_z, "", "Depth error z [mm]", title)
        plotting.label(ax_n, "Time [s]", "Gauge-wheel force N [kN]")
    axes[1, 0].fill_between(
        [], [], color=plotting.COLORS["carriage"], alpha=0.25, label="lift-off (PID)"
    )
    axes[0, 1].legend(loc="lower right", ncols=2)
    axes[1, 0].legend(loc="center right")
    return fig


def _edges(x: NDArray[np.float64], log: bool) -> NDArray[np.float64]:
    """Cell edges halfway between grid values (geometric on a log axis)."""
    v = np.log(x) if log else x
    mid = 0.5 * (v[1:] + v[:-1])
    e = np.r_[2 * v[0] - mid[0], mid, 2 * v[-1] - mid[-1]]
    return np.exp(e) if log else e


def envelope_map(result: s1_depth.Result) -> Figure:
    """fig:f24: lift-off duration and peak depth error of the PID carriage.

    Over the reserve x bandwidth grid, with the staircase of the smallest clean reserve and the
    reference marked.

    Parameters
    ----------
    result : ctlib.verification.s1_depth.Result
        The study's envelope and reference carriage.
    """
    env = result.envelope
    fig, (ax_a, ax_b) = plotting.figure("wide", 1, 2)
    bw_e, n0_e = _edges(env.bandwidth_hz, True), _edges(env.reserve_n / 1e3, False)
    # lower edge of the first reserve cell without lift-off at this and every faster bandwidth
    clean_from = np.array(
        [
            n0_e[np.searchsorted(env.reserve_n, result.reserve_for_bandwidth_n(b))]
            for b in env.bandwidth_hz
        ]
    )
    panels = [
        (ax_a, env.liftoff_s, "Lift-off duration [s]", "(a) gauge-wheel lift-off"),
        (ax_b, 1e3 * env.peak_error_m, "Peak depth error [mm]", "(b) peak |z|"),
    ]
    cfg = result.config
    for ax, values, cbar, title in panels:
        mesh = ax.pcolormesh(bw_e, n0_e, values, shading="flat")
        fig.colorbar(mesh, ax=ax, label=cbar)
        ax.stairs(clean_from, bw_e, baseline=None, color="white", lw=1.8)
        ax.set_xscale("log")
        plotting.mark_reference(ax, cfg.bandwidth_hz, cfg.reserve_n / 1e3, "", color="white")
        plotting.label(ax, "Actuator bandwidth [Hz]", "Down-pressure reserve N0 [kN]", title)
        ax.set_xticks(env.bandwidth_hz, [f"{b:g}" for b in env.bandwidth_hz])
    return fig
