"""The stored S3 sweep (``data/dem3d/``) read back as a record, and the tables of chapter 16.

``python -m ctlib.verification.s3_soil_tool.sweep`` writes ``runs.csv``, ``bed.csv`` and
``manifest.json`` (see :mod:`.sweep`). :func:`load` reads them into a frozen
:class:`Artefact` whose :meth:`Artefact.summary` holds every number chapter 16 quotes about
the 3-D run (units in the keys); nothing here recomputes a pass: the drafts, areas and bed
statistics are the stored ones, and the ratios and gates are those of
:func:`~ctlib.verification.s3_soil_tool.study.tilth_comparison` and
:func:`~ctlib.verification.s3_soil_tool.study.trends` applied to the stored table.

Also here: the engine comparison of the prototypes (``data/dem_engine_prototypes.csv``),
the validation cases computed live (:func:`validation_frame`, :func:`validation_summary`)
and the chapter's summary that puts the 3-D artefact beside the 2-D slice
(:func:`chapter_summary`); the claims table beside the paper is the audit's
(:func:`ctlib.audit.dem.claims_frame`).
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np
import pandas as pd

from ctlib.data import data_path, read_table
from ctlib.errors import DataFileError, ParameterError
from ctlib.verification.s3_soil_tool import lab2d, study

__all__ = [
    "ARTEFACT_DIR",
    "LEGACY_GRAVITY_M_S2",
    "PROTOTYPES_FILE",
    "Artefact",
    "chapter_summary",
    "engine_comparison",
    "engine_summary",
    "load",
    "validation_frame",
    "validation_summary",
    "validation_table",
]

#: Folder of the stored sweep inside the data folder.
ARTEFACT_DIR = "dem3d"
#: The engine prototypes' measurements (the engine decision).
PROTOTYPES_FILE = "dem_engine_prototypes.csv"
#: Gravity of a sweep whose manifest predates the ``gravity_m_per_s2`` field: such sweeps
#: were computed with 9.81 m/s² (the engine's constant until then). [m/s²]
LEGACY_GRAVITY_M_S2 = 9.81

RUN_COLUMNS = study.RUN_COLUMNS
BED_COLUMNS = (
    "n_particles",
    "bulk_density_kg_per_m3",
    "solid_fraction",
    "core_solid_fraction",
    "time_step_s",
    "pack_wall_time_s",
)
MANIFEST_KEYS = (
    "complete",
    "runs_done",
    "runs_planned",
    "engine",
    "engine_version",
    "config_sha256_16",
    "config",
    "seed",
    "wall_time_s",
    "written_utc",
    "command",
)


def _list_text(values: tuple[float, ...], scale: float, fmt: str) -> str:
    """``"1.5, 3.0 and 4.5"`` for a tuple of values times ``scale``."""
    items = [format(scale * v, fmt) for v in values]
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


@dataclass(frozen=True, eq=False)
class Artefact:
    """A stored S3 sweep: its configuration, manifest, passes and bed (read-only).

    Attributes
    ----------
    path : Path
        The folder read.
    config : study.Config
        The configuration the sweep ran (rebuilt from the manifest).
    seed : int
        Bed seed of the sweep.
    manifest : Mapping
        ``manifest.json`` as read (read-only view).
    runs : pandas.DataFrame
        ``runs.csv``: one row per pass (the columns of
        :meth:`ctlib.verification.s3_soil_tool.study.Result.frame`).
    bed : Mapping
        The one row of ``bed.csv`` (read-only view).
    """

    path: Path
    config: study.Config
    seed: int
    manifest: Mapping[str, Any]
    runs: pd.DataFrame
    bed: Mapping[str, float]

    @property
    def complete(self) -> bool:
        """Whether the sweep holds every planned pass."""
        return bool(self.manifest["complete"])

    def frame(self) -> pd.DataFrame:
        """The stored passes (a copy), one row per blade pass."""
        return self.runs.copy()

    def base(self) -> pd.DataFrame:
        """The passes at the base particle friction."""
        r = self.runs
        return r[np.isclose(r["friction"], self.config.friction)].reset_index(drop=True)

    def shown_table(self) -> pd.DataFrame:
        """The passes as chapter 16 shows them (units in the column names)."""
        r = self.runs
        return pd.DataFrame(
            {
                "Tool (w × d) [cm]": [
                    f"{100 * w:.1f} × {100 * d:.0f}"
                    for w, d in zip(r["width_m"], r["depth_m"], strict=True)
                ],
                "μp": [f"{v:.1f}" for v in r["friction"]],
                "DEM draft [N]": [
                    f"{m:.2f} ± {sd:.2f}"
                    for m, sd in zip(r["dem_draft_n"], r["dem_draft_std_n"], strict=True)
                ],
                "Wedge c = 0 [N]": [f"{v:.2f}" for v in r["wedge_draft_n"]],
                "Wedge field c [N]": [f"{v:.2f}" for v in r["wedge_field_draft_n"]],
                "DEM / wedge c = 0": [f"{v:.1f}" for v in r["dem_draft_n"] / r["wedge_draft_n"]],
                "DEM disturbed [cm²]": [f"{1e4 * v:.1f}" for v in r["dem_disturbed_area_m2"]],
                "Wedge disturbed [cm²]": [f"{1e4 * v:.1f}" for v in r["wedge_disturbed_area_m2"]],
                "Spheres": [f"{int(v):,}" for v in r["n_particles"]],
                "Wall time [min]": [f"{v / 60:.1f}" for v in r["wall_time_s"]],
            }
        )

    def provenance_table(self) -> pd.DataFrame:
        """When and how the sweep was made, from its manifest (one column ``Value``)."""
        m = self.manifest
        default_hash = study.Config().digest()
        rows = {
            "Engine": m["engine"],
            "Engine version": m["engine_version"],
            "Python": m.get("python", "–"),
            "Written (UTC)": m["written_utc"],
            "Command": m["command"],
            "Worker processes": str(m.get("jobs", 1)),
            "Bed seed": str(m["seed"]),
            "Passes": f"{m['runs_done']} of {m['runs_planned']}",
            "Wall time [min]": f"{float(m['wall_time_s']) / 60:.1f}",
            "Configuration hash": m["config_sha256_16"],
            "Library default Config() hash": default_hash,
        }
        return pd.DataFrame(
            {"Value": [str(v) for v in rows.values()]}, index=pd.Index(list(rows), name="Manifest")
        )

    def gates(self) -> dict[str, bool]:
        """The D-39 trend gates of the stored passes (:func:`~ctlib.verification.s3_soil_tool.study.trends`)."""
        return study.trends(self.runs, self.config)

    def headline(self) -> dict[str, float | int]:
        """The chapter's headline numbers (the ``report.headline`` table), units in the keys."""
        s = self.summary()
        keys = (
            "n_particles",
            "bulk_density_kg_per_m3",
            "solid_frac",
            "draft_sn_n",
            "draft_mid_n",
            "draft_dw_n",
            "draft_mu_lo_n",
            "draft_mu_hi_n",
            "wedge_sn_n",
            "wedge_dw_n",
            "dem_area_ratio",
            "dem_draft_ratio",
            "dem_per_area_ratio",
            "wedge_area_ratio",
            "wedge_draft_ratio",
            "n_gates_ok",
        )
        return {k: s[k] for k in keys}  # type: ignore[misc]

    def summary(self) -> dict[str, float | int | str]:
        """Every number chapter 16 quotes about the 3-D sweep, units in the keys.

        Groups: provenance (``engine``, ``engine_version``, ``seed``, ``wall_time_min``,
        ``pack_wall_time_min``, ``written_utc``, ``command``, ``config_sha256_16`` and
        ``config_hash_status``: ``"equals"`` or ``"differs from"`` the hash of the library's
        default ``Config()``); the set-up from the stored configuration (``bin_*_cm``,
        ``r_min_mm``, ``particle_density_kg_per_m3``, ``young_mpa``, ``restitution_ratio``,
        ``friction*_ratio``, ``widths_cm`` and ``depths_cm`` as text, ``speed_m_per_s``,
        ``travel_cm``, ``dt_us``, ``n_steps``, ``gravity_m_per_s2``); the bed
        (``n_particles``, ``bulk_density_kg_per_m3``, ``solid_frac``, ``core_solid_frac``, the
        spec's targets ``*_target*`` (``n_particles_target``: the spheres that fill the bin to
        the target solid fraction) and the deviations ``*_dev_pct``); the drafts of the
        shallow-narrow (``*_sn_*``), middle (``*_mid_*``) and deep-wide (``*_dw_*``) tools [N],
        the friction sweep (``draft_mu_lo_n``, ``draft_mu_hi_n``) and the DEM over wedge ratio
        ranges (``over_*_ratio``); the tilth (``area_*_cm2`` and ``wedge_area_*_cm2`` disturbed, ``section_*_cm2`` = w d,
        ``area_over_section_*_ratio``,
        ``{dem,wedge}_{area,draft,per_area}_ratio``, geometric ``scale_*ratio``); the gates
        (``n_gates_ok`` of ``n_gates``) and the sweep's speed (``particle_steps_per_s``:
        particle-steps of all passes over their wall time, also in millions
        ``particle_steps_mega_per_s``).

        Raises
        ------
        ctlib.errors.DataFileError
            If the artefact is incomplete (it has no tilth pair yet).
        """
        if not self.complete:
            raise DataFileError(
                f"{self.path}: the sweep holds {self.manifest['runs_done']} of "
                f"{self.manifest['runs_planned']} passes; run `make dem` to complete it"
            )
        cfg, m, r = self.config, self.manifest, self.runs
        base = self.base()
        w_sn, d_sn = min(cfg.widths_m), min(cfg.depths_m)
        w_dw, d_dw = max(cfg.widths_m), max(cfg.depths_m)
        w_mid = cfg.widths_m[len(cfg.widths_m) // 2]
        d_mid = cfg.depths_m[len(cfg.depths_m) // 2]
        sn = study.dem.tool_row(r, w_sn, d_sn, cfg.friction)
        dw = study.dem.tool_row(r, w_dw, d_dw, cfg.friction)
        mid = r[np.isclose(r["width_m"], w_mid) & np.isclose(r["depth_m"], d_mid)]
        mid = mid.set_index("friction")["dem_draft_n"].sort_index()
        over_lower = base["dem_draft_n"] / base["wedge_draft_n"]
        over_field = base["dem_draft_n"] / base["wedge_field_draft_n"]
        gates = self.gates()
        bulk_target = cfg.solid_fraction_target * cfg.particle_density_kg_per_m3
        bulk = float(self.bed["bulk_density_kg_per_m3"])
        solid = float(self.bed["solid_fraction"])
        default_hash = study.Config().digest()
        scale = w_dw / w_sn
        return {
            "engine": str(m["engine"]),
            "engine_version": str(m["engine_version"]),
            "seed": self.seed,
            "wall_time_min": float(m["wall_time_s"]) / 60,
            "pack_wall_time_min": float(self.bed["pack_wall_time_s"]) / 60,
            "pass_wall_time_min_min": float(r["wall_time_s"].min()) / 60,
            "pass_wall_time_max_min": float(r["wall_time_s"].max()) / 60,
            "written_utc": str(m["written_utc"]),
            "command": str(m["command"]),
            "config_sha256_16": str(m["config_sha256_16"]),
            "config_hash_status": (
                "equals" if m["config_sha256_16"] == default_hash else "differs from"
            ),
            "n_runs": int(m["runs_done"]),
            "bin_length_cm": 100 * cfg.bin_length_m,
            "bin_width_cm": 100 * cfg.bin_width_m,
            "bed_depth_cm": 100 * cfg.bed_depth_m,
            "r_min_mm": 1e3 * cfg.radius_min_m,
            "r_max_mm": 1e3 * cfg.radius_max_m,
            "particle_density_kg_per_m3": cfg.particle_density_kg_per_m3,
            "young_mpa": cfg.young_pa / 1e6,
            "poisson_ratio": cfg.poisson,
            "restitution_ratio": cfg.restitution,
            "friction_ratio": cfg.friction,
            "friction_lo_ratio": min(cfg.frictions),
            "friction_hi_ratio": max(cfg.frictions),
            "rolling_resistance_ratio": cfg.rolling_resistance,
            "wall_friction_ratio": cfg.wall_friction,
            "widths_cm": _list_text(cfg.widths_m, 100, ".1f"),
            "depths_cm": _list_text(cfg.depths_m, 100, ".0f"),
            "frictions_text": _list_text(cfg.frictions, 1, ".1f"),
            "speed_m_per_s": cfg.tool_speed_m_per_s,
            "travel_cm": 100 * cfg.travel_m,
            "tool_thickness_mm": 1e3 * cfg.tool_thickness_m,
            "tool_start_cm": 100 * cfg.tool_start_m,
            "dt_us": 1e6 * float(self.bed["time_step_s"]),
            "n_steps": int(r["n_steps"].max()),
            "gravity_m_per_s2": cfg.gravity_m_per_s2,
            "n_particles": int(self.bed["n_particles"]),
            "bulk_density_kg_per_m3": bulk,
            "solid_frac": solid,
            "core_solid_frac": float(self.bed["core_solid_fraction"]),
            "solid_frac_target": cfg.solid_fraction_target,
            "n_particles_target": _target_count(cfg),
            "bulk_density_target_kg_per_m3": bulk_target,
            "bulk_density_dev_pct": 100 * (bulk / bulk_target - 1),
            "solid_frac_dev_pct": 100 * (solid / cfg.solid_fraction_target - 1),
            "draft_sn_n": float(sn["dem_draft_n"]),
            "draft_dw_n": float(dw["dem_draft_n"]),
            "draft_mid_n": float(mid.loc[cfg.friction]),
            "draft_mu_lo_n": float(mid.iloc[0]),
            "draft_mu_hi_n": float(mid.iloc[-1]),
            "wedge_sn_n": float(sn["wedge_draft_n"]),
            "wedge_dw_n": float(dw["wedge_draft_n"]),
            "sn_width_cm": 100 * w_sn,
            "sn_depth_cm": 100 * d_sn,
            "dw_width_cm": 100 * w_dw,
            "dw_depth_cm": 100 * d_dw,
            "mid_width_cm": 100 * w_mid,
            "mid_depth_cm": 100 * d_mid,
            "over_lower_min_ratio": float(over_lower.min()),
            "over_lower_max_ratio": float(over_lower.max()),
            "over_field_min_ratio": float(over_field.min()),
            "over_field_max_ratio": float(over_field.max()),
            "n_tools": len(base),
            "n_below_field": int((over_field < 1).sum()),
            "area_sn_cm2": 1e4 * float(sn["dem_disturbed_area_m2"]),
            "area_dw_cm2": 1e4 * float(dw["dem_disturbed_area_m2"]),
            "section_sn_cm2": 1e4 * w_sn * d_sn,
            "section_dw_cm2": 1e4 * w_dw * d_dw,
            "wedge_area_sn_cm2": 1e4 * float(sn["wedge_disturbed_area_m2"]),
            "wedge_area_dw_cm2": 1e4 * float(dw["wedge_disturbed_area_m2"]),
            "area_over_section_sn_ratio": float(sn["dem_disturbed_area_m2"]) / (w_sn * d_sn),
            "area_over_section_dw_ratio": float(dw["dem_disturbed_area_m2"]) / (w_dw * d_dw),
            **study.tilth_comparison(r, cfg),
            "scale_ratio": scale,
            "scale_sq_ratio": scale**2,
            "scale_cube_ratio": scale**3,
            "n_gates_ok": sum(gates.values()),
            "n_gates": len(gates),
            "particle_steps_per_s": float(
                (r["n_particles"] * r["n_steps"]).sum() / r["wall_time_s"].sum()
            ),
            "particle_steps_mega_per_s": float(
                (r["n_particles"] * r["n_steps"]).sum() / r["wall_time_s"].sum() / 1e6
            ),
            "n_friction_runs": len(r) - len(base),
        }


def _target_count(cfg: study.Config) -> float:
    """Spheres that fill the bin to the target solid fraction [-].

    ``phi V / E[4/3 pi r^3]`` with r uniform on [r_min, r_max]:
    ``E[r^3] = (r_max^4 - r_min^4) / (4 (r_max - r_min))``.
    """
    a, b = cfg.radius_min_m, cfg.radius_max_m
    mean_r3 = (b**4 - a**4) / (4 * (b - a)) if b > a else a**3
    volume = cfg.bin_length_m * cfg.bin_width_m * cfg.bed_depth_m
    return float(cfg.solid_fraction_target * volume / (4 / 3 * np.pi * mean_r3))


def _config_from_manifest(values: Mapping[str, Any], where: Path) -> study.Config:
    kwargs = {k: tuple(v) if isinstance(v, list) else v for k, v in values.items()}
    kwargs.setdefault("gravity_m_per_s2", LEGACY_GRAVITY_M_S2)
    known = {f.name for f in dataclasses.fields(study.Config)}
    unknown = sorted(set(kwargs) - known)
    if unknown:
        raise DataFileError(f"{where}: config holds {unknown}, not fields of study.Config")
    try:
        return study.Config(**kwargs)
    except ParameterError as exc:
        raise DataFileError(f"{where}: config is not a valid study.Config: {exc}") from exc


def load(path: str | Path | None = None, require_complete: bool = True) -> Artefact:
    """Read a stored S3 sweep.

    Parameters
    ----------
    path : str or Path, optional
        Folder holding ``runs.csv``, ``bed.csv`` and ``manifest.json`` (default the bundled
        ``data/dem3d/``).
    require_complete : bool
        Refuse a sweep that does not hold every planned pass (default True).

    Returns
    -------
    Artefact

    Raises
    ------
    ctlib.errors.DataFileError
        For a missing file, a manifest that is not JSON or lacks a key, a table without its
        columns, a configuration that is not a valid ``Config``, or (``require_complete``) an
        incomplete sweep.
    """
    folder = data_path(ARTEFACT_DIR) if path is None else Path(path)
    files = {name: folder / name for name in ("runs.csv", "bed.csv", "manifest.json")}
    missing = [name for name, p in files.items() if not p.is_file()]
    if missing:
        raise DataFileError(f"{folder}: no {', '.join(missing)} (run `make dem`)")
    try:
        manifest = json.loads(files["manifest.json"].read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise DataFileError(f"{files['manifest.json']}: not valid JSON ({exc})") from exc
    if not isinstance(manifest, dict):
        raise DataFileError(f"{files['manifest.json']}: expected a JSON object")
    lacking = [k for k in MANIFEST_KEYS if k not in manifest]
    if lacking:
        raise DataFileError(f"{files['manifest.json']}: lacks {lacking}")
    if require_complete and not manifest["complete"]:
        raise DataFileError(
            f"{folder}: the sweep holds {manifest['runs_done']} of {manifest['runs_planned']} "
            "passes; run `make dem` to complete it"
        )
    tables = {}
    for name, cols in (("runs.csv", RUN_COLUMNS), ("bed.csv", BED_COLUMNS)):
        try:
            table = pd.read_csv(files[name])
        except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
            raise DataFileError(f"{files[name]}: not a readable CSV ({exc})") from exc
        absent = [c for c in cols if c not in table.columns]
        if absent:
            raise DataFileError(f"{files[name]}: lacks the columns {absent}")
        tables[name] = table
    runs, bed = tables["runs.csv"], tables["bed.csv"]
    if len(bed) != 1:
        raise DataFileError(f"{files['bed.csv']}: expected one row, found {len(bed)}")
    if len(runs) != manifest["runs_done"]:
        raise DataFileError(
            f"{files['runs.csv']}: {len(runs)} rows but the manifest says "
            f"{manifest['runs_done']} passes"
        )
    config = _config_from_manifest(manifest["config"], files["manifest.json"])
    return Artefact(
        path=folder,
        config=config,
        seed=int(manifest["seed"]),
        manifest=MappingProxyType(manifest),
        runs=runs,
        bed=MappingProxyType({k: float(v) for k, v in bed.iloc[0].items()}),
    )


def engine_comparison() -> pd.DataFrame:
    """The engine decision (``data/dem_engine_prototypes.csv``) as chapter 16 shows it.

    Returns
    -------
    pandas.DataFrame
        One row per engine: version, download and installed size [MB], install time [s],
        particle-steps per wall-clock and per CPU second in the rain of the spec's bed, the
        Hertz impact's contact-time error against the analytic damped value [%] and the
        restitution at asked 0.3 and 0.9, and what was reached of the bed and the blade.
    """
    t = read_table(PROTOTYPES_FILE)
    err = {
        e: 100 * (t[f"impact_{e}_contact_time_ms"] / t[f"impact_{e}_analytic_ms"] - 1)
        for e in ("e03", "e09")
    }
    return pd.DataFrame(
        {
            "Engine": t["engine"] + ", " + t["version"],
            "Download / installed [MB]": [
                f"{a:.1f} / {b:.0f}"
                for a, b in zip(t["download_mb"], t["installed_mb"], strict=True)
            ],
            "pip install [s]": [f"{v:.1f}" for v in t["install_s"]],
            "Particle-steps/s, millions (wall / CPU)": [
                f"{a / 1e6:.2g} / {b / 1e6:.2g}"
                for a, b in zip(
                    t["rain_particle_steps_per_wall_s"],
                    t["rain_particle_steps_per_cpu_s"],
                    strict=True,
                )
            ],
            "Contact time error e 0.3 / 0.9 [%]": [
                f"{a:+.2f} / {b:+.2f}" for a, b in zip(err["e03"], err["e09"], strict=True)
            ],
            "Restitution (asked 0.3 / 0.9)": [
                f"{a:.4f} / {b:.4f}"
                for a, b in zip(
                    t["impact_e03_restitution"], t["impact_e09_restitution"], strict=True
                )
            ],
            "Packed bed": t["bed_deposition"],
            "Moving blade": t["moving_blade"],
        }
    )


def engine_summary() -> dict[str, float]:
    """Speed ratios of the engine decision: our kernel over Kratos in the rain of the bed.

    ``kernel_over_kratos_wall_ratio`` (particle-steps per wall-clock second) and
    ``kernel_over_kratos_cpu_ratio`` (per CPU second).
    """
    t = read_table(PROTOTYPES_FILE).set_index("engine")
    kratos = t.loc[t.index.str.startswith("Kratos")].iloc[0]
    kernel = t.loc[t.index.str.startswith("numba")].iloc[0]
    return {
        "kernel_over_kratos_wall_ratio": float(
            kernel["rain_particle_steps_per_wall_s"] / kratos["rain_particle_steps_per_wall_s"]
        ),
        "kernel_over_kratos_cpu_ratio": float(
            kernel["rain_particle_steps_per_cpu_s"] / kratos["rain_particle_steps_per_cpu_s"]
        ),
    }


#: Radius of the sphere of the wall-impact cases [m].
IMPACT_RADIUS_M = 4e-3
#: Impact cases of the validation table: (asked restitution, speed [m/s], fine time step).
IMPACT_CASES = ((1.0, 0.5, True), (0.3, 0.5, True), (0.3, 0.1, False), (0.3, 0.5, False))


def validation_frame(config: study.Config | None = None) -> pd.DataFrame:
    """The Hertz wall impact of one sphere (:data:`IMPACT_RADIUS_M`) against the analytic answers.

    Cases :data:`IMPACT_CASES`: elastic and at the configuration's restitution, at a fine
    step (t_c / 200) and at the configuration's step.

    Returns
    -------
    pandas.DataFrame
        ``restitution_asked``, ``speed_m_per_s``, ``dt_us``, ``contact_time_ms``,
        ``analytic_contact_time_ms`` (elastic Hertz for e = 1, else the damped solution),
        ``contact_time_error_pct``, ``restitution``, ``restitution_error``.
    """
    cfg = config or study.Config()
    rows = []
    for e, v, fine in IMPACT_CASES:
        e_cfg = cfg.restitution if e != 1.0 else 1.0
        t_c = study.hertz_contact_time_s(cfg, IMPACT_RADIUS_M, v)
        dt = t_c / 200 if fine else cfg.time_step_s()
        res = study.wall_impact(cfg, IMPACT_RADIUS_M, v, restitution=e_cfg, dt_s=dt)
        analytic = res["hertz_contact_time_s"] if e_cfg == 1.0 else res["damped_contact_time_s"]
        rows.append(
            {
                "restitution_asked": e_cfg,
                "speed_m_per_s": v,
                "dt_us": 1e6 * dt,
                "contact_time_ms": 1e3 * res["contact_time_s"],
                "analytic_contact_time_ms": 1e3 * analytic,
                "contact_time_error_pct": 100 * (res["contact_time_s"] / analytic - 1),
                "restitution": res["restitution"],
                "restitution_error": res["restitution"] - e_cfg,
            }
        )
    return pd.DataFrame(rows)


def validation_table(config: study.Config | None = None) -> pd.DataFrame:
    """:func:`validation_frame` as chapter 16 shows it (units in the column names)."""
    f = validation_frame(config)
    return pd.DataFrame(
        {
            "Asked e": [f"{v:.1f}" for v in f["restitution_asked"]],
            "Impact speed [m/s]": [f"{v:.1f}" for v in f["speed_m_per_s"]],
            "Time step [µs]": [f"{v:.2f}" for v in f["dt_us"]],
            "Contact time [ms]": [f"{v:.4f}" for v in f["contact_time_ms"]],
            "Analytic [ms]": [f"{v:.4f}" for v in f["analytic_contact_time_ms"]],
            "Error [%]": [f"{v:+.2f}" for v in f["contact_time_error_pct"]],
            "Restitution": [f"{v:.4f}" for v in f["restitution"]],
        }
    )


def validation_summary(config: study.Config | None = None) -> dict[str, float]:
    """The validation numbers chapter 16 quotes (units in the keys).

    ``impact_radius_mm``: the sphere's radius;
    ``impact_*``: the fine-step elastic contact-time error [%], the damped one [%] and its
    restitution; ``impact_spec_*``: at the configuration's step, the largest contact-time
    error [%] and the largest restitution error [-]; ``impact_steps_per_contact``.
    """
    f = validation_frame(config)
    fine = f["dt_us"] < f["dt_us"].max()
    spec = ~fine
    elastic = fine & np.isclose(f["restitution_asked"], 1.0)
    damped = fine & ~np.isclose(f["restitution_asked"], 1.0)
    return {
        "impact_radius_mm": 1e3 * IMPACT_RADIUS_M,
        "impact_elastic_error_pct": float(f.loc[elastic, "contact_time_error_pct"].iloc[0]),
        "impact_damped_error_pct": float(f.loc[damped, "contact_time_error_pct"].iloc[0]),
        "impact_damped_restitution_ratio": float(f.loc[damped, "restitution"].iloc[0]),
        "impact_spec_max_error_pct": float(f.loc[spec, "contact_time_error_pct"].abs().max()),
        "impact_spec_max_restitution_error": float(f.loc[spec, "restitution_error"].abs().max()),
        "impact_steps_per_contact": float(
            (f.loc[spec, "analytic_contact_time_ms"] / (f.loc[spec, "dt_us"] / 1e3)).min()
        ),
    }


def chapter_summary(art: Artefact, slice2d: lab2d.Result) -> dict[str, float | int | str]:
    """The numbers chapter 16 glues: the 3-D artefact, the 2-D slice and the field wedge.

    The 3-D keys are :meth:`Artefact.summary`'s; the 2-D slice's summary follows with the
    prefix ``slice2d_``; the field extrapolation of the wedge (``cohesion_kpa``,
    ``field_width_cm``, ``wedge_40_kn``, ``wedge_40_lower_kn``, ``depth_40_cm``, ``d497_kn``,
    ``crossing_cm``) is unprefixed (it does not depend on the DEM).
    """
    s2 = slice2d.summary()
    field = ("cohesion_kpa", "field_width_cm", "wedge_40_kn", "wedge_40_lower_kn")
    field += ("depth_40_cm", "d497_kn", "crossing_cm")
    out: dict[str, float | int | str] = dict(art.summary())
    out.update({f"slice2d_{k}": v for k, v in s2.items()})
    out.update({k: s2[k] for k in field})
    return out
