"""Closed-loop tilling-depth control of the light carriage (paper sec:v-s1, spec models §22, D-40).

Two parts.

**Cable.** The cable checks (lumped-mass chain against the catenary sag, the taut-string
frequency, energy conservation and the midspan point stiffness ``4T/L``) are those of the one
cable model of S1 and S2, :mod:`ctlib.verification.cable_model`. The point stiffness is the
number the control study needs: the cable is some three orders of magnitude softer than the
gauge wheel, so the wheel sets depth.

**Reduced vertical plant.** The depth error ``z`` [m] (+ = tool rises) of a body of mass
``m`` obeys

    m z'' = F_lift(t) + (N - N0) - u_a - k_c z - k_h z - c_h z'

with a unilateral gauge-wheel contact ``N = max(0, k_g (delta0 - z) - c_g z')`` while
``delta0 - z > 0`` (else 0), ``delta0 = N0 / k_g``; ``u_a >= 0`` is the down-pressure increment of
a first-order, rate- and range-limited actuator, ``u_a' = 2 pi f_bw (u_cmd - u_a)``. The light
carriage has the cable stiffness ``k_c`` and no hitch; the heavy-tractor benchmark has a stiff
three-point hitch ``k_h`` and no actuator. :func:`simulate` integrates it explicitly
(semi-implicit Euler, dt = 1e-4 s) under a PID, an offset-free MPC (box-constrained QP
solved by accelerated projected gradient, cross-checked against exact bounded least squares)
or no controller. Every plant constant may be an array: the cells of a design grid are
integrated together in one time loop, which is how :func:`envelope` computes fig:f24.

All constants are the spec's (models §22, decision D-40, tag [chosen] unless the paper gives
them); the paper states only 1.5 kN, ±2 cm, 5.6 mm, 0.4 mm, 5.7 kN, <= 0.15 s, 1.75 kN / 5 Hz.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
import scipy.linalg
import scipy.optimize
from numpy.typing import ArrayLike, NDArray

from ctlib.errors import ParameterError
from ctlib.validation import as_scalar, check_in_range, check_nonnegative, check_positive

__all__ = [
    "ACTUATOR_MAX_N",
    "ACTUATOR_RATE_N_PER_S",
    "DEPTH_TOLERANCE_M",
    "DISTURBANCES",
    "ENVELOPE_BANDWIDTH_HZ",
    "ENVELOPE_RESERVE_N",
    "HARDPAN_N",
    "ONSET_S",
    "RAMP_DURATION_S",
    "RAMP_N",
    "STONE_DURATION_S",
    "STONE_PEAK_N",
    "DepthPlant",
    "DepthResult",
    "Envelope",
    "MPCSettings",
    "PIDGains",
    "carriage_plant",
    "disturbance_n",
    "envelope",
    "minimum_reserve_n",
    "simulate",
    "tractor_plant",
]

#: Agronomic depth tolerance, ±2 cm (paper). [m]
DEPTH_TOLERANCE_M = 0.02
#: Actuator range 0..3 kN and slew-rate limit 20 kN/s (models §22 [chosen]).
ACTUATOR_MAX_N = 3000.0
ACTUATOR_RATE_N_PER_S = 20_000.0

#: Grid of fig:f24: steady down-pressure reserve N0 [N] × actuator bandwidth [Hz] (models §22).
ENVELOPE_RESERVE_N = np.array([1000, 1250, 1500, 1625, 1750, 1875, 2000, 2500, 3000], dtype=float)
ENVELOPE_BANDWIDTH_HZ = np.array([0.5, 1, 2, 3, 5, 8, 12, 20], dtype=float)

#: Programmed disturbances (models §22): upward lift force on the tool.
DISTURBANCES = ("stone", "hardpan", "ramp")
#: Time of the disturbance onset in every run. [s]
ONSET_S = 0.5
#: Buried stone: half-sine lift of this peak and duration. [N], [s]
STONE_PEAK_N, STONE_DURATION_S = 1500.0, 0.15
#: Hardpan: step lift. [N]
HARDPAN_N = 800.0
#: Soil-moisture ramp: lift rising linearly to this value over this time. [N], [s]
RAMP_N, RAMP_DURATION_S = 500.0, 5.0


# ---------------------------------------------------------------------------------------------
# Reduced vertical plant
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class DepthPlant:
    """Constants of the reduced vertical plant; every field may be an array (grid cells).

    Attributes
    ----------
    mass_kg : array_like
        Vertically moving mass m. [kg]
    reserve_n : array_like
        Steady gauge-wheel load N0 (the down-pressure reserve). [N]
    gauge_stiffness_n_per_m, gauge_damping_ns_per_m : array_like
        Gauge-wheel contact k_g, c_g. [N/m], [N s/m]
    cable_stiffness_n_per_m : array_like
        Cable vertical point stiffness k_c (0 for the tractor). [N/m]
    hitch_stiffness_n_per_m, hitch_damping_ns_per_m : array_like
        Three-point hitch k_h, c_h (0 for the carriage). [N/m], [N s/m]
    bandwidth_hz : array_like
        Actuator bandwidth f_bw. [Hz]
    actuator_max_n, actuator_rate_n_per_s : array_like
        Actuator range [0, u_max] and slew limit. [N], [N/s]
    """

    mass_kg: ArrayLike
    reserve_n: ArrayLike
    gauge_stiffness_n_per_m: ArrayLike = 3e5
    gauge_damping_ns_per_m: ArrayLike = 0.0
    cable_stiffness_n_per_m: ArrayLike = 0.0
    hitch_stiffness_n_per_m: ArrayLike = 0.0
    hitch_damping_ns_per_m: ArrayLike = 0.0
    bandwidth_hz: ArrayLike = 2.0
    actuator_max_n: ArrayLike = ACTUATOR_MAX_N
    actuator_rate_n_per_s: ArrayLike = ACTUATOR_RATE_N_PER_S

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        self.arrays()  # validate at construction, not only when simulated (NaN reserve, ...)

    def arrays(self) -> dict[str, NDArray[np.float64]]:
        """Validated fields as float arrays broadcast to the common cell shape."""
        checks = {
            "mass_kg": (check_positive, "kg"),
            "reserve_n": (check_positive, "N"),
            "gauge_stiffness_n_per_m": (check_positive, "N/m"),
            "gauge_damping_ns_per_m": (check_nonnegative, "N s/m"),
            "cable_stiffness_n_per_m": (check_nonnegative, "N/m"),
            "hitch_stiffness_n_per_m": (check_nonnegative, "N/m"),
            "hitch_damping_ns_per_m": (check_nonnegative, "N s/m"),
            "bandwidth_hz": (check_positive, "Hz"),
            "actuator_max_n": (check_nonnegative, "N"),
            "actuator_rate_n_per_s": (check_positive, "N/s"),
        }
        out = {k: f(k, getattr(self, k), unit=u) for k, (f, u) in checks.items()}
        try:
            shape = np.broadcast_shapes(*(a.shape for a in out.values()))
        except ValueError as exc:
            shapes = {k: a.shape for k, a in out.items() if a.shape}
            raise ParameterError(f"DepthPlant: field shapes {shapes} do not broadcast") from exc
        if np.any(out["bandwidth_hz"] > 200):
            raise ParameterError(
                "bandwidth_hz: must be <= 200 Hz for the explicit 1e-4 s step (lag time step)"
            )
        return {k: np.broadcast_to(a, shape).astype(float) for k, a in out.items()}


def carriage_plant(
    reserve_n: ArrayLike = 1600.0,
    bandwidth_hz: ArrayLike = 2.0,
    *,
    mass_kg: ArrayLike = 250.0,
    gauge_stiffness_n_per_m: ArrayLike = 3e5,
    damping_ratio: ArrayLike = 0.25,
    cable_stiffness_n_per_m: ArrayLike = 144.0,
) -> DepthPlant:
    """The light cable carriage (models §22).

    250 kg [paper], k_g = 3e5 N/m [paper], zeta = 0.25 on (k_g, m), cable stiffness 144 N/m (the
    lumped-cable check), N0 = 1.6 kN and a 2 Hz actuator [chosen]. ``c_g = 2 zeta sqrt(k_g m)``.
    """
    m = check_positive("mass_kg", mass_kg, unit="kg")
    kg = check_positive("gauge_stiffness_n_per_m", gauge_stiffness_n_per_m, unit="N/m")
    zeta = check_nonnegative("damping_ratio", damping_ratio)
    return DepthPlant(
        mass_kg=m,
        reserve_n=reserve_n,
        gauge_stiffness_n_per_m=kg,
        gauge_damping_ns_per_m=2 * zeta * np.sqrt(kg * m),
        cable_stiffness_n_per_m=cable_stiffness_n_per_m,
        bandwidth_hz=bandwidth_hz,
    )


def tractor_plant(
    reserve_n: ArrayLike = 5700.0,
    *,
    mass_kg: ArrayLike = 4000.0,
    gauge_stiffness_n_per_m: ArrayLike = 3e5,
    hitch_stiffness_n_per_m: ArrayLike = 3.5e6,
    damping_ratio: ArrayLike = 0.5,
) -> DepthPlant:
    """Heavy-tractor benchmark (models §22); no actuator.

    4000 kg on a 3.5e6 N/m three-point hitch in parallel with the gauge wheel, zeta = 0.5 on (k_g +
    k_h, m) with the damping split in proportion to stiffness, static gauge-wheel load 5.7 kN
    [paper].
    """
    m = check_positive("mass_kg", mass_kg, unit="kg")
    kg = check_positive("gauge_stiffness_n_per_m", gauge_stiffness_n_per_m, unit="N/m")
    kh = check_nonnegative("hitch_stiffness_n_per_m", hitch_stiffness_n_per_m, unit="N/m")
    zeta = check_nonnegative("damping_ratio", damping_ratio)
    c_total = 2 * zeta * np.sqrt((kg + kh) * m)
    return DepthPlant(
        mass_kg=m,
        reserve_n=reserve_n,
        gauge_stiffness_n_per_m=kg,
        gauge_damping_ns_per_m=c_total * kg / (kg + kh),
        hitch_stiffness_n_per_m=kh,
        hitch_damping_ns_per_m=c_total * kh / (kg + kh),
        actuator_max_n=0.0,
    )


def disturbance_n(kind: str, t_s: ArrayLike) -> NDArray[np.float64]:
    """Upward lift force on the tool of a programmed disturbance (models §22).

    ``"stone"``: half-sine of 1.5 kN [paper] lasting 0.15 s from t = 0.5 s; ``"hardpan"``: a
    sustained +0.8 kN step from t = 0.5 s; ``"ramp"``: moisture change, +0.5 kN rising
    linearly over 5 s from t = 0.5 s, then held.

    Parameters
    ----------
    kind : {"stone", "hardpan", "ramp"}
    t_s : array_like
        Times. [s]

    Returns
    -------
    numpy.ndarray
        F_lift(t). [N]
    """
    t = check_nonnegative("t_s", t_s, unit="s")
    tau = t - ONSET_S
    if kind == "stone":
        inside = (tau >= 0) & (tau <= STONE_DURATION_S)
        return np.where(inside, STONE_PEAK_N * np.sin(np.pi * tau / STONE_DURATION_S), 0.0)
    if kind == "hardpan":
        return np.where(tau >= 0, HARDPAN_N, 0.0)
    if kind == "ramp":
        return RAMP_N * np.clip(tau / RAMP_DURATION_S, 0.0, 1.0)
    raise ParameterError(f"disturbance: got {kind!r}; allowed are {list(DISTURBANCES)}")


@dataclass(frozen=True)
class PIDGains:
    """PID on the depth error (models §22): u_cmd = clip(Kp z + Ki ∫z + Kd z', 0, u_max)."""

    kp_n_per_m: float = 2e5
    ki_n_per_m_s: float = 1e6
    kd_ns_per_m: float = 1e3

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        # NaN gains once gave a controller reporting zero error and no lift-off
        for name, unit in (
            ("kp_n_per_m", "N/m"),
            ("ki_n_per_m_s", "N/(m s)"),
            ("kd_ns_per_m", "N s/m"),
        ):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | float | np.floating):
                raise ParameterError(f"{name}: expected a number in {unit}, got {value!r}")
            check_nonnegative(name, float(value), unit=unit)


