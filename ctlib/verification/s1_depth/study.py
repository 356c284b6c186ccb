"""S1 as one study: the cable checks and every closed-loop run of the depth-control chapter.

``run(config, params) -> Result`` evaluates the cable of :mod:`ctlib.verification.cable_model`
at the reference draft, builds the light carriage (with that cable's point stiffness) and the
heavy tractor of :mod:`ctlib.verification.s1_depth.model`, runs the three controllers through
the three disturbances and maps the PID carriage's stone strike over the (reserve x bandwidth)
grid of fig:f24. ``Config()`` holds the spec's values (models §22, decision D-40).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ctlib import params as params_mod
from ctlib.errors import ParameterError
from ctlib.rng import check_seed
from ctlib.validation import check_in_range, check_positive
from ctlib.verification import cable_model
from ctlib.verification.s1_depth import model

__all__ = ["CASES", "DEFAULT_SEED", "Config", "Result", "run"]

#: The study is deterministic; the seed is kept for the uniform face of the studies.
DEFAULT_SEED = 0

#: (label, controller) of the closed-loop comparison; the tractor runs without a controller.
CASES = (("carriage PID", "pid"), ("carriage MPC", "mpc"), ("heavy tractor", "none"))


@dataclass(frozen=True)
class Config:
    """Set-up of S1 (models §22): the numbers the chapter quotes about its runs.

    Attributes
    ----------
    reserve_n : float
        Steady down-pressure reserve N0 of the carriage, (0, 1e4]. [N]
    bandwidth_hz : float
        Actuator bandwidth of the carriage, (0, 200]. [Hz]
    carriage_damping_ratio, tractor_damping_ratio : float
        Damping ratios of the carriage's gauge wheel and of the tractor, [0, 2]. [-]
    energy_amplitude_m, energy_dt_s, energy_duration_s : float
        Free-vibration energy check: first-mode amplitude [m], Verlet step [s], run time [s].
    point_load_n : float
        Midspan load of the point-stiffness check. [N]
    dt_s : float
        Integration step of every closed-loop run, (0, 1e-3]. [s]
    run_duration_s : tuple of float
        Simulated time per disturbance, in the order of ``model.DISTURBANCES`` (the ramp needs
        its 5 s rise). [s]
    fast_bandwidth_hz, mid_bandwidth_hz : float
        Bandwidths at which the envelope's minimum reserve is read. [Hz]
    envelope_reserve_n, envelope_bandwidth_hz : tuple of float
        Grid of fig:f24. [N], [Hz]
    """

    reserve_n: float = 1600.0
    bandwidth_hz: float = 2.0
    carriage_damping_ratio: float = 0.25
    tractor_damping_ratio: float = 0.5
    energy_amplitude_m: float = 0.01
    energy_dt_s: float = 2e-5
    energy_duration_s: float = 5.0
    point_load_n: float = 1.0
    dt_s: float = 1e-4
    run_duration_s: tuple[float, float, float] = (3.0, 3.0, 6.0)
    fast_bandwidth_hz: float = 5.0
    mid_bandwidth_hz: float = 3.0
    envelope_reserve_n: tuple[float, ...] = tuple(model.ENVELOPE_RESERVE_N.tolist())
    envelope_bandwidth_hz: tuple[float, ...] = tuple(model.ENVELOPE_BANDWIDTH_HZ.tolist())

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""

        def scalar(name: str, lo: float, hi: float, unit: str, lo_incl: bool = False) -> None:
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | float | np.floating):
                raise ParameterError(f"{name}: expected a number in {unit or '-'}, got {value!r}")
            check_in_range(name, float(value), lo, hi, lower_inclusive=lo_incl, unit=unit)

        scalar("reserve_n", 0.0, 1e4, "N")
        scalar("bandwidth_hz", 0.0, 200.0, "Hz")
        scalar("carriage_damping_ratio", 0.0, 2.0, "", lo_incl=True)
        scalar("tractor_damping_ratio", 0.0, 2.0, "", lo_incl=True)
        scalar("energy_amplitude_m", 0.0, 1.0, "m")
        scalar("energy_dt_s", 0.0, 1e-3, "s")
        scalar("energy_duration_s", 0.0, 60.0, "s")
        scalar("point_load_n", 0.0, 1e3, "N")
        scalar("dt_s", 0.0, 1e-3, "s")
        scalar("fast_bandwidth_hz", 0.0, 200.0, "Hz")
        scalar("mid_bandwidth_hz", 0.0, 200.0, "Hz")
        if len(self.run_duration_s) != len(model.DISTURBANCES):
            raise ParameterError(
                f"run_duration_s: got {self.run_duration_s!r}; one duration per disturbance "
                f"{list(model.DISTURBANCES)} is required"
            )
        check_in_range("run_duration_s", np.asarray(self.run_duration_s), 0.0, 60.0, unit="s")
        for name in ("envelope_reserve_n", "envelope_bandwidth_hz"):
            grid = np.asarray(getattr(self, name), dtype=float)
            if grid.ndim != 1 or grid.size == 0:
                raise ParameterError(f"{name}: a non-empty 1-D grid is required, got {grid!r}")
            check_positive(name, grid, unit="N" if name.endswith("_n") else "Hz")

    def durations_s(self) -> dict[str, float]:
        """Simulated time per disturbance [s]."""
        return dict(zip(model.DISTURBANCES, self.run_duration_s, strict=True))


@dataclass(frozen=True)
class Result:
    """Everything the S1 chapter shows: cable checks, plants, runs and the envelope."""

    config: Config
    tension_n: float
    sag: dict[str, float]
    frequency: dict[str, float]
    energy: dict[str, float]
    stiffness: dict[str, float]
    stiffness_sagged: dict[str, float]
    carriage: model.DepthPlant
    tractor: model.DepthPlant
    runs: dict[tuple[str, str], model.DepthResult] = field(repr=False)
    envelope: model.Envelope = field(repr=False)

    def reserve_for_bandwidth_n(self, bandwidth_hz: float) -> float:
        """Smallest envelope reserve without lift-off at this and every faster bandwidth [N]."""
        return model.minimum_reserve_n(self.envelope, bandwidth_hz)

    def frame(self) -> pd.DataFrame:
        """One row per (controller, disturbance) run.

        Peak ``|z|`` [mm], lift-off [s], lowest gauge-wheel force [kN] and largest actuator force [kN].
        """
        rows = [
            {
                "controller": label,
                "disturbance": kind,
                "peak_error_mm": 1e3 * float(res.peak_error_m),
                "liftoff_s": float(res.liftoff_s),
                "min_contact_kn": float(res.min_contact_n) / 1e3,
                "max_actuator_kn": float(res.actuator_max_n) / 1e3,
            }
            for (label, kind), res in self.runs.items()
        ]
        return pd.DataFrame(rows).set_index(["controller", "disturbance"])

    def cable_checks_frame(self) -> pd.DataFrame:
        """The four cable checks against the paper's gates.

        The energy drift is round-off level (about 3e-6 %) and its trailing digits differ between
        CPUs, so it is given to one significant digit.
        """
        drift = float(f"{self.energy['drift_pct']:.1g}")
        return pd.DataFrame(
            {
                "check": [
                    "sag vs catenary",
                    "first frequency vs taut string",
                    "energy drift, free vibration",
                    "midspan point stiffness",
                ],
                "ours": [
                    self.sag["error_pct"],
                    self.frequency["error_pct"],
                    drift,
                    self.stiffness["stiffness_n_per_m"],
                ],
                "unit": ["%", "%", "%", "N/m"],
                "paper": ["0.0", "0.03", "0.008", "≈144 (4T/L)"],
                "gate": ["< 0.1 %", "≤ 0.05 %", "≤ 0.01 %", "±2 %"],
            }
        ).set_index("check")

    def comparison_frame(self) -> pd.DataFrame:
        """Our headline values next to the paper's, as text."""
        s = self.summary()
        return pd.DataFrame(
            {
                "quantity": [
                    "tractor peak error, stone [mm]",
                    "tractor wheel force [kN]",
                    "carriage PID peak error, stone [mm]",
                    "lift-off, stone [s]",
                    "reserve for no lift-off at ≥ 5 Hz [kN]",
                    "worst error, all runs [mm]",
                ],
                "ours": [
                    f"{s['tr_peak_mm']:.2f}",
                    f"{s['tr_nmin_kn']:.2f}-{s['tr_nmax_kn']:.2f}",
                    f"{s['pid_peak_mm']:.2f}",
                    f"{s['pid_lift_s']:.3f}",
                    f"{s['n0_5hz_kn']:.3f}",
                    f"{s['worst_mm']:.2f}",
                ],
                "paper": ["0.4", "≈5.7", "5.6", "≤ 0.15", "≈1.75", "within ±20"],
            }
        ).set_index("quantity")

    def summary(self) -> dict[str, float | int]:
        """Every number the S1 chapter quotes, units in the keys.

        Groups: the cable (``span_m`` ... ``k_ratio``: geometry, the four checks and their
        settings), the carriage and tractor plants (``mass_kg`` ... ``zeta_tractor_ratio``),
        the disturbances (``onset_s`` ... ``ramp_s``), the runs (``pid_peak_mm`` ...
        ``worst_mm``, ``within_tol_frac``) and the envelope (``n0_5hz_kn`` ... ``n_env_cells``).
        """
        cfg = self.config
        plant_c = self.carriage.arrays()
        plant_t = self.tractor.arrays()
        mpc = model.MPCSettings()
        k_gauge = float(plant_c["gauge_stiffness_n_per_m"])
        peaks_m = np.array([float(r.peak_error_m) for r in self.runs.values()])
        pid = self.runs["carriage PID", "stone"]
        mpc_run = self.runs["carriage MPC", "stone"]
        tractor = self.runs["heavy tractor", "stone"]
        env = self.envelope
        return {
            "span_m": cable_model.CABLE_SPAN_M,
            "n_segments": cable_model.CABLE_SEGMENTS,
            "ea_mn": cable_model.CABLE_EA_N / 1e6,
            "mu_kg_per_m": cable_model.CABLE_MASS_KG_PER_M,
            "tension_n": self.tension_n,
            "sag_mm": 1e3 * self.sag["sag_lumped_m"],
            "sag_catenary_mm": 1e3 * self.sag["sag_catenary_m"],
            "sag_err_pct": self.sag["error_pct"],
            "f1_hz": self.frequency["f_string_hz"],
            "f_lumped_hz": self.frequency["f_lumped_hz"],
            "f_err_pct": self.frequency["error_pct"],
            "f_sag_hz": self.frequency["f_sagged_hz"],
            "irvine_lambda2_ratio": self.frequency["irvine_lambda2"],
            # round-off level; its trailing digits differ between CPUs, so one significant digit
            "drift_pct": float(f"{self.energy['drift_pct']:.1g}"),
            "cfl_us": 1e6 * self.energy["axial_cfl_s"],
            "amp_cm": 1e2 * cfg.energy_amplitude_m,
            "energy_dur_s": cfg.energy_duration_s,
            "energy_dt_us": 1e6 * self.energy["dt_s"],
            "load_n": cfg.point_load_n,
            "k_cable_n_per_m": self.stiffness["stiffness_n_per_m"],
            "k_cable_sag_n_per_m": self.stiffness_sagged["stiffness_n_per_m"],
            "gauge_stiffness_n_per_m": k_gauge,
            "k_ratio": k_gauge / self.stiffness["stiffness_n_per_m"],
            "mass_kg": float(plant_c["mass_kg"]),
            "reserve_kn": cfg.reserve_n / 1e3,
            "bw_hz": cfg.bandwidth_hz,
            "delta0_mm": 1e3 * cfg.reserve_n / k_gauge,
            "c_g_ns_per_m": float(plant_c["gauge_damping_ns_per_m"]),
            "zeta_carriage_ratio": cfg.carriage_damping_ratio,
            "rate_kn_per_s": model.ACTUATOR_RATE_N_PER_S / 1e3,
            "umax_kn": model.ACTUATOR_MAX_N / 1e3,
            "mpc_dt_ms": 1e3 * mpc.sample_s,
            "n_mpc_horizon": mpc.horizon,
            "n_mpc_iter": mpc.max_iterations,
            "tr_mass_t": float(plant_t["mass_kg"]) / 1e3,
            "zeta_tractor_ratio": cfg.tractor_damping_ratio,
            "tr_load_kn": float(plant_t["reserve_n"]) / 1e3,
            "onset_s": model.ONSET_S,
            "stone_kn": model.STONE_PEAK_N / 1e3,
            "stone_s": model.STONE_DURATION_S,
            "hardpan_kn": model.HARDPAN_N / 1e3,
            "ramp_kn": model.RAMP_N / 1e3,
            "ramp_s": model.RAMP_DURATION_S,
            "sim_dt_ms": 1e3 * cfg.dt_s,
            "tol_mm": 1e3 * model.DEPTH_TOLERANCE_M,
            "pid_peak_mm": 1e3 * float(pid.peak_error_m),
            "pid_lift_s": float(pid.liftoff_s),
            "pid_lift_ms": 1e3 * float(pid.liftoff_s),
            "mpc_peak_mm": 1e3 * float(mpc_run.peak_error_m),
            "mpc_lift_ms": 1e3 * float(mpc_run.liftoff_s),
            "mpc_min_n": float(mpc_run.min_contact_n),
            "tr_peak_mm": 1e3 * float(tractor.peak_error_m),
            "tr_lift_s": float(tractor.liftoff_s),
            "tr_nmin_kn": float(tractor.min_contact_n) / 1e3,
            "tr_nmax_kn": float(tractor.max_contact_n) / 1e3,
            "hp_pid_mm": 1e3 * float(self.runs["carriage PID", "hardpan"].peak_error_m),
            "ramp_pid_mm": 1e3 * float(self.runs["carriage PID", "ramp"].peak_error_m),
            "worst_mm": 1e3 * float(peaks_m.max()),
            "within_tol_frac": float(np.mean(peaks_m <= model.DEPTH_TOLERANCE_M)),
            "n_runs": len(self.runs),
            "fast_hz": cfg.fast_bandwidth_hz,
            "mid_hz": cfg.mid_bandwidth_hz,
            "n0_5hz_kn": self.reserve_for_bandwidth_n(cfg.fast_bandwidth_hz) / 1e3,
            "n0_3hz_kn": self.reserve_for_bandwidth_n(cfg.mid_bandwidth_hz) / 1e3,
            "env_max_mm": 1e3 * float(env.peak_error_m.max()),
            "n_env_cells": int(env.liftoff_s.size),
        }

    def headline(self) -> dict[str, float]:
        """The chapter's headline numbers (the last table of the chapter)."""
        s = self.summary()
        return {
            "sag_error_pct": s["sag_err_pct"],
            "frequency_error_pct": s["f_err_pct"],
            "energy_drift_pct": s["drift_pct"],
            "cable_stiffness_n_per_m": s["k_cable_n_per_m"],
            "tractor_peak_error_mm": s["tr_peak_mm"],
            "tractor_min_contact_kn": s["tr_nmin_kn"],
            "pid_peak_error_mm": s["pid_peak_mm"],
            "pid_liftoff_s": s["pid_lift_s"],
            "mpc_peak_error_mm": s["mpc_peak_mm"],
            "hardpan_pid_peak_mm": s["hp_pid_mm"],
            "reserve_5hz_kn": s["n0_5hz_kn"],
            "reserve_3hz_kn": s["n0_3hz_kn"],
            "envelope_max_error_mm": s["env_max_mm"],
        }


