# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ctlib)
#     language: python
#     name: python3
# ---

# %% [markdown]
# (ch-depth-control)=
# # Holding the tilling depth with a light carriage
#
# A tractor keeps its implement at depth largely by being heavy: several tonnes sit on a stiff
# hitch, and a stone under the share barely moves it. The CableTract carriage weighs a few
# hundred kilograms and hangs on a long cable, so the question is whether it can hold the
# working depth at all when the soil pushes back. The study names this loop its largest open
# engineering risk. This chapter answers in two steps with `ctlib.verification.s1_depth.model`: first a
# lumped-mass model of the cable, checked against textbook limits, tells how much the cable
# contributes to holding depth; then a reduced vertical model of the carriage, its gauge wheel
# and a down-pressure actuator is run under three soil disturbances with two controllers and
# compared with a heavy tractor. All constants not given by the paper are the spec's choices
# (models §22, decision D-40).

# %% tags=["parameters"]
# Study knobs (papermill): parameter overrides; down-pressure reserve [N] and actuator
# bandwidth [Hz] of the carriage; paper checks run only at the reference.
overrides = {}
check_reference = True
reserve_n = 1600.0
bandwidth_hz = 2.0

# %% tags=["hide-input"]
import inspect

import numpy as np
import pandas as pd

from ctlib import params, plotting
from ctlib.audit import depth_control as audit_depth
from ctlib.audit import ledger_number
from ctlib.book import report
from ctlib.verification.s1_depth import model as dc

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = (
    check_reference and not p.overrides() and reserve_n == 1600.0 and bandwidth_hz == 2.0
)
tension_n = float(p.draft_n)  # the cable runs at the draft load
sag = dc.cable_sag_check(tension_h_n=tension_n)
freq = dc.cable_frequency_check(tension_h_n=tension_n)
energy = dc.cable_energy_check()  # reference cable (cached)
stiff = dc.cable_point_stiffness(tension_h_n=tension_n, gravity=False)
stiff_sag = dc.cable_point_stiffness(tension_h_n=tension_n)

carriage = dc.carriage_plant(
    reserve_n,
    bandwidth_hz,
    mass_kg=float(p.carriage_mass_kg),
    cable_stiffness_n_per_m=stiff["stiffness_n_per_m"],
)
tractor = dc.tractor_plant()
cases = {
    "carriage PID": (carriage, "pid"),
    "carriage MPC": (carriage, "mpc"),
    "heavy tractor": (tractor, "none"),
}
runs = {
    (label, kind): dc.simulate(plant, kind, ctl, duration_s=audit_depth.DURATION_S[kind])
    for label, (plant, ctl) in cases.items()
    for kind in dc.DISTURBANCES
}
env = dc.envelope()
fast_hz, mid_hz = 5.0, 3.0  # bandwidths at which the envelope is read
n0_5hz = dc.minimum_reserve_n(env, fast_hz)
n0_3hz = dc.minimum_reserve_n(env, mid_hz)
pid_stone = runs["carriage PID", "stone"]
mpc_stone = runs["carriage MPC", "stone"]
tr_stone = runs["heavy tractor", "stone"]
worst_mm = 1e3 * max(float(r.peak_error_m) for r in runs.values())
plant_c = carriage.arrays()
plant_t = tractor.arrays()
mpc_set = dc.MPCSettings()


def defaults(func) -> dict:
    """Default arguments of a model function (the inputs the prose quotes)."""
    return {k: v.default for k, v in inspect.signature(func).parameters.items()}


