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
# (ch-appendix)=
# # Appendix: variants, acronyms and decisions
#
# ## Architectural variants considered
#
# The machine has several possible relatives. The baseline already includes the regenerative
# drive; two relatives are compared with it in the {ref}`variants chapter <ch-variants>`, two
# act only on setup time and are left out of that comparison because setup is a small share
# of the season ({glue:text}`setup_share_pct:.1f` % with the paper's accounting, see the
# {ref}`layout chapter <ch-layout>`), and two are left for later work. The catalogue below is
# read from the library, as every chapter reads it.

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input", "remove-stderr"]
import pandas as pd

from ctlib import narrative, params
from ctlib.audit import narrative as audit_narrative
from ctlib.book import report

pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
s = narrative.summary(p)
report.glue_many(s)

# %% tags=["hide-input"]
narrative.variant_table().set_index("variant")

# %% [markdown]
# ## Acronyms
#
# The {glue:text}`n_acronyms:d` acronyms used in this book. The paper's list also defines terms
# for a surrogate model and a genetic optimiser that the study never uses; they are left out
# (decision D-36).

# %% tags=["hide-input"]
narrative.acronym_table().set_index("acronym")

# %% [markdown]
# ## Decisions
#
# Where the paper is inconsistent or silent, the book follows a numbered decision (D-01,
# D-02, …) of the project's specification, `spec/decisions.md`; the chapters cite the
# decision where it applies, and every claim it touches is listed with its reason in the
# {ref}`audit <ch-audit>`. How to rebuild every number from a clean checkout is described on
# {ref}`reproducibility page <ch-reproducibility>`.

# %% tags=["hide-input"]
report.headline(narrative.headline("appendix", s))

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_narrative.claim_checks(s))
