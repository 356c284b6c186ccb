"""S3 at the study's scale: a 3-D soft-sphere bed cut by a blunt vertical blade (models.md §24).

Coordinates: x along the travel (0 .. bin length), y across (0 .. bin width), z up from the
floor. The bed is rained from a jittered lattice under gravity, levelled at the bed depth and
let come to rest; each cut removes the spheres that the blade's start position would overlap,
then pulls the blade (an axis-aligned box, centred across the bin, from ``depth`` below the
surface to above it) at constant speed. The draft is the mean horizontal force the blade
exerts over the second half of the travel; the disturbed cross-section is the volume of
spheres that started in that window and moved more than one mean diameter, divided by the
bed's solid fraction and the window length (a transverse area, m²).

The contact laws and the kernel are in :mod:`ctlib.verification.s3_soil_tool.engine`.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from ctlib import validation
from ctlib.constants import GRAVITY_M_S2
from ctlib.errors import ParameterError
from ctlib.rng import check_seed
from ctlib.verification.s3_soil_tool import dem2d as dem
from ctlib.verification.s3_soil_tool import engine, wedge

__all__ = [
    "DEFAULT_SEED",
    "RUN_COLUMNS",
    "Bed",
    "Config",
    "CutResult",
    "Result",
    "cases",
    "cut",
    "cut_bed",
    "pack_bed",
    "run",
    "tilth_comparison",
    "trends",
]

DEFAULT_SEED = 20260413
#: Columns of :meth:`Result.frame` (and of the artefact's ``runs.csv``), in order.
RUN_COLUMNS = (
    "width_m",
    "depth_m",
    "friction",
    "dem_draft_n",
    "dem_draft_std_n",
    "dem_disturbed_area_m2",
    "n_particles",
    "n_steps",
    "wall_time_s",
    "wedge_draft_n",
    "wedge_field_draft_n",
    "wedge_disturbed_area_m2",
)


@dataclass(frozen=True)
class Config:
    """Constants of the S3 DEM (models.md §24; [chosen] where the spec says so).

    Attributes
    ----------
    bin_length_m, bin_width_m, bed_depth_m : float
        Bin 0.30 x 0.15 m, levelled bed 0.10 m deep.
    radius_min_m, radius_max_m : float
        Sphere radii, uniform on [3.5, 5.0] mm.
    particle_density_kg_per_m3 : float
        Grain density (2650).
    young_pa, poisson : float
        Contact modulus (50 MPa, reduced for the time step) and Poisson ratio (0.3).
    restitution : float
        Normal restitution (0.3), reached by the calibrated damping.
    friction : float
        Particle friction mu_p of the base case (0.5).
    frictions : tuple of float
        The friction sweep at the middle tool (0.3, 0.5, 0.7).
    rolling_resistance : float
        Rolling-resistance coefficient (0.1).
    wall_friction : float
        Sphere-wall and sphere-tool friction (0.3).
    widths_m, depths_m : tuple of float
        Blade widths (1.5/3.0/4.5 cm) and working depths (2/4/6 cm).
    tool_speed_m_per_s, travel_m : float
        Pull at 0.1 m/s over 0.15 m.
    tool_start_m : float
        Start of the blade's front face from the x = 0 wall [m].
    tool_thickness_m : float
        Blade thickness along x [m].
    dt_factor : float
        Time step as a fraction of the Rayleigh step of the smallest sphere (0.2).
    deposition_s, rest_s : float
        Duration of the rain and of the rest after levelling [s].
    deposition_friction : float
        Particle friction while raining (0: frictionless rain packs the bed to the spec's
        solid fraction 0.613); the working friction applies from the levelling on.
    deposition_damping_per_s : float
        Mass-proportional damping while raining and resting (none during the cuts) [1/s].
    overfill : float
        Spheres rained per sphere kept, before levelling [-].
    solid_fraction_target : float
        Solid fraction the rain is sized for [-] (spec 0.613).
    gravity_m_per_s2 : float
        Gravity of the run [m/s²]; the default is the book's one constant,
        :data:`ctlib.constants.GRAVITY_M_S2` (9.80665), with which the stored sweep
        ``data/dem3d/`` was computed.
    """

    bin_length_m: float = 0.30
    bin_width_m: float = 0.15
    bed_depth_m: float = 0.10
    radius_min_m: float = 3.5e-3
    radius_max_m: float = 5.0e-3
    particle_density_kg_per_m3: float = 2650.0
    young_pa: float = 5.0e7
    poisson: float = 0.3
    restitution: float = 0.3
    friction: float = 0.5
    frictions: tuple[float, ...] = (0.3, 0.5, 0.7)
    rolling_resistance: float = 0.1
    wall_friction: float = 0.3
    widths_m: tuple[float, ...] = (0.015, 0.03, 0.045)
    depths_m: tuple[float, ...] = (0.02, 0.04, 0.06)
    tool_speed_m_per_s: float = 0.1
    travel_m: float = 0.15
    tool_start_m: float = 0.05
    tool_thickness_m: float = 0.006
    dt_factor: float = 0.2
    deposition_s: float = 0.35
    rest_s: float = 0.08
    deposition_friction: float = 0.0
    deposition_damping_per_s: float = 3.0
    overfill: float = 1.15
    solid_fraction_target: float = field(default=0.613)
    gravity_m_per_s2: float = GRAVITY_M_S2

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        chk = validation.check_in_range
        chk("bin_length_m", self.bin_length_m, 0.05, 2.0, unit="m")
        chk("bin_width_m", self.bin_width_m, 0.02, 2.0, unit="m")
        chk("bed_depth_m", self.bed_depth_m, 0.02, 0.5, unit="m")
        chk("radius_min_m", self.radius_min_m, 5e-4, 0.02, unit="m")
        chk("radius_max_m", self.radius_max_m, self.radius_min_m, 0.02, unit="m")
        chk(
            "particle_density_kg_per_m3",
            self.particle_density_kg_per_m3,
            500.0,
            10000.0,
            unit="kg/m3",
        )
        chk("young_pa", self.young_pa, 1e5, 1e11, unit="Pa")
        chk("poisson", self.poisson, 0.0, 0.5, upper_inclusive=False)
        chk("restitution", self.restitution, 0.05, 1.0)
        chk("friction", self.friction, 0.0, 2.0)
        for mu in self.frictions:
            chk("frictions", mu, 0.0, 2.0)
        chk("rolling_resistance", self.rolling_resistance, 0.0, 1.0)
        chk("wall_friction", self.wall_friction, 0.0, 2.0)
        for w in self.widths_m:
            chk("widths_m", w, 0.005, 0.6 * self.bin_width_m, unit="m")
        for d in self.depths_m:
            chk("depths_m", d, 0.005, 0.8 * self.bed_depth_m, unit="m")
        chk("tool_speed_m_per_s", self.tool_speed_m_per_s, 0.01, 2.0, unit="m/s")
        chk("tool_start_m", self.tool_start_m, 0.01, self.bin_length_m / 2, unit="m")
        chk("travel_m", self.travel_m, 0.01, self.bin_length_m - self.tool_start_m - 0.02, unit="m")
        chk("tool_thickness_m", self.tool_thickness_m, 1e-3, 0.05, unit="m")
        chk("dt_factor", self.dt_factor, 0.01, 0.5)
        chk("deposition_s", self.deposition_s, 0.05, 5.0, unit="s")
        chk("rest_s", self.rest_s, 0.0, 5.0, unit="s")
        chk("deposition_friction", self.deposition_friction, 0.0, 2.0)
        chk("deposition_damping_per_s", self.deposition_damping_per_s, 0.0, 100.0, unit="1/s")
        chk("overfill", self.overfill, 1.0, 2.0)
        chk("solid_fraction_target", self.solid_fraction_target, 0.3, 0.74)
        chk("gravity_m_per_s2", self.gravity_m_per_s2, 0.0, 100.0, unit="m/s2")
        if not self.widths_m or not self.depths_m or not self.frictions:
            raise ParameterError("widths_m, depths_m, frictions: each needs at least one value")

    @classmethod
    def reduced(cls) -> Config:
        """CI bed: 1/8 of the bin's volume (0.15 x 0.075 x 0.05 m... scaled), two tools a side.

        Length 0.14 m, width 0.075 m, depth 0.05 m (about 1000 spheres), widths 1.5/3 cm,
        depths 2/3.5 cm, frictions 0.1/0.9 (and the base 0.5), 5 cm travel.

        The friction contrast is wider than the spec's 0.3/0.5/0.7: on this small bed the draft
        of one pass scatters by about ±30 % between seeds (and between gravities 9.81 and
        9.80665), which hides the step from 0.5 to 0.7; from 0.1 to 0.9 the rise is larger than
        that scatter for every seed tried (8 of 8 beds).
        """
        return cls(
            bin_length_m=0.14,
            bin_width_m=0.075,
            bed_depth_m=0.05,
            widths_m=(0.015, 0.03),
            depths_m=(0.02, 0.035),
            frictions=(0.1, 0.5, 0.9),
            travel_m=0.05,
            tool_start_m=0.03,
            deposition_s=0.25,
        )

    @property
    def mean_diameter_m(self) -> float:
        """Mean sphere diameter [m]."""
        return self.radius_min_m + self.radius_max_m

    def time_step_s(self) -> float:
        """``dt_factor`` times the Rayleigh step ``pi r sqrt(rho/G)/(0.1631 nu + 0.8766)`` [s]."""
        g = self.young_pa / (2 * (1 + self.poisson))
        t_r = (
            np.pi
            * self.radius_min_m
            * np.sqrt(self.particle_density_kg_per_m3 / g)
            / (0.1631 * self.poisson + 0.8766)
        )
        return float(self.dt_factor * t_r)

    def material(self, friction: float, depositing: bool = False) -> NDArray[np.float64]:
        """Kernel constants for a phase of the run."""
        return engine.Material.vector(
            self.young_pa,
            self.poisson,
            self.restitution,
            self.deposition_friction if depositing else friction,
            self.wall_friction,
            self.wall_friction,
            self.rolling_resistance,
            self.deposition_damping_per_s if depositing else 0.0,
        )

    def digest(self) -> str:
        """SHA-256 of the configuration's values (first 16 hex digits)."""
        values = dataclasses.asdict(self)
        text = json.dumps(values, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Bed:
    """A packed, levelled bed (read-only arrays) and its statistics."""

    pos_m: NDArray[np.float64]
    radius_m: NDArray[np.float64]
    config: Config
    seed: int
    wall_time_s: float

    @property
    def n_particles(self) -> int:
        """Number of spheres."""
        return int(self.radius_m.size)

    @property
    def bulk_density_kg_per_m3(self) -> float:
        """Sphere mass over the bin volume up to the levelling height [kg/m3]."""
        cfg = self.config
        mass = cfg.particle_density_kg_per_m3 * 4 / 3 * np.pi * np.sum(self.radius_m**3)
        return float(mass / (cfg.bin_length_m * cfg.bin_width_m * cfg.bed_depth_m))

    @property
    def solid_fraction(self) -> float:
        """Bulk density over grain density [-] (whole bed, walls included)."""
        return self.bulk_density_kg_per_m3 / self.config.particle_density_kg_per_m3

    def core_solid_fraction(self, n_points: int = 200_000) -> float:
        """Solid fraction of the core, one mean diameter away from every wall and the surface.

        Estimated on a seeded uniform point set: the share of points inside a sphere.
        """
        from scipy.spatial import cKDTree

        cfg = self.config
        m = cfg.mean_diameter_m
        rng = np.random.default_rng(self.seed)
        lo = np.array([m, m, m])
        hi = np.array([cfg.bin_length_m - m, cfg.bin_width_m - m, cfg.bed_depth_m - m])
        pts = lo + rng.random((n_points, 3)) * (hi - lo)
        tree = cKDTree(self.pos_m)
        dist, idx = tree.query(pts, k=4)
        inside = (dist < self.radius_m[idx]).any(axis=1)
        return float(inside.mean())


def _rain_positions(cfg: Config, rng: np.random.Generator) -> tuple[NDArray, NDArray]:
    mean_vol = (
        4
        / 3
        * np.pi
        * (cfg.radius_max_m**4 - cfg.radius_min_m**4)
        / (4 * (cfg.radius_max_m - cfg.radius_min_m))
    )
    n_keep = cfg.solid_fraction_target * cfg.bin_length_m * cfg.bin_width_m * cfg.bed_depth_m
    n_rain = int(np.ceil(cfg.overfill * n_keep / mean_vol))
    sp = 2.05 * cfg.radius_max_m
    nx = int((cfg.bin_length_m - 0.2 * sp) / sp)
    ny = int((cfg.bin_width_m - 0.2 * sp) / sp)
    nz = int(np.ceil(n_rain / (nx * ny)))
    ix, iy, iz = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij")
    order = np.argsort(iz.ravel(), kind="stable")
    pos = np.column_stack(
        [
            (ix.ravel()[order] + 0.5) * sp + (cfg.bin_length_m - nx * sp) / 2,
            (iy.ravel()[order] + 0.5) * sp + (cfg.bin_width_m - ny * sp) / 2,
            (iz.ravel()[order] + 0.5) * sp,
        ]
    )[:n_rain]
    pos[:, :2] += rng.uniform(-0.02, 0.02, (len(pos), 2)) * sp
    rad = rng.uniform(cfg.radius_min_m, cfg.radius_max_m, len(pos))
    return pos, rad


def _box(cfg: Config, top_m: float) -> tuple[float, float, float]:
    return (cfg.bin_length_m, cfg.bin_width_m, top_m)


@functools.cache
def _packed(cfg: Config, seed: int) -> Bed:
    t0 = time.perf_counter()
    rng = np.random.default_rng(seed)
    pos, rad = _rain_positions(cfg, rng)
    dt = cfg.time_step_s()
    skin = 0.3 * cfg.radius_min_m
    top = float(pos[:, 2].max() + cfg.radius_max_m)
    st = engine.State(
        pos,
        rad,
        cfg.particle_density_kg_per_m3,
        _box(cfg, top),
        cfg.material(cfg.friction, depositing=True),
        dt,
        skin,
        cfg.gravity_m_per_s2,
    )
    st.run(int(cfg.deposition_s / dt), 1000)
    st.subset(st.pos[:, 2] <= cfg.bed_depth_m)
    st.hi[2] = cfg.bed_depth_m + 2 * cfg.radius_max_m
    st.mat = cfg.material(cfg.friction, depositing=True)
    st.mat[5] = cfg.friction  # working friction from the levelling on, still damped
    st.vel[:] = 0.0
    st.omg[:] = 0.0
    st.run(int(cfg.rest_s / dt), 1000)
    pos_out = st.pos.copy()
    rad_out = st.rad.copy()
    for a in (pos_out, rad_out):
        a.setflags(write=False)
    return Bed(pos_out, rad_out, cfg, seed, time.perf_counter() - t0)


def pack_bed(config: Config | None = None, seed: int = DEFAULT_SEED) -> Bed:
    """Gravity-deposited, levelled bed (cached per configuration and seed).

    Parameters
    ----------
    config : Config, optional
        Constants (default :class:`Config`, the spec's bed).
    seed : int
        Seed of the radii and the lattice jitter (spec 20260413).
    """
    cfg = config or Config()
    if not isinstance(cfg, Config):
        raise ParameterError(f"config: got {type(cfg).__name__}; a Config is required")
    return _packed(cfg, check_seed(seed))


@dataclass(frozen=True)
class CutResult:
    """One blade pass (forces in N, areas in m²)."""

    width_m: float
    depth_m: float
    friction: float
    draft_n: float
    draft_std_n: float
    disturbed_area_m2: float
    n_particles: int
    n_steps: int
    wall_time_s: float
    time_s: NDArray[np.float64]
    force_n: NDArray[np.float64]


@functools.cache
def _cut(cfg: Config, seed: int, width_m: float, depth_m: float, friction: float) -> CutResult:
    return cut_bed(_packed(cfg, seed), width_m, depth_m, friction)


def cut_bed(bed: Bed, width_m: float, depth_m: float, friction: float) -> CutResult:
    """One blade pass through a given packed bed (not cached; what :func:`cut` computes).

    The pass depends only on the bed (its configuration included) and the tool, so passes of
    one bed are independent of each other: the sweep's ``--jobs`` runs them in worker
    processes, each handed the bed.
    """
    cfg = bed.config
    t0 = time.perf_counter()
    dt = cfg.time_step_s()
    tip = cfg.bed_depth_m - depth_m
    x0 = cfg.tool_start_m
    y0 = 0.5 * (cfg.bin_width_m - width_m)
    tool = np.array(
        [
            x0 - cfg.tool_thickness_m,
            x0,
            y0,
            y0 + width_m,
            tip,
            cfg.bed_depth_m + 0.05,
            cfg.tool_speed_m_per_s,
        ]
    )
    q = np.clip(bed.pos_m, tool[0:6:2], tool[1:6:2])
    clear = np.linalg.norm(bed.pos_m - q, axis=1) > bed.radius_m
    st = engine.State(
        bed.pos_m[clear],
        bed.radius_m[clear],
        cfg.particle_density_kg_per_m3,
        _box(cfg, cfg.bed_depth_m + 0.06),
        cfg.material(friction),
        dt,
        0.3 * cfg.radius_min_m,
        cfg.gravity_m_per_s2,
    )
    st.tool[:] = tool
    st.tool_on = True
    start = st.pos.copy()
    n_steps = round(cfg.travel_m / cfg.tool_speed_m_per_s / dt)
    every = 10
    fx = st.run(n_steps, every)
    steady = fx[fx.size // 2 :]
    lo, hi = x0 + 0.5 * cfg.travel_m, x0 + cfg.travel_m
    in_window = (start[:, 0] >= lo) & (start[:, 0] < hi)
    moved = np.linalg.norm(st.pos - start, axis=1) > cfg.mean_diameter_m
    vol = 4 / 3 * np.pi * np.sum(st.rad[in_window & moved] ** 3)
    area = float(vol / bed.solid_fraction / (hi - lo))
    return CutResult(
        width_m=width_m,
        depth_m=depth_m,
        friction=friction,
        draft_n=float(steady.mean()),
        draft_std_n=float(steady.std()),
        disturbed_area_m2=area,
        n_particles=int(st.rad.size),
        n_steps=fx.size * every,
        wall_time_s=time.perf_counter() - t0,
        time_s=np.arange(1, fx.size + 1) * every * dt,
        force_n=fx,
    )


def cut(
    width_m: float,
    depth_m: float,
    friction: float | None = None,
    config: Config | None = None,
    seed: int = DEFAULT_SEED,
) -> CutResult:
    """Pull the blade of ``width_m`` x ``depth_m`` through the packed bed (cached).

    Raises
    ------
    ctlib.errors.ParameterError
        For a width, depth, friction or seed out of range.
    """
    cfg = config or Config()
    w = float(validation.check_in_range("width_m", width_m, 0.005, 0.6 * cfg.bin_width_m, unit="m"))
    d = float(validation.check_in_range("depth_m", depth_m, 0.005, 0.8 * cfg.bed_depth_m, unit="m"))
    mu = (
        cfg.friction
        if friction is None
        else float(validation.check_in_range("friction", friction, 0.0, 2.0))
    )
    return _cut(cfg, check_seed(seed), w, d, mu)


def cases(config: Config) -> list[tuple[float, float, float]]:
    """(width, depth, friction) of every run.

    All tools at mu_p, then the friction sweep at the middle tool.
    """
    out = [(w, d, config.friction) for d in config.depths_m for w in config.widths_m]
    w_mid = config.widths_m[len(config.widths_m) // 2]
    d_mid = config.depths_m[len(config.depths_m) // 2]
    out += [(w_mid, d_mid, mu) for mu in config.frictions if mu != config.friction]
    return out


@dataclass(frozen=True)
class Result:
    """All runs of a configuration."""

    config: Config
    seed: int
    bed: Bed
    runs: tuple[CutResult, ...]
    wall_time_s: float

    def frame(self) -> pd.DataFrame:
        """One row per run, with the wedge's drafts and disturbed area for the same tool.

        The wedge's drafts are the cohesionless and the field-cohesion ones.
        """
        rows = [
            {
                "width_m": r.width_m,
                "depth_m": r.depth_m,
                "friction": r.friction,
                "dem_draft_n": r.draft_n,
                "dem_draft_std_n": r.draft_std_n,
                "dem_disturbed_area_m2": r.disturbed_area_m2,
                "n_particles": r.n_particles,
                "n_steps": r.n_steps,
                "wall_time_s": r.wall_time_s,
            }
            for r in self.runs
        ]
        dem_cols = [c for c in RUN_COLUMNS if not c.startswith("wedge_")]
        out = pd.DataFrame(rows, columns=dem_cols).astype(float)
        out[["n_particles", "n_steps"]] = out[["n_particles", "n_steps"]].astype(int)
        d, w = out["depth_m"].to_numpy(), out["width_m"].to_numpy()
        out["wedge_draft_n"] = wedge.draft_n(d, w)
        out["wedge_field_draft_n"] = wedge.draft_n(d, w, cohesion_pa=wedge.FIELD_COHESION_PA)
        out["wedge_disturbed_area_m2"] = wedge.disturbed_area_m2(d, w)
        return out

    def summary(self) -> dict[str, float | int | bool | str]:
        """Bed statistics, tilth ratios and the D-39 gates (units in the keys)."""
        frame = self.frame()
        out: dict[str, float | int | bool | str] = {
            "n_particles": self.bed.n_particles,
            "bulk_density_kg_per_m3": self.bed.bulk_density_kg_per_m3,
            "solid_fraction": self.bed.solid_fraction,
            "time_step_s": self.config.time_step_s(),
            "n_runs": len(self.runs),
            "wall_time_s": self.wall_time_s,
            "config_sha256_16": self.config.digest(),
            "seed": self.seed,
        }
        try:
            out.update(tilth_comparison(frame, self.config))
        except ParameterError:
            pass
        out.update(trends(frame, self.config))
        return out


def tilth_comparison(frame: pd.DataFrame, config: Config) -> dict[str, float]:
    """Shallow-narrow (smallest width and depth) versus deep-wide (largest) tool.

    Returns ``{dem,wedge}_area_ratio`` (deep-wide / shallow-narrow disturbed area),
    ``{dem,wedge}_draft_ratio`` (shallow-narrow / deep-wide draft) and
    ``{dem,wedge}_per_area_ratio`` (shallow-narrow / deep-wide draft per disturbed area).
    """
    sn = dem.tool_row(frame, min(config.widths_m), min(config.depths_m), config.friction)
    dw = dem.tool_row(frame, max(config.widths_m), max(config.depths_m), config.friction)
    return dem.tilth_ratios(sn, dw)


def trends(frame: pd.DataFrame, config: Config) -> dict[str, bool]:
    """The D-39 gates.

    Draft rises with depth and width (every step of the base-friction grid) and with friction
    (the highest friction of the sweep above the lowest, for the middle tool: the middle
    friction's draft lies within one pass's scatter on the small CI bed); DEM above the
    cohesionless wedge; the narrow tool disturbs less (at the deepest depth).
    """
    base = frame[np.isclose(frame["friction"], config.friction)]
    grid = base.pivot_table(index="depth_m", columns="width_m", values="dem_draft_n")
    area = base.pivot_table(index="depth_m", columns="width_m", values="dem_disturbed_area_m2")
    w_mid = config.widths_m[len(config.widths_m) // 2]
    d_mid = config.depths_m[len(config.depths_m) // 2]
    mid = frame[np.isclose(frame["width_m"], w_mid) & np.isclose(frame["depth_m"], d_mid)]
    mu = mid.sort_values("friction")["dem_draft_n"].to_numpy()
    g = grid.to_numpy()
    return {
        "rises_with_depth": bool(g.shape[0] > 1 and (np.diff(g, axis=0) > 0).all()),
        "rises_with_width": bool(g.shape[1] > 1 and (np.diff(g, axis=1) > 0).all()),
        "rises_with_friction": bool(mu.size >= 2 and mu[-1] > mu[0]),
        "above_cohesionless_wedge": bool((frame["dem_draft_n"] > frame["wedge_draft_n"]).all()),
        "narrow_disturbs_less": bool(
            (np.diff(area.to_numpy(), axis=1) > 0).all() if area.shape[1] > 1 else False
        ),
    }


def run(
    config: Config | None = None,
    seed: int = DEFAULT_SEED,
    progress: object | None = None,
) -> Result:
    """Pack the bed and run every case of :func:`cases` (the full S3 sweep for the default).

    Parameters
    ----------
    config : Config, optional
        Constants (default: the spec's; :meth:`Config.reduced` for CI).
    seed : int
        Bed seed (spec 20260413).
    progress : callable, optional
        Called with ``(index, n_cases, CutResult)`` after each run.
    """
    cfg = config or Config()
    if not isinstance(cfg, Config):
        raise ParameterError(f"config: got {type(cfg).__name__}; a Config is required")
    seed = check_seed(seed)
    t0 = time.perf_counter()
    bed = pack_bed(cfg, seed)
    todo = cases(cfg)
    runs = []
    for k, (w, d, mu) in enumerate(todo):
        res = cut(w, d, mu, cfg, seed)
        runs.append(res)
        if progress is not None:
            progress(k, len(todo), res)  # type: ignore[operator]
    return Result(cfg, seed, bed, tuple(runs), time.perf_counter() - t0)


def hertz_contact_time_s(config: Config, radius_m: float, speed_m_per_s: float) -> float:
    """Elastic Hertz contact time of a sphere hitting a rigid wall [s].

    ``t_c = 2.8683 (m^2 / (R E*^2 v))^{1/5}`` with ``E* = E / (1 - nu^2)`` (Johnson 1985, §11.4).
    """
    r = float(validation.check_in_range("radius_m", radius_m, 1e-4, 0.05, unit="m"))
    v = float(validation.check_in_range("speed_m_per_s", speed_m_per_s, 1e-3, 10.0, unit="m/s"))
    m = config.particle_density_kg_per_m3 * 4 / 3 * np.pi * r**3
    e_star = config.young_pa / (1 - config.poisson**2)
    return float(2.8683 * (m**2 / (r * e_star**2 * v)) ** 0.2)


def wall_impact(
    config: Config | None = None,
    radius_m: float = 4e-3,
    speed_m_per_s: float = 0.5,
    restitution: float | None = None,
    dt_s: float | None = None,
) -> dict[str, float]:
    """One sphere hitting the floor head-on without gravity: contact time and restitution.

    Parameters
    ----------
    config : Config, optional
        Contact constants (default the spec's).
    radius_m, speed_m_per_s : float
        Sphere radius [m] and impact speed [m/s].
    restitution : float, optional
        Asked restitution (default the configuration's).
    dt_s : float, optional
        Time step [s] (default the configuration's).

    Returns
    -------
    dict
        ``contact_time_s`` (steps in contact x dt), ``hertz_contact_time_s`` (elastic
        analytic), ``damped_contact_time_s`` (analytic for the asked restitution, from
        :func:`engine.contact_solution`), ``restitution`` (rebound / impact speed), ``restitution_asked``.
    """
    cfg = config or Config()
    e = (
        cfg.restitution
        if restitution is None
        else float(validation.check_in_range("restitution", restitution, 0.05, 1.0))
    )
    t_c = hertz_contact_time_s(cfg, radius_m, speed_m_per_s)
    dt = (
        cfg.time_step_s()
        if dt_s is None
        else float(validation.check_in_range("dt_s", dt_s, 1e-9, 0.1 * t_c, unit="s"))
    )
    gap = 0.05 * radius_m
    cfg_e = dataclasses.replace(cfg, restitution=e)
    st = engine.State(
        np.array([[0.05, 0.05, radius_m + gap]]),
        np.array([radius_m]),
        cfg.particle_density_kg_per_m3,
        (0.3, 0.15, 0.3),
        cfg_e.material(cfg.friction),
        dt,
        1e-3,
    )
    st.gravity = 0.0
    st.vel[0, 2] = -speed_m_per_s
    n_contact = 0
    for _ in range(int((gap / speed_m_per_s + 3 * t_c) / dt) + 1):
        st.run(1, 1)
        n_contact += int(st.pos[0, 2] < radius_m)
    c_n = engine.damping_for_restitution(e)
    m = cfg.particle_density_kg_per_m3 * 4 / 3 * np.pi * radius_m**3
    k = 4 / 3 * cfg.young_pa / (1 - cfg.poisson**2) * np.sqrt(radius_m)
    tau = engine.contact_solution(c_n)[1]
    return {
        "contact_time_s": n_contact * dt,
        "hertz_contact_time_s": t_c,
        "damped_contact_time_s": float(tau * (m / k) ** 0.4 * speed_m_per_s**-0.2),
        "restitution": float(st.vel[0, 2] / speed_m_per_s),
        "restitution_asked": e,
    }
