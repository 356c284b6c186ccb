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
# to the value our code computes, the tolerance it is held to and the outcome:
#
# - **reproduced**: our value is within the tolerance of the paper's (the test suite asserts it);
# - **diverges**: it is not, and the note says why (usually a decision recorded in the
#   specification, where the paper's own numbers conflict or cannot follow from its formulas);
#   the tests assert the divergence, so it cannot silently appear or disappear;
# - **not numeric**: an input, a literature band or a qualitative statement, with a note on how
#   the book handles it.

# %% tags=["hide-input", "remove-stderr"]
# (remove-stderr: the corpus loader logs its five known polygon repairs, see the layout chapter)
import pandas as pd

from ctlib import audit, report

frame = audit.audit_frame()
ledger = audit.ledger()
counts = frame["status"].value_counts()
report.glue_many(
    {
        "n_checked": len(frame),
        "n_ledger": len(ledger),
        "n_reproduced": int(counts.get("reproduced", 0)),
        "n_diverges": int(counts.get("diverges", 0)),
        "n_not_numeric": int(counts.get("not_numeric", 0)),
    }
)

# %% [markdown]
# Of the {glue:text}`n_ledger` claims in the ledger, the chapters built so far check
# {glue:text}`n_checked`: {glue:text}`n_reproduced` are reproduced, {glue:text}`n_diverges`
# diverge for a documented reason and {glue:text}`n_not_numeric` are not numeric.

# %% tags=["hide-input"]
summary = frame.pivot_table(
    index="chapter", columns="status", values="claim_id", aggfunc="count", fill_value=0
)
summary

# %% [markdown]
# ## Where our numbers differ from the paper
#
# Each of these is explained in the chapter that owns it; most follow from a decision of the
# specification where the paper's own numbers cannot all hold at once.

# %% tags=["hide-input"]
pd.set_option("display.max_colwidth", None)
pd.set_option("display.max_rows", None)


def _num(v: float | None) -> str:
    return "" if v is None or pd.isna(v) else f"{v:.4g}"


def claims_table(rows: pd.DataFrame, columns: list[str]) -> pd.DataFrame:
    out = rows.assign(
        paper=[_num(v) for v in rows["paper"]],
        ours=[_num(v) for v in rows["ours"]],
        deviation_pct=[_num(v) for v in rows["deviation_pct"]],
    )
    return out.set_index("claim_id")[columns].rename(columns={"deviation_pct": "deviation [%]"})


claims_table(frame[frame["status"] == "diverges"], ["chapter", "quantity", "paper", "ours", "note"])

# %% [markdown]
# ## Claims that are not numeric checks
#
# Inputs of the models, literature bands and qualitative statements: the note says how the
# book handles each.

# %% tags=["hide-input"]
claims_table(frame[frame["status"] == "not_numeric"], ["chapter", "quantity", "note"])

# %% [markdown]
# ## Reproduced claims, chapter by chapter
#
# Deviation is (ours − paper) / paper; the tolerance is the one the test suite asserts.

# %% tags=["hide-input"]
reproduced = frame[frame["status"] == "reproduced"]
claims_table(reproduced, ["chapter", "quantity", "paper", "ours", "deviation_pct", "tolerance"])
