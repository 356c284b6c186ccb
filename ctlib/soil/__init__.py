"""ASABE D497.7 draft model and the co-designed implement library (paper sec:codesign, sec:soil).

>>> from ctlib import soil
>>> round(float(soil.draft_n("narrow_ripper_1shank", 2.0)))      # T* = 15 cm, θ = 0.20
2973
>>> round(float(soil.draft_percentiles("violin").loc["narrow_sweep_1p5m", "p90_n"]))
7307

Modules: ``ctlib.soil.library`` (bundled tables, pairing, texture factors),
``ctlib.soil.draft`` (eq:d497 and the moisture factor), ``ctlib.soil.sampler``
(seeded Monte Carlo, tab:codesigned-library), ``ctlib.soil.anchor`` (auger counts and the
fig:f4 zones), ``ctlib.soil.chapter`` (the chapter's :func:`~ctlib.soil.chapter.summary` and tables).
"""

from __future__ import annotations

from ctlib.soil.anchor import ANCHOR_AUGERS, CAPACITIES_N, ZONES, anchor_feasibility, envelope_n
from ctlib.soil.chapter import (
    REFERENCE_OPTIONS,
    SPEED_POINTS_KMH,
    agronomic_view,
    anchor_view,
    headline,
    implement_pairs_view,
    library_view,
    off_reference_designs,
    summary,
    violin_order,
)
from ctlib.soil.draft import (
    MOISTURE_MODELS,
    REFERENCE_THETA,
    d497_draft_n,
    draft_n,
    moisture_factor,
    speed_term_reduction,
)
from ctlib.soil.library import (
    LIBRARIES,
    TEXTURE_MODES,
    TEXTURES,
    agronomic_table,
    codesigned,
    conventional,
    implement,
    implements,
    pairs,
    texture_factor,
)
from ctlib.soil.sampler import (
    DEFAULT_SAMPLES,
    DRAFT_SEED,
    SAMPLERS,
    DraftSamples,
    SamplingRange,
    draft_percentiles,
    library_summary,
    library_table,
    sample_drafts,
)

__all__ = [
    "ANCHOR_AUGERS",
    "CAPACITIES_N",
    "DEFAULT_SAMPLES",
    "DRAFT_SEED",
    "LIBRARIES",
    "MOISTURE_MODELS",
    "REFERENCE_OPTIONS",
    "REFERENCE_THETA",
    "SAMPLERS",
    "SPEED_POINTS_KMH",
    "TEXTURES",
    "TEXTURE_MODES",
    "ZONES",
    "DraftSamples",
    "SamplingRange",
    "agronomic_table",
    "agronomic_view",
    "anchor_feasibility",
    "anchor_view",
    "codesigned",
    "conventional",
    "d497_draft_n",
    "draft_n",
    "draft_percentiles",
    "envelope_n",
    "headline",
    "implement",
    "implement_pairs_view",
    "implements",
    "library_summary",
    "library_table",
    "library_view",
    "moisture_factor",
    "off_reference_designs",
    "pairs",
    "sample_drafts",
    "speed_term_reduction",
    "summary",
    "texture_factor",
    "violin_order",
]