@dataclass(frozen=True)
class MPCSettings:
    """Offset-free MPC settings (models §22).

    Sample time [s], horizon [steps], weights of ``Σ q z_k² + r (u_k - u_{k-1})²`` (z in m, u in N),
    the design noises of the estimator of (z, z', u_a, d) (disturbance random-walk step per sample
    [N], depth and actuator-force measurement noise [m], [N]) and the QP solver: ``"fista"``,
    accelerated projected gradient warm-started, at most ``max_iterations`` (the spec's), or
    ``"bvls"``, the exact bounded least-squares solution of ``scipy.optimize.lsq_linear`` (a
    cross-check). q and r were chosen so that the stone-strike peak stays below the PID's with the
    commands in the box.
    """

    sample_s: float = 5e-3
    horizon: int = 40
    q_per_m2: float = 1e10
    r_per_n2: float = 1.0
    disturbance_step_n: float = 1000.0
    depth_noise_m: float = 1e-5
    actuator_noise_n: float = 1.0
    solver: str = "fista"
    max_iterations: int = 200


@dataclass(frozen=True)
class DepthResult:
    """Outcome of :func:`simulate`. Histories have shape ``cells + (n_samples,)``.

    Attributes
    ----------
    t_s : numpy.ndarray
        Sample times of the histories. [s]
    depth_error_m, contact_n, actuator_n, lift_n : numpy.ndarray
        z, gauge-wheel force N, actuator force u_a, disturbance F_lift. [m], [N], [N], [N]
    peak_error_m : numpy.ndarray
        max abs(z) over the run (every integration step). [m]
    liftoff_s : numpy.ndarray
        Total time with N = 0 (gauge wheel unloaded). [s]
    min_contact_n, max_contact_n : numpy.ndarray
        Extremes of N. [N]
    actuator_min_n, actuator_max_n : numpy.ndarray
        Extremes of u_a (the box is [0, u_max]). [N]
    """

    t_s: NDArray[np.float64]
    depth_error_m: NDArray[np.float64]
    contact_n: NDArray[np.float64]
    actuator_n: NDArray[np.float64]
    lift_n: NDArray[np.float64]
    peak_error_m: NDArray[np.float64]
    liftoff_s: NDArray[np.float64]
    min_contact_n: NDArray[np.float64]
    max_contact_n: NDArray[np.float64]
    actuator_min_n: NDArray[np.float64]
    actuator_max_n: NDArray[np.float64]


