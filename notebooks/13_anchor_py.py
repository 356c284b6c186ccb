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
# (ch-anchor-py)=
# # Anchor lateral capacity from a nonlinear p–y model
#
# The physics chapter sized the Anchor with two per-auger capacities taken from the
# literature, a pessimistic {glue:text}`khand_n:.0f` N and a nominal {glue:text}`magnum_kn:.0f` kN, and left open which one a real field
# would deliver. This chapter asks the question directly: what horizontal load can one of the
# Anchor's helical augers carry before its head moves one inch, and what working value per
# auger follows for a {glue:text}`group_rows` × {glue:text}`group_cols` cluster? We answer it with a laterally loaded pile model of the
# kind geotechnical designers use — a steel shaft on nonlinear soil springs — and compare the
# result with the paper's verification study S7.

# %% tags=["parameters"]
# Study knobs (papermill): shaft overrides (fields of ctlib.verification.s7_pile.model.Pile, e.g. {"embedment_m": 2.5});
# the paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import numpy as np
import pandas as pd

from ctlib import audit, plotting
from ctlib.audit import pile as audit_pile
from ctlib.book import report
from ctlib.physics import anchor
from ctlib.physics.motor import REFERENCE_P50_DRAFT_N, REFERENCE_P90_DRAFT_N
from ctlib.verification.s7_pile import model as pile

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
shaft = pile.Pile(**overrides)
check_reference = check_reference and not overrides
SOIL_LABEL = {"loose": "loose sand", "medium_dense": "medium-dense sand"}

# Single-pile capacities at the 25.4 mm limit, free and fixed head, and the group.
single_n = {
    (s, f): pile.head_capacity_n(s, fixed_head=f, pile=shaft)
    for s in pile.SOILS
    for f in (False, True)
}
eta_g = pile.group_efficiency()
eta_nl = {
    (s, f): pile.nonlinear_group_efficiency(s, fixed_head=f, pile=shaft)
    for s in pile.SOILS
    for f in (False, True)
}
# Capacity kept by the trailing row (smallest multiplier), loose sand, free head.
trailing = min(pile.GROUP_ROW_MULTIPLIERS)
trailing_keep = (
    pile.head_capacity_n("loose", pile=shaft, p_multiplier=trailing) / single_n[("loose", False)]
)
working_n = {k: float(pile.working_capacity_n(v, eta_g)) for k, v in single_n.items()}
derived_loose_n = working_n[("loose", False)]
derived_md_n = working_n[("medium_dense", False)]
khand_n = anchor.auger_capacity_n(anchor.WORST_CASE)
magnum_n = anchor.auger_capacity_n(anchor.NOMINAL)

# Deflected shapes at capacity: bending moments in the (elastic) shaft.
shapes = {
    k: pile.solve_head_load(v, k[0], fixed_head=k[1], pile=shaft) for k, v in single_n.items()
}
free_moment_depth_m = float(
    shapes[("loose", False)].depth_m[np.argmax(np.abs(shapes[("loose", False)].moment_n_m))]
)
stress_mpa = {
    k: float(np.max(np.abs(sol.moment_n_m))) / shaft.section_modulus_m3 / 1e6
    for k, sol in shapes.items()
}

# The linear limit against the Hetényi closed form, and the mesh check.
het_free = pile.hetenyi_check(fixed_head=False, modulus_n_m2=5.4e6)
het_fixed = pile.hetenyi_check(fixed_head=True, modulus_n_m2=5.4e6)
h400 = pile.head_capacity_n("loose", pile=shaft, n_elements=400)

p90_counts = pile.auger_counts(REFERENCE_P90_DRAFT_N, derived_n=derived_loose_n)
p50_counts = pile.auger_counts(REFERENCE_P50_DRAFT_N, derived_n=derived_loose_n)
phi_deg = [pile.soil(s).friction_angle_deg for s in pile.SOILS]
c1, c2, c3 = pile.api_sand_coefficients(phi_deg)
fm_lead, fm_mid, fm_trail = pile.GROUP_ROW_MULTIPLIERS
paper_loose_free_kn = audit.ledger_number("s7_single_loose_free")
paper_md_fixed_kn = audit.ledger_number("s7_single_md_fixed")

