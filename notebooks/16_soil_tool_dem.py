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
# {ref}`draft chapter <ch-soil>`. A regression leaves two questions open: does the force on a
# small co-designed tine follow what soil mechanics predicts, and is a shallow, narrow pass
# really gentler on the soil than a deep, wide one? This chapter puts both to two independent
# idealisations of a tine in tilled soil. The main one is a three-dimensional
# discrete-element model (DEM) {cite:p}`cundall1979discrete`, a bin of a few thousand
# spheres cut by a blade, at the scale
# the study specifies; the other is the classical analytic wedge of soil-cutting theory
# {cite:p}`reece1965fundamental`.
# Neither replaces a soil bin. What we look for is whether the *trends* agree, whether the two
# bracket the force, and how the tilth comparison of the paper comes out. A much smaller
# two-dimensional slice, the chapter's earlier DEM, is kept as a secondary comparison.

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): 2-D slice overrides (DemConfig fields) and its seed; the folder of
# the stored 3-D sweep (None: the bundled data/dem3d). Paper checks only at the defaults.
overrides = {}
seed = 20260413
artefact_dir = None
check_reference = True

# %% tags=["hide-input"]
import pandas as pd

from ctlib import audit, cache, plotting
from ctlib.audit import dem as audit_dem
from ctlib.book import report
from ctlib.figures import soil_tool
from ctlib.verification.s3_soil_tool import artefact, lab2d

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
check_reference = (
    check_reference and not overrides and seed == lab2d.DEFAULT_SEED and artefact_dir is None
)
art = artefact.load(artefact_dir)
# computed once per library version; the audit of the same build reads the same result
slice2d = cache.study(lab2d.run, lab2d.Config.with_dem(**overrides), seed=seed)
report.glue_many(artefact.chapter_summary(art, slice2d))
report.glue_many(artefact.validation_summary(art.config))
report.glue_many(artefact.engine_summary())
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
# **The 3-D DEM.** The soil is a bed of {glue:text}`n_particles:,` spheres with radii drawn
# uniformly between {glue:text}`r_min_mm:.1f` and {glue:text}`r_max_mm:.1f` mm and a grain
# density of {glue:text}`particle_density_kg_per_m3:,.0f` kg/m³, in a bin
# {glue:text}`bin_length_cm:.0f` cm long and {glue:text}`bin_width_cm:.0f` cm wide, levelled
# at {glue:text}`bed_depth_cm:.0f` cm. The spheres are rained under gravity
# ({glue:text}`gravity_m_per_s2:.6g` m/s²) from a jittered lattice without friction, which
# packs them densely, the bed is levelled by removing every sphere whose centre lies above the
# bed depth, and it rests with its working friction before any blade enters.
#
# Two spheres that overlap push apart with a Hertz normal force ($F_n \propto
# \delta^{3/2}$, modulus {glue:text}`young_mpa:.0f` MPa, Poisson ratio
# {glue:text}`poisson_ratio:.1f`, the modulus reduced as usual to allow a time step of
# {glue:text}`dt_us:.1f` µs, a fifth of the Rayleigh step of the smallest sphere) and resist
# sliding with a Mindlin tangential spring capped by Coulomb friction $\mu_p$ =
# {glue:text}`friction_ratio:.1f`. A constant rolling-resistance torque (coefficient
# {glue:text}`rolling_resistance_ratio:.1f`) stands in for the angularity of real grains, and
# the normal damping is calibrated so that a collision rebounds with the asked restitution
# {glue:text}`restitution_ratio:.1f`. There is no cohesion; walls and blade carry friction
# {glue:text}`wall_friction_ratio:.1f`.
#
# The tool is a rigid, blunt vertical blade, {glue:text}`tool_thickness_mm:.0f` mm thick and
# centred across the bin, reaching the working depth. Each of the {glue:text}`n_tools`
# blades (widths {glue:text}`widths_cm` cm at depths {glue:text}`depths_cm` cm) is pulled
# {glue:text}`travel_cm:.0f` cm at {glue:text}`speed_m_per_s:.1f` m/s
# ({glue:text}`n_steps:,` steps) through a fresh copy of the same packed bed; the middle blade
# is pulled {glue:text}`n_friction_runs` more times to sweep the particle friction over
# {glue:text}`frictions_text`. The
# draft is the mean horizontal force on the blade over the second half of the travel. A
# sphere counts as *disturbed* when it has moved more than one mean diameter; the volume of
# the disturbed spheres that started in the steady window, divided by the bed's solid
# fraction and by the window length, is the transverse section the blade disturbs.

