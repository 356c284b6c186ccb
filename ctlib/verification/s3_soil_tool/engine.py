"""Numba-compiled 3-D soft-sphere DEM kernel (S3; models.md §24).

Contacts between spheres ``i`` and ``j`` (unit normal ``n`` from ``i`` to ``j``, overlap
``delta = r_i + r_j - |x_j - x_i|``, effective radius ``R*`` and mass ``m*``):

* **Hertz normal force** ``F_n = max(4/3 E* sqrt(R*) delta^{3/2} - c_n sqrt(S_n m*) v_n, 0)``
  with ``S_n = 2 E* sqrt(R* delta)``; the dimensionless damping ``c_n`` is calibrated
  (:func:`damping_for_restitution`) so the normal restitution equals the asked value.
* **Mindlin tangential force** ``F_t = -S_t xi - c_n sqrt(S_t m*) v_t``, ``S_t = 8 G* sqrt(R* delta)``,
  with the tangential spring ``xi`` carried over the life of the contact (rotated into the
  current tangent plane) and capped by Coulomb, ``|F_t| <= mu F_n``.
* **Rolling resistance** (constant torque, type A): ``M_r = -mu_r R* F_n w_rel/|w_rel|``,
  limited so it cannot reverse the relative spin within a step.

The bin's five walls (floor, two ends, two sides) and the tool (an axis-aligned box moving in
+x) are rigid: the same laws with ``R* = r``, ``m* = m`` and the rigid-wall moduli.
Neighbours come from a cell list (cell edge = the Verlet cutoff), rebuilt when a particle has
moved half the skin. The whole time loop runs compiled and serial (one core; deterministic
summation order). Integration is symplectic Euler.
"""

from __future__ import annotations

import contextlib
import functools
import signal
import threading

import numba
import numpy as np
from numba import njit
from numpy.typing import NDArray
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from ctlib.constants import GRAVITY_M_S2

__all__ = [
    "Material",
    "State",
    "damping_for_restitution",
    "restitution_for_damping",
]

#: Wall slots of the per-particle history: floor, x=0, x=L, y=0, y=W, tool.
N_WALLS = 6


def contact_solution(c_n: float) -> tuple[float, float]:
    """Restitution and dimensionless duration of the clipped damped Hertz contact.

    In units where the impact speed ``v`` and the Hertz scales are one, the overlap obeys
    ``s'' = -max(s^{3/2} + c_n sqrt(3/2) s^{1/4} s', 0)`` with ``s(0) = 0, s'(0) = 1``; the
    restitution ``-s'`` at separation does not depend on speed, radius or modulus, and the
    contact lasts ``tau (m*/K)^{2/5} v^{-1/5}`` with ``K = 4/3 E* sqrt(R*)``
    (``tau = 3.218`` for ``c_n = 0``, the elastic Hertz value).
    """
    k = c_n * np.sqrt(1.5)

    def rhs(_t: float, y: NDArray[np.float64]) -> list[float]:
        s = max(y[0], 0.0)
        f = s**1.5 + k * s**0.25 * y[1]
        return [y[1], -max(f, 0.0)]

    def out(_t: float, y: NDArray[np.float64]) -> float:
        return y[0]

    out.terminal = True
    out.direction = -1
    sol = solve_ivp(rhs, (0.0, 50.0), [0.0, 1.0], events=out, rtol=1e-10, atol=1e-12)
    if not sol.t_events[0].size:
        return 0.0, float("inf")
    return float(-sol.y_events[0][0][1]), float(sol.t_events[0][0])


def restitution_for_damping(c_n: float) -> float:
    """Normal restitution of the clipped damped Hertz contact for damping ``c_n`` [-].

    See ``contact_solution``.
    """
    return contact_solution(c_n)[0]


@functools.cache
def damping_for_restitution(restitution: float) -> float:
    """Dimensionless damping ``c_n`` giving the normal restitution ``restitution`` [-]."""
    if restitution >= 1.0:
        return 0.0
    return float(brentq(lambda c: restitution_for_damping(c) - restitution, 0.0, 20.0, xtol=1e-10))