report.glue_many(
    {
        "span_m": dc.CABLE_SPAN_M,
        "n_seg": dc.CABLE_SEGMENTS,
        "ea_mn": dc.CABLE_EA_N / 1e6,
        "mu_kg_m": dc.CABLE_MASS_KG_PER_M,
        "tension_n": tension_n,
        "sag_mm": 1e3 * sag["sag_lumped_m"],
        "sag_err_pct": sag["error_pct"],
        "f1_hz": freq["f_string_hz"],
        "f_lumped_hz": freq["f_lumped_hz"],
        "f_err_pct": freq["error_pct"],
        "f_sag_hz": freq["f_sagged_hz"],
        "irvine": freq["irvine_lambda2"],
        "drift_pct": energy["drift_pct"],
        "cfl_us": 1e6 * energy["axial_cfl_s"],
        "k_cable": stiff["stiffness_n_per_m"],
        "k_cable_sag": stiff_sag["stiffness_n_per_m"],
        "k_ratio": float(plant_c["gauge_stiffness_n_per_m"]) / stiff["stiffness_n_per_m"],
        "mass_kg": float(p.carriage_mass_kg),
        "reserve_kn": reserve_n / 1e3,
        "bw_hz": bandwidth_hz,
        "delta0_mm": 1e3 * reserve_n / float(plant_c["gauge_stiffness_n_per_m"]),
        "c_g": float(plant_c["gauge_damping_ns_per_m"]),
        "pid_peak_mm": 1e3 * float(pid_stone.peak_error_m),
        "pid_lift_s": float(pid_stone.liftoff_s),
        "pid_lift_ms": 1e3 * float(pid_stone.liftoff_s),
        "mpc_peak_mm": 1e3 * float(mpc_stone.peak_error_m),
        "mpc_lift_ms": 1e3 * float(mpc_stone.liftoff_s),
        "mpc_min_n": float(mpc_stone.min_contact_n),
        "tr_peak_mm": 1e3 * float(tr_stone.peak_error_m),
        "tr_nmin_kn": float(tr_stone.min_contact_n) / 1e3,
        "tr_nmax_kn": float(tr_stone.max_contact_n) / 1e3,
        "hp_pid_mm": 1e3 * float(runs["carriage PID", "hardpan"].peak_error_m),
        "ramp_pid_mm": 1e3 * float(runs["carriage PID", "ramp"].peak_error_m),
        "worst_mm": worst_mm,
        "n0_5hz_kn": n0_5hz / 1e3,
        "n0_3hz_kn": n0_3hz / 1e3,
        "env_max_mm": 1e3 * float(env.peak_error_m.max()),
        "env_cells": env.liftoff_s.size,
        "amp_cm": 1e2 * defaults(dc.cable_energy_check)["amplitude_m"],
        "energy_dur_s": defaults(dc.cable_energy_check)["duration_s"],
        "energy_dt_us": 1e6 * energy["dt_s"],
        "load_n": defaults(dc.cable_point_stiffness)["load_n"],
        "zeta_c": defaults(dc.carriage_plant)["damping_ratio"],
        "rate_kn_s": dc.ACTUATOR_RATE_N_PER_S / 1e3,
        "umax_kn": dc.ACTUATOR_MAX_N / 1e3,
        "mpc_dt_ms": 1e3 * mpc_set.sample_s,
        "mpc_horizon": mpc_set.horizon,
        "mpc_iter": mpc_set.max_iterations,
        "tr_mass_t": float(plant_t["mass_kg"]) / 1e3,
        "zeta_t": defaults(dc.tractor_plant)["damping_ratio"],
        "tr_load_kn": float(plant_t["reserve_n"]) / 1e3,
        "onset_s": dc.ONSET_S,
        "stone_kn": dc.STONE_PEAK_N / 1e3,
        "stone_s": dc.STONE_DURATION_S,
        "hardpan_kn": dc.HARDPAN_N / 1e3,
        "ramp_kn": dc.RAMP_N / 1e3,
        "ramp_s": dc.RAMP_DURATION_S,
        "sim_dt_ms": 1e3 * defaults(dc.simulate)["dt_s"],
        "tol_mm": 1e3 * dc.DEPTH_TOLERANCE_M,
        "fast_hz": fast_hz,
        "mid_hz": mid_hz,
        "paper_liftoff_s": ledger_number("s1_liftoff_duration"),
        "paper_n0_kn": ledger_number("s1_reserve_spec", index=0),
        "paper_bw_hz": ledger_number("s1_reserve_spec", index=-1),
    }
)

