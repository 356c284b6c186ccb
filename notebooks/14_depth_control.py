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

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): parameter overrides; down-pressure reserve [N] and actuator
# bandwidth [Hz] of the carriage; paper checks run only at the reference.
overrides = {}
check_reference = True
reserve_n = 1600.0
bandwidth_hz = 2.0

# %% tags=["hide-input"]
import pandas as pd

from ctlib import cache, params, plotting
from ctlib.audit import depth_control as audit_depth
from ctlib.book import report
from ctlib.figures import depth_control as figures_dc
from ctlib.formatting import number_format
from ctlib.verification import s1_depth

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = (
    check_reference and not p.overrides() and reserve_n == 1600.0 and bandwidth_hz == 2.0
)
# computed once per library version; the audit of the same build reads the same result
result = cache.study(
    s1_depth.run, s1_depth.Config(reserve_n=reserve_n, bandwidth_hz=bandwidth_hz), p
)
report.glue_many(result.summary())
report.glue_many(audit_depth.paper_values())

# %% [markdown]
# ## The cable: stiff enough to carry, far too soft to hold depth
#
# The {glue:text}`span_m:.0f` m Dyneema cable is cut into {glue:text}`n_segments` segments, each an
# axial spring of stiffness $EA/\ell_0$ ($EA$ = {glue:text}`ea_mn:.3f` MN) that carries tension
# only; its mass, {glue:text}`mu_kg_per_m:.3f` kg/m, sits at the nodes and gravity acts on it. The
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
#   hanging cable adds stiffness (Irvine parameter {cite:p}`irvine1981cables` $\lambda^2$ = {glue:text}`irvine_lambda2_ratio:.2f`), so that
#   case is reported and not compared with the string formula;
# * released from a {glue:text}`amp_cm:.0f` cm first-mode shape and integrated for {glue:text}`energy_dur_s:.0f` s with velocity Verlet at
#   {glue:text}`energy_dt_us:.0f` µs (the axial wave would allow {glue:text}`cfl_us:.0f` µs), the total energy wanders by
#   {glue:text}`drift_pct:.1e` % of the vibration energy;
# * a {glue:text}`load_n:.0f` N load at midspan deflects it by the amount of a spring of
#   {glue:text}`k_cable_n_per_m:.1f` N/m, the string value $4T/L$.
#
# The last number is the one that matters for depth. A gauge wheel on firm soil is a spring
# of about $3\times10^5$ N/m, {glue:text}`k_ratio:,.0f` times stiffer: the cable carries the
# carriage along, but the wheel decides how deep the tool runs. (Counting the sag, the elastic
# cable is slightly stiffer, {glue:text}`k_cable_sag_n_per_m:.1f` N/m; it changes nothing here.)

# %% tags=["hide-input"]
report.format_table(result.cable_checks_frame(), {"ours": number_format(3)})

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
# $$
# N = \begin{cases}
#   \max\bigl(0,\ k_g(\delta_0 - z) - c_g \dot z\bigr) & \text{while } z < \delta_0,\\
#   0 & \text{otherwise,}
# \end{cases}
# $$
#
# with $c_g$ = {glue:text}`c_g_ns_per_m:.0f` N s/m (damping ratio {glue:text}`zeta_carriage_ratio:.2f`). When the tool rises by more than
# $\delta_0$ the wheel leaves the ground; that is *lift-off*. The controller adds down-pressure
# $u_a \ge 0$ through an actuator that lags its command with a first-order response of
# bandwidth $f_\text{bw}$ = {glue:text}`bw_hz:.1f` Hz, slews at most {glue:text}`rate_kn_per_s:.0f` kN/s and saturates at
# {glue:text}`umax_kn:.0f` kN. Two controllers are compared:
#
# * a **PID** on $z$, $u = \mathrm{clip}(K_p z + K_i\!\int\! z + K_d \dot z,\,0,\,3\,\text{kN})$
#   with $K_p = 2\times10^5$ N/m, $K_i = 10^6$ N/(m s), $K_d = 10^3$ N s/m;
# * an **offset-free MPC**: every {glue:text}`mpc_dt_ms:.0f` ms it predicts {glue:text}`n_mpc_horizon` steps ahead with the linear in-contact
#   model and minimises $\sum q z_k^2 + r (u_k-u_{k-1})^2$ over commands bounded to [0, {glue:text}`umax_kn:.0f`] kN;
#   an estimator of the state and of a constant unknown force (a steady-state Kalman gain)
#   removes the offset a sustained disturbance would leave. The QP is solved by an
#   accelerated projected gradient (at most {glue:text}`n_mpc_iter` iterations, started from the previous plan),
#   which agrees with an exact bounded least-squares solution to a fraction of a micrometre.
#
# The **heavy tractor** is the same equation with {glue:text}`tr_mass_t:.0f` t on a $3.5\times10^6$ N/m hitch in
# parallel with the gauge wheel (damping ratio {glue:text}`zeta_tractor_ratio:.1f`), a {glue:text}`tr_load_kn:.1f` kN wheel load and no controller.
# Three lifts are applied from $t$ = {glue:text}`onset_s:.1f` s: a buried stone, a {glue:text}`stone_kn:.1f` kN half-sine lasting {glue:text}`stone_s:.2f` s;
# a hardpan, a sustained {glue:text}`hardpan_kn:.1f` kN step; a moisture change, {glue:text}`ramp_kn:.1f` kN rising over {glue:text}`ramp_s:.0f` s. Every case is
# integrated explicitly at {glue:text}`sim_dt_ms:.1f` ms.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Depth error (top) and gauge-wheel contact force (bottom) of the light carriage under PID and MPC and of the heavy tractor, for the buried stone (left) and the hardpan step (right). The grey band is the ±20 mm agronomic tolerance; the shaded interval marks the PID carriage's gauge wheel off the ground. Every trace stays deep inside the band; only the light carriage's wheel unloads, briefly, during the stone.", "name": "fig-depth-control-f23"}}
fig = figures_dc.time_histories(result)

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
columns = {
    "peak_error_mm": "peak |z| [mm]",
    "liftoff_s": "lift-off [s]",
    "min_contact_kn": "min N [kN]",
    "max_actuator_kn": "max u_a [kN]",
}
report.format_table(
    result.frame().rename(columns=columns),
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
# {glue:text}`n_env_cells` combinations of the two, all cells advancing together in one
# vectorised time loop.


# %% tags=["hide-input"] mystnb={"figure": {"caption": "PID carriage in the 1.5 kN stone strike over the steady down-pressure reserve N0 and the actuator bandwidth: (a) time the gauge wheel spends off the ground, with the white staircase above which the wheel stays on the ground at that and every faster bandwidth; (b) peak depth error. The white star is the reference carriage (1.6 kN, 2 Hz). Lift-off vanishes from about 1.6-1.75 kN once the actuator is 3-5 Hz or faster; the depth error stays well inside ±20 mm everywhere.", "name": "fig-depth-control-f24"}}
fig = figures_dc.envelope_map(result)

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
report.format_table(result.comparison_frame(), {})

# %% tags=["remove-cell"]
report.headline(result.headline())

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_depth.claim_checks(result))
