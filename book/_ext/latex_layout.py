"""Sphinx extension for the PDF: tables sized to the text width, no links into HTML-only pages.

**Tables.** Every table of the PDF gets column widths sized to its content.

Without widths Sphinx sets a table of more than 30 rows as a ``longtable`` of ``l`` columns,
which never wrap: a wide audit table runs hundreds of points off the page. Sphinx sets a table
with given widths (the ``colwidths-given`` class, as ``:widths:`` gives) as ``\\X{w}{total}``
paragraph columns that wrap inside the text width, long or short. A table whose wrapped cells
are estimated taller than ``TALL_LINES`` becomes a ``longtable``, which breaks across pages
(unless it is nested in another table or a box): with wrapped cells even a table of a few
rows can be taller than a page, and a tabular cannot break. This extension gives every
table that has no widths of its own such widths, for the LaTeX builder only (the HTML is
untouched), from the text of its cells:

* a column's *natural* width is its longest cell, in characters (capped at ``CAP_CHARS``);
* its *minimum* is its longest word (a number, a unit, a short identifier), so a number is
  never broken; a word longer than ``BREAKABLE_CHARS`` counts as its longest part between
  underscores, where the preamble lets it break (without a hyphen); header words count wider
  (bold sans);
* when the natural widths fit ``LINE_CHARS`` they are used as they are; otherwise each column
  gets its minimum and the rest of the line is shared in proportion to what each still lacks
  (text columns wrap, numeric columns stay whole).

The preamble (``book/_latex/cabletract-layout.sty``) sets table text smaller and ragged-right.

**Links into the HTML-only library reference.** ``book/api.md`` renders its autodoc content in
the HTML only, but the chapters' cross-references to ``ctlib`` objects resolve to it while
the book is read; in the PDF those targets are gone and LaTeX would report each link as an
undefined reference. For the LaTeX builder such a link keeps its text (the object's name, in
monospace) and drops the link. Links to the page itself (its title) are kept.

**HTML-only content dropped before the book is assembled.** The LaTeX builder inlines every
page into one tree and runs its reference resolution over all of it before it drops the
``only`` blocks that do not match (Sphinx's ``OnlyNodeTransform``, a post-transform). The
library reference alone is more than half of the book's doctrees, so for the LaTeX builder
each page's ``only`` blocks are settled as the page is loaded for the assembly: the same
filter with the same tags, applied before the work instead of after it.

**Its own output folder.** ``make book`` may run the LaTeX build beside the HTML build; myst-nb
writes a page's notebook outputs (images, the executed notebook) into ``jupyter_execute`` next
to the builder's output folder, the same for both builders, so the LaTeX build writes its own
into ``_build/latex_execute``: no file is ever written by one build while the other reads it.
"""

from __future__ import annotations

import math
from pathlib import Path

from docutils import nodes
from sphinx.application import Sphinx
from sphinx.util.nodes import process_only_nodes

#: characters of table text (\small, FreeSerif) that fit the A4 text width, column padding
#: included (the text width is about 470 pt, an average character about 4.3 pt)
LINE_CHARS = 108
#: the space between two columns (2 x \tabcolsep = 8 pt), in characters
PAD_CHARS = 2
#: longest natural width a column asks for [characters]
CAP_CHARS = 48
#: narrowest column [characters]
MIN_CHARS = 4
#: words longer than this [characters] may break after an underscore
BREAKABLE_CHARS = 16
#: header cells are set in bold sans, wider than the body's serif by about this factor
HEADER_WIDTH_FACTOR = 1.15
#: pages whose body is in the HTML edition only (their title and label stay in the PDF)
HTML_ONLY_DOCS = ("book/api",)


def _widened(text: str, factor: float) -> str:
    """The text with each word lengthened to the width it takes in a font ``factor`` wider."""
    return " ".join(w + "m" * math.ceil(len(w) * (factor - 1)) for w in text.split())


def _cell_texts(tgroup: nodes.Element, ncols: int) -> list[list[str]]:
    columns: list[list[str]] = [[] for _ in range(ncols)]
    for row in tgroup.findall(nodes.row):
        factor = HEADER_WIDTH_FACTOR if isinstance(row.parent, nodes.thead) else 1.0
        col = 0
        for entry in row.children:
            if not isinstance(entry, nodes.entry):
                continue
            span = int(entry.get("morecols", 0)) + 1
            if col < ncols and span == 1:
                columns[col].append(_widened(entry.astext().strip(), factor))
            col += span
    return columns


def _unbreakable(word: str) -> int:
    """Width [characters] a word needs on one line (see the module text)."""
    if len(word) <= BREAKABLE_CHARS or "_" not in word:
        return len(word)
    return max(BREAKABLE_CHARS, *(len(part) + 1 for part in word.split("_")))


def column_widths(columns: list[list[str]]) -> list[int]:
    """Column widths [characters] for the cell texts of each column (see the module text)."""
    natural = [min(max([len(t) for t in texts] + [MIN_CHARS]), CAP_CHARS) for texts in columns]
    minimum = [
        min(max([_unbreakable(w) for t in texts for w in t.split()] + [MIN_CHARS]), nat)
        for texts, nat in zip(columns, natural, strict=True)
    ]
    natural = [n + PAD_CHARS for n in natural]
    minimum = [m + PAD_CHARS for m in minimum]
    if sum(natural) <= LINE_CHARS:
        return natural
    spare = LINE_CHARS - sum(minimum)
    lack = [n - m for n, m in zip(natural, minimum, strict=True)]
    if spare <= 0 or sum(lack) == 0:
        return minimum
    return [m + round(spare * d / sum(lack)) for m, d in zip(minimum, lack, strict=True)]