report.glue_many(
    {
        "diameter_mm": 1e3 * shaft.diameter_m,
        "wall_mm": 1e3 * shaft.wall_m,
        "embedment_m": shaft.embedment_m,
        "ei_kn_m2": shaft.bending_stiffness_n_m2 / 1e3,
        "limit_mm": 1e3 * pile.DEFLECTION_LIMIT_M,
        "n_elements": pile.N_ELEMENTS,
        "h_mm": 1e3 * shaft.embedment_m / pile.N_ELEMENTS,
        "phi_loose": pile.soil("loose").friction_angle_deg,
        "phi_md": pile.soil("medium_dense").friction_angle_deg,
        "k_loose": pile.soil("loose").subgrade_modulus_n_m3 / 1e6,
        "k_md": pile.soil("medium_dense").subgrade_modulus_n_m3 / 1e6,
        "gamma_loose": pile.soil("loose").unit_weight_eff_n_m3 / 1e3,
        "gamma_md": pile.soil("medium_dense").unit_weight_eff_n_m3 / 1e3,
        "h_loose_free_kn": single_n[("loose", False)] / 1e3,
        "h_loose_fixed_kn": single_n[("loose", True)] / 1e3,
        "h_md_free_kn": single_n[("medium_dense", False)] / 1e3,
        "h_md_fixed_kn": single_n[("medium_dense", True)] / 1e3,
        "fixed_gain_loose": single_n[("loose", True)] / single_n[("loose", False)],
        "fixed_gain_md": single_n[("medium_dense", True)] / single_n[("medium_dense", False)],
        "eta_g": eta_g,
        "eta_nl_min": min(eta_nl.values()),
        "eta_nl_max": max(eta_nl.values()),
        "sf": pile.WORKING_SAFETY_FACTOR,
        "derived_loose_kn": derived_loose_n / 1e3,
        "derived_md_kn": derived_md_n / 1e3,
        "fixed_working_loose_kn": working_n[("loose", True)] / 1e3,
        "fixed_working_md_kn": working_n[("medium_dense", True)] / 1e3,
        "khand_kn": khand_n / 1e3,
        "khand_n": khand_n,
        "magnum_kn": magnum_n / 1e3,
        "derived_over_khand": derived_loose_n / khand_n,
        "het_free_err_pct": het_free["error_pct"],
        "het_fixed_err_pct": het_fixed["error_pct"],
        "het_beta": het_free["beta_per_m"],
        "het_length_m": het_free["length_m"],
        "mesh_change_pct": 100 * abs(single_n[("loose", False)] / h400 - 1),
        "p90_kn": REFERENCE_P90_DRAFT_N / 1e3,
        "p50_kn": REFERENCE_P50_DRAFT_N / 1e3,
        "augers_p90_derived": int(p90_counts["derived"]),
        "augers_p90_khand": int(p90_counts["khand"]),
        "augers_p90_magnum": int(p90_counts["magnum"]),
        "augers_p50_derived": int(p50_counts["derived"]),
        "margin": anchor.ANCHOR_AUGERS / int(p90_counts["derived"]),
        "installed": anchor.ANCHOR_AUGERS,
        "stress_free_loose_mpa": stress_mpa[("loose", False)],
        "stress_free_md_mpa": stress_mpa[("medium_dense", False)],
        "stress_fixed_loose_mpa": stress_mpa[("loose", True)],
        "stress_fixed_md_mpa": stress_mpa[("medium_dense", True)],
        "c3_loose": float(c3[0]),
        "c3_md": float(c3[1]),
        "trailing_fm": trailing,
        "free_moment_depth_m": free_moment_depth_m,
        "trailing_keep_pct": 100 * trailing_keep,
        "het_kh_mn": 5.4,
        "dev_loose_pct": 100 * (single_n[("loose", False)] / 1e3 / paper_loose_free_kn - 1),
        "dev_md_fixed_pct": 100 * (single_n[("medium_dense", True)] / 1e3 / paper_md_fixed_kn - 1),
        "paper_fixed_working_kn": paper_md_fixed_kn * eta_g / pile.WORKING_SAFETY_FACTOR,
        "paper_loose_free_kn": paper_loose_free_kn,
        "paper_md_fixed_kn": paper_md_fixed_kn,
        "paper_nominal_lo_kn": audit.ledger_number("s7_working_nominal", index=0),
        "paper_nominal_hi_kn": abs(audit.ledger_number("s7_working_nominal", index=-1)),
        "paper_hetenyi_pct": audit.ledger_number("s7_hetenyi"),
        "paper_augers_p90": audit.ledger_number("s7_augers_p90"),
        "group_rows": len(pile.GROUP_ROW_MULTIPLIERS),
        "group_cols": anchor.ANCHOR_AUGERS // len(pile.GROUP_ROW_MULTIPLIERS),
        "fm_lead": fm_lead,
        "fm_mid": fm_mid,
    }
)