# %% [markdown]
# ## The cable: stiff enough to carry, far too soft to hold depth
#
# The {glue:text}`span_m:.0f` m Dyneema cable is cut into {glue:text}`n_seg` segments, each an
# axial spring of stiffness $EA/\ell_0$ ($EA$ = {glue:text}`ea_mn:.3f` MN) that carries tension
# only; its mass, {glue:text}`mu_kg_m:.3f` kg/m, sits at the nodes and gravity acts on it. The
# static shape at a horizontal tension of {glue:text}`tension_n:.0f` N follows from Newton
# iterations on the force balance of every node, with the rest length adjusted until the
# tension matches. Before this model is used for anything, it has to pass four checks:
#
# * its midspan sag, {glue:text}`sag_mm:.2f` mm, matches the exact catenary at the same
#   tension to {glue:text}`sag_err_pct:.4f` %;
# * without gravity its first natural frequency is {glue:text}`f_lumped_hz:.4f` Hz against the
#   taut-string value $f_1 = \frac{1}{2L}\sqrt{T/\mu}$ = {glue:text}`f1_hz:.4f` Hz
#   ({glue:text}`f_err_pct:.4f` %, the known discretisation error $\frac{N}{\pi}\sin\frac{\pi}{2N}-1$);
#   with its sag the in-plane mode rises to {glue:text}`f_sag_hz:.3f` Hz because stretching the
#   hanging cable adds stiffness (Irvine parameter $\lambda^2$ = {glue:text}`irvine:.2f`), so that
#   case is reported and not compared with the string formula;
# * released from a {glue:text}`amp_cm:.0f` cm first-mode shape and integrated for {glue:text}`energy_dur_s:.0f` s with velocity Verlet at
#   {glue:text}`energy_dt_us:.0f` µs (the axial wave would allow {glue:text}`cfl_us:.0f` µs), the total energy wanders by
#   {glue:text}`drift_pct:.1e` % of the vibration energy;
# * a {glue:text}`load_n:.0f` N load at midspan deflects it by the amount of a spring of
#   {glue:text}`k_cable:.1f` N/m, the string value $4T/L$.
#
# The last number is the one that matters for depth. A gauge wheel on firm soil is a spring
# of about $3\times10^5$ N/m, {glue:text}`k_ratio:,.0f` times stiffer: the cable carries the
# carriage along, but the wheel decides how deep the tool runs. (Counting the sag, the elastic
# cable is slightly stiffer, {glue:text}`k_cable_sag:.1f` N/m; it changes nothing here.)

# %% tags=["hide-input"]
report.format_table(
    pd.DataFrame(
        {
            "check": [
                "sag vs catenary",
                "first frequency vs taut string",
                "energy drift, free vibration",
                "midspan point stiffness",
            ],
            "ours": [
                sag["error_pct"],
                freq["error_pct"],
                energy["drift_pct"],
                stiff["stiffness_n_per_m"],
            ],
            "unit": ["%", "%", "%", "N/m"],
            "paper": ["0.0", "0.03", "0.008", "≈144 (4T/L)"],
            "gate": ["< 0.1 %", "≤ 0.05 %", "≤ 0.01 %", "±2 %"],
        }
    ).set_index("check"),
    {"ours": "{:.3g}"},
)