class Material:
    """Contact constants in the form the kernel takes (a float64 vector)."""

    #: Index of each constant in the vector.
    FIELDS = (
        "e_star_pp",
        "g_star_pp",
        "e_star_w",
        "g_star_w",
        "c_n",
        "mu_pp",
        "mu_w",
        "mu_tool",
        "mu_roll",
        "global_damping",
    )

    @staticmethod
    def vector(
        young_pa: float,
        poisson: float,
        restitution: float,
        friction: float,
        wall_friction: float,
        tool_friction: float,
        rolling: float,
        global_damping: float = 0.0,
    ) -> NDArray[np.float64]:
        """Pack the constants; sphere-sphere and rigid-wall moduli follow Hertz-Mindlin."""
        g = young_pa / (2 * (1 + poisson))
        e_pp = young_pa / (2 * (1 - poisson**2))
        g_pp = g / (2 * (2 - poisson))
        e_w = young_pa / (1 - poisson**2)
        g_w = g / (2 - poisson)
        c_n = damping_for_restitution(restitution)
        return np.array(
            [
                e_pp,
                g_pp,
                e_w,
                g_w,
                c_n,
                friction,
                wall_friction,
                tool_friction,
                rolling,
                global_damping,
            ],
            dtype=np.float64,
        )


@njit(cache=True)
def _cell_index(p: NDArray[np.float64], lo: NDArray[np.float64], h: float, nc: NDArray[np.int64]):
    out = np.empty(3, dtype=np.int64)
    for d in range(3):
        k = int((p[d] - lo[d]) / h)
        out[d] = min(max(k, 0), nc[d] - 1)
    return out


@njit(cache=True)
def build_pairs(pos, rad, skin, lo, hi):
    """Pairs ``i < j`` closer than ``r_i + r_j + skin``, sorted by ``i * N + j`` (cell list)."""
    n = pos.shape[0]
    h = 2.0 * rad.max() + skin
    nc = np.empty(3, dtype=np.int64)
    for d in range(3):
        nc[d] = max(1, int((hi[d] - lo[d]) / h))
    ncell = nc[0] * nc[1] * nc[2]
    head = -np.ones(ncell, dtype=np.int64)
    nxt = -np.ones(n, dtype=np.int64)
    cid = np.empty((n, 3), dtype=np.int64)
    for i in range(n):
        c = _cell_index(pos[i], lo, h, nc)
        cid[i] = c
        flat = (c[0] * nc[1] + c[1]) * nc[2] + c[2]
        nxt[i] = head[flat]
        head[flat] = i
    cap = 16 * n + 16
    keys = np.empty(cap, dtype=np.int64)
    m = 0
    for i in range(n):
        ci = cid[i]
        for dx in range(-1, 2):
            cx = ci[0] + dx
            if cx < 0 or cx >= nc[0]:
                continue
            for dy in range(-1, 2):
                cy = ci[1] + dy
                if cy < 0 or cy >= nc[1]:
                    continue
                for dz in range(-1, 2):
                    cz = ci[2] + dz
                    if cz < 0 or cz >= nc[2]:
                        continue
                    j = head[(cx * nc[1] + cy) * nc[2] + cz]
                    while j >= 0:
                        if j > i:
                            d2 = 0.0
                            for d in range(3):
                                t = pos[j, d] - pos[i, d]
                                d2 += t * t
                            cut = rad[i] + rad[j] + skin
                            if d2 < cut * cut:
                                if m == keys.size:
                                    bigger = np.empty(2 * keys.size, dtype=np.int64)
                                    bigger[:m] = keys[:m]
                                    keys = bigger
                                keys[m] = i * n + j
                                m += 1
                        j = nxt[j]
    keys = np.sort(keys[:m])
    return keys


@njit(cache=True)
def carry_history(old_keys, old_hist, new_keys):
    """Tangential springs of the new pair list, carried from the old one where a pair persists."""
    out = np.zeros((new_keys.size, 3))
    if old_keys.size == 0:
        return out
    idx = np.searchsorted(old_keys, new_keys)
    for p in range(new_keys.size):
        k = idx[p]
        if k < old_keys.size and old_keys[k] == new_keys[p]:
            out[p] = old_hist[k]
    return out