def run(
    config: Config | None = None,
    params: params_mod.ReferenceParams | None = None,
    seed: int = DEFAULT_SEED,
) -> Result:
    """Run S1: the cable checks at the draft, nine closed-loop runs and the envelope.

    Parameters
    ----------
    config : Config, optional
        Set-up (default: the spec's).
    params : ReferenceParams, optional
        Reference parameters (default ``params.reference()``): the draft sets the cable
        tension, the carriage mass the plant.
    seed : int
        Unused (S1 is deterministic); kept for the uniform face of the studies.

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
    tension_n = float(p.draft_n)  # the cable runs at the draft load
    sag = cable_model.cable_sag_check(tension_h_n=tension_n)
    freq = cable_model.cable_frequency_check(tension_h_n=tension_n)
    energy = cable_model.cable_energy_check(
        cfg.energy_amplitude_m, cfg.energy_dt_s, cfg.energy_duration_s
    )
    stiff = cable_model.cable_point_stiffness(
        cfg.point_load_n, tension_h_n=tension_n, gravity=False
    )
    stiff_sag = cable_model.cable_point_stiffness(cfg.point_load_n, tension_h_n=tension_n)
    carriage = model.carriage_plant(
        cfg.reserve_n,
        cfg.bandwidth_hz,
        mass_kg=float(p.carriage_mass_kg),
        damping_ratio=cfg.carriage_damping_ratio,
        cable_stiffness_n_per_m=stiff["stiffness_n_per_m"],
    )
    tractor = model.tractor_plant(damping_ratio=cfg.tractor_damping_ratio)
    plants = {"pid": carriage, "mpc": carriage, "none": tractor}
    durations = cfg.durations_s()
    runs = {
        (label, kind): model.simulate(
            plants[ctl], kind, ctl, duration_s=durations[kind], dt_s=cfg.dt_s
        )
        for label, ctl in CASES
        for kind in model.DISTURBANCES
    }
    env = model.envelope(
        np.asarray(cfg.envelope_reserve_n), np.asarray(cfg.envelope_bandwidth_hz), dt_s=cfg.dt_s
    )
    return Result(cfg, tension_n, sag, freq, energy, stiff, stiff_sag, carriage, tractor, runs, env)
