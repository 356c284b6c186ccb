"""Explorable figures for the HTML edition: values on hover, the same figure as an image elsewhere.

Four figures of the book are worth exploring cell by cell: the operating envelope
(``notebooks/10_envelope.py``), the grid-hours maps over PV area × battery and the calendar
heatmaps (``notebooks/04_energy.py``) and the Sobol indices (``notebooks/08_uncertainty.py``).
Each function here takes the same data as the matplotlib figure of the chapter and returns an
:class:`InteractiveFigure`, whose IPython display is one MIME bundle with

* ``text/html``: a ``<div>`` and a script that draws the figure with Plotly (plotly.js is
  *not* included and never fetched from a CDN; the book serves the copy bundled in the plotly
  wheel once per page, see ``book/_ext/offline_plotly.py``), and
* ``image/png``: the chapter's matplotlib figure, rendered as the inline backend would.

The book chooses per builder (``nb_mime_priority_overrides`` in ``_config.yml``): the HTML
takes the explorable figure, the PDF (LaTeX builder) the image; nbval compares the HTML and
the text (image comparison is off), so the ``<div>`` id is derived from the figure's name and
the plotted numbers are rounded: the output is the same on every run.
"""

from __future__ import annotations

import base64
import io
import re
from dataclasses import dataclass, field
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import plotly.graph_objects as go
import plotly.io as pio
from matplotlib.figure import Figure
from numpy.typing import ArrayLike
from plotly.subplots import make_subplots

from ctlib import envelope, plotting, uncertainty
from ctlib.energy import analysis
from ctlib.energy.chapter import EnergyRun
from ctlib.errors import ParameterError
from ctlib.figures import energy as energy_figures
from ctlib.figures import envelope as envelope_figures
from ctlib.figures import uncertainty as uq_figures
from ctlib.params import ReferenceParams
from ctlib.uncertainty import UncertaintyStudy
from ctlib.validation import check_integer

__all__ = [
    "CONFIG",
    "RESIZE_SCRIPT",
    "InteractiveFigure",
    "calendars",
    "envelope_maps",
    "grid_hours_maps",
    "sobol_indices",
]

#: Plotly options of every explorable figure: no Plotly logo in the tool bar; resize with
#: the page.
CONFIG: dict[str, Any] = {"displaylogo": False, "responsive": True}

#: Run after the plot is drawn (``{plot_id}`` is its ``<div>``): redraw at the width of the
#: column whenever it changes. The figure's script runs while the page is still being read,
#: before the theme's side bars take their share of the width, and Plotly's own ``responsive``
#: follows only the window.
RESIZE_SCRIPT = (
    "var gd = document.getElementById('{plot_id}');"
    " if (window.ResizeObserver) {"
    " new ResizeObserver(function () { Plotly.Plots.resize(gd); }).observe(gd.parentElement); }"
)

#: Full month names for the hover text of the calendars (the axis keeps one letter).
MONTH_NAMES = (
    "January",
    "February",
    "March",
    "April",
    "May",
    "June",
    "July",
    "August",
    "September",
    "October",
    "November",
    "December",
)

_NAME = re.compile(r"^[a-z][a-z0-9-]*$")
_FONT = {"family": "DejaVu Sans, Verdana, sans-serif", "size": 12, "color": "#222222"}
_GRID = "rgba(0, 0, 0, 0.12)"


