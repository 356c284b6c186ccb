"""Every command-line failure is one line on stderr and a non-zero exit; --debug shows more.

Most cases call ``main(argv)`` in this process (:func:`_ctlib_here`: the same exit status and
messages, without the cost of a new interpreter); one case of each exit status runs the real
``python -m ctlib`` process (:func:`_ctlib`).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from cli_runner import ctlib_here as _ctlib_here

from ctlib.cli import main, one_line, run_cli
from ctlib.errors import DataFileError

ROOT = Path(__file__).resolve().parents[2]
FARM = ROOT / "data/fields/farm_5field.geojson"


def _ctlib(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "ctlib", *args], capture_output=True, text=True, timeout=120
    )


def test_layout_csv_refuses_to_overwrite_without_force(tmp_path, capsys):
    csv = tmp_path / "fields.csv"
    csv.write_text("my spreadsheet")
    assert main(["layout", str(FARM), "--csv", str(csv)]) == 1
    err = capsys.readouterr().err
    assert err == f"ctlib layout: error: --csv {csv} exists; pass --force to overwrite it\n"
    assert csv.read_text() == "my spreadsheet"
    assert main(["layout", str(FARM), "--csv", str(csv), "--force"]) == 0
    assert csv.read_text().startswith("id,")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fields.csv"]  # no partial left


@pytest.mark.parametrize(
    ("content", "match"),
    [
        (b"\x89PNG\r\n\x1a\n\x00\x00garbage", "a binary file"),
        (b"[1]", "got a JSON list"),
        (b'{"type": "FeatureCollection", "features": [1]}', "feature 1: expected a GeoJSON"),
    ],
)
def test_layout_bad_files_one_line(tmp_path, capsys, content, match):
    path = tmp_path / "farm.geojson"
    path.write_bytes(content)
    run = _ctlib_here(capsys, "layout", str(path))
    assert run.returncode == 1
    assert run.stderr.count("\n") == 1 and match in run.stderr
    assert "Traceback" not in run.stderr


@pytest.mark.parametrize(
    ("arg", "where"),
    [("span_m=-5", "process"), ("span_m=abc", "in-process"), ("nonsense=1", "in-process")],
)
def test_evaluate_bad_override_is_an_error_line_not_a_traceback(capsys, arg, where):
    """ctlib evaluate reports through argparse: its usage line, then one error line."""
    run = _ctlib("evaluate", arg) if where == "process" else _ctlib_here(capsys, "evaluate", arg)
    assert run.returncode == 2 and "Traceback" not in run.stderr
    lines = run.stderr.strip().splitlines()
    assert lines[0].startswith("usage: ctlib evaluate") and len(lines) == 2
    assert lines[1].startswith("ctlib evaluate: error: ")


def test_run_cli_one_line_and_debug():
    def boom(argv):
        raise KeyError("deep\ninside a dependency")

    assert run_cli(boom, "prog", []) == 1
    with pytest.raises(KeyError):
        run_cli(boom, "prog", ["--debug"])
    assert one_line(DataFileError("a.csv: bad\nrow")) == "a.csv: bad row"
    assert one_line(ValueError("x")) == "ValueError: x"


def test_unknown_failure_in_a_command_has_no_traceback(tmp_path, capsys):
    """An error raised inside a dependency still comes out as one line."""
    path = tmp_path / "farm.geojson"
    path.write_text(json.dumps({"type": "FeatureCollection", "features": [], "crs": 5}))
    run = _ctlib("layout", str(path))
    assert run.returncode == 1 and "Traceback" not in run.stderr
    debug = _ctlib_here(capsys, "layout", str(tmp_path / "missing.geojson"), "--debug")
    assert debug.returncode == 1  # layout catches ctlib errors itself: still one line
    assert debug.stderr.count("\n") == 1
