"""The PDF check fails on over-wide boxes and undefined references, and passes on noise."""

from __future__ import annotations

import importlib.util
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location(
    "check_latex_log", ROOT / "scripts" / "check_latex_log.py"
)
check = importlib.util.module_from_spec(_spec)
sys.modules["check_latex_log"] = check  # dataclasses look their module up
_spec.loader.exec_module(check)

# excerpts in the shape xelatex writes them (page marks "[N]", box reports, warnings)
_HEAD = """This is XeTeX, Version 3.141592653-2.6-0.999995 (TeX Live 2023/Debian) (preloaded format=xelatex)
(./cabletract.tex
LaTeX2e <2023-11-01> patch level 1
[1] [2
]
"""
_TAIL = """
[3] [4]
Output written on cabletract.pdf (4 pages).
"""
WIDE_TABLE = (
    _HEAD
    + """Overfull \\hbox (448.03758pt too wide) in alignment at lines 5123--5140
 [] [] [] [] [] [] []
"""
    + _TAIL
)
NINE_PT = (
    _HEAD
    + """Overfull \\hbox (9.0pt too wide) in paragraph at lines 201--203
[]\\TU/lmr/m/n/10 The mean draft of the co-designed library is
"""
    + _TAIL
)
UNDEFINED_REF = (
    _HEAD
    + "LaTeX Warning: Reference `notebooks/04_energy:eq-pv' on page 3 undefined on input line 812.\n"
    + _TAIL
)
UNDEFINED_CITE = (
    _HEAD
    + "LaTeX Warning: Citation `mckyes1985soil' on page 3 undefined on input line 900.\n"
    + _TAIL
)


def _run(tmp_path: Path, text: str, *args: str) -> int:
    log = tmp_path / "cabletract.log"
    log.write_text(text)
    return check.main([str(log), *args])


def test_over_wide_table_fails(tmp_path, capsys):
    assert _run(tmp_path, WIDE_TABLE) == 1
    out = capsys.readouterr()
    assert "1 wider than 10 pt" in out.out
    assert "448.04 pt" in out.out
    assert "pages: 4" in out.out
    assert "overfull" in out.err


def test_nine_point_box_passes(tmp_path, capsys):
    assert _run(tmp_path, NINE_PT) == 0
    out = capsys.readouterr().out
    assert "1 in all, 0 wider than 10 pt" in out
    assert out.rstrip().endswith("OK")


def test_the_limit_is_a_parameter(tmp_path):
    assert _run(tmp_path, NINE_PT, "--max-overfull-pt", "5") == 1
    assert _run(tmp_path, WIDE_TABLE, "--max-overfull-pt", "500") == 0


def test_undefined_reference_fails(tmp_path, capsys):
    assert _run(tmp_path, UNDEFINED_REF) == 1
    out = capsys.readouterr()
    assert "undefined references: 1" in out.out
    assert "notebooks/04_energy:eq-pv" in out.out
    assert "undefined reference" in out.err


def test_undefined_hyper_reference_fails():
    text = (
        _HEAD
        + "LaTeX Warning: Hyper reference `book/audit:ch-audit' on page 1 undefined on input line 9.\n"
        + _TAIL
    )
    assert check.parse_log(text).undefined_references == ["book/audit:ch-audit"]


def test_undefined_citation_fails(tmp_path, capsys):
    assert _run(tmp_path, UNDEFINED_CITE) == 1
    assert "undefined citations: 1" in capsys.readouterr().out


def test_clean_log_passes_and_counts_pages():
    report = check.parse_log(_HEAD + _TAIL)
    assert report.pages == 4
    assert report.failures() == []


def test_box_is_placed_on_the_page_being_built():
    report = check.parse_log(WIDE_TABLE)
    # the last page shipped before the warning is 2, so the table sits on page 3
    assert [b.page for b in report.overfull] == [3]


def test_wrapped_log_lines_are_joined():
    # TeX breaks log lines at 79 characters; a warning split there is still found
    line = "LaTeX Warning: Reference `a-very-long-label-name-that-makes-the-line-wrap-at-79"
    assert len(line) == 79
    text = _HEAD + line + "\n-chars' on page 3 undefined on input line 9.\n" + _TAIL
    assert check.parse_log(text).undefined_references == [
        "a-very-long-label-name-that-makes-the-line-wrap-at-79-chars"
    ]


def test_unfinished_build_is_an_error(tmp_path, capsys):
    assert _run(tmp_path, _HEAD) == 2
    assert "not written" in capsys.readouterr().err


def test_missing_log_is_an_error(tmp_path, capsys):
    assert check.main([str(tmp_path / "absent.log")]) == 2
    assert "cannot read" in capsys.readouterr().err


def test_negative_limit_is_refused(tmp_path):
    with pytest.raises(SystemExit) as exc:
        _run(tmp_path, NINE_PT, "--max-overfull-pt", "-1")
    assert exc.value.code == 2


TINY_DOC = r"""\documentclass{article}
\begin{document}
Text.

\begin{tabular}{lllll}
claim identifier of the audit & chapter of the book & quantity that is checked &
value printed in the paper & value computed by the book\\
\end{tabular}
\end{document}
"""


@pytest.mark.skipif(shutil.which("xelatex") is None, reason="xelatex not installed")
def test_real_xelatex_log_of_an_over_wide_tabular_fails(tmp_path, capsys):
    (tmp_path / "wide.tex").write_text(TINY_DOC)
    done = subprocess.run(
        ["xelatex", "-interaction=nonstopmode", "-halt-on-error", "wide.tex"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stdout[-2000:]
    assert check.main([str(tmp_path / "wide.log")]) == 1
    out = capsys.readouterr().out
    assert "pages: 1" in out
    report = check.parse_log((tmp_path / "wide.log").read_text())
    assert max(b.width_pt for b in report.overfull) > 100