@dataclass(frozen=True, eq=False)
class InteractiveFigure:
    """An explorable Plotly figure with its static matplotlib twin.

    Attributes
    ----------
    name : str
        The figure's name in the book (``fig-...``, as in the cell's ``mystnb`` metadata); the
        ``<div>`` id is ``name + "-plot"``, the same on every run.
    plot : plotly.graph_objects.Figure
        The explorable figure (hover shows the values, with units).
    static : matplotlib.figure.Figure
        The chapter's matplotlib figure (already closed, so the inline backend does not show it
        a second time).
    height_px : int
        Height of the explorable figure in the page. [px]
    png : bytes
        ``static`` rendered as PNG at its own dpi, as the inline backend renders it.
    """

    name: str
    plot: go.Figure
    static: Figure
    height_px: int
    png: bytes = field(repr=False)

    @property
    def div_id(self) -> str:
        """Id of the ``<div>`` that Plotly draws into (derived from :attr:`name`)."""
        return f"{self.name}-plot"

    def html(self) -> str:
        """The ``text/html`` output: a ``<div>`` and an inline script calling ``Plotly.newPlot``.

        The script expects ``window.Plotly`` (served by the book); it loads nothing itself.
        """
        return pio.to_html(
            self.plot,
            config=CONFIG,
            include_plotlyjs=False,
            include_mathjax=False,
            full_html=False,
            div_id=self.div_id,
            post_script=RESIZE_SCRIPT,
            default_width="100%",
            default_height=f"{self.height_px}px",
        )

    def _repr_mimebundle_(self, include: Any = None, exclude: Any = None) -> dict[str, str]:
        return {
            "text/html": self.html(),
            "image/png": base64.b64encode(self.png).decode("ascii"),
            "text/plain": f"<explorable figure {self.name}>",
        }


def _check_name(name: object) -> str:
    """The figure's name, checked: it becomes an HTML id."""
    if not isinstance(name, str) or not _NAME.match(name):
        raise ParameterError(
            f"name: got {name!r}; allowed are lower-case letters, digits and '-', "
            "starting with a letter (it becomes an HTML id)"
        )
    return name


def _finish(
    name: str, plot: go.Figure, static: Figure, height_px: int, left_px: int = 70
) -> InteractiveFigure:
    """Render and close the static figure, style the plot, wrap both."""
    buffer = io.BytesIO()
    static.savefig(
        buffer, format="png", dpi=static.dpi, bbox_inches="tight", facecolor=static.get_facecolor()
    )
    plt.close(static)
    plot.update_layout(
        template="none",
        font=_FONT,
        paper_bgcolor="white",
        plot_bgcolor="white",
        hoverlabel={"font": {"family": _FONT["family"], "size": 12}},
        margin={"l": left_px, "r": 30, "t": 50, "b": 60},
    )
    plot.update_xaxes(showgrid=True, gridcolor=_GRID, zeroline=False, ticks="outside")
    plot.update_yaxes(showgrid=True, gridcolor=_GRID, zeroline=False, ticks="outside")
    return InteractiveFigure(name, plot, static, int(height_px), buffer.getvalue())


def _rounded(values: ArrayLike, decimals: int) -> list:
    """Values rounded for the page (stable output; NaN becomes null in the JSON)."""
    return np.round(np.asarray(values, dtype=float), decimals).tolist()


def _crossing(levels: np.ndarray, values: np.ndarray, target: float) -> np.ndarray:
    """Where each column of ``values`` (increasing along axis 0) reaches ``target``.

    Linear interpolation of ``levels`` (axis 0); NaN where the column does not reach it.
    """
    v = np.asarray(values, dtype=float)
    above = v >= target
    inside = above.any(axis=0) & ~above.all(axis=0)
    k = np.clip(np.argmax(above, axis=0), 1, v.shape[0] - 1)  # first index at or above target
    cols = np.arange(v.shape[1])
    v0, v1 = v[k - 1, cols], v[k, cols]
    frac = (target - v0) / np.where(v1 == v0, 1.0, v1 - v0)
    x = levels[k - 1] + frac * (levels[k] - levels[k - 1])
    return np.where(inside, x, np.nan)


