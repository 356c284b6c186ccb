"""The climate-site library (paper sec:sites, tab:sites; spec data §4).

Each site is one row of ``data/sites.csv``: location, climate label, the published annual
global horizontal irradiation with its source, and twelve monthly values each of the
clearness index, the mean wind speed and the mean air temperature. A user adds a site by
adding a row; ``load_site`` validates it.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass
from functools import cache

import numpy as np
import pandas as pd

from ctlib.data import read_table
from ctlib.errors import DataFileError, ParameterError
from ctlib.validation import check_finite, check_in_range

__all__ = [
    "BASE_WEATHER_SEED",
    "SITES_FILE",
    "Site",
    "load_site",
    "site_ids",
    "site_table",
    "weather_seed",
]

SITES_FILE = "sites.csv"
#: Base of the per-site weather seed (models §0): seed = (BASE + crc32(site id)) mod 2**32.
BASE_WEATHER_SEED = 0

_META_COLUMNS = (
    "site_id",
    "name",
    "lat_deg",
    "lon_deg",
    "elevation_m",
    "climate",
    "published_ghi_kwh_m2",
    "ghi_source",
)
_MONTHLY = {
    "kt": ("kt_{:02d}", 0.0, 1.0),
    "wind_m_s": ("wind_m_s_{:02d}", 0.0, 40.0),
    "temp_c": ("temp_c_{:02d}", -60.0, 60.0),
}
REQUIRED_COLUMNS = _META_COLUMNS + tuple(
    fmt.format(m) for fmt, _, _ in _MONTHLY.values() for m in range(1, 13)
)


@dataclass(frozen=True)
class Site:
    """One climate site.

    Attributes
    ----------
    site_id : str
        Identifier (also the seed key of its synthetic weather), e.g. ``"Konya_TR"``.
    name, climate, ghi_source : str
        Display name, climate label and source of the published irradiation.
    lat_deg, lon_deg, elevation_m : float
        Latitude [deg N], longitude [deg E], elevation [m] (elevation is informational).
    published_ghi_kwh_m2 : float
        Published annual global horizontal irradiation [kWh/m²/yr] (NaN if unknown).
    kt, wind_m_s, temp_c : tuple of 12 float
        Monthly clearness index [-], mean wind speed [m/s] and mean air temperature [°C],
        January to December.
    """

    site_id: str
    name: str
    lat_deg: float
    lon_deg: float
    elevation_m: float
    climate: str
    published_ghi_kwh_m2: float
    ghi_source: str
    kt: tuple[float, ...]
    wind_m_s: tuple[float, ...]
    temp_c: tuple[float, ...]

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        # a hand-built Site is checked like a bundled one (NaN latitude, clearness 1.5, ...)
        check_in_range("lat_deg", self.lat_deg, -90.0, 90.0, unit="deg")
        check_in_range("lon_deg", self.lon_deg, -180.0, 180.0, unit="deg")
        check_finite("elevation_m", self.elevation_m)
        for name, lower, upper, unit in (
            ("kt", 0.0, 1.0, "-"),
            ("wind_m_s", 0.0, 100.0, "m/s"),
            ("temp_c", -90.0, 60.0, "degC"),
        ):
            values = getattr(self, name)
            if np.ndim(values) != 1 or len(values) != 12:
                raise ParameterError(
                    f"{name}: expected 12 monthly values, got {np.shape(values)} for {self.site_id!r}"
                )
            check_in_range(name, np.asarray(values, dtype=float), lower, upper, unit=unit)

    @property
    def seed(self) -> int:
        """Seed of this site's synthetic weather (models §0)."""
        return weather_seed(self.site_id)


def weather_seed(site_id: str) -> int:
    """Seed of the synthetic weather of ``site_id``: ``(BASE + crc32(id, UTF-8)) mod 2**32``.

    crc32 is stable across processes and platforms, unlike Python's salted ``hash()``
    (decision D-17).
    """
    if not isinstance(site_id, str) or not site_id:
        raise ParameterError(f"site_id: expected a non-empty string, got {site_id!r}")
    return (BASE_WEATHER_SEED + zlib.crc32(site_id.encode("utf-8"))) % 2**32


@cache
def _table() -> pd.DataFrame:
    frame = read_table(SITES_FILE, required_columns=REQUIRED_COLUMNS)
    dup = frame["site_id"][frame["site_id"].duplicated()].tolist()
    if dup:
        raise DataFileError(f"{SITES_FILE}: site_id must be unique, repeated: {dup}")
    return frame


def site_table() -> pd.DataFrame:
    """The site library as a frame, one row per site (a copy of ``data/sites.csv``)."""
    return _table().copy()


def site_ids() -> tuple[str, ...]:
    """Ids of the bundled sites, in file order."""
    return tuple(_table()["site_id"])


def _row_to_site(row: pd.Series) -> Site:
    sid = str(row["site_id"])

    def number(col: str, lo: float, hi: float, allow_nan: bool = False) -> float:
        try:
            value = float(row[col])
        except (TypeError, ValueError):
            raise DataFileError(
                f"{SITES_FILE}: site {sid!r}, column {col}: got {row[col]!r}, expected a number"
            ) from None
        if np.isnan(value) and allow_nan:
            return value
        if not (lo <= value <= hi):
            raise DataFileError(
                f"{SITES_FILE}: site {sid!r}, column {col}: got {value!r}; allowed [{lo}, {hi}]"
            )
        return value

    monthly = {
        key: tuple(number(fmt.format(m), lo, hi) for m in range(1, 13))
        for key, (fmt, lo, hi) in _MONTHLY.items()
    }
    return Site(
        site_id=sid,
        name=str(row["name"]),
        lat_deg=number("lat_deg", -66.0, 66.0),  # no polar day/night in the synthesiser
        lon_deg=number("lon_deg", -180.0, 180.0),
        elevation_m=number("elevation_m", -500.0, 9000.0, allow_nan=True),
        climate=str(row["climate"]),
        published_ghi_kwh_m2=number("published_ghi_kwh_m2", 0.0, 3000.0, allow_nan=True),
        ghi_source=str(row["ghi_source"]),
        **monthly,
    )


@cache
def load_site(site_id: str) -> Site:
    """The validated ``Site`` of ``site_id`` from ``data/sites.csv``.

    Raises
    ------
    ctlib.errors.ParameterError
        If the id is not in the library (the message lists the known ids).
    ctlib.errors.DataFileError
        If a value of the row is missing or out of range (named by column).
    """
    frame = _table()
    match = frame[frame["site_id"] == site_id]
    if match.empty:
        raise ParameterError(f"site_id: got {site_id!r}; known sites are {list(site_ids())}")
    return _row_to_site(match.iloc[0])
