"""A small two-dimensional soft-disk DEM of a blade cutting a soil bed (S3, sec:v-s3).

The paper ran a 3-D Hertz-Mindlin DEM with about 8000 spheres. No light Python DEM exists,
so this module is our own, deliberately small model (toolchain.md): a **2-D plane-strain
section** along the direction of travel (x horizontal, z up) holding a few hundred disks.
Every force, mass and stiffness is per metre of thickness, so the blade force ``F'`` comes
out in N/m and a tool of width ``w`` draws ``F = F' w`` (plane strain: no side crescents).

* Bed: disks of radius U[3.5, 5.0] mm (spec §24) dropped under gravity on a jittered grid
  into a 0.24 m bin (spec 0.30 m), levelled at 0.10 m. A random 2-D disk packing is denser
  than a 3-D one (solid fraction ~0.8 instead of 0.61), so the grain density is set to
  ``BULK_DENSITY / SOLID_FRACTION_2D`` to give the field bulk density of 1625 kg/m3: the bed's
  unit weight, which sets the draft, is then the field one.
* Contacts: linear spring-dashpot in the normal direction (damping from the restitution
  coefficient), a tangential spring with Coulomb cap (history kept per contact), no
  cohesion. Disk rotation is not integrated: locked rotation is the simplest stand-in for
  the rolling resistance of angular soil grains.
* Walls (bottom, two ends) and the tool are rigid. The tool is a blunt vertical blade through
  the full working depth, moved at constant speed; the draft is the time-mean horizontal
  force over the second half of the travel.
* Tilth: a grain is *disturbed* when it moved more than one mean diameter; the disturbed
  depth is the bulk area of disturbed grains that started in the steady window divided by
  the window length, and the transverse disturbed cross-section of a tool of width ``w``
  is ``w`` times that depth.

Integration is semi-implicit Euler with a Verlet neighbour list rebuilt from a
:class:`scipy.spatial.cKDTree` when a grain has moved half the skin. Deterministic for a
given seed (spec seed 20260413). The step is compiled with numba (``_step_loop``, issue 19);
``_Sim.forces_numpy`` is the numpy reference it matches bit for bit
(tests/verification/test_s3_dem2d_kernel.py), used where numba is missing.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from ctlib import _jit, validation
from ctlib.constants import GRAVITY_M_S2
from ctlib.errors import ParameterError
from ctlib.rng import check_seed
from ctlib.verification.s3_soil_tool import wedge

__all__ = [
    "DEEP_WIDE",
    "DEFAULT_SEED",
    "FRICTIONS",
    "LAB_DEPTHS_M",
    "LAB_WIDTHS_M",
    "MAX_COLLISION_STEPS",
    "MAX_IMPACT_SPEED_M_PER_S",
    "SHALLOW_NARROW",
    "SOLID_FRACTION_2D",
    "Bed",
    "CutResult",
    "DemConfig",
    "collide_pair",
    "cut",
    "lab_sweep",
    "pack_bed",
    "tilth_comparison",
    "tilth_ratios",
    "tool_row",
    "trends",
]

DEFAULT_SEED = 20260413
G_M_PER_S2 = GRAVITY_M_S2  # one constant for the book (ctlib.constants)
#: Nominal solid fraction of a random 2-D disk packing, used to set the grain density [-].
SOLID_FRACTION_2D = 0.80
#: Fastest approach of :func:`collide_pair` [m/s]. The largest overlap of the linear contact,
#: over the radius, is ``v sqrt(pi rho_p / (2 k))`` = 0.13 s/m x v at the default constants:
#: a quarter of a radius at 2 m/s (grains hit by the 0.4 m/s blade move slower than that).
MAX_IMPACT_SPEED_M_PER_S = 2.0
#: Work limit of :func:`collide_pair`: time steps of one collision [-]. 0.5 m/s needs about 70;
#: the limit keeps a call well under a second and refuses approaches slower than ~1 cm/s.
MAX_COLLISION_STEPS = 2_000


@dataclass(frozen=True)
class DemConfig:
    """Constants of the DEM (per metre of thickness; [chosen] unless noted).

    Attributes
    ----------
    bin_length_m, bed_depth_m : float
        Bin length and levelled bed depth [m] (spec 0.30 x 0.10; 0.24 long here, enough
        for the 0.12 m travel and the heap ahead of the blade).
    radius_min_m, radius_max_m : float
        Grain radii, uniform [m] (spec §24).
    bulk_density_kg_per_m3 : float
        Target bulk density of the bed [kg/m3] (paper, 1625).
    stiffness_n_per_m2 : float
        Normal contact stiffness per metre of thickness [N/m per m]; reduced (as in the
        spec) so the time step stays affordable: grain overlaps stay below ~10 % of a radius.
    restitution : float
        Normal coefficient of restitution [-] (spec 0.3).
    friction : float
        Grain-grain friction coefficient mu_p [-] (spec 0.5; swept 0.3/0.5/0.7).
    wall_friction : float
        Grain-wall friction [-] (spec 0.3).
    tool_friction_deg : float
        Soil-metal friction angle delta on the blade [deg] (20, as the wedge).
    tool_speed_m_per_s : float
        Blade speed [m/s]; 0.4 rather than the spec's 0.1 to keep the run short (the
        momentum flux ``rho v^2 d`` stays below 2 % of the draft; ``benchmarks/bench_dem.py``
        runs the spec's 0.1 m/s over 0.15 m).
    travel_m : float
        Blade travel [m] (0.12; spec 0.15).
    tool_start_m : float
        Initial blade position from the left wall [m].
    tool_thickness_m : float
        Blade thickness [m].
    dt_factor : float
        Time step as a fraction of sqrt(m_min / k) [-].
    settle_s : float
        Duration of the gravity deposition [s].
    deposition_friction : float
        Grain friction while the bed is deposited [-]: frictionless deposition packs the
        disks densely (solid fraction ~0.80, the nominal value that sets the grain density);
        the working friction applies from the levelling on.
    """

    bin_length_m: float = 0.24
    bed_depth_m: float = 0.10
    radius_min_m: float = 3.5e-3
    radius_max_m: float = 5.0e-3
    bulk_density_kg_per_m3: float = 1625.0
    stiffness_n_per_m2: float = 2.0e5
    restitution: float = 0.3
    friction: float = 0.5
    wall_friction: float = 0.3
    tool_friction_deg: float = 20.0
    tool_speed_m_per_s: float = 0.4
    travel_m: float = 0.12
    tool_start_m: float = 0.04
    tool_thickness_m: float = 2.0e-3
    dt_factor: float = 0.2
    settle_s: float = 0.25
    deposition_friction: float = 0.0

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        chk = validation.check_in_range
        chk("bin_length_m", self.bin_length_m, 0.05, 2.0, unit="m")
        chk("bed_depth_m", self.bed_depth_m, 0.02, 1.0, unit="m")
        chk("radius_min_m", self.radius_min_m, 1e-4, 0.05, unit="m")
        chk("radius_max_m", self.radius_max_m, self.radius_min_m, 0.05, unit="m")
        chk("bulk_density_kg_per_m3", self.bulk_density_kg_per_m3, 500.0, 3000.0, unit="kg/m3")
        validation.check_positive("stiffness_n_per_m2", self.stiffness_n_per_m2, unit="N/m2")
        chk("restitution", self.restitution, 0.0, 1.0, lower_inclusive=False)
        chk("friction", self.friction, 0.0, 2.0)
        chk("wall_friction", self.wall_friction, 0.0, 2.0)
        chk("tool_friction_deg", self.tool_friction_deg, 0.0, 45.0, unit="deg")
        chk("tool_speed_m_per_s", self.tool_speed_m_per_s, 0.0, 5.0, lower_inclusive=False)
        chk("travel_m", self.travel_m, 0.0, self.bin_length_m, lower_inclusive=False, unit="m")
        chk("tool_start_m", self.tool_start_m, 0.0, self.bin_length_m - self.travel_m, unit="m")
        chk("tool_thickness_m", self.tool_thickness_m, 0.0, 0.05, lower_inclusive=False, unit="m")
        chk("dt_factor", self.dt_factor, 0.0, 0.5, lower_inclusive=False)
        chk("settle_s", self.settle_s, 0.0, 10.0, lower_inclusive=False, unit="s")
        chk("deposition_friction", self.deposition_friction, 0.0, 2.0)

    @property
    def particle_density_kg_per_m3(self) -> float:
        """Grain density giving the target bulk density in a 2-D packing [kg/m3]."""
        return self.bulk_density_kg_per_m3 / SOLID_FRACTION_2D

    @property
    def mean_diameter_m(self) -> float:
        """Mean grain diameter [m]."""
        return self.radius_min_m + self.radius_max_m

    def time_step_s(self) -> float:
        """Time step [s]: ``dt_factor * sqrt(m_min / k)`` (m_min per metre of thickness)."""
        m_min = self.particle_density_kg_per_m3 * np.pi * self.radius_min_m**2
        return float(self.dt_factor * np.sqrt(m_min / self.stiffness_n_per_m2))


@dataclass(frozen=True)
class Bed:
    """A packed, levelled bed (arrays read-only)."""

    x_m: NDArray[np.float64]
    z_m: NDArray[np.float64]
    radius_m: NDArray[np.float64]
    config: DemConfig
    seed: int

    @property
    def n_particles(self) -> int:
        """Number of grains."""
        return int(self.radius_m.size)

    @property
    def surface_m(self) -> float:
        """Bed surface height [m] (the levelling height)."""
        return self.config.bed_depth_m

    @property
    def solid_fraction(self) -> float:
        """Grain area over bed area below the surface [-]."""
        area = np.pi * self.radius_m**2
        return float(area.sum() / (self.config.bin_length_m * self.surface_m))

    @property
    def bulk_density_kg_per_m3(self) -> float:
        """Grain mass over bed area [kg/m3]."""
        return self.solid_fraction * self.config.particle_density_kg_per_m3


@dataclass(frozen=True)
class CutResult:
    """Outcome of one blade pass.

    Attributes
    ----------
    depth_m, friction : float
        Working depth [m] and grain friction [-] of the run.
    draft_n_per_m : float
        Time-mean horizontal blade force over the steady second half, per metre of width [N/m].
    draft_std_n_per_m : float
        Standard deviation of the force signal in that window [N/m].
    disturbed_depth_m : float
        Disturbed bulk area per unit travel in the steady window [m].
    time_s, force_n_per_m : ndarray
        Force history (sampled every ten steps).
    n_steps : int
        Integration steps of the pass.
    """

    depth_m: float
    friction: float
    draft_n_per_m: float
    draft_std_n_per_m: float
    disturbed_depth_m: float
    time_s: NDArray[np.float64]
    force_n_per_m: NDArray[np.float64]
    n_steps: int

    def draft_n(self, width_m: float | NDArray[np.float64]) -> NDArray[np.float64]:
        """Draft of a tool of width ``width_m`` [N] (plane strain: ``F' w``)."""
        w = validation.check_positive("width_m", width_m, unit="m")
        return self.draft_n_per_m * w

    def disturbed_area_m2(self, width_m: float | NDArray[np.float64]) -> NDArray[np.float64]:
        """Transverse disturbed cross-section of a tool of width ``width_m`` [m2]."""
        w = validation.check_positive("width_m", width_m, unit="m")
        return self.disturbed_depth_m * w


#: Grid of the dimensionless step h = omega dt over which the damping ratio is calibrated
#: (dt_factor 0.2 gives h <= 0.2 sqrt(2) on grain pairs; values outside are clamped).
_H_GRID = np.linspace(0.02, 0.32, 11)
_PHASES = np.linspace(0.0, 1.0, 8, endpoint=False)


def _discrete_restitution(zeta: float, h: float) -> float:
    """Restitution of one clamped spring-dashpot contact integrated as the simulation does.

    Dimensionless overlap u (unit natural frequency, unit approach speed): semi-implicit Euler
    with step ``h``, contact force per effective mass max(u + 2 zeta u', 0) (a cable of grains
    carries no tension), averaged over the phase at which the contact starts within a step.
    """
    u = -_PHASES * h
    du = np.ones_like(u)
    for _ in range(int(60.0 / h)):
        force = np.where(u > 0.0, np.maximum(u + 2.0 * zeta * du, 0.0), 0.0)
        du = du - h * force
        u = u + h * du
        if np.all((u < 0.0) & (du < 0.0)):
            break
    return float(np.mean(-du))


@functools.cache
def _zeta_table(restitution: float) -> NDArray[np.float64]:
    """Damping ratio that gives ``restitution`` at each step of :data:`_H_GRID`.

    The textbook zeta = -ln e / sqrt(pi^2 + ln^2 e) assumes the dashpot may pull; with the
    no-tension clamp the contact ends early and rebounds faster (e about 0.40 for 0.3 asked),
    and the explicit integration shifts it further. The ratio is therefore calibrated on the
    integrator itself (issue 13).
    """
    from scipy.optimize import brentq

    out = np.empty_like(_H_GRID)
    for i, h in enumerate(_H_GRID):
        # the explicit scheme stays stable (and e monotone in zeta) for 2 zeta h < 1
        z_max = 0.5 / h
        if _discrete_restitution(z_max, h) > restitution:
            out[i] = z_max  # the strongest stable damping: as close as the step allows
            continue
        out[i] = brentq(
            lambda z, h=h: _discrete_restitution(z, h) - restitution, 0.0, z_max, xtol=1e-8
        )
    return out


def _damping(
    mass_eff: NDArray[np.float64], k: float, restitution: float, dt: float
) -> NDArray[np.float64]:
    """Dashpot coefficient giving the effective restitution ``e`` [N s/m per m].

    Of a clamped linear contact of effective mass ``mass_eff`` integrated with step ``dt``.

    gamma = 2 zeta sqrt(m k), zeta interpolated in h = dt sqrt(k / m) from the calibration
    :func:`_zeta_table`.
    """
    h = dt * np.sqrt(k / np.asarray(mass_eff, dtype=float))
    zeta = np.interp(h, _H_GRID, _zeta_table(float(restitution)))
    return 2.0 * zeta * np.sqrt(mass_eff * k)


class _Sim:
    """State and force evaluation of one DEM run (internal)."""

    def __init__(
        self,
        x: NDArray[np.float64],
        z: NDArray[np.float64],
        r: NDArray[np.float64],
        cfg: DemConfig,
        friction: float,
    ) -> None:
        self.cfg = cfg
        self.pos = np.column_stack([x, z]).astype(float)
        self.vel = np.zeros_like(self.pos)
        self.r = r.astype(float)
        self.m = cfg.particle_density_kg_per_m3 * np.pi * self.r**2
        self.k = cfg.stiffness_n_per_m2
        self.kt = 2.0 / 7.0 * self.k
        self.mu = friction
        self.dt = cfg.time_step_s()
        self.skin = 0.4 * cfg.radius_min_m
        self.keys = np.zeros(0, dtype=np.int64)
        self.xi = np.zeros(0)
        self.tool_x: float | None = None
        self.tool_tip_z = 0.0
        #: the compiled step (:func:`_step_compiled`), or None for the numpy reference
        self.kernel = _step_compiled()
        self._tables_src: tuple | None = None
        self._tables_val: tuple = ()
        self._moved_sq = np.zeros(1)
        self._tool_consts = (
            0.5 * cfg.tool_thickness_m,
            float(cfg.tool_speed_m_per_s),
            float(np.tan(np.deg2rad(cfg.tool_friction_deg))),
        )
        self._build_list()

    def _build_list(self) -> None:
        tree = cKDTree(self.pos)
        cutoff = 2 * self.cfg.radius_max_m + self.skin
        pairs = tree.query_pairs(cutoff, output_type="ndarray")
        self.pi = pairs[:, 0].astype(np.int64)
        self.pj = pairs[:, 1].astype(np.int64)
        self.pos_at_build = self.pos.copy()

    def forces(self, global_damping: float = 0.0) -> tuple[NDArray[np.float64], float]:
        """Forces on the grains [N/m] and the horizontal force the tool exerts [N/m].

        The compiled kernel when numba is there (:attr:`kernel`), else :meth:`forces_numpy`;
        both update the tangential-spring history and give bit-identical results.
        """
        if self.kernel is None:
            return self.forces_numpy(global_damping)
        f = np.empty_like(self.pos)
        tool_fx = self._run_kernel(f, global_damping, integrate=False)
        return f, tool_fx

    def forces_numpy(self, global_damping: float = 0.0) -> tuple[NDArray[np.float64], float]:
        """Forces on the grains [N/m] and the tool's horizontal force [N/m] (numpy reference).

        The reference the compiled kernel (:func:`_step_loop`) must match bit for bit
        (tests/verification/test_s3_dem2d_kernel.py).
        """
        n = self.r.size
        cfg = self.cfg
        f = np.zeros_like(self.pos)
        f[:, 1] = -self.m * G_M_PER_S2
        # Grain-grain contacts.
        i, j = self.pi, self.pj
        dvec = self.pos[j] - self.pos[i]
        dist = np.hypot(dvec[:, 0], dvec[:, 1])
        overlap = self.r[i] + self.r[j] - dist
        c = overlap > 0
        i, j, dvec, dist, overlap = i[c], j[c], dvec[c], dist[c], overlap[c]
        nrm = dvec / dist[:, None]
        tan = np.column_stack([-nrm[:, 1], nrm[:, 0]])
        dv = self.vel[j] - self.vel[i]
        vn = np.einsum("ij,ij->i", dv, nrm)
        vt = np.einsum("ij,ij->i", dv, tan)
        m_eff = self.m[i] * self.m[j] / (self.m[i] + self.m[j])
        gam = _damping(m_eff, self.k, cfg.restitution, self.dt)
        fn = np.maximum(self.k * overlap - gam * vn, 0.0)
        # Tangential spring: carry the displacement of contacts that persist.
        keys = i * n + j
        xi = np.zeros(keys.size)
        if self.keys.size:
            idx = np.searchsorted(self.keys, keys).clip(max=self.keys.size - 1)
            hit = self.keys[idx] == keys
            xi[hit] = self.xi[idx[hit]]
        xi += vt * self.dt
        gam_t = gam * np.sqrt(2.0 / 7.0)
        ft = -self.kt * xi - gam_t * vt
        cap = self.mu * fn
        slip = np.abs(ft) > cap
        ft = np.where(slip, np.sign(ft) * cap, ft)
        # On slip the spring is reset to the Coulomb limit (no energy stored beyond it).
        xi = np.where(slip, -ft / self.kt, xi)
        order = np.argsort(keys)
        self.keys, self.xi = keys[order], xi[order]
        fij = fn[:, None] * nrm + ft[:, None] * tan  # force on j
        f[:, 0] += np.bincount(j, fij[:, 0], n) - np.bincount(i, fij[:, 0], n)
        f[:, 1] += np.bincount(j, fij[:, 1], n) - np.bincount(i, fij[:, 1], n)
        # Rigid walls: bottom (normal +z), left (+x), right (-x).
        self._wall(f, self.pos[:, 1], np.array([0.0, 1.0]), cfg.wall_friction)
        self._wall(f, self.pos[:, 0], np.array([1.0, 0.0]), cfg.wall_friction)
        self._wall(f, cfg.bin_length_m - self.pos[:, 0], np.array([-1.0, 0.0]), cfg.wall_friction)
        tool_fx = self._tool(f) if self.tool_x is not None else 0.0
        if global_damping:
            f -= global_damping * self.m[:, None] * self.vel
        return f, tool_fx

    def _wall(
        self, f: NDArray[np.float64], gap: NDArray[np.float64], nrm: NDArray[np.float64], mu: float
    ) -> None:
        overlap = self.r - gap
        c = np.flatnonzero(overlap > 0)
        if c.size:
            self._rigid_contact(f, c, overlap[c], np.broadcast_to(nrm, (c.size, 2)), 0.0, mu)

    def _rigid_contact(
        self,
        f: NDArray[np.float64],
        c: NDArray[np.int64],
        overlap: NDArray[np.float64],
        nrm: NDArray[np.float64],
        wall_vx: float,
        mu: float,
    ) -> NDArray[np.float64]:
        """Add a rigid-body contact force to grains ``c``; return it (on the grains)."""
        tan = np.column_stack([-nrm[:, 1], nrm[:, 0]])
        dv = self.vel[c] - np.array([wall_vx, 0.0])
        vn = np.einsum("ij,ij->i", dv, nrm)
        vt = np.einsum("ij,ij->i", dv, tan)
        gam = _damping(self.m[c], self.k, self.cfg.restitution, self.dt)
        fn = np.maximum(self.k * overlap - gam * vn, 0.0)
        # Rigid surfaces: viscous-regularised Coulomb friction (no stored history needed).
        ft = -np.sign(vt) * np.minimum(mu * fn, 2.0 * gam * np.abs(vt))
        fc = fn[:, None] * nrm + ft[:, None] * tan
        f[c] += fc
        return fc

    def _tool(self, f: NDArray[np.float64]) -> float:
        cfg = self.cfg
        half = 0.5 * cfg.tool_thickness_m
        dx = self.pos[:, 0] - self.tool_x
        near = np.flatnonzero(np.abs(dx) < self.r + half)
        if not near.size:
            return 0.0
        zc = np.maximum(self.pos[near, 1], self.tool_tip_z)  # closest point on the blade
        vec = np.column_stack([dx[near], self.pos[near, 1] - zc])
        dist = np.hypot(vec[:, 0], vec[:, 1])
        overlap = self.r[near] + half - dist
        c = overlap > 0
        if not c.any():
            return 0.0
        nrm = vec[c] / np.maximum(dist[c], 1e-12)[:, None]
        fc = self._rigid_contact(
            f,
            near[c],
            overlap[c],
            nrm,
            cfg.tool_speed_m_per_s,
            float(np.tan(np.deg2rad(cfg.tool_friction_deg))),
        )
        return float(fc[:, 0].sum())

    def step(self, global_damping: float = 0.0) -> float:
        """One semi-implicit Euler step; the tool's horizontal force [N/m]."""
        if self.kernel is None:
            f, tool_fx = self.forces_numpy(global_damping)
            self.vel += f / self.m[:, None] * self.dt
            self.pos += self.vel * self.dt
            moved = np.max(np.sum((self.pos - self.pos_at_build) ** 2, axis=1))
        else:
            f = np.empty_like(self.pos)
            tool_fx = self._run_kernel(f, global_damping, integrate=True)
            moved = self._moved_sq[0]
        if self.tool_x is not None:
            self.tool_x += self.cfg.tool_speed_m_per_s * self.dt
        if moved > (0.5 * self.skin) ** 2:
            self._build_list()
        return tool_fx

    def _tables(self) -> tuple:
        """The kernel's inputs that change only with the neighbour list (rebuilt with it).

        The pairs, their order by contact key, the pair and grain dashpots (:func:`_damping`
        of every listed pair and every grain: elementwise, so the values are those the
        reference computes on the pairs in contact) and the scalar constants.
        """
        src = self._tables_src
        if src is None or src[0] is not self.pi or src[1] is not self.pj or src[2] is not self.m:
            cfg = self.cfg
            mi, mj = self.m[self.pi], self.m[self.pj]
            gam_pair = _damping(mi * mj / (mi + mj), self.k, cfg.restitution, self.dt)
            gam_grain = _damping(self.m, self.k, cfg.restitution, self.dt)
            order = np.argsort(self.pi * self.r.size + self.pj)
            self._tables_val = (
                np.ascontiguousarray(self.pi, dtype=np.int64),
                np.ascontiguousarray(self.pj, dtype=np.int64),
                np.ascontiguousarray(order, dtype=np.int64),
                np.ascontiguousarray(gam_pair, dtype=np.float64),
                np.ascontiguousarray(gam_grain, dtype=np.float64),
                float(self.k), float(self.kt), float(self.dt), float(self.mu), _SQRT_2_7,
                float(cfg.wall_friction), float(cfg.bin_length_m),
            )  # fmt: skip
            self._tables_src = (self.pi, self.pj, self.m)
        return self._tables_val

    def _run_kernel(self, f: NDArray[np.float64], global_damping: float, integrate: bool) -> float:
        """Call the compiled step on the state (in place) and keep the new history."""
        pairs, tool_on = self._tables(), self.tool_x is not None
        tool_fc = np.empty((self.r.size, 2))
        self.keys, self.xi, n_tool = self.kernel(
            self.pos, self.vel, self.pos_at_build, self.r, self.m, *pairs, self.keys, self.xi,
            tool_on, float(self.tool_x) if tool_on else 0.0, float(self.tool_tip_z),
            *self._tool_consts, float(global_damping), integrate, f, tool_fc, self._moved_sq,
        )  # fmt: skip
        # the reference sums the tool's contact forces with numpy (pairwise), so does this
        return float(tool_fc[:n_tool, 0].sum()) if n_tool else 0.0


# ---------------------------------------------------------------- compiled kernel (numba)

#: ``np.sqrt(2 / 7)``, the tangential over the normal dashpot of a grain pair [-].
_SQRT_2_7 = float(np.sqrt(2.0 / 7.0))


def _step_loop(pos, vel, pos_at_build, r, m, pi, pj, order, gam_pair, gam_grain, k, kt, dt,
               mu, gam_t_factor, wall_mu, bin_length, prev_keys, prev_xi, tool_on, tool_x,
               tool_tip_z, half, tool_speed, tool_mu, global_damping, integrate, f, tool_fc,
               moved_sq):  # fmt: skip
    """Forces of one step (and, with ``integrate``, the step itself), in place.

    The arithmetic of :meth:`_Sim.forces_numpy` in the same order, so the results are
    bit-identical (no fastmath): a dot product of two columns is ``a0*b0 + a1*b1``; the
    grain-grain forces are summed per grain in pair order into one array for the ``j`` ends
    and one for the ``i`` ends, then subtracted (``np.bincount(j, w) - np.bincount(i, w)``);
    every grain then takes the bottom, left and right wall, the tool and the global damping, in
    that order. The tangential history is read by a merge of the neighbour list walked in key
    order with the previous (sorted) contact keys, and written back in key order.

    Returns the new contact keys and springs (sorted by key) and the number of tool contacts,
    whose forces are the first rows of ``tool_fc``; with ``integrate`` the velocities and
    positions are stepped and ``moved_sq[0]`` is the largest squared move since the list
    was built.
    """
    n = r.size
    n_pairs = pi.size
    n_prev = prev_keys.size
    keys_out = np.empty(n_pairs, dtype=np.int64)
    xi_out = np.empty(n_pairs)
    touch = np.zeros(n_pairs, dtype=np.bool_)
    fij0 = np.empty(n_pairs)
    fij1 = np.empty(n_pairs)
    # grain-grain contacts, in key order (the history's order)
    n_c = 0
    q = 0
    for s in range(n_pairs):
        p = order[s]
        i = pi[p]
        j = pj[p]
        d0 = pos[j, 0] - pos[i, 0]
        d1 = pos[j, 1] - pos[i, 1]
        dist = math.hypot(d0, d1)
        overlap = r[i] + r[j] - dist
        if not overlap > 0.0:
            continue
        n0 = d0 / dist
        n1 = d1 / dist
        t0 = -n1
        t1 = n0
        dv0 = vel[j, 0] - vel[i, 0]
        dv1 = vel[j, 1] - vel[i, 1]
        vn = dv0 * n0 + dv1 * n1
        vt = dv0 * t0 + dv1 * t1
        gam = gam_pair[p]
        fn = k * overlap - gam * vn
        if not (fn >= 0.0 or fn != fn):  # np.maximum(fn, 0.0), NaN kept
            fn = 0.0
        key = i * n + j
        while q < n_prev and prev_keys[q] < key:
            q += 1
        xi = 0.0
        if q < n_prev and prev_keys[q] == key:
            xi = prev_xi[q]
        xi = xi + vt * dt
        ft = -kt * xi - (gam * gam_t_factor) * vt
        cap = mu * fn
        if abs(ft) > cap:
            ft = (1.0 if ft > 0.0 else -1.0) * cap
            xi = -ft / kt
        keys_out[n_c] = key
        xi_out[n_c] = xi
        n_c += 1
        touch[p] = True
        fij0[p] = fn * n0 + ft * t0
        fij1[p] = fn * n1 + ft * t1
    # the two bincounts of each component, in pair order
    on_j0 = np.zeros(n)
    on_i0 = np.zeros(n)
    on_j1 = np.zeros(n)
    on_i1 = np.zeros(n)
    for p in range(n_pairs):
        if touch[p]:
            i = pi[p]
            j = pj[p]
            on_j0[j] += fij0[p]
            on_i0[i] += fij0[p]
            on_j1[j] += fij1[p]
            on_i1[i] += fij1[p]
    n_tool = 0
    for a in range(n):
        fa0 = 0.0 + (on_j0[a] - on_i0[a])
        fa1 = -m[a] * G_M_PER_S2 + (on_j1[a] - on_i1[a])
        # rigid surfaces: 0 bottom (+z), 1 left (+x), 2 right (-x), 3 the tool
        for w in range(4):
            if w == 0:
                overlap = r[a] - pos[a, 1]
                n0, n1, wall_vx, mu_w = 0.0, 1.0, 0.0, wall_mu
            elif w == 1:
                overlap = r[a] - pos[a, 0]
                n0, n1, wall_vx, mu_w = 1.0, 0.0, 0.0, wall_mu
            elif w == 2:
                overlap = r[a] - (bin_length - pos[a, 0])
                n0, n1, wall_vx, mu_w = -1.0, 0.0, 0.0, wall_mu
            else:
                if not tool_on:
                    continue
                dx = pos[a, 0] - tool_x
                if not abs(dx) < r[a] + half:
                    continue
                zc = pos[a, 1]
                if not (zc >= tool_tip_z or zc != zc):  # np.maximum(z, tip)
                    zc = tool_tip_z
                v1 = pos[a, 1] - zc
                dist = math.hypot(dx, v1)
                overlap = r[a] + half - dist
                den = dist
                if not (den >= 1e-12 or den != den):  # np.maximum(dist, 1e-12)
                    den = 1e-12
                n0 = dx / den
                n1 = v1 / den
                wall_vx, mu_w = tool_speed, tool_mu
            if not overlap > 0.0:
                continue
            t0 = -n1
            t1 = n0
            dv0 = vel[a, 0] - wall_vx
            dv1 = vel[a, 1] - 0.0
            vn = dv0 * n0 + dv1 * n1
            vt = dv0 * t0 + dv1 * t1
            gam = gam_grain[a]
            fn = k * overlap - gam * vn
            if not (fn >= 0.0 or fn != fn):
                fn = 0.0
            lim = mu_w * fn
            visc = 2.0 * gam * abs(vt)
            if not (lim <= visc or lim != lim):  # np.minimum(lim, visc)
                lim = visc
            sgn = 1.0 if vt > 0.0 else (-1.0 if vt < 0.0 else (0.0 if vt == 0.0 else vt))
            ft = -sgn * lim
            fc0 = fn * n0 + ft * t0
            fc1 = fn * n1 + ft * t1
            fa0 += fc0
            fa1 += fc1
            if w == 3:
                tool_fc[n_tool, 0] = fc0
                tool_fc[n_tool, 1] = fc1
                n_tool += 1
        if global_damping != 0.0:
            fa0 -= global_damping * m[a] * vel[a, 0]
            fa1 -= global_damping * m[a] * vel[a, 1]
        f[a, 0] = fa0
        f[a, 1] = fa1
    if integrate:
        worst = -np.inf
        for a in range(n):
            vel[a, 0] += f[a, 0] / m[a] * dt
            vel[a, 1] += f[a, 1] / m[a] * dt
            pos[a, 0] += vel[a, 0] * dt
            pos[a, 1] += vel[a, 1] * dt
            e0 = pos[a, 0] - pos_at_build[a, 0]
            e1 = pos[a, 1] - pos_at_build[a, 1]
            sq = e0 * e0 + e1 * e1
            if sq > worst or sq != sq:
                worst = sq
        moved_sq[0] = worst
    return keys_out[:n_c], xi_out[:n_c], n_tool


def _step_compiled():
    """The numba-compiled :func:`_step_loop`, or ``None`` where numba is not installed."""
    return _jit.compiled(_step_loop)


def collide_pair(
    speed_m_per_s: float,
    restitution: float = 0.3,
    friction: float = 0.5,
    offset: float = 0.0,
    radius_m: float = 4e-3,
    config: DemConfig | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Head-on (or offset) collision of two equal free grains, without gravity or walls.

    For the tests: grain 0 moves at ``speed_m_per_s`` towards grain 1 at rest; ``offset``
    is the impact parameter in radii (0 = head-on).

    Parameters
    ----------
    speed_m_per_s : float
        Approach speed, in (0, :data:`MAX_IMPACT_SPEED_M_PER_S`]. [m/s]
    restitution : float
        Normal coefficient of restitution, in (0, 1]. [-]
    friction : float
        Grain-grain friction coefficient, in [0, 2]. [-]
    offset : float
        Impact parameter in radii, in [0, 1.9]. [-]
    radius_m : float
        Radius of both grains, inside the configuration's grain-radius range
        ``[radius_min_m, radius_max_m]`` (the time step is set for it). [m]
    config : DemConfig, optional
        DEM constants (default :class:`DemConfig`).

    Returns
    -------
    (masses [kg/m], velocities before [m/s], velocities after [m/s]), shapes (2,), (2, 2), (2, 2).

    Raises
    ------
    ctlib.errors.ParameterError
        An argument that is not one finite number in its range, a ``config`` that is not a
        :class:`DemConfig`, or an approach so slow that the run would exceed
        :data:`MAX_COLLISION_STEPS` time steps.
    """

    def scalar(
        name: str, value: float, lo: float, hi: float, open_lo: bool = False, unit: str = ""
    ) -> float:
        checked = validation.check_in_range(
            name, value, lo, hi, lower_inclusive=not open_lo, unit=unit
        )
        return validation.as_scalar(name, checked)

    if config is not None and not isinstance(config, DemConfig):
        raise ParameterError(f"config: expected a DemConfig or None, got {type(config).__name__}")
    base = config or DemConfig()
    speed_m_per_s = scalar(
        "speed_m_per_s", speed_m_per_s, 0.0, MAX_IMPACT_SPEED_M_PER_S, open_lo=True, unit="m/s"
    )
    restitution = scalar("restitution", restitution, 0.0, 1.0, open_lo=True)
    friction = scalar("friction", friction, 0.0, 2.0)
    offset = scalar("offset", offset, 0.0, 1.9)
    radius_m = scalar("radius_m", radius_m, base.radius_min_m, base.radius_max_m, unit="m")
    cfg = replace(base, restitution=restitution, friction=friction)
    gap = 0.5 * radius_m
    x = np.array([0.1, 0.1 + 2 * radius_m + gap])
    z = np.array([0.5, 0.5 + offset * radius_m])
    sim = _Sim(x, z, np.array([radius_m, radius_m]), cfg, friction)
    # Two grains, one pair: the pair is always in the contact list (the neighbour search's
    # cutoff, built for a bed, misses a wide offset or a grain near radius_max_m).
    sim.pi, sim.pj = np.array([0], dtype=np.int64), np.array([1], dtype=np.int64)
    sim.vel[0, 0] = speed_m_per_s
    before = sim.vel.copy()
    contact_time = np.pi * np.sqrt(0.5 * sim.m[0] / sim.k)
    # travel to first contact: the gap, plus what the offset takes off the centre distance
    travel_m = gap + (2.0 - np.sqrt(4.0 - offset**2)) * radius_m
    n_steps = int((travel_m / speed_m_per_s + 3 * contact_time) / sim.dt) + 1
    if n_steps > MAX_COLLISION_STEPS:
        slowest = travel_m / (MAX_COLLISION_STEPS * sim.dt - 3 * contact_time)
        raise ParameterError(
            f"speed_m_per_s: value {speed_m_per_s:g} m/s needs {n_steps} time steps to close "
            f"the gap (limit {MAX_COLLISION_STEPS}); use at least {slowest:.3g} m/s"
        )
    for _ in range(n_steps):
        f, _ = sim.forces()
        f[:, 1] += sim.m * G_M_PER_S2  # no gravity in this test
        sim.vel += f / sim.m[:, None] * sim.dt
        sim.pos += sim.vel * sim.dt
    return sim.m.copy(), before, sim.vel.copy()


@functools.cache
def _packed(cfg: DemConfig, seed: int) -> Bed:
    rng = np.random.default_rng(seed)
    spacing = 2.05 * cfg.radius_max_m
    ncol = int((cfg.bin_length_m - spacing) / spacing) + 1
    # Enough grains to overfill the bin by ~20 % before levelling.
    mean_area = (
        np.pi
        * (cfg.radius_min_m**2 + cfg.radius_min_m * cfg.radius_max_m + cfg.radius_max_m**2)
        / 3
    )
    n_need = 1.2 * SOLID_FRACTION_2D * cfg.bin_length_m * cfg.bed_depth_m / mean_area
    nrow = int(np.ceil(n_need / ncol))
    ix, iz = np.meshgrid(np.arange(ncol), np.arange(nrow))
    x = (ix.ravel() + 0.5) * spacing + (cfg.bin_length_m - ncol * spacing) / 2
    z = (iz.ravel() + 0.5) * spacing
    r = rng.uniform(cfg.radius_min_m, cfg.radius_max_m, x.size)
    x = x + rng.uniform(-0.1, 0.1, x.size) * spacing  # break the lattice symmetry
    sim = _Sim(x, z, r, cfg, cfg.deposition_friction)
    n_settle = int(cfg.settle_s / sim.dt)
    for _ in range(n_settle):
        sim.step(global_damping=5.0)
    # Level at the bed depth and let the remaining grains come to rest.
    keep = sim.pos[:, 1] + sim.r <= cfg.bed_depth_m
    sim = _Sim(sim.pos[keep, 0], sim.pos[keep, 1], sim.r[keep], cfg, cfg.friction)
    for _ in range(n_settle // 3):
        sim.step(global_damping=5.0)
    pos = sim.pos.copy()
    rad = sim.r.copy()
    for a in (pos, rad):
        a.setflags(write=False)
    return Bed(pos[:, 0], pos[:, 1], rad, cfg, seed)


def pack_bed(config: DemConfig | None = None, seed: int = DEFAULT_SEED) -> Bed:
    """Gravity-deposited, levelled bed of grains (cached per configuration and seed).

    Parameters
    ----------
    config : DemConfig, optional
        DEM constants (default :class:`DemConfig`).
    seed : int
        Seed of the grain radii and the lattice jitter (spec: 20260413).

    Returns
    -------
    Bed
    """
    return _packed(config or DemConfig(), check_seed(seed))


@functools.cache
def _cut(cfg: DemConfig, seed: int, depth_m: float, friction: float) -> CutResult:
    bed = _packed(cfg, seed)
    x0 = cfg.tool_start_m
    tip = bed.surface_m - depth_m
    # Open the slot the blade starts in: grains it would overlap are removed.
    half = 0.5 * cfg.tool_thickness_m
    zc = np.maximum(bed.z_m, tip)
    clear = np.hypot(bed.x_m - x0, bed.z_m - zc) > bed.radius_m + half
    sim = _Sim(bed.x_m[clear], bed.z_m[clear], bed.radius_m[clear], cfg, friction)
    start = sim.pos.copy()
    sim.tool_x = x0
    sim.tool_tip_z = tip
    n_steps = round(cfg.travel_m / cfg.tool_speed_m_per_s / sim.dt)
    fx = np.empty(n_steps)
    for k in range(n_steps):
        fx[k] = sim.step()
    steady = fx[n_steps // 2 :]
    # Tilth: grains that began in the steady window and moved more than a mean diameter.
    lo, hi = x0 + 0.5 * cfg.travel_m, x0 + cfg.travel_m
    in_window = (start[:, 0] >= lo) & (start[:, 0] < hi)
    moved = np.hypot(*(sim.pos - start).T) > cfg.mean_diameter_m
    area = np.pi * sim.r[in_window & moved] ** 2
    disturbed_depth = float(area.sum() / bed.solid_fraction / (hi - lo))
    t = np.arange(n_steps) * sim.dt
    return CutResult(
        depth_m=depth_m,
        friction=friction,
        draft_n_per_m=float(steady.mean()),
        draft_std_n_per_m=float(steady.std()),
        disturbed_depth_m=disturbed_depth,
        time_s=t[::10].copy(),
        force_n_per_m=fx[::10].copy(),
        n_steps=n_steps,
    )


def cut(
    depth_m: float,
    friction: float | None = None,
    config: DemConfig | None = None,
    seed: int = DEFAULT_SEED,
) -> CutResult:
    """Pull the blunt vertical blade through the packed bed (cached per inputs).

    Parameters
    ----------
    depth_m : float
        Working depth of the blade below the bed surface [m], in (0, 0.8 bed depth].
    friction : float, optional
        Grain-grain friction for the cut [-], in [0, 2] (default: the configuration's).
        The bed is packed once with the configuration's friction.
    config : DemConfig, optional
        DEM constants.
    seed : int
        Bed seed (spec 20260413).

    Returns
    -------
    CutResult
        Draft per metre of width [N/m], disturbed depth [m] and the force history.

    Raises
    ------
    ctlib.errors.ParameterError
        For a depth, friction or seed out of range.
    """
    cfg = config or DemConfig()
    d = float(
        validation.check_in_range(
            "depth_m", depth_m, 0.0, 0.8 * cfg.bed_depth_m, lower_inclusive=False, unit="m"
        )
    )
    mu = (
        cfg.friction
        if friction is None
        else validation.as_scalar(
            "friction", validation.check_in_range("friction", friction, 0.0, 2.0)
        )
    )
    return _cut(cfg, check_seed(seed), d, mu)


#: Lab-scale tool sizes of the sweep (spec §24) [m].
LAB_DEPTHS_M = (0.02, 0.04, 0.06)
LAB_WIDTHS_M = (0.015, 0.03, 0.045)
#: Grain friction values of the friction sweep [-] (at 3 cm x 4 cm).
FRICTIONS = (0.3, 0.5, 0.7)
#: The two tools of the tilth comparison, (width, depth) [m].
SHALLOW_NARROW = (0.015, 0.02)
DEEP_WIDE = (0.045, 0.06)


def lab_sweep(config: DemConfig | None = None, seed: int = DEFAULT_SEED) -> pd.DataFrame:
    """DEM and wedge draft for every lab tool (depth x width at mu_p 0.5, plus mu_p sweep).

    Five DEM passes (three depths at the configuration's friction, two more frictions at
    4 cm); each width is the plane-strain scaling of the pass at its depth. The wedge columns
    are :func:`ctlib.verification.s3_soil_tool.wedge.draft_n` for the same tool, cohesionless and with the field
    cohesion.

    Returns
    -------
    DataFrame
        Columns ``depth_m, width_m, friction, dem_draft_n, dem_draft_std_n,
        dem_disturbed_area_m2, wedge_draft_n, wedge_field_draft_n, wedge_disturbed_area_m2``.
    """
    cfg = config or DemConfig()
    rows = []
    cases = [(d, w, cfg.friction) for d in LAB_DEPTHS_M for w in LAB_WIDTHS_M]
    cases += [(0.04, 0.03, mu) for mu in FRICTIONS if mu != cfg.friction]
    for d, w, mu in cases:
        res = cut(d, mu, cfg, seed)
        rows.append(
            {
                "depth_m": d,
                "width_m": w,
                "friction": mu,
                "dem_draft_n": float(res.draft_n(w)),
                "dem_draft_std_n": res.draft_std_n_per_m * w,
                "dem_disturbed_area_m2": float(res.disturbed_area_m2(w)),
            }
        )
    out = pd.DataFrame(rows)
    d_m, w_m = out["depth_m"].to_numpy(), out["width_m"].to_numpy()
    out["wedge_draft_n"] = wedge.draft_n(d_m, w_m)
    out["wedge_field_draft_n"] = wedge.draft_n(d_m, w_m, cohesion_pa=wedge.FIELD_COHESION_PA)
    out["wedge_disturbed_area_m2"] = wedge.disturbed_area_m2(d_m, w_m)
    return out


def tool_row(frame: pd.DataFrame, width_m: float, depth_m: float, friction: float) -> pd.Series:
    """The single row of a sweep frame for one tool and particle friction.

    Raises
    ------
    ParameterError
        If the frame holds no row, or more than one, for that tool.
    """
    sel = (
        np.isclose(frame["width_m"], width_m)
        & np.isclose(frame["depth_m"], depth_m)
        & np.isclose(frame["friction"], friction)
    )
    if sel.sum() != 1:
        raise ParameterError(
            f"sweep: no single row for w={width_m} m, d={depth_m} m, mu={friction}"
        )
    return frame[sel].iloc[0]


def tilth_ratios(shallow_narrow: pd.Series, deep_wide: pd.Series) -> dict[str, float]:
    """Area, draft and draft-per-area ratios of two sweep rows, for the DEM and the wedge.

    ``{m}_area_ratio`` = deep-wide / shallow-narrow disturbed area, ``{m}_draft_ratio`` =
    shallow-narrow / deep-wide draft, ``{m}_per_area_ratio`` = shallow-narrow / deep-wide draft
    per disturbed area, for ``m`` in ``dem`` and ``wedge`` (a tool that disturbs nothing gives
    an infinite area ratio and a zero per-area ratio).
    """
    out: dict[str, float] = {}
    for m in ("dem", "wedge"):
        a_sn, a_dw = shallow_narrow[f"{m}_disturbed_area_m2"], deep_wide[f"{m}_disturbed_area_m2"]
        f_sn, f_dw = shallow_narrow[f"{m}_draft_n"], deep_wide[f"{m}_draft_n"]
        out[f"{m}_area_ratio"] = float(a_dw / a_sn) if a_sn > 0 else float("inf")
        out[f"{m}_draft_ratio"] = float(f_sn / f_dw)
        out[f"{m}_per_area_ratio"] = float((f_sn / a_sn) / (f_dw / a_dw)) if a_sn > 0 else 0.0
    return out


def tilth_comparison(sweep: pd.DataFrame, friction: float = 0.5) -> dict[str, float]:
    """Shallow-narrow versus deep-wide tool (fig:f27): area, draft and draft-per-area ratios.

    Returns
    -------
    dict
        ``area_ratio`` (deep-wide / shallow-narrow disturbed area), ``draft_ratio``
        (shallow-narrow / deep-wide draft), ``per_area_ratio`` (shallow-narrow / deep-wide
        draft per unit disturbed area), each for the DEM (``dem_``) and the wedge (``wedge_``).
    """
    return tilth_ratios(
        tool_row(sweep, *SHALLOW_NARROW, friction), tool_row(sweep, *DEEP_WIDE, friction)
    )


def trends(sweep: pd.DataFrame, friction: float = 0.5) -> dict[str, bool]:
    """The D-39 gates.

    Draft rises with depth, width and friction; DEM above the cohesionless wedge; the narrow tool
    disturbs less.
    """
    base = sweep[np.isclose(sweep["friction"], friction)]
    by_depth = base.pivot(index="depth_m", columns="width_m", values="dem_draft_n")
    mu = sweep[np.isclose(sweep["depth_m"], 0.04) & np.isclose(sweep["width_m"], 0.03)]
    mu = mu.sort_values("friction")["dem_draft_n"].to_numpy()
    tilth = tilth_comparison(sweep, friction)
    return {
        "rises_with_depth": bool((np.diff(by_depth.to_numpy(), axis=0) > 0).all()),
        "rises_with_width": bool((np.diff(by_depth.to_numpy(), axis=1) > 0).all()),
        "rises_with_friction": bool(mu.size >= 2 and (np.diff(mu) > 0).all()),
        "above_cohesionless_wedge": bool((sweep["dem_draft_n"] > sweep["wedge_draft_n"]).all()),
        "narrow_disturbs_less": tilth["dem_area_ratio"] > 1.0,
    }