def envelope_maps(
    p: ReferenceParams | None = None,
    *,
    alpha: float = envelope.ALPHA,
    idle_kwh_per_yr: float = envelope.IDLE_KWH_PER_YR,
    wind_kwh_per_yr: float = 0.0,
    name: str = "fig-envelope-maps",
) -> InteractiveFigure:
    """The operating envelope (fig:f21) with the value of every cell on hover.

    Same inputs and panels as :func:`ctlib.figures.envelope.maps`: (a) the annual surplus
    [MWh/yr] over worked area [ha/yr] × annual GHI [kWh/m²/yr] with the break-even line, the
    six sites at 25 ha/yr and the single-unit capacity; (b) the replacement-frame discounted
    payback [yr] with the investor-threshold line. Hovering a cell shows its area, GHI, surplus,
    grid import, payback and NPV; hovering a site its surplus.

    Parameters
    ----------
    p : ReferenceParams, optional
        The design (default: the reference).
    alpha : float
        Harvest coefficient of eq:harvest. [-]
    idle_kwh_per_yr, wind_kwh_per_yr : float
        Idle load and flat wind yield of the sweep (D-33). [kWh/yr]
    name : str
        The figure's name in the book (the ``<div>`` id derives from it).

    Returns
    -------
    InteractiveFigure
    """
    name = _check_name(name)
    static = envelope_figures.maps(
        p, alpha=alpha, idle_kwh_per_yr=idle_kwh_per_yr, wind_kwh_per_yr=wind_kwh_per_yr
    )
    env = envelope.sweep(
        p, alpha=alpha, idle_kwh_per_yr=idle_kwh_per_yr, wind_kwh_per_yr=wind_kwh_per_yr
    )
    sites = envelope.site_points(p, alpha=alpha, idle_kwh_per_yr=idle_kwh_per_yr)
    capacity = envelope.single_unit_capacity_ha_per_yr(p)
    area, ghi = env.area_ha_per_yr, env.ghi_kwh_m2
    area_r, ghi_r = _rounded(area, 2), _rounded(ghi, 1)
    # per cell: grid import [MWh/yr], NPV [EUR] (hover only)
    cell_data = np.stack(
        [np.round(env.grid_kwh / 1000, 2), np.round(env.npv_replacement_eur, 0)], axis=-1
    ).tolist()
    surplus_mwh = env.surplus_kwh / 1000
    spacing = 0.2  # between the panels: room for the colour bar of (a)
    limit = float(np.abs(surplus_mwh).max())
    fig = make_subplots(
        1,
        2,
        shared_yaxes=True,
        horizontal_spacing=spacing,
        subplot_titles=("(a) energy balance", "(b) payback, replacement frame"),
    )
    cell_hover = (
        "worked area %{x:,.1f} ha/yr<br>GHI %{y:,.0f} kWh/m²/yr<br>"
        "surplus %{z:+,.2f} MWh/yr<br>grid import %{customdata[0]:,.2f} MWh/yr<br>"
    )
    fig.add_trace(
        go.Heatmap(
            x=area_r,
            y=ghi_r,
            z=_rounded(surplus_mwh, 3),
            customdata=cell_data,
            colorscale="RdYlGn",
            zmid=0.0,
            zmin=-limit,
            zmax=limit,
            colorbar={
                "title": {"text": "Annual surplus [MWh/yr]", "side": "right"},
                "x": (1 - spacing) / 2 + 0.01,  # just right of panel (a)
                "thickness": 14,
            },
            hovertemplate=cell_hover + "<extra></extra>",
            name="surplus",
        ),
        1,
        1,
    )
    # the surplus falls with the area: per GHI row, the area where harvest = demand and the
    # area where the payback reaches the threshold, interpolated in log(area)
    log_area_desc = np.log10(area)[::-1]
    breakeven = _crossing(log_area_desc, env.surplus_kwh.T[::-1], 0.0)
    fig.add_trace(
        go.Scatter(
            x=_rounded(10**breakeven, 2),
            y=ghi_r,
            mode="lines",
            line={"color": "black", "width": 2},
            name="break-even",
            hovertemplate="break-even: %{x:,.1f} ha/yr at %{y:,.0f} kWh/m²/yr<extra></extra>",
        ),
        1,
        1,
    )
    for sid, row in sites.iterrows():
        fig.add_trace(
            go.Scatter(
                x=[round(float(row["area_ha_per_yr"]), 2)],
                y=[round(float(row["ghi_kwh_m2"]), 1)],
                mode="markers",
                marker={
                    "color": plotting.SITE_COLORS.get(sid, plotting.COLORS["reference"]),
                    "size": 11,
                    "line": {"color": "black", "width": 1},
                },
                name=row["name"],
                customdata=[round(float(row["surplus_kwh"]), 0)],
                hovertemplate=(
                    f"{row['name']}<br>%{{x:,.0f}} ha/yr at %{{y:,.0f}} kWh/m²/yr<br>"
                    "surplus %{customdata:+,.0f} kWh/yr<extra></extra>"
                ),
            ),
            1,
            1,
        )
    fig.add_trace(
        go.Scatter(
            x=[round(capacity, 1)] * 2,
            y=[ghi_r[0], ghi_r[-1]],
            mode="lines",
            line={"color": plotting.COLORS["reference"], "dash": "dot", "width": 1},
            name=f"one unit ≈ {capacity:,.0f} ha/yr",
            hovertemplate="one unit covers %{x:,.0f} ha/yr<extra></extra>",
        ),
        1,
        1,
    )
    fig.add_trace(
        go.Heatmap(
            x=area_r,
            y=ghi_r,
            z=_rounded(env.payback_yr, 3),
            customdata=cell_data,
            colorscale="Viridis",
            colorbar={
                "title": {"text": "Discounted payback [yr]", "side": "right"},
                "x": 1.01,
                "thickness": 14,
            },
            hovertemplate=(
                "worked area %{x:,.1f} ha/yr<br>GHI %{y:,.0f} kWh/m²/yr<br>"
                "payback %{z:.2f} yr<br>NPV %{customdata[1]:+,.0f} EUR<extra></extra>"
            ),
            name="payback",
        ),
        1,
        2,
    )
    threshold = envelope.INVESTOR_THRESHOLD_YR
    slow = _crossing(log_area_desc, env.payback_yr.T[::-1], threshold)
    fig.add_trace(
        go.Scatter(
            x=_rounded(10**slow, 2),
            y=ghi_r,
            mode="lines",
            line={"color": plotting.COLORS["khand"], "dash": "dash", "width": 2},
            name=f"payback = {threshold:.0f} yr",
            hovertemplate=(
                f"payback {threshold:.0f} yr at %{{x:,.1f}} ha/yr, %{{y:,.0f}} kWh/m²/yr"
                "<extra></extra>"
            ),
        ),
        1,
        2,
    )
    s = env.summary()
    fig.add_annotation(
        text=(
            f"payback {s['payback_min_yr']:.2f}–{s['payback_max_yr']:.2f} yr"
            f"<br>NPV > 0 in {s['npv_positive_replacement_pct']:.0f} % of cells"
            f"<br>worst-cell NPV {s['worst_npv_replacement_eur']:+,.0f} EUR"
            f"<br>additive frame: NPV > 0 in {s['npv_positive_additive_pct']:.1f} %"
        ),
        xref="x2 domain",
        yref="y2 domain",
        x=0.98,
        y=0.98,
        xanchor="right",
        yanchor="top",
        align="right",
        showarrow=False,
        bgcolor="rgba(255, 255, 255, 0.85)",
        bordercolor="black",
        borderwidth=1,
        font={"size": 10},
    )
    fig.update_xaxes(type="log", title_text="Annual worked area [ha/yr]")
    fig.update_yaxes(title_text="Annual GHI [kWh/m²/yr]", row=1, col=1)
    fig.update_layout(legend={"orientation": "h", "y": -0.22, "x": 0.0}, hovermode="closest")
    return _finish(name, fig, static, 560)


