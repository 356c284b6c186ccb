"""Real typical-year weather files: EPW and PVGIS TMY (CSV or JSON) via ``pvlib.iotools``.

The reader returns the same ``ctlib.energy.weather.Weather`` as the synthesiser, so the
PV, wind and battery models run unchanged on measured-climate years. Files are checked at the
boundary: a file that is not a full hourly year, has gaps (missing hours or missing values)
or holds unphysical values raises ``ctlib.errors.DataFileError`` naming the file, the
column and the first offending time.

Conventions: the rows are ordered by (month, day, hour) on a non-leap calendar (a 29 February
is dropped; typical years mix source years). The clock hour of each row is the start of its
hourly interval in local time: EPW files are in local standard time already; PVGIS files are
in UTC and are shifted by ``round(longitude / 15)`` hours (approximate local time), with the
year wrapped around.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from ctlib.energy.weather import HOURS_PER_YEAR, Weather, calendar
from ctlib.errors import DataFileError

__all__ = ["FORMATS", "read_typical_year"]

FORMATS = ("epw", "pvgis_csv", "pvgis_json")
_REQUIRED = ("ghi", "dhi", "dni", "temp_air", "wind_speed")
_RANGES = {
    "ghi": (0.0, 1500.0),
    "dhi": (0.0, 1500.0),
    "dni": (0.0, 1500.0),
    "temp_air": (-80.0, 70.0),
    "wind_speed": (0.0, 80.0),
}
# EPW "missing" sentinels per column (EnergyPlus auxiliary programs documentation)
_EPW_MISSING = {"ghi": 9999.0, "dni": 9999.0, "dhi": 9999.0, "temp_air": 99.9, "wind_speed": 999.0}


def _guess_format(path: Path) -> str:
    suffix = path.suffix.lower()
    if suffix == ".epw":
        return "epw"
    if suffix == ".json":
        return "pvgis_json"
    if suffix == ".csv":
        return "pvgis_csv"
    raise DataFileError(
        f"{path}: cannot tell the format from the suffix {suffix!r}; pass fmt= one of {FORMATS}"
    )


def _read(path: Path, fmt: str) -> tuple[pd.DataFrame, dict, int]:
    from pvlib import iotools

    try:
        if fmt == "epw":
            data, meta = iotools.read_epw(str(path))
            for col, sentinel in _EPW_MISSING.items():
                if col in data:
                    data[col] = data[col].where(data[col] < sentinel)
            return data, meta, 0
        pvgis = {"pvgis_csv": "csv", "pvgis_json": "json"}[fmt]
        data, meta = iotools.read_pvgis_tmy(str(path), pvgis_format=pvgis, map_variables=True)
        inputs = meta["inputs"]
        lon = float(inputs["location"]["longitude"] if pvgis == "json" else inputs["longitude"])
        return data, meta, round(lon / 15.0)
    except DataFileError:
        raise
    except (ValueError, KeyError, IndexError, TypeError, OSError) as exc:
        raise DataFileError(
            f"{path}: not a readable {fmt} file ({type(exc).__name__}: {exc})"
        ) from exc


def read_typical_year(
    path: str | Path, fmt: str | None = None, site_id: str | None = None
) -> Weather:
    """Read a typical-year file into an hourly ``Weather`` (8 760 rows).

    Parameters
    ----------
    path : path
        EPW (``.epw``) or PVGIS TMY file (``.csv`` or ``.json`` as downloaded from PVGIS).
    fmt : {"epw", "pvgis_csv", "pvgis_json"}, optional
        File format; guessed from the suffix if omitted.
    site_id : str, optional
        Label of the weather (default: the file stem).

    Raises
    ------
    ctlib.errors.DataFileError
        If the file is missing, unreadable, not one full hourly year (8 760 or 8 784 rows,
        no repeated or missing hours), has missing values in GHI, air temperature or wind
        speed, or values outside the physical ranges.
    """
    path = Path(path)
    if not path.exists():
        raise DataFileError(f"typical-year file {path} does not exist")
    fmt = fmt or _guess_format(path)
    if fmt not in FORMATS:
        raise DataFileError(f"fmt: got {fmt!r}; allowed {FORMATS}")
    data, _meta, shift_h = _read(path, fmt)
    missing_cols = [c for c in _REQUIRED if c not in data.columns]
    if missing_cols:
        raise DataFileError(f"{path}: missing column(s) {missing_cols} after reading as {fmt}")
    idx = pd.DatetimeIndex(data.index)
    keep = ~((idx.month == 2) & (idx.day == 29))
    data = data[keep]
    idx = idx[keep]
    if len(data) != HOURS_PER_YEAR:
        raise DataFileError(
            f"{path}: expected one hourly year ({HOURS_PER_YEAR} rows, 8784 with 29 Feb), "
            f"got {len(data)} rows"
        )
    # order by the calendar position, not the (mixed) source years of a typical year
    on_2001 = pd.to_datetime(pd.DataFrame({"year": 2001, "month": idx.month, "day": idx.day}))
    pos = (on_2001.dt.day_of_year.to_numpy() - 1) * 24 + idx.hour.to_numpy()
    if len(np.unique(pos)) != HOURS_PER_YEAR:
        counts = np.bincount(pos, minlength=HOURS_PER_YEAR)
        gap = int(np.argmin(counts))
        raise DataFileError(
            f"{path}: hours missing or repeated; first missing hour is day {gap // 24 + 1}, "
            f"hour {gap % 24}"
        )
    order = np.argsort(pos)
    data = data.iloc[order]
    values = {}
    for col in _REQUIRED:
        v = pd.to_numeric(data[col], errors="coerce").to_numpy(dtype=float)
        bad = ~np.isfinite(v)
        if bad.any():
            first = int(np.argmax(bad))
            raise DataFileError(
                f"{path}: column {col} has {int(bad.sum())} missing value(s); first at day "
                f"{first // 24 + 1}, hour {first % 24}"
            )
        lo, hi = _RANGES[col]
        outside = (v < lo) | (v > hi)
        if outside.any():
            first = int(np.argmax(outside))
            raise DataFileError(
                f"{path}: column {col} value {v[first]:g} at day {first // 24 + 1}, hour "
                f"{first % 24} is outside [{lo:g}, {hi:g}]"
            )
        values[col] = np.roll(v, shift_h)  # UTC -> approximate local clock hour
    day, hour, month = calendar()
    return Weather(
        site_id=site_id or path.stem,
        ghi_w_m2=values["ghi"],
        dhi_w_m2=values["dhi"],
        dni_w_m2=values["dni"],
        wind_m_s=values["wind_speed"],
        temp_air_c=values["temp_air"],
        day_of_year=day,
        hour=hour,
        month=month,
        source=str(path),
    )
