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
# (ch-soil-tool-dem)=
# # Soil–tool DEM of the co-designed implements (S3)
#
# The screening model takes its draft forces from the ASABE D497 regressions
# {cite:p}`asabe-d497` of the
# {ref}`draft chapter <ch-soil>`. Two questions are left open by a regression: does the
# force of a small co-designed tine behave the way soil mechanics says it should, and is a
# shallow, narrow pass really gentler on the soil than a deep, wide one? This chapter
# answers both with two independent idealisations of a tine in tilled soil: a small
# discrete-element model (DEM) {cite:p}`cundall1979discrete` in which the soil is a bed of
# grains, and the classical analytic wedge of soil-cutting theory {cite:p}`reece1965fundamental`. Neither is a substitute for a soil bin; what we
# look for is whether their *trends* agree and whether they bracket the D497 number.

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): DemConfig overrides and the bed seed; paper checks only at defaults.
overrides = {}
seed = 20260413
check_reference = True

# %% tags=["hide-input"]
from ctlib import audit, plotting
from ctlib.audit import dem as audit_dem
from ctlib.book import report
from ctlib.figures import soil_tool
from ctlib.verification.s3_soil_tool import lab2d

plotting.apply_style()
check_reference = check_reference and not overrides and seed == lab2d.DEFAULT_SEED
result = lab2d.run(lab2d.Config.with_dem(**overrides), seed=seed)
report.glue_many(result.summary())
report.glue_many(
    {
        "paper_particles": int(audit.ledger_value("s3_particles")),
        "paper_bulk_density_kg_per_m3": audit.ledger_number("s3_bulk_density"),
        "paper_wedge_40_kn": audit.ledger_value("s3_wedge_40cm"),
        "paper_area_ratio": audit.ledger_value("s3_disturbance_ratio"),
        "paper_draft_ratio": audit.ledger_value("s3_draft_ratio"),
    }
)

# %% [markdown]
# ## Two idealisations of a tine
#
# **The wedge.** A tine of width $w$ and rake $\alpha$ working at depth $d$ shears off a
# wedge of soil along a plane at angle $\beta$ below the surface, plus a crescent on each
# side. Balancing the weight of the wedge, the cohesion $c$ on the failure surfaces and the
# friction on the plane and on the tool {cite:p}`mckyes1985soil` (with the side crescents of
# {cite:t}`godwin1977soil`) gives
# the tool force
#
# $$ P = w\left(\gamma d^2 N_\gamma + c\, d\, N_c\right), \qquad H = P \sin(\alpha + \delta), $$
#
# where the dimensionless factors $N_\gamma$, $N_c$ depend on $\alpha$, $\beta$, the soil
# friction angle $\phi$, the soil–metal angle $\delta$ and the crescent angle $\rho$ (both
# grow with $r/w$, the forward reach of the wedge over the tool width, so narrow tools pay
# relatively more for their sides). The soil fails on the cheapest plane, so $P$ is
# minimised over $\beta$. We use $\phi = 30°$, $\delta = 20°$, $\alpha = \rho = 45°$ and the
# bed's unit weight; with $c = 0$ the wedge is a **lower bound**, and a **field cohesion** of
# {glue:text}`cohesion_kpa:.2f` kPa is the value at which the {glue:text}`field_width_cm:.0f` cm
# field tine needs the paper's {glue:text}`paper_wedge_40_kn:.1f` kN at
# {glue:text}`depth_40_cm:.0f` cm (decision D-39). The transverse section the
# wedge disturbs is the tool's own $w d$ plus the two crescents.
#
# **The DEM.** The paper used a 3-D soft-sphere model with about
# {glue:text}`paper_particles:,.0f` grains. No lightweight Python DEM exists, so `ctlib.verification.s3_soil_tool.dem2d` is
# our own minimal one, and it is two-dimensional: a vertical slice along the direction of
# travel, one metre thick, holding {glue:text}`n_particles` disks of radius
# {glue:text}`r_min_mm:.1f`–{glue:text}`r_max_mm:.1f` mm in a bin
# {glue:text}`bin_length_cm:.0f` cm long and {glue:text}`bed_depth_cm:.0f` cm deep. The disks
# are dropped under gravity from a jittered grid without friction (which packs them
# densely), levelled, and then given their working friction. A disk packing is denser than a
# sphere packing, so the grain density ({glue:text}`grain_density_kg_per_m3:,.0f` kg/m³) is chosen to
# give the field bulk density; the packed bed reaches {glue:text}`bulk_density_kg_per_m3:,.0f` kg/m³
# at a solid fraction of {glue:text}`solid_frac:.3f`.
#
# Grains touch through a linear spring and dashpot (restitution
# {glue:text}`restitution_ratio:.1f`, stiffness {glue:text}`stiffness_kpa:,.0f` kN/m per metre,
# soft enough for a time step of {glue:text}`dt_us:.0f` µs) and a tangential spring capped
# by Coulomb friction $\mu_p$ = {glue:text}`friction_ratio:.1f`, with no cohesion. Rotation of the
# disks is not integrated, a crude but common stand-in for the rolling resistance of angular
# grains. Walls carry friction {glue:text}`wall_friction_ratio:.1f`, the blade a soil–metal angle of
# {glue:text}`tool_friction_deg:.0f`°. The tool is a blunt vertical blade reaching the working depth,
# pulled {glue:text}`travel_cm:.0f` cm at {glue:text}`speed_m_per_s:.1f` m/s
# ({glue:text}`n_steps:,` steps); its draft is the mean horizontal force over the second half
# of the travel. A grain counts as *disturbed* when it has moved more than one mean
# diameter; the disturbed bulk area in the steady window divided by the window length is the
# disturbed depth, and a tool of width $w$ disturbs $w$ times that section.
#
# Because the slice is two-dimensional, every force comes out per metre of tool width, and a
# tool of width $w$ draws $F' w$: the DEM is in *plane strain*. It has no side crescents and,
# more importantly, nowhere for the soil to escape sideways, so the soil the blade collects
# piles up in front of it for the whole pass. The five passes of the chapter (three depths,
# two more friction values) take a few seconds; `benchmarks/bench_dem.py` times them and
# repeats the sweep with the spec's slower 0.1 m/s pass over 15 cm in a 30-cm bin.

