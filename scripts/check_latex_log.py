"""Check the LaTeX log of the PDF build: no over-wide boxes, no undefined references.

Usage::

    python scripts/check_latex_log.py _build/latex/cabletract.log [--max-overfull-pt 10]

Fails (exit 1) when the log holds

* an ``Overfull \\hbox`` wider than the limit (10 pt by default): text or a table that runs
  into the margin or off the page (a 9 pt box is typographic noise and passes);
* an undefined reference (``LaTeX Warning: Reference `x' on page 3 undefined``, or hyperref's
  ``Hyper reference `x' ... undefined``) or an
  undefined citation (``Citation `x' ... undefined``), which print as ``??`` in the PDF.

It prints the count of each, the widest over-wide boxes with the log line and the page they
were reported on (the printed page number, which the PDF viewer's page index exceeds by the
front matter), and the page count from the log's ``Output written on ... (N pages``
line. Exit 2 when the log cannot be read or holds no output line (the build did not finish).
``make pdf-check`` runs ``make pdf`` and then this check.
"""

from __future__ import annotations

import argparse
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

DEFAULT_MAX_OVERFULL_PT = 10.0

_OVERFULL = re.compile(
    r"Overfull \\hbox \((?P<pt>[0-9.]+)pt too wide\)(?P<where>[^\n]*)", re.MULTILINE
)
_REFERENCE = re.compile(
    r"LaTeX Warning: (?:Hyper r|R)eference `(?P<key>[^']*)' on page \S+ undefined"
)
_CITATION = re.compile(r"Warning: Citation [`'\"](?P<key>[^'\"]*)['\"][^\n]*?undefined")
_OUTPUT = re.compile(r"Output written on (?P<file>.+?) \((?P<pages>\d+) pages?")
# TeX reports the page it is about to ship out as "[N" (possibly "[N{...}]"); the last one
# before a warning tells on which page the box sits (approximately: TeX warns while building
# the paragraph, before the page is shipped, so the box is on the page after the last "[N").
_PAGE = re.compile(r"\[(?P<page>\d+)(?=[\]{\s<]|$)", re.MULTILINE)


@dataclass
class Overfull:
    """One over-wide horizontal box: its excess width [pt], log line and page."""

    width_pt: float
    where: str
    page: int


@dataclass
class LogReport:
    """What the check found in one LaTeX log."""

    overfull: list[Overfull] = field(default_factory=list)
    undefined_references: list[str] = field(default_factory=list)
    undefined_citations: list[str] = field(default_factory=list)
    pages: int | None = None

    def too_wide(self, max_pt: float = DEFAULT_MAX_OVERFULL_PT) -> list[Overfull]:
        """The over-wide boxes beyond ``max_pt`` [pt], widest first."""
        return sorted((b for b in self.overfull if b.width_pt > max_pt), key=lambda b: -b.width_pt)

    def failures(self, max_pt: float = DEFAULT_MAX_OVERFULL_PT) -> list[str]:
        """One line per failing category (empty when the log passes)."""
        out = []
        if n := len(self.too_wide(max_pt)):
            out.append(f"{n} overfull \\hbox wider than {max_pt:g} pt")
        if self.undefined_references:
            out.append(f"{len(self.undefined_references)} undefined reference(s)")
        if self.undefined_citations:
            out.append(f"{len(self.undefined_citations)} undefined citation(s)")
        return out


def _unwrap(text: str) -> str:
    """Undo TeX's hard wrapping of log lines at 79 characters (max_print_line)."""
    lines = text.split("\n")
    out: list[str] = []
    for line in lines:
        if out and len(out[-1]) == 79:
            out[-1] += line
        else:
            out.append(line)
    return "\n".join(out)


def parse_log(text: str) -> LogReport:
    """Read over-wide boxes, undefined references/citations and the page count from a log."""
    text = _unwrap(text)
    report = LogReport()
    page_marks = [(m.start(), int(m.group("page"))) for m in _PAGE.finditer(text)]
    for m in _OVERFULL.finditer(text):
        shipped = [p for pos, p in page_marks if pos < m.start()]
        report.overfull.append(
            Overfull(
                float(m.group("pt")), m.group("where").strip(), shipped[-1] + 1 if shipped else 1
            )
        )
    report.undefined_references = [m.group("key") for m in _REFERENCE.finditer(text)]
    report.undefined_citations = [m.group("key") for m in _CITATION.finditer(text)]
    outputs = list(_OUTPUT.finditer(text))
    if outputs:
        report.pages = int(outputs[-1].group("pages"))
    return report


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("log", type=Path, help="LaTeX log, e.g. _build/latex/cabletract.log")
    parser.add_argument(
        "--max-overfull-pt",
        type=float,
        default=DEFAULT_MAX_OVERFULL_PT,
        help="widest overfull \\hbox allowed [pt] (default %(default)s)",
    )
    parser.add_argument("--show", type=int, default=15, help="how many of the widest boxes to list")
    args = parser.parse_args(argv)
    if args.max_overfull_pt < 0:
        parser.error(f"--max-overfull-pt must be >= 0, got {args.max_overfull_pt}")
    try:
        # TeX writes its log in the input encoding, with bytes it cannot print escaped
        text = args.log.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        print(f"check_latex_log: cannot read {args.log}: {exc}", file=sys.stderr)
        return 2
    report = parse_log(text)
    wide = report.too_wide(args.max_overfull_pt)
    print(f"{args.log}:")
    print(f"  pages: {report.pages if report.pages is not None else 'unknown (no output line)'}")
    print(
        f"  overfull \\hbox: {len(report.overfull)} in all, "
        f"{len(wide)} wider than {args.max_overfull_pt:g} pt"
    )
    for box in wide[: args.show]:
        print(f"    {box.width_pt:9.2f} pt  printed page ~{box.page:<4d} {box.where[:80]}")
    print(f"  undefined references: {len(report.undefined_references)}")
    for key in sorted(set(report.undefined_references))[: args.show]:
        print(f"    {key}")
    print(f"  undefined citations: {len(report.undefined_citations)}")
    for key in sorted(set(report.undefined_citations))[: args.show]:
        print(f"    {key}")
    if report.pages is None:
        print("FAIL: no 'Output written on' line: the PDF was not written", file=sys.stderr)
        return 2
    failures = report.failures(args.max_overfull_pt)
    if failures:
        print("FAIL: " + "; ".join(failures), file=sys.stderr)
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
