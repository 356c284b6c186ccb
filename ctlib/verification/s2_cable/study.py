"""S2 as one study: snap-back, the transverse wave check, fatigue, replacement and wind.

``run(config, params) -> Result`` evaluates every sub-model of
:mod:`ctlib.verification.s2_cable.model` on the three 8 mm ropes at the reference span and
draft; the wave check and the wave speeds come from the one cable model of S1 and S2
(:mod:`ctlib.verification.cable_model`). ``Config()`` holds the spec's values (models §23,
decision D-41).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ctlib import economics
from ctlib import params as params_mod
from ctlib.errors import ParameterError
from ctlib.physics.cables import DESIGN_CABLE, Cable, cable, cable_ids, cable_table
from ctlib.physics.catenary import taut_string_frequency_hz
from ctlib.rng import check_seed
from ctlib.validation import check_in_range
from ctlib.verification import cable_model
from ctlib.verification.s2_cable import model

__all__ = ["DEFAULT_SEED", "Config", "Result", "run"]

#: The study is deterministic; the seed is kept for the uniform face of the studies.
DEFAULT_SEED = 0


@dataclass(frozen=True)
class Config:
    """Set-up of S2 (models §23): the numbers the chapter quotes about its checks.

    Attributes
    ----------
    comparator_cable_id : str
        The steel rope set against the design rope.
    wave_dx_m, wave_courant, wave_distance_m, wave_pulse_width_m : float
        Transverse wave check: grid spacing [m], Courant number [-], probe separation [m],
        Gaussian pulse width [m] (:func:`ctlib.verification.cable_model.wave_check`).
    sweep_tension_n : tuple of float
        Tension sweep of fig:f25a: first, last value [N] and number of points.
    sweep_sheave_ratio : tuple of float
        Sheave-ratio sweep of fig:f25b: first, last value [-] and number of points.
    """

    comparator_cable_id: str = "steel_6x19_iwrc_8mm"
    wave_dx_m: float = 0.05
    wave_courant: float = 0.5
    wave_distance_m: float = 20.0
    wave_pulse_width_m: float = 1.0
    sweep_tension_n: tuple[float, float, int] = (500.0, 15000.0, 120)
    sweep_sheave_ratio: tuple[float, float, int] = (10.0, 40.0, 121)

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        if self.comparator_cable_id not in cable_ids():
            raise ParameterError(
                f"comparator_cable_id: unknown rope {self.comparator_cable_id!r}; known ropes "
                f"are {list(cable_ids())}"
            )
        for name, lo, hi, unit in (
            ("wave_dx_m", 0.0, 10.0, "m"),
            ("wave_courant", 0.0, 1.0, ""),
            ("wave_distance_m", 0.0, 1e3, "m"),
            ("wave_pulse_width_m", 0.0, 1e2, "m"),
        ):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | float | np.floating):
                raise ParameterError(f"{name}: expected a number in {unit or '-'}, got {value!r}")
            check_in_range(name, float(value), lo, hi, lower_inclusive=False, unit=unit)
        for name, unit in (("sweep_tension_n", "N"), ("sweep_sheave_ratio", "")):
            lo, hi, n = getattr(self, name)
            if not isinstance(n, int) or isinstance(n, bool) or n < 2 or not 0 < lo < hi:
                raise ParameterError(
                    f"{name}: got {getattr(self, name)!r}; (first > 0, last > first, "
                    f"points >= 2) is required{f' [{unit}]' if unit else ''}"
                )

    def tension_grid_n(self) -> np.ndarray:
        """Tension sweep of fig:f25a [N]."""
        lo, hi, n = self.sweep_tension_n
        return np.linspace(lo, hi, n)

    def sheave_ratio_grid(self) -> np.ndarray:
        """Sheave-ratio sweep of fig:f25b [-]."""
        lo, hi, n = self.sweep_sheave_ratio
        return np.linspace(lo, hi, n)


@dataclass(frozen=True)
class Result:
    """Everything the S2 chapter shows."""

    config: Config
    span_m: float
    draft_n: float
    horizon_yr: int
    snap: pd.DataFrame = field(repr=False)
    wave: cable_model.WaveCheck
    bends_per_yr: float
    replacement: pd.DataFrame = field(repr=False)
    npv_lines: dict[str, dict[str, float]]
    npv_reference_eur: float
    galloping_band_m_s: tuple[float, float]
    winds: pd.DataFrame = field(repr=False)
    viv_modes: np.ndarray = field(repr=False)

    @property
    def design(self) -> Cable:
        """The design rope."""
        return cable(DESIGN_CABLE)

    @property
    def steel(self) -> Cable:
        """The comparator rope."""
        return cable(self.config.comparator_cable_id)

    def frame(self) -> pd.DataFrame:
        """Snap-back of each rope at its rated working load (``model.snap_back_table``)."""
        return self.snap

    def snap_back_curves(self) -> pd.DataFrame:
        """Recoil velocity, exclusion radius and energy over the tension sweep (fig:f25a)."""
        return model.snap_back_curves(self.config.tension_grid_n(), self.span_m)

    def fatigue_life_grid_yr(self) -> np.ndarray:
        """Fatigue life of every rope (rows, table order) over the sheave sweep (fig:f25b) [yr]."""
        return np.asarray(
            model.fatigue_life_yr(
                self.config.sheave_ratio_grid()[None, :],
                model.FATIGUE_LOAD_N,
                cable_table()["mbl_n"].to_numpy()[:, None],
                self.bends_per_yr,
            )
        )

    def galloping_tension_n(self, onset_m_s: float) -> float:
        """Tension at which the lower end of the galloping band would reach ``onset_m_s`` [N].

        The onset speed grows as sqrt(T).
        """
        lo = self.galloping_band_m_s[0]
        return float(model.GALLOPING_TENSIONS_N[0] * (onset_m_s / lo) ** 2)

    def summary(self) -> dict[str, float | int | str]:
        """Every number the S2 chapter quotes, units in the keys.

        Groups: snap-back (``v_dy_m_s`` ... ``injury_t_dy_kn``), the wave check (``wave_*``),
        fatigue (``bends_per_yr`` ... ``fatigue_ratio_st``), replacement and NPV
        (``uv_yr`` ... ``pb_st_yr``) and wind (``gal_lo_m_s`` ... ``gal_t_hi_kn``).
        ``governing_dy`` names what ends the design rope's life (text).
        ``dy`` is the design rope (Dyneema), ``st`` the steel comparator, ``sp`` Spectra.
        """
        design, steel = self.design, self.steel
        dy, st, snap, repl = design.id, steel.id, self.snap, self.replacement
        npv_dy, npv_st = self.npv_lines["dyneema"], self.npv_lines["steel"]
        wave, bends = self.wave, self.bends_per_yr
        gal_lo, gal_hi = self.galloping_band_m_s
        winds = self.winds["wind_m_s"]
        return {
            "span_m": self.span_m,
            "v_dy_m_s": float(snap.loc[dy, "velocity_m_s"]),
            "v_st_m_s": float(snap.loc[st, "velocity_m_s"]),
            "v_sp_m_s": float(snap.loc["uhmwpe_spectra_8mm", "velocity_m_s"]),
            "wl_dy_kn": float(snap.loc[dy, "working_load_n"]) / 1e3,
            "wl_st_kn": float(snap.loc[st, "working_load_n"]) / 1e3,
            "wl_frac_pct": 100 * design.rated_working_load_n / design.mbl_n,
            "e_dy_j": float(snap.loc[dy, "energy_j"]),
            "e_st_j": float(snap.loc[st, "energy_j"]),
            "r_dy_m": float(snap.loc[dy, "radius_m"]),
            "r_st_m": float(snap.loc[st, "radius_m"]),
            "c_axial_dy_m_s": float(snap.loc[dy, "wave_speed_m_s"]),
            "injury_j": model.INJURY_THRESHOLD_J,
            "injury_t_dy_kn": float(snap.loc[dy, "injury_tension_n"]) / 1e3,
            "draft_n": self.draft_n,
            "wave_c_m_s": wave.analytic_m_s,
            "wave_meas_m_s": wave.measured_m_s,
            "wave_err_pct": wave.error_pct,
            "n_wave_cells": wave.n_cells,
            "n_wave_steps": wave.n_steps,
            "wave_dist_m": wave.distance_m,
            "n_cells_per_width": wave.pulse_width_m / wave.dx_m,
            "bends_per_yr": bends,
            "rounds_per_yr": bends / model.BENDS_PER_ROUND,
            "n_bends_per_round": model.BENDS_PER_ROUND,
            "fat_load_kn": model.FATIGUE_LOAD_N / 1e3,
            "fat_load_pct": 100 * model.FATIGUE_LOAD_N / design.mbl_n,
            "draft_pct": 100 * self.draft_n / design.mbl_n,
            "design_sheave_ratio": model.FATIGUE_DESIGN_RATIO,
            "life_dy_yr": float(repl.loc[dy, "fatigue_life_yr"]),
            "life_st_yr": float(repl.loc[st, "fatigue_life_yr"]),
            "fatigue_ratio_dy": float(
                model.sheave_ratio_for_life(
                    repl.loc[dy, "uv_interval_yr"], model.FATIGUE_LOAD_N, design.mbl_n, bends
                )
            ),
            "fatigue_ratio_st": float(
                model.sheave_ratio_for_life(
                    repl.loc[st, "uv_interval_yr"], model.FATIGUE_LOAD_N, steel.mbl_n, bends
                )
            ),
            "uv_yr": float(repl.loc[dy, "uv_interval_yr"]),
            "interval_dy_yr": float(repl.loc[dy, "interval_yr"]),
            "governing_dy": str(repl.loc[dy, "governing"]),
            "cost_dy_eur_per_yr": float(repl.loc[dy, "eur_per_yr"]),
            "cost_st_eur_per_yr": float(repl.loc[st, "eur_per_yr"]),
            "eur_per_m_dy": float(repl.loc[dy, "eur_per_m"]),
            "eur_per_m_st": float(repl.loc[st, "eur_per_m"]),
            "set_m": model.REPLACEMENT_SET_LENGTH_M,
            "co2_dy_kg_per_yr": float(repl.loc[dy, "kg_co2e_per_yr"]),
            "co2_st_kg_per_yr": float(repl.loc[st, "kg_co2e_per_yr"]),
            "horizon_yr": self.horizon_yr,
            "npv_ref_eur": self.npv_reference_eur,
            "npv_dy_eur": npv_dy["npv_eur"],
            "npv_st_eur": npv_st["npv_eur"],
            "npv_drop_dy_pct": 100 * (1 - npv_dy["npv_eur"] / self.npv_reference_eur),
            "pb_dy_yr": npv_dy["payback_yr"],
            "pb_st_yr": npv_st["payback_yr"],
            "gal_lo_m_s": gal_lo,
            "gal_hi_m_s": gal_hi,
            "gal_t_lo_kn": model.GALLOPING_TENSIONS_N[0] / 1e3,
            "gal_t_hi_kn": model.GALLOPING_TENSIONS_N[1] / 1e3,
            "ice_mm": model.ICE_THICKNESS_M * 1e3,
            "iced_mass_kg_per_m": float(model.iced_mass_kg_per_m()),
            "damping_ratio": model.STRUCTURAL_DAMPING,
            "den_hartog_ratio": model.DEN_HARTOG_COEFF,
            "strouhal_ratio": model.STROUHAL,
            "wind_min_m_s": float(winds.min()),
            "wind_max_m_s": float(winds.max()),
            "n_site_months": len(winds),
            "f1_hz": float(
                taut_string_frequency_hz(self.draft_n, design.mass_kg_per_m, self.span_m)
            ),
            "viv_lo_ratio": float(self.viv_modes.min()),
            "viv_hi_ratio": float(self.viv_modes.max()),
        }

    def headline(self) -> dict[str, float]:
        """The chapter's headline numbers (the last table of the chapter)."""
        s = self.summary()
        return {
            "snap_back_dyneema_m_s": s["v_dy_m_s"],
            "snap_back_steel_m_s": s["v_st_m_s"],
            "exclusion_radius_dyneema_m": s["r_dy_m"],
            "exclusion_radius_steel_m": s["r_st_m"],
            "stored_energy_dyneema_j": s["e_dy_j"],
            "wave_error_pct": s["wave_err_pct"],
            "fatigue_life_dyneema_yr": s["life_dy_yr"],
            "bends_per_yr": s["bends_per_yr"],
            "npv_with_dyneema_line_eur": s["npv_dy_eur"],
            "cable_co2_steel_kg_per_yr": s["co2_st_kg_per_yr"],
            "galloping_onset_low_m_s": s["gal_lo_m_s"],
            "galloping_onset_high_m_s": s["gal_hi_m_s"],
        }


