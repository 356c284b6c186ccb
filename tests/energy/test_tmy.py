"""Reading real typical-year files (EPW, PVGIS TMY JSON and CSV) into the hourly model.

The suite writes its own small files in each format from a synthetic year, so reading them
back must return the same hours.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pvlib
import pytest
from weather_files import pvgis_records, write_epw, write_pvgis_csv, write_pvgis_json

from ctlib.energy import analysis, tmy, weather
from ctlib.errors import DataFileError

W = weather.site_weather("Konya_TR")


def assert_same_hours(got: weather.Weather, ref: weather.Weather) -> None:
    np.testing.assert_allclose(got.ghi_w_m2, ref.ghi_w_m2, atol=1e-5)
    np.testing.assert_allclose(got.temp_air_c, ref.temp_air_c, atol=1e-5)
    np.testing.assert_allclose(got.wind_m_s, ref.wind_m_s, atol=1e-5)
    np.testing.assert_array_equal(got.hour, ref.hour)


def test_epw_round_trip(tmp_path):
    path = tmp_path / "konya.epw"
    write_epw(path, W)
    got = tmy.read_typical_year(path)
    assert got.site_id == "konya" and got.source == str(path)
    assert_same_hours(got, W)
    # the hourly model runs unchanged on it
    assert analysis.daily_decares(got) == pytest.approx(analysis.daily_decares(W), rel=1e-6)


def test_pvgis_json_round_trip_with_utc_shift(tmp_path):
    path = tmp_path / "konya.json"
    write_pvgis_json(path, W)
    assert_same_hours(tmy.read_typical_year(path, site_id="Konya real"), W)


def test_pvgis_csv_round_trip(tmp_path):
    path = tmp_path / "konya_tmy.csv"
    write_pvgis_csv(path, W)
    got = tmy.read_typical_year(path)
    assert_same_hours(got, W)
    r = analysis.simulate_year(got)
    assert int(r.grid_hours) == int(analysis.simulate_year(W).grid_hours)


def test_missing_hour_is_reported(tmp_path):
    path = tmp_path / "gappy.epw"
    write_epw(path, W, drop_row=1000)
    with pytest.raises(
        DataFileError,
        match=r"got 8759 rows; first bad hour 11 Feb 16:00 local standard time \(day 42, hour 16\) is missing",
    ):
        tmy.read_typical_year(path)


def test_missing_value_is_reported(tmp_path):
    path = tmp_path / "missing.epw"
    write_epw(path, W, missing_ghi_row=24 * 10 + 12)
    with pytest.raises(DataFileError, match=r"column ghi has 1 missing.*day 11, hour 12"):
        tmy.read_typical_year(path)


def test_repeated_hour_is_reported(tmp_path):
    rows = pvgis_records(W, 0.0)
    rows[5] = dict(rows[4])  # hour 4 twice, hour 5 missing
    path = tmp_path / "dup.json"
    write_pvgis_json(path, W, lon=0.0, rows=rows)
    with pytest.raises(
        DataFileError, match=r"first bad hour 01 Jan 04:00 UTC \(day 1, hour 4\) is given 2 times"
    ):
        tmy.read_typical_year(path)


def test_unphysical_value_is_reported(tmp_path):
    rows = pvgis_records(W, 0.0)
    rows[100]["WS10m"] = -4.0
    path = tmp_path / "neg.json"
    write_pvgis_json(path, W, lon=0.0, rows=rows)
    with pytest.raises(DataFileError, match=r"wind_speed value -4.*outside"):
        tmy.read_typical_year(path)


def test_unreadable_and_unknown_files(tmp_path):
    with pytest.raises(DataFileError, match="does not exist"):
        tmy.read_typical_year(tmp_path / "nothing.epw")
    junk = tmp_path / "junk.json"
    junk.write_text("{not json")
    with pytest.raises(DataFileError, match="not a readable pvgis_json"):
        tmy.read_typical_year(junk)
    odd = tmp_path / "weather.txt"
    odd.write_text("x")
    with pytest.raises(DataFileError, match="not a weather file ctlib recognises"):
        tmy.read_typical_year(odd)


# --- real files shipped with pvlib, recognised by content; broken copies (issue 14) ----------

PVLIB_DATA = Path(pvlib.__file__).parent / "data"
TMY3 = PVLIB_DATA / "723170TYA.CSV"  # NSRDB TMY3, Greensboro NC
TMY2 = PVLIB_DATA / "12839.tm2"  # NSRDB TMY2, Miami FL


@pytest.fixture(scope="module")
def shipped():
    """``tmy.read_typical_year`` of a pvlib-shipped file, read once for the module's tests.

    The tests only look at the (frozen) Weather it returns.
    """
    return functools.cache(tmy.read_typical_year)


@pytest.mark.parametrize(
    ("path", "fmt", "ghi_kwh", "temp_c"),
    [(TMY3, "tmy3", 1566.2, 14.42), (TMY2, "tmy2", 1792.6, 24.31)],
)
def test_pvlib_shipped_typical_years(shipped, path, fmt, ghi_kwh, temp_c):
    """The real TMY3 (.CSV, not PVGIS) and TMY2 of pvlib pass every check."""
    assert tmy.detect_format(path.read_text(errors="replace")[:4096]) == fmt
    w = shipped(path)
    assert w.annual_ghi_kwh_m2 == pytest.approx(ghi_kwh, abs=0.1)
    assert w.temp_air_c.mean() == pytest.approx(temp_c, abs=0.01)
    assert len(w.ghi_w_m2) == weather.HOURS_PER_YEAR
    # the sun is up around noon, not at midnight: the hours are in the right place
    noon = w.ghi_w_m2[w.hour == 12].mean()
    assert noon > 300 and w.ghi_w_m2[w.hour == 0].max() == 0
    # a copy under a misleading suffix is read the same
    with pytest.raises(DataFileError, match=f"content is {fmt}"):
        tmy.read_typical_year(path, fmt="pvgis_csv")


def test_tmy3_leap_february_keeps_28_february(shipped):
    """pvlib moves the 02/28 24:00 row of a leap source year to 1 March; the reader does not."""
    w = shipped(TMY3)
    assert w.ghi_w_m2.shape == (8760,)


def test_truncated_tmy3_names_the_first_missing_hour(tmp_path):
    lines = TMY3.read_text().splitlines()
    path = tmp_path / "cut.CSV"
    path.write_text("\n".join(lines[:5002]) + "\n")
    with pytest.raises(DataFileError, match=r"got 5000 rows; first bad hour 28 Jul 08:00"):
        tmy.read_typical_year(path)


def test_truncated_pvgis_csv_refused_not_padded(tmp_path):
    """First 5 000 lines of a PVGIS CSV: pvlib pads the rest with NaT; refused at that row."""
    full = tmp_path / "full.csv"
    write_pvgis_csv(full, W)
    path = tmp_path / "tmy_cut.csv"
    path.write_bytes(b"\r\n".join(full.read_bytes().split(b"\r\n")[:5000]) + b"\r\n")
    with pytest.raises(DataFileError, match=r"data row 4984 has no timestamp \(after 27 Jul 14:00"):
        tmy.read_typical_year(path)


def test_latin1_epw_accepted(tmp_path):
    path = tmp_path / "latin.epw"
    write_epw(path, W)
    text = path.read_text().replace("LOCATION,Test", "LOCATION,Saint-Étienne-du-Grès")
    path.write_bytes(text.encode("latin-1"))
    assert_same_hours(tmy.read_typical_year(path), W)


def _edit_epw(path, column: int, row: int, value: str | None = None, scale: float | None = None):
    lines = path.read_text().splitlines()
    for i in range(8, len(lines)) if row < 0 else [8 + row]:
        cells = lines[i].split(",")
        cells[column] = value if value is not None else f"{float(cells[column]) * scale:.6f}"
        lines[i] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")


def test_dhi_above_ghi_refused(tmp_path):
    path = tmp_path / "swap.epw"
    write_epw(path, W)
    noon = 24 * 170 + 12
    _edit_epw(path, 15, noon, value=f"{W.ghi_w_m2[noon] * 1.5 + 40:.1f}")  # DHI
    with pytest.raises(DataFileError, match=r"column dhi value .* at 20 Jun 12:00 .*exceeds GHI"):
        tmy.read_typical_year(path)


def test_ghi_in_kw_refused(tmp_path):
    path = tmp_path / "kw.epw"
    write_epw(path, W)
    _edit_epw(path, 13, -1, scale=1e-3)  # every GHI in kW/m²
    with pytest.raises(DataFileError, match=r"column ghi value 0\.\d+ W/m² .*kW/m²"):
        tmy.read_typical_year(path)


def test_ghi_above_extraterrestrial_refused(tmp_path):
    path = tmp_path / "night_sun.epw"
    write_epw(path, W)
    _edit_epw(path, 13, 24 * 10 + 2, value="400")  # 400 W/m² at 02:00 on 11 January
    with pytest.raises(
        DataFileError,
        match=r"column ghi value 400 W/m² at 11 Jan 02:00 .*extraterrestrial horizontal irradiance \(0 W",
    ):
        tmy.read_typical_year(path)


def test_kelvin_temperature_refused(tmp_path):
    path = tmp_path / "kelvin.epw"
    write_epw(path, W)
    _edit_epw(path, 6, 0, value="271.3")
    with pytest.raises(
        DataFileError,
        match=r"column temp_air value 271\.3 °C at 01 Jan 00:00 .*outside \[-80, 65\]",
    ):
        tmy.read_typical_year(path)


def test_binary_and_empty_files_refused(tmp_path):
    junk = tmp_path / "junk.epw"
    junk.write_bytes(bytes(range(256)) * 10)
    with pytest.raises(DataFileError, match="not a weather file ctlib recognises"):
        tmy.read_typical_year(junk)
    empty = tmp_path / "empty.csv"
    empty.write_bytes(b"")
    with pytest.raises(DataFileError, match=r"it starts '\(empty\)'"):
        tmy.read_typical_year(empty)
    cut = tmp_path / "cut.epw"
    write_epw(cut, W)
    cut.write_text("\n".join(cut.read_text().splitlines()[:8]) + "\n")
    with pytest.raises(DataFileError, match=r"cut\.epw"):
        tmy.read_typical_year(cut)