# %% [markdown]
# ## How the stored run was made
#
# The {glue:text}`n_runs` passes are far too long for a book build, so they are computed once
# and stored with the book as a versioned artefact (`data/dem3d/`: one row per pass, the
# bed's statistics and a manifest). This chapter only reads it; the table gives the
# manifest's record of when and how the run was made.

# %% tags=["hide-input"]
art.provenance_table()

# %% [markdown]
# The run was made on {glue:text}`written_utc` with the command in the table (the one
# `make dem` runs), {glue:text}`engine_version` and bed seed {glue:text}`seed`. The whole sweep took
# {glue:text}`wall_time_min:.0f` min of wall-clock time on the shared two-core project
# machine: {glue:text}`pack_wall_time_min:.1f` min to pack the bed and
# {glue:text}`pass_wall_time_min_min:.1f`–{glue:text}`pass_wall_time_max_min:.1f` min per pass,
# on average {glue:text}`particle_steps_mega_per_s:.1f` million particle-steps per second. The
# stored configuration hash {glue:text}`config_hash_status` the hash of the library's current
# default configuration (`Config().digest()`), so a change of any constant in the library
# since the run shows up here.
#
# ## Choosing the engine
#
# Before building the bed we measured two engines on it: KratosDEMApplication, the DEM of
# the Kratos Multiphysics suite, which installs from the package registry and runs the same
# contact law, and a compact kernel of our own compiled with numba. The table gives what was
# measured on the project machine (the set-up is in `DEVELOPING.md` and
# `benchmarks/prototypes/`).

# %% tags=["hide-input"]
artefact.engine_comparison()

# %% [markdown]
# Both engines reproduce the analytic impact to a fraction of a percent, so fidelity does not
# decide. Speed does: in the rain of the specified bed our kernel made
# {glue:text}`kernel_over_kratos_wall_ratio:.0f` times more particle-steps per wall-clock
# second ({glue:text}`kernel_over_kratos_cpu_ratio:.0f` times per CPU second), and Kratos lost
# time to its threads when the two cores were shared. Kratos also needs a file-based driver per run and a moving rigid face with a force
# read-out that we would have had to build. We therefore took the kernel; it adds numba to the
# dependencies.
#
# ## Validation cases
#
# **A sphere hitting a wall.** A single sphere of radius {glue:text}`impact_radius_mm:.0f` mm
# hits a rigid floor head-on
# without gravity. For an elastic contact Hertz theory gives the contact time in closed form;
# with damping the contact law is integrated once, accurately, to give the contact time and
# the damping that yields the asked restitution. The table compares the engine with these
# answers at a fine time step and at the step of the study.

# %% tags=["hide-input"]
artefact.validation_table(art.config)

# %% [markdown]
# At the fine step the elastic contact time is reproduced to
# {glue:text}`impact_elastic_error_pct:.2f` % and the damped one to
# {glue:text}`impact_damped_error_pct:+.2f` %, with a rebound of
# {glue:text}`impact_damped_restitution_ratio:.3f` for the asked
# {glue:text}`restitution_ratio:.1f`. At the study's step a contact lasts only about
# {glue:text}`impact_steps_per_contact:.0f` steps; the contact time is then right to
# {glue:text}`impact_spec_max_error_pct:.1f` % at worst and the restitution to
# {glue:text}`impact_spec_max_restitution_error:.3f` (the tests require 0.02).
#
# **The packed bed.** The bed holds {glue:text}`n_particles:,` spheres, where filling the bin
# to the specified solid fraction of {glue:text}`solid_frac_target:.3f` needs
# {glue:text}`n_particles_target:,.0f`. Its bulk density is
# {glue:text}`bulk_density_kg_per_m3:,.0f` kg/m³ against the specified
# {glue:text}`bulk_density_target_kg_per_m3:,.0f` kg/m³
# ({glue:text}`bulk_density_dev_pct:+.1f` %, within the tolerance of the paper's claim) at a
# solid fraction of
# {glue:text}`solid_frac:.3f` over the whole bin and {glue:text}`core_solid_frac:.3f` in the
# core one mean diameter away from walls and surface, where the walls do not loosen the
# packing.