# %% [markdown]
# ## The model
#
# One auger is treated as a slender steel tube, {glue:text}`diameter_mm:.1f` mm across with a
# {glue:text}`wall_mm:.2f` mm wall (bending stiffness $EI$ = {glue:text}`ei_kn_m2:.1f` kN m²),
# pushed {glue:text}`embedment_m:.1f` m into the ground and loaded horizontally at the surface
# by its share of the cable pull $H$. The soil is a row of independent springs along the
# shaft (a Winkler foundation), so the deflection $y(z)$ at depth $z$ obeys the beam equation
#
# $$EI\,\frac{d^4y}{dz^4} + p(y, z) = 0 ,$$
#
# where $p$ is the soil reaction per metre of shaft. The springs follow the static sand
# curves of API RP 2A (after Reese and co-workers, with Murchison and O'Neill's hyperbolic
# tangent form):
#
# $$p = A\,p_u \tanh\!\left(\frac{k\,z\,y}{A\,p_u}\right), \qquad
# A = \max\!\left(3 - 0.8\,\frac{z}{D},\ 0.9\right), \qquad
# p_u = \min\big[(C_1 z + C_2 D)\,\gamma' z,\; C_3 D\,\gamma' z\big].$$
#
# Near the surface a wedge of sand is pushed up and out ($C_1$, $C_2$); deeper down the sand
# flows round the shaft ($C_3$, which is {glue:text}`c3_loose:.0f` at {glue:text}`phi_loose:.0f`° and
# {glue:text}`c3_md:.0f` at {glue:text}`phi_md:.0f`°). The initial slope $kz$ grows linearly with depth, the
# asymptote $A p_u$ caps what the sand can give, and the tanh joins the two smoothly.
#
# At the head the bending moment is zero (*free head*, the auger may rotate) or the rotation
# is zero (*fixed head*, as if the Anchor frame clamped it), and the shear equals $H$; at the toe
# moment and shear vanish. The equation is discretised with central differences on
# {glue:text}`n_elements` elements ({glue:text}`h_mm:.0f` mm apart, two fictitious nodes at each
# end for the boundary conditions) and solved by Newton's method with the exact spring tangent
# $kz\,\mathrm{sech}^2(\cdot)$. Rather than searching for the load that produces a given head
# deflection, the solver prescribes the deflection and treats $H$ as one more unknown, which
# returns the serviceability capacity — the load at the IBC 2021 limit of
# {glue:text}`limit_mm:.1f` mm (one inch) — in one solve.
#
# A {glue:text}`group_rows` × {glue:text}`group_cols` cluster does not carry nine times one pile: the trailing rows stand in soil already
# loaded by the leading ones. The usual design allowance scales the springs of each row by a
# p-multiplier, here {glue:text}`fm_lead:.1f`, {glue:text}`fm_mid:.1f` and {glue:text}`trailing_fm:.1f` for the leading, middle and trailing rows at three
# diameters spacing. Their mean, {glue:text}`eta_g:.2f`, is the group efficiency, and the
# working capacity per auger is
#
# $$c = \frac{\eta_g\,H_{25.4}}{SF}, \qquad SF = 1.5 .$$
#
# The sand constants are ours (the paper does not give them): two sands below the water
# table, the wet-season case an Anchor left in the field all season must survive. The
# friction angles sit at the loose and medium-dense ends of the API sand range and the moduli
# $k$ are the API values below the water table for those angles; `data/pile_soils.csv`
# records the basis of each number.