# %% [markdown]
# ## The vertical plant
#
# For depth only the vertical motion counts. Let $z$ be the depth error, positive when the tool
# rises. The carriage of mass $m$ = {glue:text}`mass_kg:.0f` kg obeys
#
# $$m\ddot z = F_\text{lift}(t) + (N - N_0) - u_a - k_c z ,$$
#
# where $k_c$ is the cable's point stiffness and $N$ the gauge-wheel force. The wheel is
# pressed into the ground by the steady reserve $N_0$ = {glue:text}`reserve_kn:.2f` kN, which
# compresses it by $\delta_0 = N_0/k_g$ = {glue:text}`delta0_mm:.2f` mm. It can push but not
# pull:
#
# $$N = \max\bigl(0,\ k_g(\delta_0 - z) - c_g \dot z\bigr) \text{ while } z < \delta_0,
# \qquad N = 0 \text{ otherwise,}$$
#
# with $c_g$ = {glue:text}`c_g:.0f` N s/m (damping ratio {glue:text}`zeta_c:.2f`). When the tool rises by more than
# $\delta_0$ the wheel leaves the ground; that is *lift-off*. The controller adds down-pressure
# $u_a \ge 0$ through an actuator that lags its command with a first-order response of
# bandwidth $f_\text{bw}$ = {glue:text}`bw_hz:.1f` Hz, slews at most {glue:text}`rate_kn_s:.0f` kN/s and saturates at
# {glue:text}`umax_kn:.0f` kN. Two controllers are compared:
#
# * a **PID** on $z$, $u = \mathrm{clip}(K_p z + K_i\!\int\! z + K_d \dot z,\,0,\,3\,\text{kN})$
#   with $K_p = 2\times10^5$ N/m, $K_i = 10^6$ N/(m s), $K_d = 10^3$ N s/m;
# * an **offset-free MPC**: every {glue:text}`mpc_dt_ms:.0f` ms it predicts {glue:text}`mpc_horizon` steps ahead with the linear in-contact
#   model and minimises $\sum q z_k^2 + r (u_k-u_{k-1})^2$ over commands bounded to [0, {glue:text}`umax_kn:.0f`] kN;
#   an estimator of the state and of a constant unknown force (a steady-state Kalman gain)
#   removes the offset a sustained disturbance would leave. The QP is solved by an
#   accelerated projected gradient (at most {glue:text}`mpc_iter` iterations, started from the previous plan),
#   which agrees with an exact bounded least-squares solution to a fraction of a micrometre.
#
# The **heavy tractor** is the same equation with {glue:text}`tr_mass_t:.0f` t on a $3.5\times10^6$ N/m hitch in
# parallel with the gauge wheel (damping ratio {glue:text}`zeta_t:.1f`), a {glue:text}`tr_load_kn:.1f` kN wheel load and no controller.
# Three lifts are applied from $t$ = {glue:text}`onset_s:.1f` s: a buried stone, a {glue:text}`stone_kn:.1f` kN half-sine lasting {glue:text}`stone_s:.2f` s;
# a hardpan, a sustained {glue:text}`hardpan_kn:.1f` kN step; a moisture change, {glue:text}`ramp_kn:.1f` kN rising over {glue:text}`ramp_s:.0f` s. Every case is
# integrated explicitly at {glue:text}`sim_dt_ms:.1f` ms.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Depth error (top) and gauge-wheel contact force (bottom) of the light carriage under PID and MPC and of the heavy tractor, for the buried stone (left) and the hardpan step (right). The grey band is the ±20 mm agronomic tolerance; the shaded interval marks the PID carriage's gauge wheel off the ground. Every trace stays deep inside the band; only the light carriage's wheel unloads, briefly, during the stone.", "name": "fig-depth-control-f23"}}
styles = {
    "carriage PID": dict(color=plotting.COLORS["carriage"]),
    "carriage MPC": dict(color=plotting.COLORS["main_unit"], linestyle="--"),
    "heavy tractor": dict(color=plotting.COLORS["tractor"]),
}
fig, axes = plotting.figure("grid", 2, 2, sharex=True)
for col, (kind, title) in enumerate(
    [("stone", "(a) buried stone, 1.5 kN"), ("hardpan", "(b) hardpan step, 0.8 kN")]
):
    ax_z, ax_n = axes[0, col], axes[1, col]
    ax_z.axhspan(-20, 20, color=plotting.COLORS["limit"], alpha=0.12, lw=0, label="±20 mm")
    for label in cases:
        res = runs[label, kind]
        keep = res.t_s <= 2.0
        ax_z.plot(res.t_s[keep], 1e3 * res.depth_error_m[keep], label=label, **styles[label])
        ax_n.plot(res.t_s[keep], res.contact_n[keep] / 1e3, label=label, **styles[label])
    pid = runs["carriage PID", kind]
    off = (pid.contact_n <= 0) & (pid.t_s <= 2.0)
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
_ = axes[0, 1].legend(loc="lower right", ncols=2)
_ = axes[1, 0].legend(loc="center right")