@njit(cache=True)
def _tangential(xi, vt0, vt1, vt2, n0, n1, n2, s_t, damp_t, fn, mu, dt):
    """Update spring ``xi`` (3,) in place; return the capped tangential force components."""
    # Rotate the spring into the current tangent plane, keeping its length.
    mag0 = np.sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2])
    dn = xi[0] * n0 + xi[1] * n1 + xi[2] * n2
    x0 = xi[0] - dn * n0
    x1 = xi[1] - dn * n1
    x2 = xi[2] - dn * n2
    mag1 = np.sqrt(x0 * x0 + x1 * x1 + x2 * x2)
    if mag1 > 0.0:
        sc = mag0 / mag1
        x0 *= sc
        x1 *= sc
        x2 *= sc
    x0 += vt0 * dt
    x1 += vt1 * dt
    x2 += vt2 * dt
    f0 = -s_t * x0 - damp_t * vt0
    f1 = -s_t * x1 - damp_t * vt1
    f2 = -s_t * x2 - damp_t * vt2
    fmag = np.sqrt(f0 * f0 + f1 * f1 + f2 * f2)
    cap = mu * fn
    if fmag > cap:
        sc = cap / fmag
        f0 *= sc
        f1 *= sc
        f2 *= sc
        if s_t > 0.0:
            x0 = -f0 / s_t
            x1 = -f1 / s_t
            x2 = -f2 / s_t
    xi[0] = x0
    xi[1] = x1
    xi[2] = x2
    return f0, f1, f2


@njit(cache=True)
def pair_forces(pos, vel, omg, rad, mass, inert, keys, hist, mat, dt, frc, trq):
    """Add the sphere-sphere forces and torques to ``frc``/``trq`` (n, 3)."""
    n = pos.shape[0]
    e_s, g_s, c_n, mu, mu_r = mat[0], mat[1], mat[4], mat[5], mat[8]
    for p in range(keys.size):
        i = keys[p] // n
        j = keys[p] - i * n
        n0 = pos[j, 0] - pos[i, 0]
        n1 = pos[j, 1] - pos[i, 1]
        n2 = pos[j, 2] - pos[i, 2]
        dist = np.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
        ri = rad[i]
        rj = rad[j]
        delta = ri + rj - dist
        if delta <= 0.0:
            hist[p, 0] = 0.0
            hist[p, 1] = 0.0
            hist[p, 2] = 0.0
            continue
        n0 /= dist
        n1 /= dist
        n2 /= dist
        # Relative velocity of j with respect to i at the contact point.
        wx = ri * omg[i, 0] + rj * omg[j, 0]
        wy = ri * omg[i, 1] + rj * omg[j, 1]
        wz = ri * omg[i, 2] + rj * omg[j, 2]
        vr0 = vel[j, 0] - vel[i, 0] - (wy * n2 - wz * n1)
        vr1 = vel[j, 1] - vel[i, 1] - (wz * n0 - wx * n2)
        vr2 = vel[j, 2] - vel[i, 2] - (wx * n1 - wy * n0)
        vn = vr0 * n0 + vr1 * n1 + vr2 * n2
        r_eff = ri * rj / (ri + rj)
        m_eff = mass[i] * mass[j] / (mass[i] + mass[j])
        a = np.sqrt(r_eff * delta)
        s_n = 2.0 * e_s * a
        s_t = 8.0 * g_s * a
        fn = 4.0 / 3.0 * e_s * a * delta - c_n * np.sqrt(s_n * m_eff) * vn
        if fn < 0.0:
            fn = 0.0
        f0, f1, f2 = _tangential(
            hist[p],
            vr0 - vn * n0,
            vr1 - vn * n1,
            vr2 - vn * n2,
            n0,
            n1,
            n2,
            s_t,
            c_n * np.sqrt(s_t * m_eff),
            fn,
            mu,
            dt,
        )
        g0 = fn * n0 + f0
        g1 = fn * n1 + f1
        g2 = fn * n2 + f2
        frc[j, 0] += g0
        frc[j, 1] += g1
        frc[j, 2] += g2
        frc[i, 0] -= g0
        frc[i, 1] -= g1
        frc[i, 2] -= g2
        # Torques of the tangential force: -r n x F_t on each sphere.
        cx = n1 * f2 - n2 * f1
        cy = n2 * f0 - n0 * f2
        cz = n0 * f1 - n1 * f0
        trq[i, 0] -= ri * cx
        trq[i, 1] -= ri * cy
        trq[i, 2] -= ri * cz
        trq[j, 0] -= rj * cx
        trq[j, 1] -= rj * cy
        trq[j, 2] -= rj * cz
        # Rolling resistance on the relative spin.
        if mu_r > 0.0:
            o0 = omg[i, 0] - omg[j, 0]
            o1 = omg[i, 1] - omg[j, 1]
            o2 = omg[i, 2] - omg[j, 2]
            om = np.sqrt(o0 * o0 + o1 * o1 + o2 * o2)
            if om > 0.0:
                i_eff = inert[i] * inert[j] / (inert[i] + inert[j])
                mr = min(mu_r * r_eff * fn, i_eff * om / dt) / om
                trq[i, 0] -= mr * o0
                trq[i, 1] -= mr * o1
                trq[i, 2] -= mr * o2
                trq[j, 0] += mr * o0
                trq[j, 1] += mr * o1
                trq[j, 2] += mr * o2