def _grid_subplots(r: EnergyRun, **kwargs: Any) -> go.Figure:
    """A 2 × 3 grid of panels titled with the site names, axes shared."""
    return make_subplots(
        2,
        3,
        shared_xaxes=True,
        shared_yaxes=True,
        horizontal_spacing=0.04,
        vertical_spacing=0.1,
        subplot_titles=[r.names[s] for s in r.ids],
        **kwargs,
    )


def grid_hours_maps(r: EnergyRun, name: str = "fig-energy-grid-hours") -> InteractiveFigure:
    """Annual grid hours over PV area × battery at each site (fig:f8), values on hover.

    Same data and colour scale as :func:`ctlib.figures.energy.grid_hours_maps` (one log(1 + h)
    scale for the six sites, ticks in hours); hovering a cell shows the PV area [m²], the
    battery [kWh] and the annual grid hours [h]; the star is the reference hardware with its
    directly computed value, the circle the sweep's smallest value.

    Parameters
    ----------
    r : EnergyRun
        The chapter's run (:func:`ctlib.energy.chapter.run`). [h]
    name : str
        The figure's name in the book (the ``<div>`` id derives from it).

    Returns
    -------
    InteractiveFigure
    """
    name = _check_name(name)
    static = energy_figures.grid_hours_maps(r)
    areas = np.asarray(analysis.SWEEP_AREAS_M2, dtype=float)
    caps_kwh = np.asarray(analysis.SWEEP_BATTERY_WH, dtype=float) / 1000
    hours = np.asarray(r.sweep, dtype=float)
    ticks = np.array([0, 10, 100, 1000, 3000])
    fig = _grid_subplots(r)
    for k, s in enumerate(r.ids):
        row, col = divmod(k, 3)
        h = hours[k]
        fig.add_trace(
            go.Heatmap(
                x=_rounded(areas, 2),
                y=_rounded(caps_kwh, 3),
                z=_rounded(np.log1p(h), 4),
                customdata=_rounded(h, 0),
                coloraxis="coloraxis",
                name=r.names[s],
                hovertemplate=(
                    f"{r.names[s]}<br>PV area %{{x:.1f}} m²<br>battery %{{y:.1f}} kWh<br>"
                    "grid hours %{customdata:,.0f} h/yr<extra></extra>"
                ),
            ),
            row + 1,
            col + 1,
        )
        i, j = np.unravel_index(np.argmin(h), h.shape)
        fig.add_trace(
            go.Scatter(
                x=[round(r.area_m2, 2), round(float(areas[j]), 2)],
                y=[round(r.battery_wh / 1000, 3), round(float(caps_kwh[i]), 3)],
                customdata=[int(r.star[s]), round(float(h[i, j]), 0)],
                mode="markers",
                marker={
                    "symbol": ["star", "circle-open"],
                    "size": [15, 12],
                    "color": "white",
                    "line": {"color": "black", "width": 1},
                },
                text=["reference", "smallest of the sweep"],
                showlegend=False,
                hovertemplate=(
                    f"{r.names[s]}, %{{text}}<br>PV area %{{x:.1f}} m²<br>"
                    "battery %{y:.1f} kWh<br>grid hours %{customdata:,.0f} h/yr<extra></extra>"
                ),
            ),
            row + 1,
            col + 1,
        )
    fig.update_layout(
        coloraxis={
            "colorscale": "Viridis",
            "cmin": 0.0,
            "cmax": float(np.log1p(hours.max())),
            "colorbar": {
                "title": {"text": "Grid hours per year [h]", "side": "right"},
                "tickvals": _rounded(np.log1p(ticks), 4),
                "ticktext": [f"{t:,d}" for t in ticks],
            },
        },
    )
    fig.update_xaxes(title_text="PV area [m²]", row=2)
    fig.update_yaxes(title_text="Battery [kWh]", col=1)
    return _finish(name, fig, static, 620)