# %% tags=["hide-input"]
soils = pile.soil_table()
report.format_table(
    pd.DataFrame(
        {
            "φ′ [°]": soils["friction_angle_deg"].to_numpy(),
            "γ′ [kN/m³]": soils["unit_weight_eff_kn_m3"].to_numpy(),
            "k [MN/m³]": soils["subgrade_modulus_mn_m3"].to_numpy(),
            "tag": soils["tag"].to_numpy(),
        },
        index=pd.Index([SOIL_LABEL[s] for s in soils.index], name="soil"),
    ),
    {"φ′ [°]": "{:.0f}", "γ′ [kN/m³]": "{:.1f}", "k [MN/m³]": "{:.1f}"},
)

# %% [markdown]
# ## Checking the solver against a closed form
#
# With linear springs of constant modulus $k_h$ the same equation has Hetényi's solution for a
# long beam: $y_0 = 2H\beta/k_h = H/(2\beta^3 EI)$ for a free head and $H\beta/k_h$ for a
# fixed one, with $\beta = (k_h/4EI)^{1/4}$. Running the finite-difference solver with linear
# springs ($k_h$ = {glue:text}`het_kh_mn:.1f` MN/m², $\beta$ = {glue:text}`het_beta:.2f` m⁻¹) on a pile
# {glue:text}`het_length_m:.1f` m long (12/$\beta$, long enough to count as infinite) reproduces
# the closed form to {glue:text}`het_free_err_pct:.4f` % (free head) and
# {glue:text}`het_fixed_err_pct:.4f` % (fixed head). On the real {glue:text}`embedment_m:.0f` m auger, refining the mesh
# fourfold changes the loose-sand capacity by {glue:text}`mesh_change_pct:.3f` %.

# %% tags=["hide-input"]
report.format_table(
    pd.DataFrame(
        {
            "finite differences [mm]": [1e3 * het_free["fd_m"], 1e3 * het_fixed["fd_m"]],
            "Hetényi [mm]": [1e3 * het_free["closed_form_m"], 1e3 * het_fixed["closed_form_m"]],
            "error [%]": [het_free["error_pct"], het_fixed["error_pct"]],
        },
        index=pd.Index(["free head", "fixed head"], name="1 kN on linear springs"),
    ),
    {"finite differences [mm]": "{:.5f}", "Hetényi [mm]": "{:.5f}", "error [%]": "{:.4f}"},
)

# %% [markdown]
# ## Results
#
# The figure collects the study. Panel (a) shows the springs: in the loose sand they are
# softer and saturate sooner. Panel (b) pushes the auger head sideways; where each curve
# crosses the one-inch line is its serviceability capacity. A free head in loose sand holds
# **{glue:text}`h_loose_free_kn:.2f` kN**, in medium-dense sand
# {glue:text}`h_md_free_kn:.2f` kN; clamping the head raises these to
# {glue:text}`h_loose_fixed_kn:.1f` and **{glue:text}`h_md_fixed_kn:.1f` kN**
# ({glue:text}`fixed_gain_loose:.1f` and {glue:text}`fixed_gain_md:.1f` times). Panel (c)
# turns the free-head capacities into the working value per auger, and panel (d) counts
# augers.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The auger as a pile on nonlinear sand springs. (a) API sand p–y curves at three depths in loose (orange) and medium-dense (blue) sand. (b) Head load against head deflection for both sands, free head (solid) and fixed head (dashed); dots mark the capacity at the 25.4 mm limit. (c) The derived working capacity per auger (free head, group efficiency 0.5, safety factor 1.5) against the two literature references of the physics chapter; it lies between them, close to the 2 kN nominal. (d) Augers needed against the load the Anchor must hold, for the three per-auger capacities; the star is the co-designed P90 draft, the grey line the nine installed augers.", "name": "fig-anchor-py-f28"}}
fig, axes = plotting.figure("grid", 2, 2)
ax_a, ax_b, ax_c, ax_d = axes.ravel()