def _unlink_html_only_targets(doctree: nodes.document) -> int:
    """Replace links to objects of the HTML-only pages by their text; return how many."""
    dropped = 0
    for ref in list(doctree.findall(nodes.reference)):
        uri = ref.get("refuri", "")
        for doc in HTML_ONLY_DOCS:
            # the LaTeX builder writes a link into the single document as %docname#id
            if uri.startswith(f"%{doc}#") and not uri.startswith(f"%{doc}#ch-"):
                ref.replace_self(ref.children)
                dropped += 1
                break
    return dropped


def _latex_layout(app: Sphinx, doctree: nodes.document, docname: str) -> None:
    if app.builder.format != "latex":
        return
    _unlink_html_only_targets(doctree)
    for table in list(doctree.findall(nodes.table)):
        if "colwidths-given" in table["classes"]:
            continue
        for tgroup in table.findall(nodes.tgroup):
            colspecs = [c for c in tgroup.children if isinstance(c, nodes.colspec)]
            if not colspecs:
                continue
            widths = column_widths(_cell_texts(tgroup, len(colspecs)))
            for colspec, width in zip(colspecs, widths, strict=True):
                colspec["colwidth"] = max(width, 1)
            table["classes"].append("colwidths-given")
            # wrapped cells can make even a short table taller than a page, and only a
            # longtable breaks across pages (a nested table cannot be one)
            if _may_be_longtable(table) and _lines(tgroup, widths) > TALL_LINES:
                table["classes"].append("longtable")
            if sum(widths) > LINE_CHARS:
                _set_smaller(table)
            break


#: a table estimated taller than this [lines] becomes a longtable (a page holds about 60)
TALL_LINES = 30


def _lines(tgroup: nodes.Element, widths: list[int]) -> int:
    """Estimated height of the table body [lines] when its cells wrap at ``widths``."""
    scale = LINE_CHARS / max(sum(widths), 1)  # widths are proportions of the line
    total = 0
    for row in tgroup.findall(nodes.row):
        cells = [e for e in row.children if isinstance(e, nodes.entry)]
        total += max(
            [
                math.ceil(len(e.astext().strip()) / max((w - PAD_CHARS) * scale, 1))
                for e, w in zip(cells, widths, strict=False)
            ]
            + [1]
        )
    return total


#: a longtable cannot sit inside these (LaTeX boxes or another table)
_NO_LONGTABLE_INSIDE = (nodes.table, nodes.Admonition, nodes.topic, nodes.sidebar, nodes.footnote)


def _may_be_longtable(table: nodes.table) -> bool:
    """True unless the table holds a table or sits in a table, admonition, topic or footnote."""
    if any(True for _ in table.findall(nodes.table, include_self=False)):
        return False
    node = table.parent
    while node is not None:
        if isinstance(node, _NO_LONGTABLE_INSIDE):
            return False
        node = node.parent
    return True


def _set_smaller(table: nodes.table) -> None:
    """Set a table whose words alone exceed the line one size smaller (\\footnotesize).

    Such a table has more columns than the page holds; the chapter should split it or drop
    columns, but until then its words still fit their columns.
    """
    parent = table.parent
    at = parent.index(table)
    parent.insert(at + 1, nodes.raw("", "\\endgroup\n", format="latex"))
    parent.insert(
        at, nodes.raw("", "\\begingroup\\let\\ctTableSize\\footnotesize\n", format="latex")
    )


def _settle_only_blocks_on_load(app: Sphinx) -> None:
    """For the LaTeX builder: filter ``only`` blocks as each page is loaded for the assembly."""
    builder = app.builder
    if builder.format != "latex":
        return
    assemble = builder.assemble_doctree
    env = builder.env

    def get_doctree(docname: str) -> nodes.document:
        doctree = type(env).get_doctree(env, docname)
        process_only_nodes(doctree, builder.tags)
        return doctree

    def assemble_doctree(*args: object, **kwargs: object) -> nodes.document:
        # the environment is pickled before writing starts; the filter lives only while the
        # book is assembled, as an attribute of this environment object
        env.get_doctree = get_doctree  # type: ignore[method-assign]
        try:
            return assemble(*args, **kwargs)
        finally:
            del env.get_doctree

    builder.assemble_doctree = assemble_doctree  # type: ignore[method-assign]


#: where the LaTeX build writes the notebook outputs it reads (beside ``jupyter_execute``)
LATEX_OUTPUT_FOLDER = "latex_execute"


def _own_output_folder(app: Sphinx) -> None:
    """For the LaTeX builder: myst-nb's output folder beside, not shared with, the HTML's."""
    config = getattr(app.env, "mystnb_config", None)
    if app.builder.format != "latex" or config is None:
        return
    folder = Path(app.outdir).parent.joinpath(LATEX_OUTPUT_FOLDER).resolve()
    app.env.mystnb_config = config.copy(output_folder=str(folder))


def setup(app: Sphinx) -> dict[str, object]:
    app.connect("builder-inited", _settle_only_blocks_on_load)
    # after myst-nb's own builder-inited handler (priority 500), which sets the folder
    app.connect("builder-inited", _own_output_folder, priority=900)
    app.connect("doctree-resolved", _latex_layout)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
