"""Figures of the compaction chapter (``notebooks/07_compaction``).

Where each vehicle runs on the example fields.

Each function takes the scalar parameter set the chapter uses and returns the
:class:`~matplotlib.figure.Figure`; the numbers come from :mod:`ctlib.compaction`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from ctlib import compaction, fields_io, plotting
from ctlib.params import ReferenceParams, reference

__all__ = ["traffic_maps"]


def traffic_maps(
    params: ReferenceParams | None = None,
    *,
    passes: float = compaction.PASSES_PER_SEASON,
    carriage_path_mode: str = "band_midline",
    field_ids: Sequence[str] = compaction.EXAMPLE_FIELDS,
) -> Figure:
    """Tractor passes at its gauge against the carriage's path on each of ``field_ids``.

    The carriage runs along each piece of the planner's bands at θ = 0; the titles give the season's
    compacted fraction [%] of each vehicle.
    """
    p = reference() if params is None else params
    fields = fields_io.corpus()
    season = compaction.corpus_compaction(p, passes=passes, carriage_path_mode=carriage_path_mode)
    gauge_m = compaction.running_gear("tractor").gauge_m
    fig, axes = plotting.figure("row", 1, len(field_ids))
    for ax, fid in zip(np.atleast_1d(axes), field_ids, strict=True):
        geom = fields.loc[fid, "geometry"]
        route = compaction.tractor_paths(geom, gauge_m).intersection(geom)
        for part in getattr(route, "geoms", [route]):
            ax.plot(*part.xy, color=plotting.COLORS["tractor"], lw=0.45, alpha=0.8)
        for line in compaction.carriage_paths(geom, float(p.span_m)).geoms:
            ax.plot(*line.xy, color=plotting.COLORS["carriage"], lw=2.6)
        for poly in getattr(geom, "geoms", [geom]):
            for ring in [poly.exterior, *poly.interiors]:
                ax.plot(*ring.xy, color=plotting.COLORS["reference"], lw=1.0)
        ax.set_aspect("equal")
        row = season.loc[fid]
        plotting.label(
            ax,
            "x [m]",
            "y [m]",
            f"{fid}: tractor {row['tractor_pct']:.0f} %, carriage {row['carriage_pct']:.2f} %",
        )
    return fig