class _MPC:
    """Offset-free MPC of one plant (scalar constants)."""

    def __init__(self, pl: dict[str, float], s: MPCSettings) -> None:
        m, kg, kc = pl["mass_kg"], pl["gauge_stiffness_n_per_m"], pl["cable_stiffness_n_per_m"]
        cg, wa = pl["gauge_damping_ns_per_m"], 2 * np.pi * pl["bandwidth_hz"]
        kh, ch = pl["hitch_stiffness_n_per_m"], pl["hitch_damping_ns_per_m"]
        # continuous model in contact: x = (z, z', u_a, d), input u_cmd; d is a constant force
        a = np.array(
            [
                [0, 1, 0, 0],
                [-(kg + kc + kh) / m, -(cg + ch) / m, -1 / m, 1 / m],
                [0, 0, -wa, 0],
                [0, 0, 0, 0],
            ]
        )
        b = np.array([0.0, 0.0, wa, 0.0])
        block = np.zeros((5, 5))
        block[:4, :4], block[:4, 4] = a * s.sample_s, b * s.sample_s
        ed = scipy.linalg.expm(block)  # zero-order hold
        self.ad, self.bd = ed[:4, :4], ed[:4, 4]
        self.c = np.array([[1.0, 0, 0, 0], [0, 0, 1.0, 0]])  # z and u_a are measured
        # Luenberger gain of the steady-state Kalman filter (discrete Riccati equation): always
        # a stable estimator; the disturbance is a random walk, so it absorbs any constant
        # model error (offset-free)
        w_cov = np.diag([0.0, 0.0, 0.0, s.disturbance_step_n**2]) + 1e-12 * np.eye(4)
        v_cov = np.diag([s.depth_noise_m**2, s.actuator_noise_n**2])
        p_cov = scipy.linalg.solve_discrete_are(self.ad.T, self.c.T, w_cov, v_cov)
        self.gain = p_cov @ self.c.T @ np.linalg.inv(self.c @ p_cov @ self.c.T + v_cov)
        self.observer_poles = np.linalg.eigvals((np.eye(4) - self.gain @ self.c) @ self.ad)
        h = s.horizon
        # prediction z_k = phi_k x0 + sum_j gamma_kj u_j, k = 1..h
        phi = np.empty((h, 4))
        gamma = np.zeros((h, h))
        power = np.eye(4)
        impulse = []
        for k in range(h):
            impulse.append(power @ self.bd)
            power = self.ad @ power
            phi[k] = power[0]
        for k in range(h):
            for j in range(k + 1):
                gamma[k, j] = impulse[k - j][0]
        diff = np.eye(h) - np.eye(h, k=-1)
        self.phi, self.gamma = phi, gamma
        self.q, self.r = s.q_per_m2, s.r_per_n2
        self.ls_matrix = np.vstack([np.sqrt(s.q_per_m2) * gamma, np.sqrt(s.r_per_n2) * diff])
        self.hess = self.ls_matrix.T @ self.ls_matrix
        self.step = 1.0 / np.linalg.eigvalsh(self.hess)[-1]
        if s.solver not in ("fista", "bvls"):
            raise ParameterError(f"mpc.solver: got {s.solver!r}; allowed are ['fista', 'bvls']")
        self.solver, self.iterations = s.solver, s.max_iterations
        self.u_max = pl["actuator_max_n"]
        self.x_hat = np.zeros(4)
        self.plan = np.zeros(h)
        self.u_prev = 0.0

    def _projected_gradient(self, target: NDArray[np.float64]) -> NDArray[np.float64]:
        """Accelerated projected gradient (FISTA) on the least-squares QP.

        Warm-started from the shifted previous plan, at most ``max_iterations`` steps of 1 / L.
        """
        grad_lin = self.ls_matrix.T @ target
        u = np.clip(np.r_[self.plan[1:], self.plan[-1]], 0.0, self.u_max)
        w, t_k = u.copy(), 1.0
        for _ in range(self.iterations):
            u_new = np.clip(w - self.step * (self.hess @ w - grad_lin), 0.0, self.u_max)
            t_next = 0.5 * (1 + np.sqrt(1 + 4 * t_k * t_k))
            w = u_new + (t_k - 1) / t_next * (u_new - u)
            # stop once a step moves no command by more than 1 mN
            done = np.max(np.abs(u_new - u)) < 1e-3
            u, t_k = u_new, t_next
            if done:
                break
        return u

    def control(self, z: float, u_a: float) -> float:
        """One MPC step from the measured (z, u_a); returns the command held for Ts."""
        y = np.array([z, u_a])
        x_hat = self.x_hat
        # current-estimate correction, then the QP, then the time update
        x_hat = x_hat + self.gain @ (y - self.c @ x_hat)
        # QP in the commands u over the horizon: || sqrt(q) (phi x + gamma u) ||² +
        # || sqrt(r) (D u - e1 u_prev) ||², i.e. a box-constrained least-squares problem
        target = np.r_[-np.sqrt(self.q) * (self.phi @ x_hat), np.zeros(len(self.plan))]
        target[len(self.plan)] = np.sqrt(self.r) * self.u_prev
        if self.solver == "bvls":
            u = scipy.optimize.lsq_linear(
                self.ls_matrix, target, bounds=(0.0, self.u_max), method="bvls"
            ).x
        else:
            u = self._projected_gradient(target)
        self.plan = u
        self.u_prev = float(u[0])
        self.x_hat = self.ad @ x_hat + self.bd * u[0]
        return float(u[0])