# (a) p-y curves
y_mm = np.linspace(0, 20, 201)
for s in pile.SOILS:
    for z, ls in zip((0.25, 0.5, 1.0), (":", "--", "-"), strict=True):
        p = pile.py_curve_n_per_m(y_mm[:, None] / 1e3, z, s, shaft.diameter_m)[:, 0]
        ax_a.plot(
            y_mm, p / 1e3, color=pile.SOIL_COLORS[s], ls=ls, label=f"{SOIL_LABEL[s]}, z = {z:g} m"
        )
plotting.label(ax_a, "Deflection $y$ [mm]", "Soil reaction $p$ [kN/m]", "(a) p–y curves")
ax_a.legend(fontsize=7.5, ncol=2)

# (b) pushover
y0_mm = np.linspace(0.5, 50, 60)
for s in pile.SOILS:
    for f, ls in ((False, "-"), (True, "--")):
        h = pile.pushover(y0_mm / 1e3, s, fixed_head=f, pile=shaft)
        head = "fixed" if f else "free"
        ax_b.plot(
            y0_mm, h / 1e3, color=pile.SOIL_COLORS[s], ls=ls, label=f"{SOIL_LABEL[s]}, {head}"
        )
        ax_b.plot(
            1e3 * pile.DEFLECTION_LIMIT_M, single_n[(s, f)] / 1e3, "o", color=pile.SOIL_COLORS[s]
        )
        plotting.annotate_value(
            ax_b,
            1e3 * pile.DEFLECTION_LIMIT_M,
            single_n[(s, f)] / 1e3,
            f"{single_n[(s, f)] / 1e3:.1f}",
        )
ax_b.axvline(1e3 * pile.DEFLECTION_LIMIT_M, color=plotting.COLORS["limit"], ls="--", lw=1)
ax_b.text(26.5, 1.0, "IBC 2021\n25.4 mm", fontsize=8, color=plotting.COLORS["limit"])
plotting.label(ax_b, "Head deflection $y_0$ [mm]", "Head load $H$ [kN]", "(b) Head pushover")
ax_b.legend(fontsize=7.5)

# (c) per-auger working capacity vs references
names = ["derived,\nloose", "derived,\nmedium-dense"]
values = [derived_loose_n / 1e3, derived_md_n / 1e3]
bars = ax_c.bar(
    names, values, color=[pile.SOIL_COLORS["loose"], pile.SOIL_COLORS["medium_dense"]], width=0.5
)
for b, v in zip(bars, values, strict=True):
    ax_c.text(b.get_x() + b.get_width() / 2, v + 0.05, f"{v:.2f} kN", ha="center", fontsize=9)
ax_c.axhline(magnum_n / 1e3, color=plotting.COLORS["magnum"], lw=1.4, label="Magnum nominal 2.0 kN")
ax_c.axhline(
    khand_n / 1e3, color=plotting.COLORS["khand"], ls="--", lw=1.4, label="Khand worst case 0.4 kN"
)
ax_c.set_ylim(0, 2.8)
plotting.label(ax_c, "", "Working capacity per auger [kN]", "(c) Derived nominal vs references")
ax_c.legend(fontsize=7.5, loc="upper left")

# (d) augers vs anchor load
load_n = np.linspace(0, 8000, 801)
counts = pile.auger_counts(load_n, derived_n=derived_loose_n)
styles = {
    "khand": (plotting.COLORS["khand"], "--", f"Khand {khand_n / 1e3:.1f} kN"),
    "magnum": (plotting.COLORS["magnum"], "-", f"Magnum {magnum_n / 1e3:.1f} kN"),
    "derived": (pile.SOIL_COLORS["loose"], "-", f"derived {derived_loose_n / 1e3:.2f} kN"),
}
for key, (color, ls, lab) in styles.items():
    ax_d.step(load_n / 1e3, counts[key], where="post", color=color, ls=ls, label=lab)
