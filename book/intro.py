# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ctlib)
#     language: python
#     name: python3
# ---

# %% [markdown]
# (ch-intro)=
# # CableTract, an executable feasibility study
#
# CableTract is a proposal for a field robot that leaves its heavy parts at the edge of the
# field. A stationary *Main Unit* on one headland and a helical-pile *Anchor* on the other hold
# a cable across a strip; a carriage of about {glue:text}`intro_carriage_kg:.0f` kg, carrying the implement, is pulled along
# the cable, and after each strip both modules step sideways to the next one. Because the
# tonnes of battery, motor and frame never roll over the crop land, soil compaction falls and
# the energy of a pass goes into the soil rather than into moving a tractor.
#
# This report re-derives the published feasibility study of that machine from first
# principles, as code. **Every number, table and figure in it is computed while the book is
# built**, by the small Python library `ctlib` that ships with it: nothing is typed in by
# hand. Where the paper states a number, the {ref}`audit <ch-audit>` sets our value beside
# the paper's, claim by claim, with the tolerance it is checked at, and says why the few that
# differ do.

# %% tags=["hide-input", "remove-stderr"]
import pandas as pd

from ctlib import audit, params
from ctlib.book import report

pd.set_option("display.max_colwidth", None)
frame = audit.audit_frame().set_index("claim_id")
counts = frame["status"].value_counts()
report.glue_many(
    {
        "intro_n_checked": len(frame),
        "intro_n_reproduced": int(counts.get("reproduced", 0)),
        "intro_n_diverges": int(counts.get("diverges", 0)),
        "intro_n_independent": int(frame["independent"].sum()),
        "intro_n_input": int(counts.get("input", 0)),
        "intro_n_not_checkable": int(counts.get("not_checkable", 0)),
        "intro_carriage_kg": params.reference().carriage_mass_kg,
    }
)

# %% [markdown]
# ## Key results at a glance
#
# The headline numbers below come from the chapters' models, evaluated at the co-designed
# reference design; the paper's value sits beside each. Of the {glue:text}`intro_n_checked`
# claims the book checks, {glue:text}`intro_n_reproduced` are reproduced within their stated
# tolerance ({glue:text}`intro_n_independent` of them independent reproductions, the rest
# arithmetic on inputs), {glue:text}`intro_n_input` are inputs taken from the paper and not
# counted, {glue:text}`intro_n_diverges` differ for a reason the audit documents and
# {glue:text}`intro_n_not_checkable` carry nothing to check.

# %% tags=["hide-input"]
KEY_RESULTS = {
    "var_base_throughput": ("Off-grid throughput", "decares/day", "{:.1f}"),
    "var_base_energy": ("Battery energy per decare", "Wh", "{:.0f}"),
    "lib_median_ratio": ("Draft of co-designed vs conventional tools (median)", "-", "{:.2f}"),
    "p3_beauce_p50": ("Hourly model, median day, cloudiest site (Beauce)", "decares/day", "{:.1f}"),
    "p3_konya_p50": ("Hourly model, median day, sunniest site (Konya)", "decares/day", "{:.1f}"),
    "lay_eta_corpus_median": ("Field-shape efficiency, median of 50 fields", "-", "{:.2f}"),
    "cmp_field001_reduction": ("Compacted area avoided on a rectangle field", "%", "{:.1f}"),
    "cmp_index_ratio": ("Contact-energy index, tractor / carriage", "x", "{:.0f}"),
    "cf_npv": ("NPV replacing a used diesel tractor, 25 ha/yr, 8 %, 15 yr", "EUR", "{:,.0f}"),
    "cf_payback": ("Discounted payback of the 870 EUR capex difference", "yr", "{:.2f}"),
    "lca_ct_total": ("Life-cycle CO2, CableTract", "kg/(ha yr)", "{:.1f}"),
    "lca_diesel_total": ("Life-cycle CO2, diesel tractor", "kg/(ha yr)", "{:.1f}"),
    "lca_ev_total": ("Life-cycle CO2, electric tractor", "kg/(ha yr)", "{:.1f}"),
    "env_npv_positive_rep": ("Envelope cells with positive NPV (replacement frame)", "%", "{:.0f}"),
    "uq_mc_p50_at_ref": (
        "Monte Carlo median throughput at the reference draft",
        "decares/day",
        "{:.1f}",
    ),
}
present = [k for k in KEY_RESULTS if k in frame.index]
rows = pd.DataFrame(
    {
        "result": [KEY_RESULTS[k][0] for k in present],
        "unit": [KEY_RESULTS[k][1] for k in present],
        "ours": [KEY_RESULTS[k][2].format(frame.loc[k, "ours"]) for k in present],
        "paper": [frame.loc[k, "paper_text"] for k in present],
        "status": [frame.loc[k, "status"] for k in present],
    }
)
rows.set_index("result")

# %% [markdown]
# ## How to read it
#
# - Each *model chapter* asks one question of the design, explains the model in a few
#   paragraphs and its equations, shows the results, and ends with how they compare with the
#   paper. The code of each figure is folded away above it; open it to see exactly which
#   `ctlib` call produced it.
# - The {ref}`reference design <ch-reference>` chapter comes first: every later chapter
#   starts from its parameter set and its screening model.
# - The {ref}`site atlas <ch-atlas>` repeats the energy analysis site by site; add your own
#   site with a row of data or a typical-year weather file.
# - The {ref}`audit <ch-audit>` lists every quantitative claim of the paper that the book
#   checks, our value, and its status.
# - {ref}`Reproducibility <ch-reproducibility>` says how to rebuild the report, rerun it with
#   your own parameters or fields, and where each input comes from; the
#   {ref}`library reference <ch-api>` documents every function.
#
# ## Rebuilding it
#
# From a clone of the repository, `make book` creates the Python environment, executes every
# chapter and writes this report to `_build/html/index.html` (and a PDF when LaTeX is
# installed); `make test` runs the checks that guard it. Nothing is downloaded at build time
# apart from the Python packages of the environment.