def calendars(r: EnergyRun, name: str = "fig-energy-calendar") -> InteractiveFigure:
    """Decares a day the harvest alone pays for, a calendar per site (fig:f6), values on hover.

    Same data and colour scale as :func:`ctlib.figures.energy.calendars` (0 to the largest day,
    rounded up); hovering a day shows its date and the area its harvest pays for
    [decares/day]. Blank cells are dates that do not exist.

    Parameters
    ----------
    r : EnergyRun
        The chapter's run (:func:`ctlib.energy.chapter.run`). [dec/day]
    name : str
        The figure's name in the book (the ``<div>`` id derives from it).

    Returns
    -------
    InteractiveFigure
    """
    name = _check_name(name)
    static = energy_figures.calendars(r)
    vmax = float(np.ceil(max(np.max(d) for d in r.daily.values())))
    days = list(range(1, 32))
    month_axis = list(range(12))
    fig = _grid_subplots(r)
    for k, s in enumerate(r.ids):
        row, col = divmod(k, 3)
        grid = analysis.calendar_grid(r.daily[s])
        fig.add_trace(
            go.Heatmap(
                x=days,
                y=month_axis,
                z=_rounded(grid, 3),
                customdata=[[m] * 31 for m in MONTH_NAMES],
                coloraxis="coloraxis",
                hoverongaps=False,
                name=r.names[s],
                hovertemplate=(
                    f"{r.names[s]}<br>%{{x}} %{{customdata}}<br>"
                    "%{z:.2f} decares/day on harvest alone<extra></extra>"
                ),
            ),
            row + 1,
            col + 1,
        )
    fig.update_layout(
        coloraxis={
            "colorscale": "Viridis",
            "cmin": 0.0,
            "cmax": vmax,
            "colorbar": {
                "title": {"text": "Daily area on harvest alone [decares/day]", "side": "right"}
            },
        },
    )
    fig.update_xaxes(tickvals=[1, 10, 20, 30], showgrid=False)
    fig.update_xaxes(title_text="Day of month", row=2)
    fig.update_yaxes(
        tickvals=month_axis,
        ticktext=list(energy_figures.MONTH_LABELS),
        autorange="reversed",
        showgrid=False,
    )
    fig.update_yaxes(title_text="Month", col=1)
    return _finish(name, fig, static, 600)