# %% [markdown]
# ## Draft at lab scale and at field depth

# %% tags=["hide-input"]
art.shown_table()

# %% [markdown]
# The DEM column gives the mean draft ± the standard deviation of the force signal: the blade
# force jumps as chains of grains lock and slip, and the mean over the steady half is the
# robust quantity.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Soil-tool DEM against the analytic wedge. (a) Lab scale: 3-D DEM draft of every pass (colour = blade width, marker = particle friction, bar = standard deviation of the force) between the cohesionless wedge (solid) and the field-cohesion wedge (dashed). (b) The 5-cm field tine to 45 cm: the two wedges, the widest 3-D blade at its lab depths, the 2-D slice scaled to the tine's width (grey squares) and the D497 co-designed reference; the star is the 2.3 kN at 40 cm the field cohesion is set to.", "name": "fig-dem-f26"}}
fig = soil_tool.draft_lab_and_field(art, slice2d)

# %% [markdown]
# Every 3-D pass lies above its cohesionless wedge, by a factor of
# {glue:text}`over_lower_min_ratio:.1f` to {glue:text}`over_lower_max_ratio:.1f`, and
# {glue:text}`n_below_field` of the {glue:text}`n_tools` tools lie below the field-cohesion
# wedge (ratio {glue:text}`over_field_min_ratio:.2f`–{glue:text}`over_field_max_ratio:.2f`):
# for those tools the cohesionless bed sits between the two wedges. The draft rises with
# depth and width, from {glue:text}`draft_sn_n:.2f` N for the {glue:text}`sn_width_cm:.1f` ×
# {glue:text}`sn_depth_cm:.0f` cm blade to {glue:text}`draft_dw_n:.1f` N for the
# {glue:text}`dw_width_cm:.1f` × {glue:text}`dw_depth_cm:.0f` cm one, and with particle
# friction: {glue:text}`draft_mu_lo_n:.2f`, {glue:text}`draft_mid_n:.2f` and
# {glue:text}`draft_mu_hi_n:.2f` N for μp = {glue:text}`friction_lo_ratio:.1f`,
# {glue:text}`friction_ratio:.1f` and {glue:text}`friction_hi_ratio:.1f` on the
# {glue:text}`mid_width_cm:.0f` × {glue:text}`mid_depth_cm:.0f` cm blade. Unlike in the
# plane-strain slice, width is a real result here: soil escapes round the sides of the blade.
# {glue:text}`n_gates_ok` of the {glue:text}`n_gates` trend gates of decision D-39 hold.
#
# At field depth, the cohesionless wedge gives the {glue:text}`field_width_cm:.0f`-cm tine
# only {glue:text}`wedge_40_lower_kn:.2f` kN at {glue:text}`depth_40_cm:.0f` cm; the field
# cohesion lifts that to {glue:text}`wedge_40_kn:.2f` kN, and that curve crosses the D497
# co-designed reference of {glue:text}`d497_kn:.1f` kN at {glue:text}`crossing_cm:.0f` cm.

# %% [markdown]
# ## Shallow-narrow against deep-wide

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Tilth of shallow-narrow and deep-wide passes (particle friction 0.5). (c) Transverse soil section disturbed against the tool's own section w d: 3-D DEM, wedge and 2-D slice (grey); the shallow-narrow 1.5 x 2 cm and deep-wide 4.5 x 6 cm blades of the 3-D DEM are ringed. (d) Draft per unit disturbed section: in every model the small tool pays less per square metre loosened, not more.", "name": "fig-dem-f27"}}
fig = soil_tool.tilth(art, slice2d)