# %% [markdown]
# ## What the simulations show
#
# On the stone the PID carriage rises by {glue:text}`pid_peak_mm:.2f` mm, a little more than
# the wheel's {glue:text}`delta0_mm:.2f` mm compression, so the wheel leaves the ground for
# {glue:text}`pid_lift_ms:.0f` ms before the actuator has built up enough down-pressure. The
# MPC sees the lift in its force estimate and commands the full response at once: peak
# {glue:text}`mpc_peak_mm:.2f` mm, lift-off {glue:text}`mpc_lift_ms:.0f` ms, lowest wheel force
# {glue:text}`mpc_min_n:.0f` N. The tractor moves {glue:text}`tr_peak_mm:.2f` mm and its wheel
# load stays between {glue:text}`tr_nmin_kn:.2f` and {glue:text}`tr_nmax_kn:.2f` kN. The
# hardpan step costs the PID carriage {glue:text}`hp_pid_mm:.1f` mm before the integral action
# takes the load over; the slow moisture ramp only {glue:text}`ramp_pid_mm:.2f` mm. The worst
# of all nine runs is {glue:text}`worst_mm:.2f` mm, far inside ±{glue:text}`tol_mm:.0f` mm.

# %% tags=["hide-input"]
rows = []
for (label, kind), res in runs.items():
    rows.append(
        {
            "controller": label,
            "disturbance": kind,
            "peak |z| [mm]": 1e3 * float(res.peak_error_m),
            "lift-off [s]": float(res.liftoff_s),
            "min N [kN]": float(res.min_contact_n) / 1e3,
            "max u_a [kN]": float(res.actuator_max_n) / 1e3,
        }
    )
report.format_table(
    pd.DataFrame(rows).set_index(["controller", "disturbance"]),
    {
        "peak |z| [mm]": "{:.2f}",
        "lift-off [s]": "{:.3f}",
        "min N [kN]": "{:.2f}",
        "max u_a [kN]": "{:.2f}",
    },
)

# %% [markdown]
# ## How much reserve and how fast an actuator?
#
# Lift-off depends on two design choices: the steady down-pressure reserve $N_0$ (how far the
# wheel is pre-compressed) and the actuator bandwidth (how fast extra down-pressure arrives).
# The map below runs the PID carriage through the stone strike on
# {glue:text}`env_cells` combinations of the two, all cells advancing together in one
# vectorised time loop.


# %% tags=["hide-input"] mystnb={"figure": {"caption": "PID carriage in the 1.5 kN stone strike over the steady down-pressure reserve N0 and the actuator bandwidth: (a) time the gauge wheel spends off the ground, with the white staircase above which the wheel stays on the ground at that and every faster bandwidth; (b) peak depth error. The white star is the reference carriage (1.6 kN, 2 Hz). Lift-off vanishes from about 1.6-1.75 kN once the actuator is 3-5 Hz or faster; the depth error stays well inside ±20 mm everywhere.", "name": "fig-depth-control-f24"}}
def edges(x: np.ndarray, log: bool) -> np.ndarray:
    """Cell edges halfway between grid values (geometric on a log axis)."""
    v = np.log(x) if log else x
    mid = 0.5 * (v[1:] + v[:-1])
    e = np.r_[2 * v[0] - mid[0], mid, 2 * v[-1] - mid[-1]]
    return np.exp(e) if log else e


fig, (ax_a, ax_b) = plotting.figure("wide", 1, 2)
bw_e, n0_e = edges(env.bandwidth_hz, True), edges(env.reserve_n / 1e3, False)
# lower edge of the first reserve cell without lift-off at this and every faster bandwidth
clean_from = np.array(
    [n0_e[np.searchsorted(env.reserve_n, dc.minimum_reserve_n(env, b))] for b in env.bandwidth_hz]
)
panels = [
    (ax_a, env.liftoff_s, "Lift-off duration [s]", "(a) gauge-wheel lift-off"),
    (ax_b, 1e3 * env.peak_error_m, "Peak depth error [mm]", "(b) peak |z|"),
]
for ax, values, cbar, title in panels:
    mesh = ax.pcolormesh(bw_e, n0_e, values, shading="flat")
    fig.colorbar(mesh, ax=ax, label=cbar)
    ax.stairs(clean_from, bw_e, baseline=None, color="white", lw=1.8)
    ax.set_xscale("log")
    plotting.mark_reference(ax, bandwidth_hz, reserve_n / 1e3, "", color="white")
    plotting.label(ax, "Actuator bandwidth [Hz]", "Down-pressure reserve N0 [kN]", title)
_ = ax_a.set_xticks(env.bandwidth_hz, [f"{b:g}" for b in env.bandwidth_hz])
_ = ax_b.set_xticks(env.bandwidth_hz, [f"{b:g}" for b in env.bandwidth_hz])