# %% [markdown]
# ## Draft at lab scale and at field depth

# %% tags=["hide-input"]
result.shown_table()

# %% [markdown]
# The DEM column gives the mean draft ± the standard deviation of the force signal: with a
# few hundred grains the blade force jumps as grains lock and slip, and the mean is the
# robust quantity.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Soil-tool DEM against the analytic wedge. (a) Lab scale: DEM draft of each tool (colour = width, marker = grain friction) above the cohesionless wedge (solid) and the field-cohesion wedge (dashed). (b) The 5-cm field tine to 45 cm: the wedge bounds, the DEM at its lab depths scaled to that width, and the D497 co-designed reference; the star is the 2.3 kN at 40 cm the field cohesion is set to.", "name": "fig-dem-f26"}}
fig = soil_tool.draft_lab_and_field(result)

# %% [markdown]
# At lab scale every DEM point lies above its cohesionless wedge, by a factor of
# {glue:text}`over_lower_min_ratio:.1f`–{glue:text}`over_lower_max_ratio:.1f`. Against the
# field-cohesion wedge the ratio spans {glue:text}`over_field_min_ratio:.2f`–{glue:text}`over_field_max_ratio:.2f`:
# {glue:text}`n_below_field` of the {glue:text}`n_tools` tools fall below it (width
# {glue:text}`below_field_widths`): narrow tools are where the wedge's side crescents add the
# most, and the plane-strain DEM has none. The draft rises with depth (from {glue:text}`draft_sn_n:.1f` N for the
# {glue:text}`sn_width_cm:.1f` × {glue:text}`sn_depth_cm:.0f` cm tool to
# {glue:text}`draft_dw_n:.1f` N for the {glue:text}`dw_width_cm:.1f` ×
# {glue:text}`dw_depth_cm:.0f` cm tool) and with grain
# friction ({glue:text}`draft_mu_lo_n:.1f`, {glue:text}`draft_mid_n:.1f` and
# {glue:text}`draft_mu_hi_n:.1f` N for μp = {glue:text}`friction_lo_ratio:.1f`, {glue:text}`friction_ratio:.1f`,
# {glue:text}`friction_hi_ratio:.1f` on the {glue:text}`mid_width_cm:.0f` × {glue:text}`mid_depth_cm:.0f` cm
# tool). Width enters the DEM only as the
# plane-strain factor, so its trend is by construction; in the wedge it is a real result
# because of the crescents. {glue:text}`n_gates_ok` of the {glue:text}`n_gates` trend gates
# of decision D-39 hold.
#
# Scaled to field depth, the cohesionless wedge gives the {glue:text}`field_width_cm:.0f`-cm
# tine only {glue:text}`wedge_40_lower_kn:.2f` kN at {glue:text}`depth_40_cm:.0f` cm; the field cohesion lifts that to
# {glue:text}`wedge_40_kn:.2f` kN, and that curve crosses the D497 co-designed reference of
# {glue:text}`d497_kn:.1f` kN at {glue:text}`crossing_cm:.0f` cm.

# %% [markdown]
# ## Shallow-narrow against deep-wide

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Tilth of shallow-narrow and deep-wide passes (grain friction 0.5). (c) Transverse soil section disturbed against the tool's own section w d, DEM and wedge; the shallow-narrow 1.5 x 2 cm and deep-wide 4.5 x 6 cm tools are ringed. (d) Draft per unit disturbed section: in both models the small tool pays less per square metre loosened, not more.", "name": "fig-dem-f27"}}
fig = soil_tool.tilth(result)