def sobol_indices(
    st: UncertaintyStudy, k: int = 12, name: str = "fig-uq-sobol"
) -> InteractiveFigure:
    """S1 and ST of the ``k`` most influential inputs on the four targets (fig:f13), on hover.

    Same data as :func:`ctlib.figures.uncertainty.sobol_indices`: one panel per target, the
    bars carry the bootstrap confidence half-widths, the dashed line marks ST =
    :data:`~ctlib.figures.uncertainty.ST_GUIDE`. Hovering a bar shows the input, the index [-]
    and its confidence interval, and the target with its unit.

    Parameters
    ----------
    st : UncertaintyStudy
        The chapter's runs.
    k : int
        Number of inputs shown (largest total-order index over the targets first), in
        [1, number of inputs].
    name : str
        The figure's name in the book (the ``<div>`` id derives from it).

    Returns
    -------
    InteractiveFigure
    """
    name = _check_name(name)
    sobol, labels = st.sobol, st.labels
    n_inputs = len(next(iter(sobol.indices.values())))
    k = check_integer("k", k, 1, n_inputs)
    static = uq_figures.sobol_indices(st, k)
    top = sobol.top_parameters(k)
    names = [labels[n] for n in top]
    targets = list(uncertainty.TARGETS.items())
    fig = make_subplots(
        2,
        2,
        shared_yaxes=True,
        horizontal_spacing=0.05,
        vertical_spacing=0.12,
        subplot_titles=[t.label.split(" [")[0] for _, t in targets],
    )
    conf_pct = 100 * uncertainty.SOBOL_CONF_LEVEL
    for n, (key, target) in enumerate(targets):
        row, col = divmod(n, 2)
        idx = sobol.indices[key].loc[top]
        for column, color, label in (
            ("S1", "baseline", "first order S<sub>1</sub>"),
            ("ST", "pv", "total order S<sub>T</sub>"),
        ):
            fig.add_trace(
                go.Bar(
                    x=_rounded(idx[column], 4),
                    y=names,
                    orientation="h",
                    error_x={
                        "type": "data",
                        "array": _rounded(idx[f"{column}_conf"], 4),
                        "thickness": 1,
                        "width": 2,
                    },
                    customdata=_rounded(idx[f"{column}_conf"], 4),
                    marker={"color": plotting.COLORS[color]},
                    name=label,
                    legendgroup=column,
                    showlegend=n == 0,
                    hovertemplate=(
                        f"%{{y}}<br>{label} = %{{x:.3f}} [-] "
                        f"± %{{customdata:.3f}} ({conf_pct:.0f} % interval)"
                        f"<br>on {target.label}<extra></extra>"
                    ),
                ),
                row + 1,
                col + 1,
            )
        fig.add_vline(
            x=uq_figures.ST_GUIDE,
            line={"color": plotting.COLORS["reference"], "dash": "dash", "width": 1},
            row=row + 1,
            col=col + 1,
        )
    fig.update_xaxes(title_text="Sobol index [-]", row=2)
    fig.update_yaxes(autorange="reversed", showgrid=False)  # largest index on top
    fig.update_layout(
        barmode="group",
        bargap=0.25,
        legend={"orientation": "h", "y": -0.12, "x": 0.0},
    )
    return _finish(name, fig, static, 780, left_px=200)
