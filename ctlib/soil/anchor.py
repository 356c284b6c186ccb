"""Which co-designed implements a 9-auger Anchor can hold (paper sec:anchor, fig:f4; D-09, D-10).

Auger counts come from :func:`ctlib.physics.anchor.augers_required`, n = max(1, ceil(1.15 T / c)),
with the implement's draft as the anchor load T, on the two capacity references of the paper:
400 N per auger in loose sand (Khand et al. 2024, worst case) and 2000 N in medium-dense sand
(Magnum Piering 2024, nominal).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from ctlib.errors import ParameterError
from ctlib.physics import anchor as _anchor
from ctlib.physics.anchor import AUGER_SAFETY_FACTOR, augers_required
from ctlib.validation import as_scalar, check_positive

__all__ = [
    "ANCHOR_AUGERS",
    "CAPACITIES_N",
    "ZONES",
    "anchor_feasibility",
    "envelope_n",
]

#: Augers of the Anchor module (3 x 3), as in the physics chapter. [-]
ANCHOR_AUGERS = _anchor.ANCHOR_AUGERS
#: Per-auger lateral capacity references, read from ``data/anchor_capacity.csv``. [N]
CAPACITIES_N: dict[str, float] = {
    "khand": _anchor.auger_capacity_n(_anchor.WORST_CASE),
    "magnum": _anchor.auger_capacity_n(_anchor.NOMINAL),
}
#: Zone labels of fig:f4 (decision D-10), shared with :func:`ctlib.physics.anchor.anchor_zone`.
ZONES = _anchor.ZONES


def envelope_n(
    capacity_n: float,
    augers: int = ANCHOR_AUGERS,
    safety_factor: float | None = None,
) -> float:
    """Load an Anchor of ``augers`` augers can hold: n c, or n c / SF with a safety factor.

    The nominal 9-auger lines of fig:f4 are 3.6 kN (Khand) and 18 kN (Magnum); with the
    1.15 working factor the allowable loads are 3.13 kN and 15.65 kN. [N]

    Parameters
    ----------
    capacity_n : float
        Lateral capacity of one auger, one number > 0. [N]
    augers : int
        Augers on the Anchor, >= 1. [-]
    safety_factor : float, optional
        Working factor on the load, >= 1; ``None`` gives the nominal envelope. [-]

    Raises
    ------
    ctlib.errors.ParameterError
        A ``capacity_n`` that is not one positive number, a bad auger count or factor.
    """
    capacity_n = as_scalar("capacity_n", check_positive("capacity_n", capacity_n, unit="N"))
    if isinstance(augers, bool) or not isinstance(augers, int | np.integer) or augers < 1:
        raise ParameterError(f"augers: expected a positive integer, got {augers!r}")
    if safety_factor is None:
        return float(_anchor.nominal_capacity_n(augers, capacity_n))
    return float(_anchor.allowable_load_n(augers, capacity_n, safety_factor))


def anchor_feasibility(
    percentiles: pd.DataFrame,
    *,
    capacities_n: Mapping[str, float] | None = None,
    safety_factor: float = AUGER_SAFETY_FACTOR,
    max_augers: int = ANCHOR_AUGERS,
) -> pd.DataFrame:
    """Augers needed at the P50 and P90 draft of each implement, and its anchor zone.

    Implements the zone rule of decision D-10: an implement is "loose-sand feasible" when the
    loose-sand (first) reference needs at most ``max_augers`` augers at its P50, "medium-dense
    only" when that fails but the medium-dense (second) reference needs at most
    ``max_augers``, and "beyond the Anchor" otherwise.

    Parameters
    ----------
    percentiles : DataFrame
        Indexed by implement, with columns ``p50_n`` and ``p90_n`` (e.g. from
        :func:`ctlib.soil.sampler.draft_percentiles`). [N]
    capacities_n : mapping, optional
        Reference name -> per-auger capacity, loose sand first (default :data:`CAPACITIES_N`). [N]
    safety_factor : float
        Working factor on the load (1.15). [-]
    max_augers : int
        Augers available at the Anchor (9). [-]

    Returns
    -------
    DataFrame
        Same index; columns ``augers_<ref>_p50`` and ``augers_<ref>_p90`` for each reference,
        ``p90_within_<ref>`` (bool) and ``zone``.
    """
    missing = [c for c in ("p50_n", "p90_n") if c not in percentiles.columns]
    if missing:
        raise ParameterError(f"percentiles: missing column(s) {missing}; need p50_n and p90_n")
    caps = dict(CAPACITIES_N if capacities_n is None else capacities_n)
    if len(caps) != 2:
        raise ParameterError(
            f"capacities_n: expected two references (loose sand, medium-dense), got {list(caps)}"
        )
    out = pd.DataFrame(index=percentiles.index)
    for ref, cap in caps.items():
        for q in ("p50", "p90"):
            out[f"augers_{ref}_{q}"] = augers_required(
                percentiles[f"{q}_n"].to_numpy(), cap, safety_factor
            )
    for ref in caps:
        out[f"p90_within_{ref}"] = out[f"augers_{ref}_p90"] <= max_augers
    loose, dense = list(caps)
    out["zone"] = _anchor.anchor_zone(
        percentiles["p50_n"].to_numpy(),
        installed_augers=max_augers,
        worst_case_n=caps[loose],
        nominal_n=caps[dense],
        safety_factor=safety_factor,
    )
    return out