def simulate(
    plant: DepthPlant,
    disturbance: str = "stone",
    controller: Literal["pid", "mpc", "none"] = "pid",
    *,
    duration_s: float = 2.0,
    dt_s: float = 1e-4,
    record_every: int = 10,
    gains: PIDGains = PIDGains(),
    mpc: MPCSettings = MPCSettings(),
) -> DepthResult:
    """Integrate the reduced vertical plant under a disturbance and a controller.

    Semi-implicit Euler at ``dt_s``: contact force from (z, z'), acceleration, velocity,
    position, then the actuator lag ``u_a' = 2 pi f_bw (u_cmd - u_a)`` with the slew limit and
    the box [0, u_max]. All cells of an array-valued ``plant`` advance in the same time loop.

    Parameters
    ----------
    plant : DepthPlant
        Plant constants (arrays broadcast to the cells; ``"mpc"`` needs a single cell).
    disturbance : {"stone", "hardpan", "ramp"}
        Programmed lift force, see :func:`disturbance_n`.
    controller : {"pid", "mpc", "none"}
        Depth controller; ``"none"`` holds u_cmd = 0 (the tractor).
    duration_s : float
        Simulated time, (0, 60]. [s]
    dt_s : float
        Integration step, (0, 1e-3]. [s]
    record_every : int
        Keep every n-th step in the histories (metrics use every step).
    gains, mpc : PIDGains, MPCSettings
        Controller settings.
    """
    if controller not in ("pid", "mpc", "none"):
        raise ParameterError(f"controller: got {controller!r}; allowed are ['pid', 'mpc', 'none']")
    dur = as_scalar(
        "duration_s",
        check_in_range("duration_s", duration_s, 0.0, 60.0, lower_inclusive=False, unit="s"),
    )
    dt = as_scalar("dt_s", check_in_range("dt_s", dt_s, 0.0, 1e-3, lower_inclusive=False, unit="s"))
    if not isinstance(record_every, int | np.integer) or record_every < 1:
        raise ParameterError(f"record_every: got {record_every!r}; a positive integer is required")
    pl = plant.arrays()
    shape = pl["mass_kg"].shape
    n_steps = round(dur / dt)
    force = disturbance_n(disturbance, np.arange(n_steps) * dt)
    if controller == "mpc":
        if shape:
            raise ParameterError(f"plant: MPC runs one cell at a time; got cell shape {shape}")
        ctrl = _MPC({k: float(v) for k, v in pl.items()}, mpc)
        hold = round(mpc.sample_s / dt)
        if hold < 1 or abs(hold * dt - mpc.sample_s) > 1e-9:
            raise ParameterError(
                f"mpc.sample_s: {mpc.sample_s:g} s is not a whole number of dt_s = {dt:g} s"
            )
    if shape:
        c = pl
        mx, mn, fabs = np.maximum, np.minimum, np.abs
        zeros = np.zeros(shape)
    else:
        # one cell: Python floats and builtins step ~20x faster than 0-d numpy arrays; the
        # update below is the same expression for both
        c = {k: float(val) for k, val in pl.items()}
        mx, mn, fabs = max, min, abs
        zeros = 0.0
    m, n0 = c["mass_kg"], c["reserve_n"]
    k_g, c_g = c["gauge_stiffness_n_per_m"], c["gauge_damping_ns_per_m"]
    delta0 = n0 / k_g
    k_lin = c["cable_stiffness_n_per_m"] + c["hitch_stiffness_n_per_m"]
    c_lin = c["hitch_damping_ns_per_m"]
    omega_dt = 2 * np.pi * c["bandwidth_hz"] * dt
    rate, u_max = c["actuator_rate_n_per_s"] * dt, c["actuator_max_n"]
    kp, ki, kd = gains.kp_n_per_m, gains.ki_n_per_m_s, gains.kd_ns_per_m
    z = v = u_a = integral = u_cmd = peak = lift_time = zeros
    n_min = u_lo = zeros + np.inf
    n_max = u_hi = zeros - np.inf
    n_rec = (n_steps + record_every - 1) // record_every
    hist = {k: np.empty((*shape, n_rec)) for k in ("z", "n", "u")}
    forces = force.tolist()
    for step in range(n_steps):
        # unilateral gauge wheel: no force once its compression delta0 - z is gone, and the
        # viscous term may not make it pull
        compression = delta0 - z
        contact = mx(k_g * compression - c_g * v, 0.0) * (compression > 0)
        if step % record_every == 0:
            i = step // record_every
            hist["z"][..., i], hist["n"][..., i], hist["u"][..., i] = z, contact, u_a
        peak = mx(peak, fabs(z))
        lift_time = lift_time + dt * (contact <= 0.0)
        n_min, n_max = mn(n_min, contact), mx(n_max, contact)
        u_lo, u_hi = mn(u_lo, u_a), mx(u_hi, u_a)
        if controller == "pid":
            u_cmd = mn(mx(kp * z + ki * integral + kd * v, 0.0), u_max)
        elif controller == "mpc" and step % hold == 0:
            u_cmd = ctrl.control(z, u_a)
        acc = (forces[step] + contact - n0 - u_a - k_lin * z - c_lin * v) / m
        integral = integral + z * dt
        v = v + acc * dt
        z = z + v * dt
        # first-order lag, slew limit, then the actuator range
        du = mn(mx(omega_dt * (u_cmd - u_a), -rate), rate)
        u_a = mn(mx(u_a + du, 0.0), u_max)
    t_rec = np.arange(n_rec) * record_every * dt
    return DepthResult(
        t_s=t_rec,
        depth_error_m=hist["z"],
        contact_n=hist["n"],
        actuator_n=hist["u"],
        lift_n=force[::record_every],
        peak_error_m=np.asarray(peak, dtype=float),
        liftoff_s=np.asarray(lift_time, dtype=float),
        min_contact_n=np.asarray(n_min, dtype=float),
        max_contact_n=np.asarray(n_max, dtype=float),
        actuator_min_n=np.asarray(u_lo, dtype=float),
        actuator_max_n=np.asarray(u_hi, dtype=float),
    )