@njit(cache=True)
def _rigid(
    i, n0, n1, n2, delta, vwx, vel, omg, rad, mass, inert, xi, e_w, g_w, c_n, mu, mu_r, dt, frc, trq
):
    """Add the contact of sphere ``i`` with a rigid surface to ``frc``/``trq``.

    The unit normal ``n`` points into the sphere, the surface velocity is ``(vwx, 0, 0)``; return
    the force's x component.
    """
    r = rad[i]
    # Velocity of the sphere's contact point (at -r n) relative to the surface.
    v0 = vel[i, 0] - r * (omg[i, 1] * n2 - omg[i, 2] * n1) - vwx
    v1 = vel[i, 1] - r * (omg[i, 2] * n0 - omg[i, 0] * n2)
    v2 = vel[i, 2] - r * (omg[i, 0] * n1 - omg[i, 1] * n0)
    vn = v0 * n0 + v1 * n1 + v2 * n2
    a = np.sqrt(r * delta)
    s_n = 2.0 * e_w * a
    s_t = 8.0 * g_w * a
    fn = 4.0 / 3.0 * e_w * a * delta - c_n * np.sqrt(s_n * mass[i]) * vn
    if fn < 0.0:
        fn = 0.0
    f0, f1, f2 = _tangential(
        xi,
        v0 - vn * n0,
        v1 - vn * n1,
        v2 - vn * n2,
        n0,
        n1,
        n2,
        s_t,
        c_n * np.sqrt(s_t * mass[i]),
        fn,
        mu,
        dt,
    )
    frc[i, 0] += fn * n0 + f0
    frc[i, 1] += fn * n1 + f1
    frc[i, 2] += fn * n2 + f2
    # Torque of F_t applied at -r n.
    trq[i, 0] -= r * (n1 * f2 - n2 * f1)
    trq[i, 1] -= r * (n2 * f0 - n0 * f2)
    trq[i, 2] -= r * (n0 * f1 - n1 * f0)
    if mu_r > 0.0:
        om = np.sqrt(omg[i, 0] ** 2 + omg[i, 1] ** 2 + omg[i, 2] ** 2)
        if om > 0.0:
            mr = min(mu_r * r * fn, inert[i] * om / dt) / om
            trq[i, 0] -= mr * omg[i, 0]
            trq[i, 1] -= mr * omg[i, 1]
            trq[i, 2] -= mr * omg[i, 2]
    return fn * n0 + f0