def run(
    config: Config | None = None,
    params: params_mod.ReferenceParams | None = None,
    seed: int = DEFAULT_SEED,
) -> Result:
    """Run S2 at a parameter set (default the reference).

    Parameters
    ----------
    config : Config, optional
        Set-up (default: the spec's).
    params : ReferenceParams, optional
        Reference parameters: the span, the draft (the wave check's and the wind modes'
        tension), the throughput (bends per year) and the economics.
    seed : int
        Unused (S2 is deterministic); kept for the uniform face of the studies.

    Returns
    -------
    Result
    """
    check_seed(seed)  # validated for the uniform face, not used
    cfg = Config() if config is None else config
    if not isinstance(cfg, Config):
        raise ParameterError(f"config: got {type(cfg).__name__}; a Config is required")
    p = params_mod.reference() if params is None else params
    if not isinstance(p, params_mod.ReferenceParams):
        raise ParameterError(f"params: got {type(p).__name__}; a ReferenceParams is required")
    span_m, draft_n = float(p.span_m), float(p.draft_n)
    winds = model.site_month_winds()
    return Result(
        config=cfg,
        span_m=span_m,
        draft_n=draft_n,
        horizon_yr=int(p.horizon_yr),
        snap=model.snap_back_table(span_m),
        wave=cable_model.wave_check(
            draft_n,
            dx_m=cfg.wave_dx_m,
            courant=cfg.wave_courant,
            distance_m=cfg.wave_distance_m,
            pulse_width_m=cfg.wave_pulse_width_m,
        ),
        bends_per_yr=float(model.bends_per_year(p)),
        replacement=model.replacement_table(p=p),
        npv_lines={k: model.npv_with_cable_line(k) for k in ("dyneema", "steel")},
        npv_reference_eur=float(economics.npv_replacement_eur(p)),
        galloping_band_m_s=model.galloping_band(),
        winds=winds,
        viv_modes=np.asarray(
            model.viv_modes(winds["wind_m_s"].to_numpy(), draft_n, span_m=span_m), dtype=float
        ),
    )