@dataclass(frozen=True)
class Envelope:
    """fig:f24: PID stone-strike metrics over (reserve N0 × bandwidth), shape (n_N0, n_bw)."""

    reserve_n: NDArray[np.float64]
    bandwidth_hz: NDArray[np.float64]
    liftoff_s: NDArray[np.float64]
    peak_error_m: NDArray[np.float64]


def envelope(
    reserve_n: ArrayLike = ENVELOPE_RESERVE_N,
    bandwidth_hz: ArrayLike = ENVELOPE_BANDWIDTH_HZ,
    *,
    disturbance: str = "stone",
    duration_s: float = 2.0,
    dt_s: float = 1e-4,
) -> Envelope:
    """Lift-off duration and peak depth error of the PID carriage over a design grid.

    All ``len(reserve_n) × len(bandwidth_hz)`` cells are integrated in one vectorised time
    loop (:func:`simulate` with an array-valued plant).
    """
    n0 = np.atleast_1d(check_positive("reserve_n", reserve_n, unit="N"))
    bw = np.atleast_1d(check_positive("bandwidth_hz", bandwidth_hz, unit="Hz"))
    if n0.ndim != 1 or bw.ndim != 1:
        raise ParameterError("reserve_n, bandwidth_hz: one-dimensional grids are required")
    plant = carriage_plant(reserve_n=n0[:, None], bandwidth_hz=bw[None, :])
    res = simulate(plant, disturbance, "pid", duration_s=duration_s, dt_s=dt_s, record_every=1000)
    return Envelope(n0, bw, res.liftoff_s, res.peak_error_m)


def minimum_reserve_n(env: Envelope, min_bandwidth_hz: float) -> float:
    """Smallest grid reserve N0 with no lift-off at every bandwidth >= ``min_bandwidth_hz`` [N].

    Neither does any larger reserve show lift-off there. ``nan``-free: raises if none.
    """
    bw_min = as_scalar(
        "min_bandwidth_hz", check_positive("min_bandwidth_hz", min_bandwidth_hz, unit="Hz")
    )
    cols = env.bandwidth_hz >= bw_min
    if not cols.any():
        raise ParameterError(
            f"min_bandwidth_hz: {bw_min:g} Hz is above the grid's largest bandwidth "
            f"{env.bandwidth_hz.max():g} Hz"
        )
    clean = np.all(env.liftoff_s[:, cols] <= 0.0, axis=1)
    # the reserve must be clean and stay clean for every larger reserve
    ok_from_here = np.flip(np.cumprod(np.flip(clean)).astype(bool))
    if not ok_from_here.any():
        raise ParameterError(
            f"no reserve of the grid (max {env.reserve_n.max():g} N) removes lift-off at "
            f">= {bw_min:g} Hz"
        )
    return float(env.reserve_n[np.argmax(ok_from_here)])
