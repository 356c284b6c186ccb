"""The numbers and tables of the energy-validation chapter (notebooks/04b_energy_validation.py).

:func:`run` evaluates :func:`ctlib.energy.validation.run` (the paper's PV model, PVWatts v8 and
the pvlib chain on three typical years) and the six-site readouts under both PV models once;
:func:`summary` returns every number the chapter quotes, with units in its keys.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import pandas as pd

from ctlib.energy import pv, pvchain, sites, validation, weather
from ctlib.energy.validation import Config, Result

__all__ = ["FILE_NAMES", "ValidationRun", "run", "summary"]

#: Display names of the typical-year files.
FILE_NAMES = {"Greensboro_NC": "Greensboro", "SandPoint_AK": "Sand Point", "Miami_FL": "Miami"}


@dataclass(frozen=True)
class ValidationRun:
    """The validation and the six-site readouts under both PV models.

    Attributes
    ----------
    result : Result
        :func:`ctlib.energy.validation.run` of the chapter's :class:`Config`.
    both : dict
        PV model (``"paper"``, ``"pvlib"``) → :func:`ctlib.energy.validation.site_results`.
    verdict : DataFrame
        :func:`ctlib.energy.validation.site_conclusions` of ``both``.
    """

    result: Result
    both: dict[str, pd.DataFrame]
    verdict: pd.DataFrame

    @property
    def names(self) -> dict[str, str]:
        """Site id → place name."""
        return {k: sites.load_site(k).name.split(",")[0] for k in sites.site_ids()}

    def summary(self) -> dict[str, float | int | str]:
        """Every number the chapter quotes; see :func:`summary`."""
        res, cfg = self.result, self.result.config
        ann, mon, wd = res.annual, res.monthly, res.wind
        ref, phy = self.both["paper"], self.both["pvlib"]
        changes = validation.site_changes(ref, phy)
        renamed = {
            "p50_drop_max": "p50_drop_max_decares_per_day",
            "p10_drop_max": "p10_drop_max_decares_per_day",
            "alpha_paper": "alpha_paper_ratio",
            "alpha_pvlib": "alpha_pvlib_ratio",
        }
        sp = mon.loc["SandPoint_AK"]
        rho = 100 * (wd["windpowerlib_density_kwh"] / wd["ours_kwh"] - 1)
        konya = weather.site_weather("Konya_TR")
        return {
            **res.ranges(),
            **{renamed.get(k, k): v for k, v in changes.items()},
            "capacity_kw": cfg.capacity_kw,
            "area_m2": cfg.area_m2,
            "cell_offset_k": pv.CELL_OFFSET_K,
            "soiling_pct": 100 * (1 - pv.SOILING_FACTOR),
            "inv_pct": 100 * pv.INVERTER_EFF,
            "dc_ac_ratio": pvchain.DC_AC_RATIO,
            "tol_pct": 100 * validation.PVWATTS_AGREEMENT_TOL,
            "rise_pvw_gso_k": float(ann.loc["Greensboro_NC", "pvwatts_cell_rise_k"]),
            "sp_dec_paper_pct": float(100 * (sp.loc[12, "paper/pvwatts"] - 1)),
            "sp_dec_chain_pct": float(100 * (sp.loc[12, "pvlib/pvwatts"] - 1)),
            "sp_jul_paper_pct": float(100 * (sp.loc[7, "paper/pvwatts"] - 1)),
            "wind_rho_sp_pct": float(rho["SandPoint_AK"]),
            "wind_rho_mia_pct": float(rho["Miami_FL"]),
            "hub_m": cfg.hub_height_m,
            "z0_m": cfg.roughness_m,
            "dhi_share_pct": float(100 * konya.dhi_w_m2.sum() / konya.ghi_w_m2.sum()),
            "beauce_min_paper_h": ref.loc["Beauce_FR", "min_grid_hours_h"],
            "beauce_min_chain_h": phy.loc["Beauce_FR", "min_grid_hours_h"],
            "n_holds": self.verdict.attrs["n_hold"],
            "n_claims": self.verdict.attrs["n_statements"],
            "order_word": "is the same" if self.verdict.attrs["ranking_same"] else "changes",
        }

    def annual_frame(self) -> pd.DataFrame:
        """Per typical year: GHI, each model's AC energy and the gaps to PVWatts.

        GHI [kWh/m²/yr], each model's AC energy [kWh/yr] and the paper's and the chain's gap to
        PVWatts [%].
        """
        ann = self.result.annual
        return pd.DataFrame(
            {
                "GHI [kWh/m²/yr]": ann["ghi_kwh_m2"],
                "paper [kWh/yr]": ann["paper_kwh"],
                "PVWatts v8 [kWh/yr]": ann["pvwatts_kwh"],
                "pvlib chain [kWh/yr]": ann["pvlib_kwh"],
                "paper / PVWatts [%]": 100 * (ann["paper/pvwatts"] - 1),
                "chain / PVWatts [%]": 100 * (ann["pvlib/pvwatts"] - 1),
            }
        ).rename(index=FILE_NAMES)

    def decomposition_frame(self) -> pd.DataFrame:
        """Per typical year: the change of the paper's energy [%] one effect at a time."""
        frame = self.result.decomposition.rename(index=FILE_NAMES)
        frame.columns = [f"{c} [%]" for c in frame.columns]
        return frame

    def wind_frame(self) -> pd.DataFrame:
        """Per typical year: mean wind [m/s] and the turbine's annual energy [kWh/yr].

        Ours and windpowerlib's with the same curve, the file's air density and the rotor height.
        """
        wd, hub = self.result.wind, self.result.config.hub_height_m
        return pd.DataFrame(
            {
                "mean wind at 10 m [m/s]": wd["mean_wind_m_s"],
                "paper model [kWh/yr]": wd["ours_kwh"],
                "windpowerlib, same curve [kWh/yr]": wd["windpowerlib_curve_kwh"],
                "with the file's air density [kWh/yr]": wd["windpowerlib_density_kwh"],
                f"and rotor at {hub:.0f} m [kWh/yr]": wd["windpowerlib_hub_kwh"],
            }
        ).rename(index=FILE_NAMES)

    def sites_frame(self) -> pd.DataFrame:
        """The six-site readouts of both PV models, one row per place name and model.

        Long rather than wide (:func:`ctlib.energy.validation.site_by_model`): six readout
        columns with units, so that the table fits the PDF's text width.
        """
        return validation.site_by_model(self.both).rename(index=self.names, level="site")

    def headline(self) -> dict[str, float]:
        """The chapter's headline numbers (its last output, pinned by nbval)."""
        ann, phy = self.result.annual, self.both["pvlib"]
        return {
            **{f"pvlib_over_pvwatts_{k}": ann.loc[k, "pvlib/pvwatts"] for k in FILE_NAMES},
            **{f"paper_over_pvwatts_{k}": ann.loc[k, "paper/pvwatts"] for k in FILE_NAMES},
            **{f"grid_hours_ref_pvlib_{k}": phy.loc[k, "grid_hours_ref_h"] for k in phy.index},
            "alpha_pvlib": phy.attrs["alpha_median"],
        }


