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

# %% tags=["hide-input", "remove-stderr"]
# (remove-stderr: the corpus loader logs its five known polygon repairs, see the layout chapter)
import pandas as pd

from ctlib import audit
from ctlib.book import report

frame = audit.audit_frame()
ledger = audit.ledger()
counts = frame["status"].value_counts()
report.glue_many(
    {
        "n_checked": len(frame),
        "n_ledger": len(ledger),
        "n_reproduced": int(counts.get("reproduced", 0)),
        "n_independent": int(frame["independent"].sum()),
        "n_arithmetic": int(counts.get("reproduced", 0) - frame["independent"].sum()),
        "n_input": int(counts.get("input", 0)),
        "n_diverges": int(counts.get("diverges", 0)),
        "n_not_checkable": int(counts.get("not_checkable", 0)),
    }
)

# %% [markdown]
# Of the {glue:text}`n_ledger` claims in the ledger, the book checks {glue:text}`n_checked`:
# {glue:text}`n_reproduced` are reproduced ({glue:text}`n_independent` of them independent
# reproductions, {glue:text}`n_arithmetic` one-line arithmetic on inputs),
# {glue:text}`n_input` are inputs taken from the paper, {glue:text}`n_diverges` diverge for a
# documented reason and {glue:text}`n_not_checkable` carry nothing to check.

# %% tags=["hide-input"]
summary = pd.crosstab(frame["chapter"], frame["status"]).reindex(
    columns=list(audit.STATUSES), fill_value=0
)
summary["independent"] = frame.groupby("chapter")["independent"].sum().astype(int)
summary.loc["total"] = summary.sum(axis=0)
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


claims_table(
    frame[frame["status"] == "diverges"],
    ["chapter", "quantity", "paper", "ours", "basis", "parts", "note"],
)

# %% [markdown]
# ## Inputs taken from the paper
#
# Values the models take as given; where the paper prints a number, the tests assert that our
# data still equals it.

# %% tags=["hide-input"]
claims_table(frame[frame["status"] == "input"], ["chapter", "quantity", "paper", "ours", "note"])

# %% [markdown]
# ## Claims with nothing to check
#
# Each says in one line why it carries nothing to compare.

# %% tags=["hide-input"]
claims_table(frame[frame["status"] == "not_checkable"], ["chapter", "quantity", "note"])

# %% [markdown]
# ## Reproduced claims, chapter by chapter
#
# Deviation is (ours − paper) / paper; the tolerance is the one the test suite asserts; the
# parts are the further assertions of a compound claim, all of which hold.

# %% tags=["hide-input"]
reproduced = frame[frame["status"] == "reproduced"]
claims_table(
    reproduced,
    ["chapter", "quantity", "paper", "ours", "deviation_pct", "tolerance", "independent", "parts"],
)