# %% [markdown]
# With an actuator of {glue:text}`fast_hz:.0f` Hz or faster a reserve of {glue:text}`n0_5hz_kn:.3f` kN is enough to
# keep the wheel on the ground through the stone; at {glue:text}`mid_hz:.0f` Hz it takes
# {glue:text}`n0_3hz_kn:.3f` kN; below that, reserve has to stand in for speed. Over the whole
# map the depth error never exceeds {glue:text}`env_max_mm:.1f` mm.
#
# ## What it means
#
# Depth control is not the obstacle the study feared, but it does not come for free. The
# light carriage holds depth to a few millimetres with either controller; what it lacks is the
# tractor's inertia, so a sharp lift can unload its gauge wheel unless it carries a standing
# down-pressure reserve of about {glue:text}`n0_5hz_kn:.1f`-{glue:text}`n0_3hz_kn:.2f` kN and an actuator of a few hertz. That reserve is
# extra load on the wheel, which works against the carriage's compaction advantage (see the
# compaction chapter). The model is single-axis and its constants are chosen rather than
# measured; a soil-bin rig remains the test that settles it.
#
# ## Comparison with the paper
#
# Our values sit next to the paper's below. Where the paper gives a bound (lift-off
# ≤ {glue:text}`paper_liftoff_s:.2f` s, the check errors) we report our number against the bound. The frequency check
# uses the gravity-free cable (D-40): with its sag the cable's first in-plane mode is raised by
# the Irvine effect and is not a taut-string frequency. The paper's {glue:text}`paper_n0_kn:.2f` kN at ≥ {glue:text}`paper_bw_hz:.0f` Hz is met
# at {glue:text}`n0_5hz_kn:.3f` kN in our grid (and {glue:text}`n0_3hz_kn:.2f` kN at {glue:text}`mid_hz:.0f` Hz), inside its ±15 %. Every
# claim of the chapter is also listed in the {ref}`audit <ch-audit>`.

# %% tags=["hide-input"]
report.format_table(
    pd.DataFrame(
        {
            "quantity": [
                "tractor peak error, stone [mm]",
                "tractor wheel force [kN]",
                "carriage PID peak error, stone [mm]",
                "lift-off, stone [s]",
                "reserve for no lift-off at ≥ 5 Hz [kN]",
                "worst error, all runs [mm]",
            ],
            "ours": [
                f"{1e3 * float(tr_stone.peak_error_m):.2f}",
                f"{float(tr_stone.min_contact_n) / 1e3:.2f}-{float(tr_stone.max_contact_n) / 1e3:.2f}",
                f"{1e3 * float(pid_stone.peak_error_m):.2f}",
                f"{float(pid_stone.liftoff_s):.3f}",
                f"{n0_5hz / 1e3:.3f}",
                f"{worst_mm:.2f}",
            ],
            "paper": ["0.4", "≈5.7", "5.6", "≤ 0.15", "≈1.75", "within ±20"],
        }
    ).set_index("quantity"),
    {},
)

# %% tags=["hide-input"]
report.headline(
    {
        "sag_error_pct": sag["error_pct"],
        "frequency_error_pct": freq["error_pct"],
        "energy_drift_pct": energy["drift_pct"],
        "cable_stiffness_n_per_m": stiff["stiffness_n_per_m"],
        "tractor_peak_error_mm": 1e3 * float(tr_stone.peak_error_m),
        "tractor_min_contact_kn": float(tr_stone.min_contact_n) / 1e3,
        "pid_peak_error_mm": 1e3 * float(pid_stone.peak_error_m),
        "pid_liftoff_s": float(pid_stone.liftoff_s),
        "mpc_peak_error_mm": 1e3 * float(mpc_stone.peak_error_m),
        "hardpan_pid_peak_mm": 1e3 * float(runs["carriage PID", "hardpan"].peak_error_m),
        "reserve_5hz_kn": n0_5hz / 1e3,
        "reserve_3hz_kn": n0_3hz / 1e3,
        "envelope_max_error_mm": 1e3 * float(env.peak_error_m.max()),
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_depth.claim_checks())