@njit(cache=True)
def walls_and_update(
    pos, vel, omg, rad, mass, inert, frc, trq, whist, mat, dt, box, tool, tool_on, gravity
):
    """Walls, tool, gravity and the symplectic-Euler update; return the tool's x-force [N].

    ``box`` = (L, W) of the bin; ``tool`` = (x_min, x_max, y_min, y_max, z_min, z_max, v_x).
    """
    n = pos.shape[0]
    e_w, g_w, c_n = mat[2], mat[3], mat[4]
    mu_w, mu_tool, mu_r, gdamp = mat[6], mat[7], mat[8], mat[9]
    tool_fx = 0.0
    for i in range(n):
        r = rad[i]
        frc[i, 2] -= mass[i] * gravity
        for w in range(5):
            n0 = 0.0
            n1 = 0.0
            n2 = 0.0
            if w == 0:
                gap = pos[i, 2]
                n2 = 1.0
            elif w == 1:
                gap = pos[i, 0]
                n0 = 1.0
            elif w == 2:
                gap = box[0] - pos[i, 0]
                n0 = -1.0
            elif w == 3:
                gap = pos[i, 1]
                n1 = 1.0
            else:
                gap = box[1] - pos[i, 1]
                n1 = -1.0
            if gap < r:
                _rigid(
                    i,
                    n0,
                    n1,
                    n2,
                    r - gap,
                    0.0,
                    vel,
                    omg,
                    rad,
                    mass,
                    inert,
                    whist[i, w],
                    e_w,
                    g_w,
                    c_n,
                    mu_w,
                    mu_r,
                    dt,
                    frc,
                    trq,
                )
            else:
                whist[i, w, 0] = 0.0
                whist[i, w, 1] = 0.0
                whist[i, w, 2] = 0.0
        if tool_on:
            q0 = min(max(pos[i, 0], tool[0]), tool[1])
            q1 = min(max(pos[i, 1], tool[2]), tool[3])
            q2 = min(max(pos[i, 2], tool[4]), tool[5])
            n0 = pos[i, 0] - q0
            n1 = pos[i, 1] - q1
            n2 = pos[i, 2] - q2
            d2 = n0 * n0 + n1 * n1 + n2 * n2
            hit = False
            delta = 0.0
            if d2 > 0.0:
                if d2 < r * r:
                    dist = np.sqrt(d2)
                    hit = True
                    delta = r - dist
                    n0 /= dist
                    n1 /= dist
                    n2 /= dist
            else:  # centre inside the blade: push out through the nearer x face
                hit = True
                n1 = 0.0
                n2 = 0.0
                if pos[i, 0] >= 0.5 * (tool[0] + tool[1]):
                    n0 = 1.0
                    delta = r + tool[1] - pos[i, 0]
                else:
                    n0 = -1.0
                    delta = r + pos[i, 0] - tool[0]
            if hit:
                tool_fx += _rigid(
                    i,
                    n0,
                    n1,
                    n2,
                    delta,
                    tool[6],
                    vel,
                    omg,
                    rad,
                    mass,
                    inert,
                    whist[i, 5],
                    e_w,
                    g_w,
                    c_n,
                    mu_tool,
                    mu_r,
                    dt,
                    frc,
                    trq,
                )
            else:
                whist[i, 5, 0] = 0.0
                whist[i, 5, 1] = 0.0
                whist[i, 5, 2] = 0.0
        for d in range(3):
            vel[i, d] += (frc[i, d] / mass[i] - gdamp * vel[i, d]) * dt
            omg[i, d] += trq[i, d] / inert[i] * dt
            pos[i, d] += vel[i, d] * dt
    return tool_fx


@njit(cache=True)
def integrate(
    pos,
    vel,
    omg,
    rad,
    mass,
    inert,
    keys,
    hist,
    whist,
    ref,
    mat,
    dt,
    skin,
    lo,
    hi,
    box,
    tool,
    tool_on,
    gravity,
    n_steps,
    every,
    fx_out,
):
    """Advance ``n_steps``, recording the tool's mean x-force per block.

    ``fx_out[k]`` receives the tool's mean x-force over steps ``k*every .. (k+1)*every`` [N].
    Returns the (possibly rebuilt) pair keys and springs and the number of rebuilds.
    """
    n = pos.shape[0]
    frc = np.zeros((n, 3))
    trq = np.zeros((n, 3))
    lim = (0.5 * skin) ** 2
    rebuilds = 0
    acc = 0.0
    for s in range(n_steps):
        frc[:] = 0.0
        trq[:] = 0.0
        pair_forces(pos, vel, omg, rad, mass, inert, keys, hist, mat, dt, frc, trq)
        acc += walls_and_update(
            pos, vel, omg, rad, mass, inert, frc, trq, whist, mat, dt, box, tool, tool_on, gravity
        )
        if tool_on:
            tool[0] += tool[6] * dt
            tool[1] += tool[6] * dt
        if (s + 1) % every == 0:
            k = (s + 1) // every - 1
            if k < fx_out.size:
                fx_out[k] = acc / every
            acc = 0.0
        if max_sq_displacement(pos, ref) > lim:
            new_keys = build_pairs(pos, rad, skin, lo, hi)
            hist = carry_history(keys, hist, new_keys)
            keys = new_keys
            ref[:] = pos
            rebuilds += 1
    return keys, hist, rebuilds


#: Signals whose Python handlers are held back while the compiled kernel runs.
_DEFERRED_SIGNALS = frozenset(
    getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGALRM") if hasattr(signal, name)
)