ax_d.axhline(anchor.ANCHOR_AUGERS, color=plotting.COLORS["limit"], lw=1, label="9 installed")
plotting.mark_reference(ax_d, REFERENCE_P90_DRAFT_N / 1e3, float(p90_counts["derived"]), "P90")
ax_d.set_ylim(0, 25)
plotting.label(ax_d, "Anchor load $T$ [kN]", "Augers required [-]", "(d) Auger count, SF 1.15")
_ = ax_d.legend(fontsize=7.5, loc="upper left")

# %% [markdown]
# The table gives all four single-pile capacities with the two group efficiencies. The mean
# p-multiplier {glue:text}`eta_g:.2f` is what the working value uses. Solving each row of the
# cluster with its multiplier instead gives {glue:text}`eta_nl_min:.2f`–{glue:text}`eta_nl_max:.2f`:
# a trailing-row auger with springs scaled by {glue:text}`trailing_fm:.1f` still keeps
# {glue:text}`trailing_keep_pct:.0f` % of the single-pile capacity, because a weakened pile
# deflects further and mobilises deeper soil. We keep the simple mean; it is the more
# cautious of the two.

# %% tags=["hide-input"]
rows = pd.DataFrame(
    {
        "H at 25.4 mm [kN]": [single_n[k] / 1e3 for k in single_n],
        "η_g (rows)": [eta_g] * 4,
        "η_g (nonlinear)": [eta_nl[k] for k in single_n],
        "working per auger [kN]": [working_n[k] / 1e3 for k in single_n],
        "peak bending stress [MPa]": [stress_mpa[k] for k in single_n],
    },
    index=pd.MultiIndex.from_tuples(
        [(SOIL_LABEL[s], "fixed" if f else "free") for s, f in single_n], names=["soil", "head"]
    ),
)
report.format_table(
    rows,
    {
        "H at 25.4 mm [kN]": "{:.2f}",
        "η_g (rows)": "{:.2f}",
        "η_g (nonlinear)": "{:.2f}",
        "working per auger [kN]": "{:.2f}",
        "peak bending stress [MPa]": "{:.0f}",
    },
)

