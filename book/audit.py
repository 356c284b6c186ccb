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
# (ch-audit)=
# # Audit: the paper's claims, one by one
#
# The paper states its results by hand, and a few of them disagree with each other. This page
# lists every quantitative claim the book checks, from the ledger `data/paper_claims.csv`, next
# to the value our code computes, the tolerance it is held to and the outcome. Each outcome
# means one thing:
#
# - **reproduced**: a result our model computes lies within the ledger's tolerance of the
#   paper's value, and so does every part of a compound claim (both ends of a range, "no X
#   exceeds", a named set, an ordering). Some of these are one line of arithmetic on inputs;
#   they are true but not counted as *independent* reproductions;
# - **input**: a value we take from the paper (a parameter, a price, a sampling range). It is
#   shown beside the paper's and the tests assert our data still equals it, but it confirms
#   nothing;
# - **diverges**: computed and outside the tolerance (or a part fails); the basis says whether
#   the paper contradicts itself, the specification decided otherwise, or our model is simpler;
# - **not checkable**: the claim carries nothing to compare (a recommendation, a statement about
#   the original software); the note says why.
#
# How to read the numbers: the columns *paper* and *ours* are in the unit named in brackets at
# the end of the quantity (a dash means dimensionless). Values of 1,000 or more are printed as
# whole numbers with a comma between thousands, smaller ones with four significant digits, and
# none in exponent notation. A deviation smaller than a billionth of the values compared is
# binary rounding, not a difference, and is printed as 0 (the threshold is
# `ctlib.formatting.NOISE_REL`); a tolerance that only allows such rounding reads
# "rounding only".

# %% tags=["hide-input", "remove-stderr"]
# (remove-stderr: the corpus loader logs its five known polygon repairs, see the layout chapter)
import pandas as pd

from ctlib import audit
from ctlib.book import cache, report

pd.set_option("display.max_colwidth", None)
pd.set_option("display.max_rows", None)
frame = cache.audit_frame()  # computed once per build, shared with the other page
report.glue_many(audit.status_counts(frame))

# %% [markdown]
# Of the {glue:text}`n_ledger` claims in the ledger, the book checks {glue:text}`n_checked`:
# {glue:text}`n_reproduced` are reproduced ({glue:text}`n_independent` of them independent
# reproductions, {glue:text}`n_arithmetic` one-line arithmetic on inputs),
# {glue:text}`n_input` are inputs taken from the paper, {glue:text}`n_diverges` diverge for a
# documented reason and {glue:text}`n_not_checkable` carry nothing to check.

# %% tags=["hide-input"]
audit.chapter_table(frame)

# %% [markdown]
# ## Where our numbers differ from the paper
#
# Each of these is explained in the chapter that owns it; most follow from a decision of the
# specification where the paper's own numbers cannot all hold at once.

# %% tags=["hide-input"]
audit.claims_table(
    frame, "diverges", ["chapter", "quantity", "paper", "ours", "basis", "parts", "note"]
)

# %% [markdown]
# ## Inputs taken from the paper
#
# Values the models take as given; where the paper prints a number, the tests assert that our
# data still equals it.

# %% tags=["hide-input"]
audit.claims_table(frame, "input", ["chapter", "quantity", "paper", "ours", "note"])

# %% [markdown]
# ## Claims with nothing to check
#
# Each says in one line why it carries nothing to compare.

# %% tags=["hide-input"]
audit.claims_table(frame, "not_checkable", ["chapter", "quantity", "note"])

# %% [markdown]
# ## Reproduced claims, chapter by chapter
#
# Deviation is (ours − paper) / paper; the tolerance is the one the test suite asserts; the
# parts are the further assertions of a compound claim, all of which hold.

# %% tags=["hide-input"]
audit.claims_table(
    frame,
    "reproduced",
    ["chapter", "quantity", "paper", "ours", "deviation_pct", "tolerance", "independent", "parts"],
)