# %% [markdown]
# The deep-wide blade disturbs {glue:text}`dem_area_ratio:.1f` times the section of the
# shallow-narrow one in the 3-D DEM ({glue:text}`wedge_area_ratio:.1f` times in the wedge),
# and the shallow-narrow blade needs {glue:text}`dem_draft_ratio:.3f` of the draft of the
# deep-wide one ({glue:text}`wedge_draft_ratio:.3f` in the wedge). The two blades are
# geometrically similar, {glue:text}`scale_ratio:.0f` times apart in every dimension, so in
# any model where the force comes from the weight of the soil moved the areas scale roughly
# as {glue:text}`scale_ratio:.0f`² = {glue:text}`scale_sq_ratio:.0f` and the drafts as
# {glue:text}`scale_ratio:.0f`³ = {glue:text}`scale_cube_ratio:.0f`. The DEM's area ratio
# falls short of the wedge's at the large blade: the shallow-narrow blade disturbs
# {glue:text}`area_sn_cm2:.1f` cm² (wedge {glue:text}`wedge_area_sn_cm2:.1f` cm²), the
# deep-wide one {glue:text}`area_dw_cm2:.1f` cm² (wedge {glue:text}`wedge_area_dw_cm2:.1f`
# cm²), which is {glue:text}`area_over_section_sn_ratio:.1f` and
# {glue:text}`area_over_section_dw_ratio:.1f` times their own sections. At
# {glue:text}`sn_depth_cm:.0f` cm the small blade works only a couple of grain diameters deep,
# and the heave at the surface and the grains it pushes aside weigh relatively more. Per
# square metre loosened the small tool is the *cheaper* one: the ratio of draft per disturbed
# section, narrow over wide, is {glue:text}`dem_per_area_ratio:.2f` in the 3-D DEM and
# {glue:text}`wedge_per_area_ratio:.2f` in the wedge.
#
# ## The 2-D slice beside the 3-D bed
#
# Before the 3-D bed existed the chapter ran a vertical slice along the direction of travel:
# {glue:text}`slice2d_n_particles` disks of radius
# {glue:text}`slice2d_r_min_mm:.1f`–{glue:text}`slice2d_r_max_mm:.1f` mm in a bin
# {glue:text}`slice2d_bin_length_cm:.0f` cm long, a linear contact spring, no rotation, and a
# pass of {glue:text}`slice2d_travel_cm:.0f` cm at {glue:text}`slice2d_speed_m_per_s:.1f` m/s.
# Its forces are per metre of blade width (plane strain), so width enters only as a factor,
# and the soil in front of the blade cannot escape sideways. It still runs in seconds, and it
# is rerun here with the same seed. It packs to {glue:text}`slice2d_bulk_density_kg_per_m3:,.0f`
# kg/m³ and holds {glue:text}`slice2d_n_gates_ok` of the {glue:text}`slice2d_n_gates` trend
# gates, like the 3-D bed; its tilth ratios are {glue:text}`slice2d_dem_area_ratio:.1f` for the
# disturbed section and {glue:text}`slice2d_dem_draft_ratio:.3f` for the draft (3-D:
# {glue:text}`dem_area_ratio:.1f` and {glue:text}`dem_draft_ratio:.3f`), and its draft per
# disturbed section, narrow over wide, is {glue:text}`slice2d_dem_per_area_ratio:.2f`. Going
# from a few hundred disks to thousands of spheres changes the absolute forces and the
# disturbed sections, but none of the conclusions below.
#
# ## What it means
#
# Both idealisations agree on the trends that matter for co-design: a smaller tool working
# shallower loosens much less soil and needs far less draft, and the draft rises with depth,
# width and particle friction. The cohesionless bed of spheres sits above the cohesionless
# wedge at every size, so the two bound the force from below and above, and with a field
# cohesion the wedge reaches the size of the D497 number at subsoiling depth. The absolute DEM
# draft is not a field prediction: the grains are far coarser than soil aggregates relative to
# a {glue:text}`sn_depth_cm:.0f`-cm blade, the bed has no cohesion, and the contact modulus is
# lowered for the time step.
#
# ## Comparison with the paper
#
# The table lists each claim of the paper about S3 with our 3-D value, the 2-D slice's and the
# wedge's, and the status the {ref}`audit <ch-audit>` gives it.

