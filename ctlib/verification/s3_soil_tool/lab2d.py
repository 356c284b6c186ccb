"""S3 as the chapter shows it: the 2-D plane-strain DEM beside the analytic wedge (sec:v-s3).

The same face as the 3-D study (:mod:`ctlib.verification.s3_soil_tool.study`): a frozen
:class:`Config` (the DEM constants of :class:`~ctlib.verification.s3_soil_tool.dem2d.DemConfig`
and the field extrapolation of the wedge), ``run(config, params, seed) -> Result`` and a
:class:`Result` with :meth:`Result.summary` (every number chapter 16 quotes, units in the keys)
and :meth:`Result.frame` (the lab sweep). The models are
:mod:`~ctlib.verification.s3_soil_tool.dem2d` and :mod:`~ctlib.verification.s3_soil_tool.wedge`;
nothing is modelled here.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from ctlib import params as params_mod
from ctlib import validation
from ctlib.errors import ParameterError
from ctlib.params import ReferenceParams
from ctlib.rng import check_seed
from ctlib.verification.s3_soil_tool import dem2d, wedge

__all__ = ["DEFAULT_SEED", "Config", "Result", "run"]

DEFAULT_SEED = dem2d.DEFAULT_SEED


@dataclass(frozen=True)
class Config:
    """Setup of the chapter's 2-D study.

    Attributes
    ----------
    dem : DemConfig
        Constants of the 2-D DEM (bin, grains, contacts, blade pass).
    field_tine_width_m : float
        Width of the field tine of fig:f26(b) [m] (0.05).
    field_cohesion_pa : float
        Cohesion of the field wedge [Pa] (2110, chosen to give 2.3 kN at 40 cm, D-39).
    field_depth_m : float
        Depth of the paper's field extrapolation of the wedge [m] (0.40).
    field_curve_max_m : float
        Deepest point of the field-depth curves [m] (0.45).
    field_curve_points : int
        Points of the field-depth curves, from 0 to ``field_curve_max_m`` (91).
    """

    dem: dem2d.DemConfig = field(default_factory=dem2d.DemConfig)
    field_tine_width_m: float = wedge.FIELD_TINE_WIDTH_M
    field_cohesion_pa: float = wedge.FIELD_COHESION_PA
    field_depth_m: float = 0.40
    field_curve_max_m: float = 0.45
    field_curve_points: int = 91

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        if not isinstance(self.dem, dem2d.DemConfig):
            raise ParameterError(f"dem: got {type(self.dem).__name__}; a DemConfig is required")
        chk = validation.check_in_range
        chk("field_tine_width_m", self.field_tine_width_m, 0.005, 1.0, unit="m")
        chk("field_cohesion_pa", self.field_cohesion_pa, 0.0, 1e5, unit="Pa")
        chk("field_curve_max_m", self.field_curve_max_m, 0.05, 1.0, unit="m")
        chk("field_depth_m", self.field_depth_m, 0.01, self.field_curve_max_m, unit="m")
        chk("field_curve_points", self.field_curve_points, 10, 10_000)

    @classmethod
    def with_dem(cls, **overrides: Any) -> Config:
        """The default study with DEM constants overridden (the chapter's papermill knob).

        Raises
        ------
        ctlib.errors.ParameterError
            For a name that is not a field of ``DemConfig`` or a value out of its range.
        """
        known = set(dem2d.DemConfig.__dataclass_fields__)
        bad = sorted(set(overrides) - known)
        if bad:
            raise ParameterError(f"overrides: {bad} are not DemConfig fields ({sorted(known)})")
        return cls(dem=replace(dem2d.DemConfig(), **overrides))

    def field_depths_m(self) -> NDArray[np.float64]:
        """The depths of the field-depth curves [m]."""
        return np.linspace(0.0, self.field_curve_max_m, self.field_curve_points)


@dataclass(frozen=True, eq=False)
class Result:
    """The chapter's 2-D study at one configuration, seed and D497 reference draft."""

    config: Config
    seed: int
    d497_draft_n: float
    bed: dem2d.Bed
    sweep: pd.DataFrame
    runs: dict[float, dem2d.CutResult]

    def frame(self) -> pd.DataFrame:
        """The lab sweep: one row per tool and grain friction (dem2d.lab_sweep columns)."""
        return self.sweep.copy()

    def base(self) -> pd.DataFrame:
        """The rows of the sweep at the base grain friction."""
        s = self.sweep
        return s[np.isclose(s["friction"], self.config.dem.friction)].reset_index(drop=True)

    def field_curves(self) -> pd.DataFrame:
        """Wedge draft of the field tine against depth, cohesionless and with field cohesion.

        Columns ``depth_m``, ``lower_draft_n`` (c = 0) and ``cohesive_draft_n`` [N].
        """
        cfg = self.config
        depth = cfg.field_depths_m()
        return pd.DataFrame(
            {
                "depth_m": depth,
                "lower_draft_n": wedge.draft_n(depth, cfg.field_tine_width_m),
                "cohesive_draft_n": wedge.draft_n(
                    depth, cfg.field_tine_width_m, cohesion_pa=cfg.field_cohesion_pa
                ),
            }
        )

    def shown_table(self) -> pd.DataFrame:
        """The sweep as the chapter shows it (units in the column names, drafts as mean ± sd).

        Indexed by the tool and the grain friction μp (no row-number column).
        """
        s = self.sweep
        return pd.DataFrame(
            {
                "Tool (w × d)": [
                    f"{100 * w:.1f} × {100 * d:.0f} cm"
                    for w, d in zip(s["width_m"], s["depth_m"], strict=True)
                ],
                "μp": [f"{v:.1f}" for v in s["friction"]],
                "DEM draft [N]": [
                    f"{m:.1f} ± {sd:.1f}"
                    for m, sd in zip(s["dem_draft_n"], s["dem_draft_std_n"], strict=True)
                ],
                "Wedge c = 0 [N]": [f"{v:.2f}" for v in s["wedge_draft_n"]],
                "Wedge field c [N]": [f"{v:.2f}" for v in s["wedge_field_draft_n"]],
                "DEM disturbed [cm²]": [f"{1e4 * v:.1f}" for v in s["dem_disturbed_area_m2"]],
                "Wedge disturbed [cm²]": [f"{1e4 * v:.1f}" for v in s["wedge_disturbed_area_m2"]],
            }
        ).set_index(["Tool (w × d)", "μp"])

    def ours_columns(self) -> pd.DataFrame:
        """Our side of the paper comparison: columns ``Ours (DEM)`` and ``Ours (wedge)``.

        Rows: grains, bed bulk density, field wedge at the field depth, the tilth ratios.
        """
        s = self.summary()
        return pd.DataFrame(
            {
                "Ours (DEM)": [
                    f"{s['n_particles']} (2-D)",
                    f"{s['bulk_density_kg_per_m3']:,.0f}",
                    "–",
                    f"{s['dem_area_ratio']:.1f}",
                    f"{s['dem_draft_ratio']:.3f}",
                    f"{s['dem_per_area_ratio']:.2f}",
                ],
                "Ours (wedge)": [
                    "–",
                    "input",
                    f"{s['wedge_40_kn']:.2f}",
                    f"{s['wedge_area_ratio']:.1f}",
                    f"{s['wedge_draft_ratio']:.3f}",
                    f"{s['wedge_per_area_ratio']:.2f}",
                ],
            }
        )

    def gates(self) -> dict[str, bool]:
        """The D-39 trend gates (:func:`ctlib.verification.s3_soil_tool.dem2d.trends`)."""
        return dem2d.trends(self.sweep, self.config.dem.friction)

    def summary(self) -> dict[str, float | int | str]:
        """Every number chapter 16 quotes, units in the keys.

        Groups: the DEM setup (``bin_length_cm``, ``r_min_mm``, ``stiffness_kpa`` [kN/m per
        metre], ``dt_us``, ``speed_m_per_s`` ...); the bed (``n_particles``,
        ``bulk_density_kg_per_m3``, ``solid_frac``); the lab drafts of the shallow-narrow
        (``*_sn_*``), middle (``*_mid_*``) and deep-wide (``*_dw_*``) tools [N] and their tool
        sizes [cm]; the DEM over wedge ratio ranges (``over_*_ratio``); the field wedge
        (``cohesion_kpa``, ``wedge_40_kn``, ``crossing_cm``: depth at which the cohesive curve
        meets the D497 draft ``d497_kn``); the tilth ratios (``*_area_ratio``,
        ``*_draft_ratio``, ``*_per_area_ratio``, geometric ``scale_*ratio``), the disturbed
        depths ``h_*_cm`` and the gate counts (``n_gates_ok`` of ``n_gates``).
        """
        cfg, dcfg = self.config, self.config.dem
        s = self.sweep
        base = self.base()
        over_lower = base["dem_draft_n"] / base["wedge_draft_n"]
        over_field = base["dem_draft_n"] / base["wedge_field_draft_n"]
        mid_w, mid_d = dem2d.LAB_WIDTHS_M[1], dem2d.LAB_DEPTHS_M[1]
        mid = s[np.isclose(s["depth_m"], mid_d) & np.isclose(s["width_m"], mid_w)]
        mid = mid.set_index("friction")["dem_draft_n"].sort_index()
        sn = dem2d.tool_row(base, *dem2d.SHALLOW_NARROW, dcfg.friction)
        dw = dem2d.tool_row(base, *dem2d.DEEP_WIDE, dcfg.friction)
        curves = self.field_curves()
        w_f, c_f, d_f = cfg.field_tine_width_m, cfg.field_cohesion_pa, cfg.field_depth_m
        wedge_40_n = float(wedge.draft_n(d_f, w_f, cohesion_pa=c_f))
        wedge_40_lower_n = float(wedge.draft_n(d_f, w_f))
        crossing_m = float(
            np.interp(self.d497_draft_n, curves["cohesive_draft_n"], curves["depth_m"])
        )
        tilth = dem2d.tilth_comparison(s, dcfg.friction)
        gates = self.gates()
        below = sorted(set(base.loc[over_field < 1, "width_m"]))
        return {
            "n_particles": self.bed.n_particles,
            "bulk_density_kg_per_m3": self.bed.bulk_density_kg_per_m3,
            "solid_frac": self.bed.solid_fraction,
            "grain_density_kg_per_m3": dcfg.particle_density_kg_per_m3,
            "bin_length_cm": 100 * dcfg.bin_length_m,
            "bed_depth_cm": 100 * dcfg.bed_depth_m,
            "r_min_mm": 1e3 * dcfg.radius_min_m,
            "r_max_mm": 1e3 * dcfg.radius_max_m,
            "stiffness_kpa": dcfg.stiffness_n_per_m2 / 1e3,
            "restitution_ratio": dcfg.restitution,
            "friction_ratio": dcfg.friction,
            "friction_lo_ratio": dem2d.FRICTIONS[0],
            "friction_hi_ratio": dem2d.FRICTIONS[-1],
            "wall_friction_ratio": dcfg.wall_friction,
            "tool_friction_deg": dcfg.tool_friction_deg,
            "dt_us": 1e6 * dcfg.time_step_s(),
            "n_steps": self.runs[0.04].n_steps,
            "speed_m_per_s": dcfg.tool_speed_m_per_s,
            "travel_cm": 100 * dcfg.travel_m,
            "draft_sn_n": sn["dem_draft_n"],
            "draft_dw_n": dw["dem_draft_n"],
            "draft_mid_n": mid.loc[dcfg.friction],
            "draft_mu_lo_n": mid.iloc[0],
            "draft_mu_hi_n": mid.iloc[-1],
            "wedge_sn_n": sn["wedge_draft_n"],
            "wedge_dw_n": dw["wedge_draft_n"],
            "wedge_field_sn_n": sn["wedge_field_draft_n"],
            "wedge_field_dw_n": dw["wedge_field_draft_n"],
            "over_lower_min_ratio": over_lower.min(),
            "over_lower_max_ratio": over_lower.max(),
            "over_field_min_ratio": over_field.min(),
            "over_field_max_ratio": over_field.max(),
            "cohesion_kpa": c_f / 1e3,
            "field_width_cm": 100 * w_f,
            "wedge_40_kn": wedge_40_n / 1e3,
            "wedge_40_lower_kn": wedge_40_lower_n / 1e3,
            "depth_40_cm": 100 * d_f,
            "sn_width_cm": 100 * sn["width_m"],
            "sn_depth_cm": 100 * sn["depth_m"],
            "dw_width_cm": 100 * dw["width_m"],
            "dw_depth_cm": 100 * dw["depth_m"],
            "mid_width_cm": 100 * mid_w,
            "mid_depth_cm": 100 * mid_d,
            "scale_ratio": dw["width_m"] / sn["width_m"],
            "scale_sq_ratio": (dw["width_m"] / sn["width_m"]) ** 2,
            "scale_cube_ratio": (dw["width_m"] / sn["width_m"]) ** 3,
            "d497_kn": self.d497_draft_n / 1e3,
            "crossing_cm": 100 * crossing_m,
            **tilth,
            "h_sn_cm": 100 * self.runs[0.02].disturbed_depth_m,
            "h_dw_cm": 100 * self.runs[0.06].disturbed_depth_m,
            "n_gates_ok": sum(gates.values()),
            "n_tools": len(base),
            "n_below_field": int((over_field < 1).sum()),
            "below_field_widths": " and ".join(f"{100 * w:.1f} cm" for w in below) or "none",
            "n_gates": len(gates),
        }

    def headline(self) -> dict[str, float | int]:
        """The chapter's headline numbers (the ``report.headline`` table), units in the keys."""
        s = self.summary()
        return {
            "n_particles": s["n_particles"],
            "bulk_density_kg_per_m3": s["bulk_density_kg_per_m3"],
            "dem_draft_sn_n": s["draft_sn_n"],
            "dem_draft_mid_n": s["draft_mid_n"],
            "dem_draft_dw_n": s["draft_dw_n"],
            "wedge_lower_sn_n": s["wedge_sn_n"],
            "wedge_lower_dw_n": s["wedge_dw_n"],
            "wedge_field_40cm_kn": s["wedge_40_kn"],
            "crossing_depth_cm": s["crossing_cm"],
            "dem_area_ratio": s["dem_area_ratio"],
            "dem_draft_ratio": s["dem_draft_ratio"],
            "dem_per_area_ratio": s["dem_per_area_ratio"],
            "wedge_area_ratio": s["wedge_area_ratio"],
            "wedge_draft_ratio": s["wedge_draft_ratio"],
            "n_trend_gates_ok": s["n_gates_ok"],
        }


def run(
    config: Config | None = None,
    params: ReferenceParams | None = None,
    seed: int = DEFAULT_SEED,
) -> Result:
    """Pack the 2-D bed, run the lab sweep and the three base-friction passes.

    Parameters
    ----------
    config : Config, optional
        Setup (default :class:`Config`, the chapter's).
    params : ReferenceParams, optional
        Reference parameters; only ``draft_n`` is used, the D497 co-designed reference draft
        the field wedge is set against (default ``ctlib.params.reference()``).
    seed : int
        Bed seed (spec 20260413).

    Returns
    -------
    Result

    Raises
    ------
    ctlib.errors.ParameterError
        For a configuration that is not a :class:`Config` or a bad seed.
    """
    cfg = Config() if config is None else config
    if not isinstance(cfg, Config):
        raise ParameterError(f"config: got {type(cfg).__name__}; a Config is required")
    p = params_mod.reference() if params is None else params
    seed = check_seed(seed)
    bed = dem2d.pack_bed(cfg.dem, seed)
    sweep = dem2d.lab_sweep(cfg.dem, seed)
    runs = {d: dem2d.cut(d, None, cfg.dem, seed) for d in dem2d.LAB_DEPTHS_M}
    return Result(cfg, seed, float(p.draft_n), bed, sweep, runs)