# %% [markdown]
# ## What it means
#
# The working value we carry forward uses the **free head**: the Anchor frame ties the auger
# tops together but cannot be counted on to stop them rotating, so the fixed-head numbers are
# an upper figure, not a design basis (spec decision D-20). That gives
# **{glue:text}`derived_loose_kn:.2f` kN per auger in loose sand and
# {glue:text}`derived_md_kn:.2f` kN in medium-dense sand**. The fixed-head figures,
# {glue:text}`fixed_working_loose_kn:.1f` and {glue:text}`fixed_working_md_kn:.1f` kN, would
# also ask a lot of the shaft: the elastic model does not check its strength, and at the
# fixed-head capacity the clamped head carries a bending stress of
# {glue:text}`stress_fixed_loose_mpa:.0f`–{glue:text}`stress_fixed_md_mpa:.0f` MPa, against
# {glue:text}`stress_free_loose_mpa:.0f`–{glue:text}`stress_free_md_mpa:.0f` MPa for the free
# head, whose largest moment lies {glue:text}`free_moment_depth_m:.1f` m down (loose sand).
#
# The derived range sits close to the {glue:text}`magnum_kn:.0f` kN the physics chapter took as nominal and
# {glue:text}`derived_over_khand:.1f` times above the {glue:text}`khand_n:.0f` N worst case, which now reads as what
# it is: a pessimistic floor from small-scale tests, not an equal alternative. At the
# co-designed P90 draft of {glue:text}`p90_kn:.1f` kN the loose-sand value asks for
# {glue:text}`augers_p90_derived` augers (the Khand floor asks for {glue:text}`augers_p90_khand`,
# the Magnum value for {glue:text}`augers_p90_magnum`). The installed
# {glue:text}`installed` augers are therefore a {glue:text}`margin:.0f`-fold margin rather than a
# minimum, which buys redundancy against one auger set in a soft pocket or loosening over a
# season. The extra augers cost steel and a little setup time but no throughput, since they
# are driven once per strip while the carriage is idle.
#
# The model's limits point both ways. Sand below the water table is the weak case; a dry or
# cohesive soil would carry more, and the helix plates, which are not modelled, add some
# resistance. Against that, the cable loads the augers back and forth all season and driving
# them disturbs the sand around the shaft, neither of which the static curves include; and
# the soil constants are chosen, not measured. The working value is a design estimate, to be
# replaced by a field load test of one auger.
#
# ## Comparison with the paper
#
# The paper (sec:v-s7) reports {glue:text}`paper_loose_free_kn:.1f` kN for the loose free-head pile and
# {glue:text}`paper_md_fixed_kn:.1f` kN for the
# medium-dense fixed-head pile; ours are {glue:text}`h_loose_free_kn:.2f` and
# {glue:text}`h_md_fixed_kn:.2f` kN ({glue:text}`dev_loose_pct:+.1f` % and
# {glue:text}`dev_md_fixed_pct:+.1f` %). The paper does not give its soil constants;
# ours were chosen within the API ranges so that these two cases land near its values, so
# the agreement confirms a consistent method rather than an independent prediction. Its
# working nominal of {glue:text}`paper_nominal_lo_kn:.1f`–{glue:text}`paper_nominal_hi_kn:.1f` kN we reproduce as {glue:text}`derived_loose_kn:.2f`–{glue:text}`derived_md_kn:.2f` kN,
# but only by taking the *free-head* capacity in both sands: applying the same {glue:text}`eta_g:.1f`/{glue:text}`sf:.1f` to the
# paper's own {glue:text}`paper_md_fixed_kn:.1f` kN would give {glue:text}`paper_fixed_working_kn:.1f` kN,
# not {glue:text}`paper_nominal_hi_kn:.1f` kN, so the upper end of its band cannot come
# from the fixed-head case it quotes (spec decision D-20). The Hetényi check (paper: within
# {glue:text}`paper_hetenyi_pct:.2f` %) gives {glue:text}`het_free_err_pct:.4f` %, and the auger count at the P90 draft is the
# paper's ≈{glue:text}`paper_augers_p90:.0f`. Every claim is listed in the {ref}`audit <ch-audit>`.

# %% tags=["hide-input"]
compare = pd.DataFrame(
    {
        "paper": ["4.8", "16.8", "0.50", "1.6–2.3", "≤ 0.03", "≈ 3", "≈ 3×"],
        "ours": [
            f"{single_n[('loose', False)] / 1e3:.2f}",
            f"{single_n[('medium_dense', True)] / 1e3:.2f}",
            f"{eta_g:.2f}",
            f"{derived_loose_n / 1e3:.2f}–{derived_md_n / 1e3:.2f}",
            f"{het_free['error_pct']:.4f}",
            f"{int(p90_counts['derived'])}",
            f"{anchor.ANCHOR_AUGERS / int(p90_counts['derived']):.0f}×",
        ],
    },
    index=pd.Index(
        [
            "single pile, loose, free head [kN]",
            "single pile, medium-dense, fixed head [kN]",
            "group efficiency [-]",
            "working nominal per auger [kN]",
            "linear limit vs Hetényi [%]",
            "augers at P90 3.0 kN",
            "margin of 9 installed augers",
        ],
        name="quantity",
    ),
)
compare

# %% tags=["hide-input"]
report.headline(
    {
        "h_loose_free_kn": single_n[("loose", False)] / 1e3,
        "h_loose_fixed_kn": single_n[("loose", True)] / 1e3,
        "h_md_free_kn": single_n[("medium_dense", False)] / 1e3,
        "h_md_fixed_kn": single_n[("medium_dense", True)] / 1e3,
        "group_efficiency": eta_g,
        "nonlinear_efficiency_min": min(eta_nl.values()),
        "derived_loose_kn": derived_loose_n / 1e3,
        "derived_medium_dense_kn": derived_md_n / 1e3,
        "hetenyi_error_pct": het_free["error_pct"],
        "augers_p90_derived": int(p90_counts["derived"]),
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides the shaft).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_pile.claim_checks())