# %% tags=["hide-input"]
audit_dem.claims_frame()

# %% [markdown]
# * **Bed and wedge.** The paper's bed density is reproduced
#   ({glue:text}`bulk_density_kg_per_m3:,.0f` against {glue:text}`paper_bulk_density_kg_per_m3:.0f`
#   kg/m³), and so is the {glue:text}`paper_wedge_40_kn:.1f` kN at
#   {glue:text}`depth_40_cm:.0f` cm ({glue:text}`wedge_40_kn:.2f` kN), the latter by
#   construction: the paper does not give its cohesion, and {glue:text}`cohesion_kpa:.2f` kPa
#   is the value that yields it. Our bed has {glue:text}`n_particles:,` spheres against the
#   paper's about {glue:text}`paper_particles:,.0f`, because the specified bin and solid
#   fraction hold that many; the audit checks the count against the specified one.
# * **Trends.** The paper's trends (draft up with depth, width and friction; DEM above the
#   cohesionless wedge) are reproduced; they are what decision D-39 gates on.
# * **Tilth ratios (D-39).** The paper's "about {glue:text}`paper_area_ratio:.0f` times less
#   soil at about {glue:text}`paper_draft_ratio:.1f` of the draft" is not reproduced: for tools
#   {glue:text}`scale_ratio:.0f` times apart in every dimension the disturbed section grows about ninefold and the
#   draft about {glue:text}`scale_cube_ratio:.0f`-fold in any model whose force scales with soil
#   weight, which is what ours do ({glue:text}`dem_area_ratio:.1f`× at
#   {glue:text}`dem_draft_ratio:.3f` in the 3-D DEM). The paper's ratios would need tools that
#   are not geometrically similar, or cohesion dominating weight, and it states neither the
#   geometry nor the cohesion it used.
# * **Draft per unit loosened soil.** The paper finds the narrow tool dearer per unit of soil
#   loosened; all three of our models find it cheaper (ratio
#   {glue:text}`dem_per_area_ratio:.2f` in 3-D). Its practical conclusion survives either way:
#   the shallow-narrow pass pays because only a small loosened zone is needed, not because
#   loosening is cheap per square metre.
# * **The bracket and D497.** Like the paper we find the blunt DEM blade above the cohesionless
#   wedge. The paper's phrase that the {glue:text}`depth_40_cm:.0f`-cm wedge is "consistent
#   with" the D497 P50 of {glue:text}`d497_kn:.1f` kN compares a subsoiling depth with the
#   15-cm reference operation (D-39); the field-cohesion curve meets
#   {glue:text}`d497_kn:.1f` kN at {glue:text}`crossing_cm:.0f` cm, which says the two are of
#   the same order, not that they describe the same pass.

# %% tags=["remove-cell"]
report.headline(art.headline())

# %% tags=["remove-cell"]
# Reference-value checks (skipped when a study changes a setting): the D-39 gates, the
# statements of the prose above and the audit's statuses.
if check_reference:
    s = art.summary()
    assert all(art.gates().values()), f"D-39 trend gates failed: {art.gates()}"
    assert all(slice2d.gates().values()), f"2-D gates failed: {slice2d.gates()}"
    assert s["area_over_section_sn_ratio"] > s["area_over_section_dw_ratio"]
    assert s["area_dw_cm2"] < s["wedge_area_dw_cm2"]
    assert max(s["dem_per_area_ratio"], s["wedge_per_area_ratio"]) < 1
    assert slice2d.summary()["dem_per_area_ratio"] < 1
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_dem.claim_checks())