@contextlib.contextmanager
def _signals_deferred():
    """Hold SIGINT, SIGTERM and SIGALRM back until the compiled kernel has returned.

    A Python signal handler that raises (Ctrl-C's KeyboardInterrupt, a timeout alarm) while
    numba's dispatcher hands the kernel's results back crashed the interpreter with a
    segmentation fault. Blocking the signals in this thread for the call and unblocking them
    afterwards delivers them at the next Python instruction instead: the run stops cleanly,
    only up to one kernel call later.
    """
    if threading.current_thread() is not threading.main_thread() or not hasattr(
        signal, "pthread_sigmask"
    ):
        yield
        return
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, _DEFERRED_SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


class State:
    """Positions, velocities and contact histories of one simulation (internal)."""

    def __init__(
        self,
        pos: NDArray[np.float64],
        rad: NDArray[np.float64],
        density_kg_per_m3: float,
        box_m: tuple[float, float, float],
        mat: NDArray[np.float64],
        dt_s: float,
        skin_m: float,
        gravity_m_per_s2: float = GRAVITY_M_S2,
    ) -> None:
        self.pos = np.ascontiguousarray(pos, dtype=np.float64).copy()
        self.rad = np.ascontiguousarray(rad, dtype=np.float64).copy()
        self.density = float(density_kg_per_m3)
        self.box = np.array(box_m[:2], dtype=np.float64)
        self.lo = np.zeros(3)
        self.hi = np.array(box_m, dtype=np.float64)
        self.mat = mat
        self.dt = float(dt_s)
        self.skin = float(skin_m)
        self.tool = np.zeros(7)
        self.tool_on = False
        self.gravity = float(gravity_m_per_s2)  # the study passes Config.gravity_m_per_s2
        self.n_rebuilds = 0
        self._reset(np.ones(self.rad.size, dtype=bool), first=True)

    def _reset(self, keep: NDArray[np.bool_], first: bool = False) -> None:
        if not first:
            for name in ("pos", "rad", "vel", "omg"):
                setattr(self, name, np.ascontiguousarray(getattr(self, name)[keep]))
        n = self.rad.size
        if first:
            self.vel = np.zeros((n, 3))
            self.omg = np.zeros((n, 3))
        self.mass = self.density * 4.0 / 3.0 * np.pi * self.rad**3
        self.inert = 0.4 * self.mass * self.rad**2
        self.whist = np.zeros((n, N_WALLS, 3))
        self.keys = build_pairs(self.pos, self.rad, self.skin, self.lo, self.hi)
        self.hist = np.zeros((self.keys.size, 3))
        self.ref = self.pos.copy()

    def subset(self, keep: NDArray[np.bool_]) -> None:
        """Keep only the spheres ``keep`` (contact histories reset)."""
        self._reset(np.asarray(keep, dtype=bool))

    def run(self, n_steps: int, every: int = 1) -> NDArray[np.float64]:
        """Advance ``n_steps``; return the tool's x-force averaged over blocks of ``every`` steps.

        In N, length ``n_steps // every``.
        """
        fx = np.zeros(n_steps // every)
        with _signals_deferred():
            self.keys, self.hist, k = integrate(
                self.pos,
                self.vel,
                self.omg,
                self.rad,
                self.mass,
                self.inert,
                self.keys,
                self.hist,
                self.whist,
                self.ref,
                self.mat,
                self.dt,
                self.skin,
                self.lo,
                self.hi,
                self.box,
                self.tool,
                self.tool_on,
                self.gravity,
                int(n_steps),
                int(every),
                fx,
            )
        self.n_rebuilds += int(k)
        return fx

    def step(self, n_steps: int = 1) -> float:
        """Advance ``n_steps``; return the tool's x-force of the last step [N]."""
        fx = self.run(n_steps, 1)
        return float(fx[-1]) if fx.size else 0.0


@njit(cache=True)
def max_sq_displacement(pos, ref):
    """Largest squared displacement since the last rebuild [m2]."""
    best = 0.0
    for i in range(pos.shape[0]):
        s = 0.0
        for d in range(3):
            t = pos[i, d] - ref[i, d]
            s += t * t
        best = max(best, s)
    return best


def numba_version() -> str:
    """Version of the compiler the kernel runs on."""
    return str(numba.__version__)
