"""The PDF's table columns are sized to their content and fit the text width."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location(
    "latex_layout", ROOT / "book" / "_ext" / "latex_layout.py"
)
layout = importlib.util.module_from_spec(_spec)
sys.modules["latex_layout"] = layout
_spec.loader.exec_module(layout)


def test_narrow_table_keeps_its_natural_widths():
    widths = layout.column_widths([["name", "shape_efficiency"], ["value", "0.93"]])
    assert widths == [16 + layout.PAD_CHARS, 5 + layout.PAD_CHARS]


def test_wide_table_fits_the_line_and_keeps_numbers_whole():
    note = "the co-designed library reproduces the paper's value within its tolerance " * 2
    columns = [["claim"] + ["E3_energy"] * 5, ["paper"] + ["1 234.5"] * 5, ["note"] + [note] * 5]
    widths = layout.column_widths(columns)
    assert sum(widths) <= layout.LINE_CHARS + 1  # rounding
    assert widths[1] >= len("1 234.5") + layout.PAD_CHARS  # the longest word of the number column
    assert widths[2] > widths[1]  # the text column takes the spare room


def test_long_identifier_counts_as_its_longest_part():
    assert layout._unbreakable("op_days_per_year") == 16
    assert layout._unbreakable("energy_wh_per_decare_at_the_reference") == layout.BREAKABLE_CHARS
    # LaTeX does not break plain text at a slash: such a word stays whole
    assert layout._unbreakable("Crating/transport/commissioning") == 31


def test_more_minimum_than_line_gives_the_minimum():
    columns = [[f"identifier_{i:02d}_x"] for i in range(12)]
    widths = layout.column_widths(columns)
    assert widths == [len("identifier_00_x") + layout.PAD_CHARS] * 12


def test_links_into_the_html_only_reference_keep_their_text_only():
    from docutils import nodes
    from docutils.frontend import get_default_settings
    from docutils.parsers.rst import Parser
    from docutils.utils import new_document

    doc = new_document("t", get_default_settings(Parser))
    para = nodes.paragraph()
    to_object = nodes.reference("", "", nodes.literal("", "ctlib.audit"))
    to_object["refuri"] = "%book/api#module-ctlib.audit"
    to_page = nodes.reference("", "Library reference")
    to_page["refuri"] = "%book/api#ch-api"
    elsewhere = nodes.reference("", "energy")
    elsewhere["refuri"] = "%notebooks/04_energy#module-x"
    para += [to_object, to_page, elsewhere]
    doc += para
    assert layout._unlink_html_only_targets(doc) == 1
    refs = [r["refuri"] for r in doc.findall(nodes.reference)]
    assert refs == ["%book/api#ch-api", "%notebooks/04_energy#module-x"]
    assert para.children[0].astext() == "ctlib.audit"  # the name stays, as a literal


def test_header_words_count_wider():
    assert layout._widened("independent check", 1.3) == "independentmmmm checkmm"
    assert layout._widened("tolerance", 1.0) == "tolerance"


def test_a_table_wider_than_the_line_is_set_smaller():
    from docutils import nodes

    section = nodes.section()
    table = nodes.table()
    section += [nodes.paragraph(text="before"), table]
    layout._set_smaller(table)
    kinds = [type(n).__name__ for n in section.children]
    assert kinds == ["paragraph", "raw", "table", "raw"]
    assert "footnotesize" in section.children[1].astext()
    assert section.children[3].astext().strip() == "\\endgroup"


def test_only_free_standing_tables_become_longtables():
    from docutils import nodes

    free = nodes.table()
    nodes.section("", free)
    assert layout._may_be_longtable(free)
    boxed = nodes.table()
    nodes.note("", boxed)
    assert not layout._may_be_longtable(boxed)
    outer, inner = nodes.table(), nodes.table()
    outer += nodes.tgroup("", nodes.tbody("", nodes.row("", nodes.entry("", inner))))
    assert not layout._may_be_longtable(outer)
    assert not layout._may_be_longtable(inner)


def test_height_estimate_counts_wrapped_lines():
    from docutils import nodes

    def row(*texts):
        return nodes.row("", *(nodes.entry("", nodes.paragraph(text=t)) for t in texts))

    tgroup = nodes.tgroup("", nodes.tbody("", row("a", "x" * 40), row("b", "short")))
    # widths are shares of the line: at half the line each cell takes one line
    assert layout._lines(tgroup, [54, 54]) == 2
    # a second column of 6 characters wraps 40 characters over 7 lines ("short" takes 1)
    assert layout._lines(tgroup, [100, 6 + layout.PAD_CHARS]) == 7 + 1
