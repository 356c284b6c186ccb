"""Co-design robustness (verification study S4, paper sec:v-s4 and sec:codesign-sensitivity).

The whole case of the paper leans on the co-designed implement library pulling at about 0.37x
the draft of conventional implements. That is a model prediction, so this study asks what is
left if the reduction is only partly achieved: the reference draft is swept from the
co-designed point (1800 N) to the conventional-library median as the paper states it
(5250 N, decision D-06), and every level is pushed through the same chain as the reference
design:

* the screening model :func:`ctlib.screening.evaluate` (one vectorised call over all drafts)
  gives energy per decare and the off-grid daily area;
* the cable tension balance :func:`ctlib.physics.tension.tension_balance` gives the lateral
  load on the Anchor;
* :func:`ctlib.physics.anchor.augers_required`, n = max(1, ceil(1.15 T / c)), gives the auger
  count on the Khand (400 N, loose sand), Magnum (2000 N, medium-dense) and S7-derived
  per-auger working capacities;
* :func:`ctlib.economics.npv_replacement_eur` gives the replacement-frame NPV at the reference
  farm (25 ha/yr), off-grid (no grid energy) and in a *grid-backed* variant that buys the
  extra energy above the reference draft, ``(E_ha(D) - E_ha(D_ref)) A`` kWh/yr, at the grid
  price.

The shortfall f is the fraction of the claimed draft reduction that is delivered (decision
D-06): ``D(f) = D_max - f (D_max - D_ref)``; f = 1 is full co-design, f = 0 none, and the
paper's "0.60x shortfall" is f = 0.60, i.e. 3180 N.

The S7 per-auger working capacities (free-head p-y capacity at 25.4 mm x group efficiency 0.5 /
SF 1.5; spec models §21, decision D-20) come from the S7 chapter,
:func:`ctlib.verification.s7_pile.model.derived_auger_capacity_n`: about 1626 N in loose and 2262 N in medium-dense
sand. They are solved once per process (cached, about 2 s).
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from functools import cache

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from ctlib import economics, screening
from ctlib.constants import DECARES_PER_HA, WH_PER_KWH
from ctlib.errors import ParameterError
from ctlib.params import ReferenceParams, reference
from ctlib.physics import anchor, cables, tension
from ctlib.validation import (
    as_scalar,
    check_in_range,
    check_integer,
    check_positive,
    guard_params,
)
from ctlib.verification.s7_pile import model as pile

__all__ = [
    "CAPACITY_COLORS",
    "CAPACITY_LABELS",
    "DRAFT_MAX_N",
    "MAX_SWEEP_POINTS",
    "N_SWEEP",
    "SHORTFALL_FRACTION",
    "CodesignSweep",
    "default_capacities_n",
    "delivered_fraction",
    "energy_penalty_ratio",
    "run_sweep",
    "shortfall_draft_n",
    "shortfall_point",
    "sweep_drafts_n",
]

Array = NDArray[np.float64]

#: Upper end of the sweep: the conventional-library median as sec:v-s4 states it (D-06). [N]
DRAFT_MAX_N = 5250.0
#: Fraction of the claimed draft reduction delivered at the paper's marked point (D-06). [-]
SHORTFALL_FRACTION = 0.60
#: Evenly spaced sweep points between the reference and the endpoint (spec models §20).
N_SWEEP = 24
#: Most points of a sweep (the screening, tension and NPV chain runs once per point).
MAX_SWEEP_POINTS = 100_000
#: Short legend labels of the capacity references of :func:`default_capacities_n`.
CAPACITY_LABELS: dict[str, str] = {
    anchor.WORST_CASE: "Khand (loose)",
    anchor.NOMINAL: "Magnum (medium-dense)",
    "s7_loose": "S7 p-y (loose)",
    "s7_medium_dense": "S7 p-y (medium-dense)",
}

#: Line colours of the capacity references in fig:f22(c) (the Khand / Magnum colours of
#: ``plotting.COLORS``; Okabe-Ito orange and purple for the two S7 soils).
CAPACITY_COLORS: dict[str, str] = {
    anchor.WORST_CASE: "#D62728",
    anchor.NOMINAL: "#1F4E9C",
    "s7_loose": "#E69F00",
    "s7_medium_dense": "#CC79A7",
}

WH_PER_DECARE_TO_KWH_PER_HA = DECARES_PER_HA / WH_PER_KWH


@cache
def _default_capacities_n() -> tuple[tuple[str, float], ...]:
    return (
        (anchor.WORST_CASE, anchor.auger_capacity_n(anchor.WORST_CASE)),
        (anchor.NOMINAL, anchor.auger_capacity_n(anchor.NOMINAL)),
        ("s7_loose", pile.derived_auger_capacity_n("loose")),
        ("s7_medium_dense", pile.derived_auger_capacity_n("medium_dense")),
    )


def default_capacities_n() -> dict[str, float]:
    """Per-auger lateral working capacities of the auger counts, by reference id [N].

    Khand (2024) 400 N loose sand and Magnum (2024) 2000 N medium-dense sand from
    ``data/anchor_capacity.csv``; the S7-derived capacities ``s7_loose`` (about 1626 N) and
    ``s7_medium_dense`` (about 2262 N) from :func:`ctlib.verification.s7_pile.model.derived_auger_capacity_n`.
    """
    return dict(_default_capacities_n())


def _scalar_params(params: ReferenceParams | None) -> ReferenceParams:
    p = reference() if params is None else params
    if p.shape != ():
        raise ParameterError(
            f"params: the sweep varies the draft itself and needs a single design; got shape "
            f"{p.shape} (allowed: scalar fields)"
        )
    return p


def shortfall_draft_n(
    fraction: ArrayLike, draft_ref_n: ArrayLike = 1800.0, draft_max_n: ArrayLike = DRAFT_MAX_N
) -> Array:
    """Achieved draft when only a fraction of the co-design reduction is delivered (D-06).

    ``D(f) = D_max - f (D_max - D_ref)``.

    Parameters
    ----------
    fraction : array_like
        Delivered fraction f of the claimed reduction, in [0, 1] (1 = full co-design). [-]
    draft_ref_n : array_like
        Co-designed reference draft D_ref, > 0. [N]
    draft_max_n : array_like
        Conventional draft D_max (no co-design), > D_ref. [N]

    Returns
    -------
    numpy.ndarray
        Achieved draft. [N]

    Examples
    --------
    >>> float(shortfall_draft_n(0.60))
    3180.0
    """
    f = check_in_range("fraction", fraction, 0.0, 1.0)
    d_ref = check_positive("draft_ref_n", draft_ref_n, unit="N")
    d_max = check_positive("draft_max_n", draft_max_n, unit="N")
    if np.any(d_max <= d_ref):
        raise ParameterError(
            f"draft_max_n: got {np.min(d_max):g} N; it must exceed draft_ref_n "
            f"({np.max(d_ref):g} N)"
        )
    return d_max - f * (d_max - d_ref)


def delivered_fraction(
    draft_n: ArrayLike, draft_ref_n: ArrayLike = 1800.0, draft_max_n: ArrayLike = DRAFT_MAX_N
) -> Array:
    """Inverse of :func:`shortfall_draft_n`: f = (D_max - D) / (D_max - D_ref) [-].

    Drafts outside [D_ref, D_max] give f outside [0, 1] (no clipping: a draft above the
    conventional median is a negative delivered fraction).
    """
    d = check_positive("draft_n", draft_n, unit="N")
    d_ref = check_positive("draft_ref_n", draft_ref_n, unit="N")
    d_max = check_positive("draft_max_n", draft_max_n, unit="N")
    if np.any(d_max <= d_ref):
        raise ParameterError(
            f"draft_max_n: got {np.min(d_max):g} N; it must exceed draft_ref_n "
            f"({np.max(d_ref):g} N)"
        )
    return (d_max - d) / (d_max - d_ref)


def sweep_drafts_n(
    draft_ref_n: float = 1800.0,
    draft_max_n: float = DRAFT_MAX_N,
    n_points: int = N_SWEEP,
    fractions: ArrayLike = (SHORTFALL_FRACTION,),
) -> Array:
    """Drafts of the S4 sweep [N].

    ``n_points`` evenly spaced from D_ref to D_max plus the shortfall points D(f) of ``fractions``,
    sorted and without duplicates.

    ``draft_ref_n`` and ``draft_max_n`` are single numbers (D_max > D_ref > 0), ``n_points``
    an integer in [2, :data:`MAX_SWEEP_POINTS`] and ``fractions`` values in [0, 1].

    Examples
    --------
    >>> d = sweep_drafts_n()
    >>> d.size, float(d[0]), float(d[-1]), bool(3180.0 in d)
    (25, 1800.0, 5250.0, True)
    """
    n = check_integer("n_points", n_points, 2, MAX_SWEEP_POINTS)
    d_ref = as_scalar("draft_ref_n", check_positive("draft_ref_n", draft_ref_n, unit="N"))
    d_max = as_scalar("draft_max_n", check_positive("draft_max_n", draft_max_n, unit="N"))
    f = np.atleast_1d(check_in_range("fractions", fractions, 0.0, 1.0))
    marked = shortfall_draft_n(f, d_ref, d_max)
    grid = np.linspace(d_ref, d_max, n)
    return np.unique(np.concatenate([grid, np.ravel(marked)]))


@dataclass(frozen=True, eq=False)
class CodesignSweep:
    """Result of :func:`run_sweep`; every array has one entry per swept draft.

    Attributes
    ----------
    draft_n : numpy.ndarray
        Achieved reference draft. [N]
    delivered_fraction : numpy.ndarray
        Fraction of the claimed reduction delivered, f (D-06). [-]
    energy_wh_per_decare : numpy.ndarray
        Electrical energy per decare at the battery terminals. [Wh/dec]
    decares_per_day_offgrid : numpy.ndarray
        Off-grid energy-limited daily area. [dec/day]
    annual_capacity_ha : numpy.ndarray
        Off-grid area over the operating days, ``decares_per_day_offgrid x days / 10``. [ha/yr]
    pulling_power_w : numpy.ndarray
        Electrical draw while pulling at the implied loaded speed. [W]
    grid_wh_per_day : numpy.ndarray
        Shortfall of the battery that the off-grid area is reduced by. [Wh/day]
    tension_anchor_n : numpy.ndarray
        Resultant cable tension at the Anchor, hypot(T_h, V), the load the augers are counted
        on (decision D-25, as the physics chapter). [N]
    tension_h_anchor_n : numpy.ndarray
        Horizontal component T_h of the Anchor's cable tension. [N]
    sag_bound : numpy.ndarray of bool
        Whether the sag rather than the draft sets the tension.
    augers : dict of str to numpy.ndarray of int
        Required auger count per capacity reference (keys of ``capacities_n``).
    capacities_n : dict of str to float
        Per-auger working capacities used. [N]
    extra_grid_kwh_per_yr : numpy.ndarray
        Energy above the reference draft's over the farm area, bought by the grid-backed
        variant (never negative). [kWh/yr]
    npv_offgrid_eur : numpy.ndarray
        Replacement-frame NPV with no grid energy. [EUR]
    npv_grid_backed_eur : numpy.ndarray
        Replacement-frame NPV buying ``extra_grid_kwh_per_yr`` at the grid price. [EUR]
    draft_ref_n, draft_max_n : float
        Reference (co-designed) draft and sweep endpoint. [N]
    """

    draft_n: Array
    delivered_fraction: Array
    energy_wh_per_decare: Array
    decares_per_day_offgrid: Array
    annual_capacity_ha: Array
    pulling_power_w: Array
    grid_wh_per_day: Array
    tension_anchor_n: Array
    tension_h_anchor_n: Array
    sag_bound: NDArray[np.bool_]
    augers: dict[str, NDArray[np.int64]]
    capacities_n: dict[str, float]
    extra_grid_kwh_per_yr: Array
    npv_offgrid_eur: Array
    npv_grid_backed_eur: Array
    draft_ref_n: float
    draft_max_n: float

    def to_frame(self) -> pd.DataFrame:
        """One row per draft; auger counts as ``augers_<reference>`` columns."""
        data: dict[str, NDArray] = {}
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name == "augers":
                data.update({f"augers_{k}": v for k, v in value.items()})
            elif isinstance(value, np.ndarray):
                data[f.name] = value
        return pd.DataFrame(data)

    def at(self, draft_n: float) -> dict[str, float]:
        """Row of the sweep at a swept draft, as Python scalars (raises if not swept)."""
        hit = np.flatnonzero(np.isclose(self.draft_n, draft_n, rtol=0, atol=1e-6))
        if hit.size == 0:
            raise ParameterError(
                f"draft_n: {draft_n:g} N is not a swept draft (range "
                f"{self.draft_n.min():g}-{self.draft_n.max():g} N, {self.draft_n.size} points)"
            )
        row = self.to_frame().iloc[int(hit[0])]
        return {k: row[k].item() for k in row.index}


def run_sweep(
    draft_n: ArrayLike | None = None,
    params: ReferenceParams | None = None,
    *,
    draft_max_n: float = DRAFT_MAX_N,
    capacities_n: dict[str, float] | None = None,
    cable_id: str = cables.DESIGN_CABLE,
) -> CodesignSweep:
    """Propagate a range of achieved reference drafts through the full pipeline (S4).

    Implements spec models §20: the draft is a parameter transformation of the reference set,
    evaluated in one vectorised :func:`ctlib.screening.evaluate` call (eq:pass, eq:time and
    the off-grid battery correction), then the tension balance of sec:tension-balance, the
    auger count n = max(1, ceil(1.15 T / c)) of sec:anchor and the replacement-frame NPV
    ``-Δ + S AF(r, H) - C_bat (1 + r)^-Y_b`` of sec:economics, off-grid and grid-backed.

    Parameters
    ----------
    draft_n : array_like, optional
        Achieved drafts, each > 0, evaluated sorted and without duplicates (default
        :func:`sweep_drafts_n` from the parameter set's draft to ``draft_max_n``). [N]
    params : ReferenceParams, optional
        A single design (scalar fields); default the reference. Its ``draft_n`` is the
        co-designed reference D_ref.
    draft_max_n : float
        Conventional draft D_max defining the delivered fraction (D-06). [N]
    capacities_n : dict, optional
        Per-auger working capacities by name (default :func:`default_capacities_n`). [N]
    cable_id : str
        Rope of ``data/cable_properties.csv`` for the tension balance.

    Returns
    -------
    CodesignSweep

    Examples
    --------
    >>> s = run_sweep([1800.0, 3180.0])
    >>> s.energy_wh_per_decare.round(1).tolist(), s.augers["khand_2024"].tolist()
    ([889.5, 1382.8], [6, 10])
    """
    p = _scalar_params(params)
    d_ref = float(p.draft_n)
    # finite and above the reference: an infinite end point gave NaN fractions
    draft_max_n = as_scalar(
        "draft_max_n", check_in_range("draft_max_n", draft_max_n, d_ref, 1e6, unit="N")
    )
    if draft_n is None:
        drafts = sweep_drafts_n(d_ref, draft_max_n)
    else:
        drafts = np.unique(check_positive("draft_n", draft_n, unit="N"))
        if drafts.size == 0:
            raise ParameterError("draft_n: got an empty array; at least one draft is required")
    caps = default_capacities_n() if capacities_n is None else dict(capacities_n)
    for name, cap in caps.items():
        check_positive(f"capacities_n[{name!r}]", cap, unit="N")

    # One evaluation over [reference, sweep...]: the first entry is the grid variant's baseline.
    swept = p.replace(draft_n=np.concatenate([[d_ref], drafts]))
    result = screening.evaluate(swept)
    energy_all = np.asarray(result.energy_wh_per_decare, dtype=float)
    energy = energy_all[1:]
    offgrid = np.asarray(result.decares_per_day_offgrid, dtype=float)[1:]

    balance = tension.tension_balance(drafts, cables.cable(cable_id).weight_n_per_m, p.span_m)
    # The augers are counted on the resultant end tension hypot(T_h, V) (D-25), as in the
    # physics chapter; the horizontal component is kept alongside.
    t_anchor = np.asarray(balance.tension_anchor_n, dtype=float)
    cap_arr = np.array(list(caps.values()), dtype=float)[:, None]
    counts = anchor.augers_required(t_anchor[None, :], cap_arr)
    augers = {name: counts[i] for i, name in enumerate(caps)}

    # Extra energy per hectare over the farm; a draft below the reference sells nothing back.
    extra_kwh = np.maximum(
        0.0, (energy - energy_all[0]) * WH_PER_DECARE_TO_KWH_PER_HA * p.farm_area_ha_per_yr
    )
    p_sweep = p.replace(draft_n=drafts)
    npv_off = np.asarray(economics.npv_replacement_eur(p_sweep), dtype=float)
    npv_grid = np.asarray(
        economics.npv_replacement_eur(p_sweep, grid_kwh_per_yr=extra_kwh), dtype=float
    )
    return CodesignSweep(
        draft_n=drafts,
        delivered_fraction=(draft_max_n - drafts) / (draft_max_n - d_ref),
        energy_wh_per_decare=energy,
        decares_per_day_offgrid=offgrid,
        annual_capacity_ha=offgrid * p.op_days_per_year / DECARES_PER_HA,
        pulling_power_w=np.asarray(result.pulling_power_w, dtype=float)[1:],
        grid_wh_per_day=np.asarray(result.grid_wh_per_day, dtype=float)[1:],
        tension_anchor_n=t_anchor,
        tension_h_anchor_n=np.asarray(balance.tension_h_anchor_n, dtype=float),
        sag_bound=np.asarray(balance.sag_bound),
        augers=augers,
        capacities_n=caps,
        extra_grid_kwh_per_yr=extra_kwh,
        npv_offgrid_eur=npv_off,
        npv_grid_backed_eur=npv_grid,
        draft_ref_n=d_ref,
        draft_max_n=float(draft_max_n),
    )


def shortfall_point(
    fraction: float = SHORTFALL_FRACTION,
    params: ReferenceParams | None = None,
    *,
    draft_max_n: float = DRAFT_MAX_N,
) -> dict[str, float]:
    """The sweep row at delivered fraction f (default the paper's 0.60x point, 3180 N).

    ``fraction`` (in [0, 1]) and ``draft_max_n`` (above the design's draft) are single numbers.
    """
    p = _scalar_params(params)
    f = as_scalar("fraction", check_in_range("fraction", fraction, 0.0, 1.0))
    d_max = as_scalar("draft_max_n", check_positive("draft_max_n", draft_max_n, unit="N"))
    d = float(shortfall_draft_n(f, p.draft_n, d_max))
    return run_sweep([d], p, draft_max_n=d_max).at(d)


def energy_penalty_ratio(sweep: CodesignSweep) -> float:
    """Energy per decare at the sweep's largest draft over that at its smallest (D-46) [-]."""
    i_max, i_min = int(np.argmax(sweep.draft_n)), int(np.argmin(sweep.draft_n))
    return float(sweep.energy_wh_per_decare[i_max] / sweep.energy_wh_per_decare[i_min])


guard_params(globals())