# %% [markdown]
# The deep-wide tool disturbs {glue:text}`dem_area_ratio:.1f` times the section of the
# shallow-narrow one in the DEM ({glue:text}`wedge_area_ratio:.1f` times in the wedge) and
# the shallow-narrow tool needs {glue:text}`dem_draft_ratio:.3f` of its draft
# ({glue:text}`wedge_draft_ratio:.3f` in the wedge). The two tools are geometrically
# similar, three times apart in every dimension, so the areas must scale roughly as
# {glue:text}`scale_ratio:.0f`² = {glue:text}`scale_sq_ratio:.0f` and the drafts as {glue:text}`scale_ratio:.0f`³
# = {glue:text}`scale_cube_ratio:.0f`. Where the DEM's area ratio departs from that, it is through
# the grains disturbed below the tip, which the wedge does not have: the shallow tool disturbs
# {glue:text}`h_sn_cm:.1f` cm for {glue:text}`sn_depth_cm:.0f` cm of working depth, the deep one
# {glue:text}`h_dw_cm:.1f` cm for {glue:text}`dw_depth_cm:.0f` cm. Per square metre of soil loosened the small tool is the *cheaper* one: the
# ratio of draft per disturbed section is {glue:text}`dem_per_area_ratio:.2f` (DEM) and
# {glue:text}`wedge_per_area_ratio:.2f` (wedge).
#
# ## What it means
#
# Both idealisations agree on the trends that matter for co-design: a smaller tool working
# shallower loosens much less soil and needs far less draft, and the draft rises with depth
# and with grain friction. The blunt plane-strain DEM blade sits above the cohesionless wedge
# at every size, so the two models bound the force from both sides, and with a field
# cohesion the wedge reaches the size of the D497 number at subsoiling depth. The
# absolute DEM draft is not a field prediction: the slice lets no soil escape sideways and
# the grains are far coarser than soil aggregates relative to a {glue:text}`sn_depth_cm:.0f`-cm
# tool.
#
# ## Comparison with the paper

# %% tags=["hide-input"]
QUANTITIES = {
    "DEM grains": "≈8000 (3-D)",
    "Bed bulk density [kg/m³]": "1625",
    "Field-cohesion wedge at 40 cm [kN]": "≈2.3",
    "Disturbed section, deep-wide / shallow-narrow": "≈13",
    "Draft, shallow-narrow / deep-wide": "≈0.5",
    "Draft per disturbed section, narrow / wide": "> 1",
}
result.ours_columns().assign(Quantity=list(QUANTITIES), Paper=list(QUANTITIES.values()))[
    ["Quantity", "Paper", "Ours (DEM)", "Ours (wedge)"]
].set_index("Quantity")

# %% [markdown]
# * **Bed and wedge.** The bulk density of the paper is reproduced
#   ({glue:text}`bulk_density_kg_per_m3:,.0f` against {glue:text}`paper_bulk_density_kg_per_m3:.0f` kg/m³) and so is
#   the {glue:text}`paper_wedge_40_kn:.1f` kN at {glue:text}`depth_40_cm:.0f` cm
#   ({glue:text}`wedge_40_kn:.2f` kN), the latter by construction: the paper does not give its
#   cohesion, and {glue:text}`cohesion_kpa:.2f` kPa is the value that yields it. Our DEM is a
#   2-D slice of {glue:text}`n_particles` grains, not the paper's 3-D bed of
#   {glue:text}`paper_particles:,.0f`.
# * **Trends.** The paper's trends (draft up with depth, width and friction; DEM above the
#   cohesionless wedge) are reproduced; they are what decision D-39 gates on.
# * **Tilth ratios (D-39).** The paper's "about {glue:text}`paper_area_ratio:.0f` times less
#   soil at about half the draft"
#   is not reproduced: for tools three times apart in every dimension the disturbed section
#   grows about ninefold and the draft about {glue:text}`scale_cube_ratio:.0f`-fold in any model in which force scales with
#   soil weight, which is what both of ours do ({glue:text}`dem_area_ratio:.1f`× at
#   {glue:text}`dem_draft_ratio:.3f` in the DEM). The paper's ratios would need tools that
#   are not geometrically similar, or cohesion dominating weight, and it gives neither the
#   geometry nor the cohesion it used.
# * **Draft per unit loosened soil.** The paper finds the narrow tool dearer per unit of soil
#   loosened; both our models find it cheaper (ratio {glue:text}`dem_per_area_ratio:.2f`).
#   Its practical conclusion survives either way: the shallow-narrow pass is worth it because
#   only a small loosened zone is needed, not because loosening is cheap per square metre.
# * **The bracket and D497.** Like the paper we find the blunt DEM blade above and the
#   cohesionless slender wedge below. The paper's phrase that the
#   {glue:text}`depth_40_cm:.0f`-cm wedge is "consistent with" the D497 P50 of
#   {glue:text}`d497_kn:.1f` kN compares a subsoiling depth with the 15-cm reference
#   operation (D-39); the field-cohesion curve meets {glue:text}`d497_kn:.1f` kN at {glue:text}`crossing_cm:.0f` cm,
#   which says the two are of the same order, not that they describe the same pass.
#
# Every claim of the chapter is listed in the {ref}`audit <ch-audit>`.

# %% tags=["remove-cell"]
report.headline(result.headline())

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study changes any setting).
if check_reference:
    assert all(result.gates().values()), f"D-39 trend gates failed: {result.gates()}"
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_dem.claim_checks())