@cache
def _run(config: Config) -> ValidationRun:
    both = {m: validation.site_results(m) for m in pv.PV_MODELS}
    return ValidationRun(validation.run(config), both, validation.site_conclusions(both))


def run(config: Config | None = None) -> ValidationRun:
    """Evaluate the chapter (cached per :class:`~ctlib.energy.validation.Config`).

    Parameters
    ----------
    config : Config, optional
        Array rating, thermal model, rotor height and roughness (default ``Config()``).

    Returns
    -------
    ValidationRun
    """
    return _run(Config() if config is None else config)


def summary(config: Config | None = None) -> dict[str, float | int | str]:
    """Every number the energy-validation chapter quotes, with units in the keys.

    Parameters
    ----------
    config : Config, optional
        As in :func:`run`.

    Returns
    -------
    dict
        The spreads over the three typical years of :meth:`ctlib.energy.validation.Result.ranges` (``*_lo``/``*_hi``
        with the unit before the suffix: the paper's and the chain's gap to PVWatts [%], the
        cell-temperature rise [K], the three effects [%], the turbine's gaps [%]); the changes
        of the six-site readouts under the chain (:func:`~ctlib.energy.validation.site_changes`:
        ``harvest_loss_*_pct``, ``grid_rise_*_pct``, ``sweep_rise_*_h``,
        ``p50_drop_max_decares_per_day``, ``alpha_*_ratio``, ``area_zero_*_m2``); the setup
        (``capacity_kw``, ``area_m2``, ``cell_offset_k``, ``soiling_pct``, ``inv_pct``,
        ``dc_ac_ratio``, ``tol_pct``, ``hub_m``, ``z0_m``); single readouts (``rise_pvw_gso_k``,
        ``sp_*_pct`` Sand Point's December and July, ``wind_rho_*_pct``, ``dhi_share_pct``,
        ``beauce_min_*_h``) and the verdict (``n_holds``, ``n_claims``, ``order_word``).
    """
    return run(config).summary()
