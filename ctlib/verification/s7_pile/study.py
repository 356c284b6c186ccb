"""Verification study S7: the Anchor's per-auger lateral capacity from the p–y pile model.

One face for the study (shape of issue 12): a frozen :class:`Config` holding the numbers the
chapter quotes about the set-up (shaft, deflection limit, mesh, group multipliers, safety
factors, the linear check), :func:`run` solving every case, and a frozen :class:`Result` whose
:meth:`Result.summary` returns every number the chapter quotes (units in the keys) and whose
:meth:`Result.frame` is the capacity table. The model itself is
:mod:`ctlib.verification.s7_pile.model` (spec models.md §21, decision D-20).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ctlib.errors import ParameterError
from ctlib.params import ReferenceParams
from ctlib.physics import anchor
from ctlib.physics.motor import REFERENCE_P50_DRAFT_N, REFERENCE_P90_DRAFT_N
from ctlib.rng import check_seed
from ctlib.validation import check_in_range, check_integer
from ctlib.verification.s7_pile import model

__all__ = ["DEFAULT_SEED", "SOIL_LABELS", "Config", "Result", "run", "soil_frame"]

#: The study is deterministic; the seed is accepted for a uniform face and not used.
DEFAULT_SEED = 0
#: Reader-facing names of the two sands of ``data/pile_soils.csv``.
SOIL_LABELS: dict[str, str] = {"loose": "loose sand", "medium_dense": "medium-dense sand"}
#: Soil and head cases of the capacity table, in its row order.
CASES: tuple[tuple[str, bool], ...] = tuple((s, f) for s in model.SOILS for f in (False, True))


@dataclass(frozen=True)
class Config:
    """Set-up of S7 (spec models.md §21; the defaults are the spec's values).

    Attributes
    ----------
    diameter_m, wall_m, youngs_modulus_pa, embedment_m : float
        The shaft (fields of :class:`ctlib.verification.s7_pile.model.Pile`): 73.0 mm x
        5.51 mm steel tube, E = 200 GPa, embedded 2.0 m.
    deflection_limit_m : float
        Serviceability head deflection of the capacity, IBC 2021 one inch (25.4 mm). [m]
    n_elements : int
        Finite-difference elements along the embedment (100).
    mesh_check_elements : int
        Elements of the mesh-refinement check (400, four times finer).
    row_multipliers : tuple of float
        Row p-multipliers of the 3 x 3 group, leading / middle / trailing (0.8, 0.4, 0.3). [-]
    working_safety_factor : float
        Group capacity to per-auger working value (1.5). [-]
    auger_safety_factor : float
        Safety factor of the auger counts n = max(1, ceil(s T / c)) (1.15). [-]
    hetenyi_modulus_n_m2 : float
        Constant spring modulus k_h of the linear (Hetényi) check (5.4 MN/m²). [N/m²]
    hetenyi_head_load_n : float
        Head load of the linear check (1 kN). [N]
    hetenyi_n_elements : int
        Elements of the linear check's 12/beta-long pile (1200).
    design_load_p90_n, design_load_p50_n : float
        Anchor loads at which augers are counted: the co-designed P90 and P50 drafts. [N]
    """

    diameter_m: float = model.REFERENCE_PILE.diameter_m
    wall_m: float = model.REFERENCE_PILE.wall_m
    youngs_modulus_pa: float = model.REFERENCE_PILE.youngs_modulus_pa
    embedment_m: float = model.REFERENCE_PILE.embedment_m
    deflection_limit_m: float = model.DEFLECTION_LIMIT_M
    n_elements: int = model.N_ELEMENTS
    mesh_check_elements: int = 400
    row_multipliers: tuple[float, ...] = model.GROUP_ROW_MULTIPLIERS
    working_safety_factor: float = model.WORKING_SAFETY_FACTOR
    auger_safety_factor: float = anchor.AUGER_SAFETY_FACTOR
    hetenyi_modulus_n_m2: float = 5.4e6
    hetenyi_head_load_n: float = 1000.0
    hetenyi_n_elements: int = 1200
    design_load_p90_n: float = REFERENCE_P90_DRAFT_N
    design_load_p50_n: float = REFERENCE_P50_DRAFT_N

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        self.pile  # noqa: B018 - the shaft's own checks (ParameterError naming the field)
        check_in_range("deflection_limit_m", self.deflection_limit_m, 1e-4, 0.5, unit="m")
        for name in ("n_elements", "mesh_check_elements", "hetenyi_n_elements"):
            check_integer(name, getattr(self, name), 10, 5000)
        fm = tuple(self.row_multipliers)
        if len(fm) == 0:
            raise ParameterError("row_multipliers: got an empty sequence; allowed: 1-10 values")
        check_in_range("row_multipliers", fm, 0.0, 1.0, lower_inclusive=False)
        check_in_range("working_safety_factor", self.working_safety_factor, 1.0, 10.0)
        check_in_range("auger_safety_factor", self.auger_safety_factor, 1.0, 10.0)
        check_in_range("hetenyi_modulus_n_m2", self.hetenyi_modulus_n_m2, 1e4, 1e9, unit="N/m^2")
        check_in_range("hetenyi_head_load_n", self.hetenyi_head_load_n, 1.0, 1e6, unit="N")
        check_in_range("design_load_p90_n", self.design_load_p90_n, 0.0, 1e6, unit="N")
        check_in_range("design_load_p50_n", self.design_load_p50_n, 0.0, 1e6, unit="N")

    @property
    def pile(self) -> model.Pile:
        """The shaft of this configuration."""
        return model.Pile(
            diameter_m=self.diameter_m,
            wall_m=self.wall_m,
            youngs_modulus_pa=self.youngs_modulus_pa,
            embedment_m=self.embedment_m,
        )


@dataclass(frozen=True, eq=False)
class Result:
    """Every case of S7 for one configuration.

    Attributes
    ----------
    config : Config
    single_n : dict
        Single-pile capacity H(25.4 mm) by (soil, fixed_head). [N]
    nonlinear_efficiency : dict
        Capacity-based group efficiency by (soil, fixed_head). [-]
    working_n : dict
        Per-auger working capacity eta_g H / SF by (soil, fixed_head). [N]
    shapes : dict
        Deflected shape at capacity by (soil, fixed_head).
    trailing_single_n : float
        Loose-sand free-head capacity with the trailing row's multiplier. [N]
    mesh_check_n : float
        Loose-sand free-head capacity on ``mesh_check_elements`` elements. [N]
    hetenyi_free, hetenyi_fixed : dict
        :func:`ctlib.verification.s7_pile.model.hetenyi_check` for each head.
    augers_p90, augers_p50 : dict
        Auger counts at the two design loads (``khand``, ``magnum``, ``derived``).
    """

    config: Config
    single_n: dict[tuple[str, bool], float]
    nonlinear_efficiency: dict[tuple[str, bool], float]
    working_n: dict[tuple[str, bool], float]
    shapes: dict[tuple[str, bool], model.PileSolution]
    trailing_single_n: float
    mesh_check_n: float
    hetenyi_free: dict[str, float]
    hetenyi_fixed: dict[str, float]
    augers_p90: dict[str, int]
    augers_p50: dict[str, int]

    @property
    def group_efficiency(self) -> float:
        """Mean row p-multiplier, the group efficiency of the working value [-]."""
        return model.group_efficiency(self.config.row_multipliers)

    def stress_mpa(self, case: tuple[str, bool]) -> float:
        """Peak bending stress of the shaft at capacity, max|M| / W [MPa]."""
        moment = float(np.max(np.abs(self.shapes[case].moment_n_m)))
        return moment / self.config.pile.section_modulus_m3 / 1e6

    def summary(self) -> dict[str, float | int]:
        """Every number the S7 chapter quotes, units in the keys.

        Groups: the shaft and mesh (``diameter_mm``, ``wall_mm``, ``embedment_m``,
        ``ei_kn_m2``, ``limit_mm``, ``n_elements``, ``h_mm``); the sands (``phi_*_deg``,
        ``k_*_mn_per_m3``, ``gamma_*_kn_per_m3``, the flow coefficient ``c3_*_ratio``); the
        single-pile capacities ``h_{loose,md}_{free,fixed}_kn`` and the fixed/free gains; the
        group (``eta_g_frac``, ``eta_nl_{min,max}_frac``, ``fm_*_ratio``, ``n_group_*``,
        ``trailing_keep_pct``); the working values ``derived_*_kn``, ``fixed_working_*_kn``
        against the literature ``khand_n``/``khand_kn``/``magnum_kn``; shaft stresses
        ``stress_*_mpa``; the checks ``het_*`` and ``mesh_change_pct``; the auger counts
        ``n_augers_*`` at the design loads ``p90_kn``/``p50_kn`` and ``margin_ratio``.
        ``*_md`` is medium-dense sand.
        """
        cfg, pile = self.config, self.config.pile
        single, working = self.single_n, self.working_n
        loose, md = model.soil("loose"), model.soil("medium_dense")
        _, _, c3 = model.api_sand_coefficients([loose.friction_angle_deg, md.friction_angle_deg])
        fm = cfg.row_multipliers
        khand_n = anchor.auger_capacity_n(anchor.WORST_CASE)
        magnum_n = anchor.auger_capacity_n(anchor.NOMINAL)
        free_loose = self.shapes[("loose", False)]
        eta_nl = self.nonlinear_efficiency.values()
        return {
            "diameter_mm": 1e3 * pile.diameter_m,
            "wall_mm": 1e3 * pile.wall_m,
            "embedment_m": pile.embedment_m,
            "ei_kn_m2": pile.bending_stiffness_n_m2 / 1e3,
            "limit_mm": 1e3 * cfg.deflection_limit_m,
            "n_elements": cfg.n_elements,
            "h_mm": 1e3 * pile.embedment_m / cfg.n_elements,
            "phi_loose_deg": loose.friction_angle_deg,
            "phi_md_deg": md.friction_angle_deg,
            "k_loose_mn_per_m3": loose.subgrade_modulus_n_m3 / 1e6,
            "k_md_mn_per_m3": md.subgrade_modulus_n_m3 / 1e6,
            "gamma_loose_kn_per_m3": loose.unit_weight_eff_n_m3 / 1e3,
            "gamma_md_kn_per_m3": md.unit_weight_eff_n_m3 / 1e3,
            "c3_loose_ratio": float(c3[0]),
            "c3_md_ratio": float(c3[1]),
            "h_loose_free_kn": single[("loose", False)] / 1e3,
            "h_loose_fixed_kn": single[("loose", True)] / 1e3,
            "h_md_free_kn": single[("medium_dense", False)] / 1e3,
            "h_md_fixed_kn": single[("medium_dense", True)] / 1e3,
            "fixed_gain_loose_ratio": single[("loose", True)] / single[("loose", False)],
            "fixed_gain_md_ratio": single[("medium_dense", True)] / single[("medium_dense", False)],
            "eta_g_frac": self.group_efficiency,
            "eta_nl_min_frac": min(eta_nl),
            "eta_nl_max_frac": max(eta_nl),
            "n_group_rows": len(fm),
            "n_group_cols": anchor.ANCHOR_AUGERS // len(fm),
            "fm_lead_ratio": fm[0],
            "fm_mid_ratio": fm[len(fm) // 2],
            "trailing_fm_ratio": min(fm),
            "trailing_keep_pct": 100 * (self.trailing_single_n / single[("loose", False)]),
            "sf_ratio": cfg.working_safety_factor,
            "derived_loose_kn": working[("loose", False)] / 1e3,
            "derived_md_kn": working[("medium_dense", False)] / 1e3,
            "fixed_working_loose_kn": working[("loose", True)] / 1e3,
            "fixed_working_md_kn": working[("medium_dense", True)] / 1e3,
            "khand_kn": khand_n / 1e3,
            "khand_n": khand_n,
            "magnum_kn": magnum_n / 1e3,
            "derived_over_khand_ratio": working[("loose", False)] / khand_n,
            "stress_free_loose_mpa": self.stress_mpa(("loose", False)),
            "stress_free_md_mpa": self.stress_mpa(("medium_dense", False)),
            "stress_fixed_loose_mpa": self.stress_mpa(("loose", True)),
            "stress_fixed_md_mpa": self.stress_mpa(("medium_dense", True)),
            "free_moment_depth_m": float(
                free_loose.depth_m[np.argmax(np.abs(free_loose.moment_n_m))]
            ),
            "het_kh_mn_per_m2": cfg.hetenyi_modulus_n_m2 / 1e6,
            "het_free_err_pct": self.hetenyi_free["error_pct"],
            "het_fixed_err_pct": self.hetenyi_fixed["error_pct"],
            "het_beta_per_m": self.hetenyi_free["beta_per_m"],
            "het_length_m": self.hetenyi_free["length_m"],
            "mesh_change_pct": 100 * abs(single[("loose", False)] / self.mesh_check_n - 1),
            "p90_kn": cfg.design_load_p90_n / 1e3,
            "p50_kn": cfg.design_load_p50_n / 1e3,
            "n_augers_p90_derived": self.augers_p90["derived"],
            "n_augers_p90_khand": self.augers_p90["khand"],
            "n_augers_p90_magnum": self.augers_p90["magnum"],
            "n_augers_p50_derived": self.augers_p50["derived"],
            "n_installed": anchor.ANCHOR_AUGERS,
            "margin_ratio": anchor.ANCHOR_AUGERS / self.augers_p90["derived"],
        }

    def frame(self) -> pd.DataFrame:
        """The capacity table: one row per sand and head fixity.

        Columns: single-pile capacity at the deflection limit [kN], the two group
        efficiencies [-], the working value per auger [kN] and the peak bending stress at
        capacity [MPa]; indexed by (soil, head).
        """
        limit_mm = 1e3 * self.config.deflection_limit_m
        eta = self.group_efficiency
        return pd.DataFrame(
            {
                f"H at {limit_mm:.1f} mm [kN]": [self.single_n[k] / 1e3 for k in CASES],
                "η_g (rows)": [eta] * len(CASES),
                "η_g (nonlinear)": [self.nonlinear_efficiency[k] for k in CASES],
                "working per auger [kN]": [self.working_n[k] / 1e3 for k in CASES],
                "peak bending stress [MPa]": [self.stress_mpa(k) for k in CASES],
            },
            index=pd.MultiIndex.from_tuples(
                [(SOIL_LABELS[s], "fixed" if f else "free") for s, f in CASES],
                names=["soil", "head"],
            ),
        )

    def hetenyi_frame(self) -> pd.DataFrame:
        """Head deflection of the linear check, finite differences vs Hetényi [mm], error [%]."""
        checks = (self.hetenyi_free, self.hetenyi_fixed)
        load_kn = self.config.hetenyi_head_load_n / 1e3
        return pd.DataFrame(
            {
                "finite differences [mm]": [1e3 * c["fd_m"] for c in checks],
                "Hetényi [mm]": [1e3 * c["closed_form_m"] for c in checks],
                "error [%]": [c["error_pct"] for c in checks],
            },
            index=pd.Index(["free head", "fixed head"], name=f"{load_kn:g} kN on linear springs"),
        )

    def headline(self) -> dict[str, float]:
        """The chapter's headline numbers (the last table of the chapter)."""
        s = self.summary()
        return {
            "h_loose_free_kn": s["h_loose_free_kn"],
            "h_loose_fixed_kn": s["h_loose_fixed_kn"],
            "h_md_free_kn": s["h_md_free_kn"],
            "h_md_fixed_kn": s["h_md_fixed_kn"],
            "group_efficiency": s["eta_g_frac"],
            "nonlinear_efficiency_min": s["eta_nl_min_frac"],
            "derived_loose_kn": s["derived_loose_kn"],
            "derived_medium_dense_kn": s["derived_md_kn"],
            "hetenyi_error_pct": s["het_free_err_pct"],
            "augers_p90_derived": s["n_augers_p90_derived"],
        }


def soil_frame() -> pd.DataFrame:
    """The two sands as the chapter shows them: phi' [deg], gamma' [kN/m³], k [MN/m³], tag."""
    soils = model.soil_table()
    return pd.DataFrame(
        {
            "φ′ [°]": soils["friction_angle_deg"].to_numpy(),
            "γ′ [kN/m³]": soils["unit_weight_eff_kn_m3"].to_numpy(),
            "k [MN/m³]": soils["subgrade_modulus_mn_m3"].to_numpy(),
            "tag": soils["tag"].to_numpy(),
        },
        index=pd.Index([SOIL_LABELS[s] for s in soils.index], name="soil"),
    )


def run(
    config: Config | None = None,
    params: ReferenceParams | None = None,
    seed: int = DEFAULT_SEED,
) -> Result:
    """Solve every case of S7: capacities, group, working values, checks and auger counts.

    Single-pile capacity H(25.4 mm) of the free and fixed head in both sands
    (:func:`~ctlib.verification.s7_pile.model.head_capacity_n`), the working value
    c = eta_g H / SF with eta_g the mean row p-multiplier (decision D-20), the deflected shapes
    at capacity, the capacity-based group efficiency, the trailing-row capacity, the mesh
    check, the linear limit against Hetényi's closed form, and the auger counts
    n = max(1, ceil(s T / c)) at the P90 and P50 design loads on the loose-sand working value.

    Parameters
    ----------
    config : Config, optional
        Set-up; default ``Config()`` (the spec's values).
    params : ReferenceParams, optional
        Not used: the pile study depends on no farm parameter (kept for a uniform face).
    seed : int
        Not used: the study is deterministic (kept for a uniform face).

    Returns
    -------
    Result
    """
    check_seed(seed)
    cfg = Config() if config is None else config
    if not isinstance(cfg, Config):
        raise ParameterError(f"config: expected a s7_pile.study.Config, got {type(cfg).__name__}")
    pile, n = cfg.pile, cfg.n_elements
    single = {
        (s, f): model.head_capacity_n(
            s, fixed_head=f, deflection_limit_m=cfg.deflection_limit_m, pile=pile, n_elements=n
        )
        for s, f in CASES
    }
    eta = model.group_efficiency(cfg.row_multipliers)
    working = {
        k: float(model.working_capacity_n(v, eta, cfg.working_safety_factor))
        for k, v in single.items()
    }
    derived_n = working[("loose", False)]

    def counts(load_n: float) -> dict[str, int]:
        out = model.auger_counts(load_n, cfg.auger_safety_factor, derived_n=derived_n)
        return {k: int(v) for k, v in out.items()}

    het = {
        f: model.hetenyi_check(
            head_load_n=cfg.hetenyi_head_load_n,
            modulus_n_m2=cfg.hetenyi_modulus_n_m2,
            fixed_head=f,
            n_elements=cfg.hetenyi_n_elements,
        )
        for f in (False, True)
    }
    return Result(
        config=cfg,
        single_n=single,
        nonlinear_efficiency={
            (s, f): model.nonlinear_group_efficiency(
                s, fixed_head=f, row_multipliers=cfg.row_multipliers, pile=pile
            )
            for s, f in CASES
        },
        working_n=working,
        shapes={
            k: model.solve_head_load(v, k[0], fixed_head=k[1], pile=pile, n_elements=n)
            for k, v in single.items()
        },
        trailing_single_n=float(
            model.head_capacity_n(
                "loose",
                deflection_limit_m=cfg.deflection_limit_m,
                pile=pile,
                p_multiplier=min(cfg.row_multipliers),
                n_elements=n,
            )
        ),
        mesh_check_n=float(
            model.head_capacity_n(
                "loose",
                deflection_limit_m=cfg.deflection_limit_m,
                pile=pile,
                n_elements=cfg.mesh_check_elements,
            )
        ),
        hetenyi_free=het[False],
        hetenyi_fixed=het[True],
        augers_p90=counts(cfg.design_load_p90_n),
        augers_p50=counts(cfg.design_load_p50_n),
    )
