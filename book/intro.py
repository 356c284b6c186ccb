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
# This report re-derives the published feasibility study of that machine
# {cite:p}`yilmaz2026cabletract` from first principles, as code. **Every number, table and figure in it is computed while the book is
# built**, by the small Python library `ctlib` that ships with it: nothing is typed in by
# hand. Where the paper states a number, the {ref}`audit <ch-audit>` sets our value beside
# the paper's, claim by claim, with the tolerance it is checked at, and says why the few that
# differ do.

# %% tags=["hide-input", "remove-stderr"]
import pandas as pd

from ctlib import audit, params
from ctlib.book import cache, report

pd.set_option("display.max_colwidth", None)
frame = cache.audit_frame()  # computed once per build, shared with the other page
report.glue_many({f"intro_{k}": v for k, v in audit.status_counts(frame).items()})
report.glue_many({"intro_carriage_kg": params.reference().carriage_mass_kg})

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
audit.key_results_table(frame)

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
