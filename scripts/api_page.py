"""Generate ``book/api.md``, the library reference, from the package itself.

Every public module of ``ctlib`` (no part of its dotted name starting with ``_``) gets an
``automodule`` entry, filed under the first section whose prefix matches it; a module that no
section names lands under "Other modules", so a new module can never be missing.
``make book`` runs this before building; ``tests/test_api_page.py`` fails when the committed
page differs from what this script generates (run ``python scripts/api_page.py`` and commit).
The reference is rendered in the HTML edition only (the PDF points to it).
"""

from __future__ import annotations

import importlib
import pkgutil
import sys
from pathlib import Path

from ctlib.book.studies import write_atomic

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "book" / "api.md"

#: (section title, module-name prefixes), in page order; first match wins
SECTIONS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("Parameters and the screening model", ("ctlib.params", "ctlib.screening", "ctlib.constants")),
    ("Cable mechanics, drivetrain and anchor", ("ctlib.physics",)),
    ("Implement draft (ASABE D497)", ("ctlib.soil",)),
    ("Energy: weather, PV, wind, battery", ("ctlib.energy",)),
    ("Economics and life-cycle CO2", ("ctlib.economics", "ctlib.lca")),
    ("Coverage planning and compaction", ("ctlib.fields_io", "ctlib.layout", "ctlib.compaction")),
    (
        "Uncertainty, variants, envelope, competitors",
        ("ctlib.uncertainty", "ctlib.variants", "ctlib.envelope", "ctlib.competitors"),
    ),
    (
        "Higher-fidelity verification studies",
        (
            "ctlib.verification",
            "ctlib.verification.s4_codesign.model",
            "ctlib.verification.s7_pile.model",
            "ctlib.verification.s1_depth.model",
            "ctlib.verification.s2_cable.model",
            "ctlib.verification.s3_soil_tool.wedge",
            "ctlib.verification.s3_soil_tool.dem2d",
        ),
    ),
    ("Narrative pages and schematics", ("ctlib.schematics", "ctlib.narrative")),
    ("The claims audit", ("ctlib.audit",)),
    (
        "Command line, studies and the book layer",
        ("ctlib.cli", "ctlib.book.studies", "ctlib.book.report"),
    ),
    (
        "Shared infrastructure",
        ("ctlib.errors", "ctlib.validation", "ctlib.data", "ctlib.plotting"),
    ),
)
OTHER = "Other modules"

HEADER = """\
(ch-api)=
# Library reference

```{only} latex
The library reference is part of the HTML edition of this book (generated from the
docstrings of `ctlib`), where it can be searched and linked.
```

```{only} html
The public modules of `ctlib`, generated from their docstrings (this page is itself generated
from the package by `scripts/api_page.py`). Every chapter of the book calls these.
```
"""


def public_modules() -> list[str]:
    """Dotted names of every public module of ctlib, sorted."""
    import ctlib

    names = ["ctlib"]
    for info in pkgutil.walk_packages(ctlib.__path__, prefix="ctlib."):
        if any(part.startswith("_") for part in info.name.split(".")[1:]):
            continue
        names.append(info.name)
    return sorted(set(names) - {"ctlib"})


def _entry(name: str) -> str:
    """automodule entry; a package lists only what it defines itself (its re-exports are
    documented once, in the module that defines them)."""
    module = importlib.import_module(name)
    if not hasattr(module, "__path__"):
        return f".. automodule:: {name}\n   :members:"
    own = [
        attr
        for attr in getattr(module, "__all__", [])
        if getattr(getattr(module, attr, None), "__module__", None) == name
    ]
    return f".. automodule:: {name}" + (f"\n   :members: {', '.join(own)}" if own else "")


def section_of(name: str) -> str:
    for title, prefixes in SECTIONS:
        if any(name == p or name.startswith(p + ".") or name.startswith(p + "_") for p in prefixes):
            return title
    return OTHER


def page() -> str:
    grouped: dict[str, list[str]] = {}
    for name in public_modules():
        grouped.setdefault(section_of(name), []).append(name)
    # one html-only block; section titles are rubrics, since "only" cannot hold real sections
    titles = [t for t in [t for t, _ in SECTIONS] + [OTHER] if grouped.get(t)]
    # The page's own contents, one line per section: the book keeps documented objects out of
    # the table of contents (toc_object_entries: false in _config.yml; listing this page's
    # objects there made every page's sidebar copy them, a third of a clean HTML build)
    contents = "\n".join(
        f"* **{title}**: " + ", ".join(f":py:mod:`{m}`" for m in grouped[title]) for title in titles
    )
    blocks = [".. rubric:: Contents", contents]
    for title in titles:
        blocks.append(f".. rubric:: {title}")
        blocks += [_entry(m) for m in grouped[title]]
    body = "\n\n".join(blocks)
    return f"{HEADER}\n````{{only}} html\n```{{eval-rst}}\n{body}\n```\n````\n"


def main(argv: list[str]) -> int:
    text = page()
    if argv == ["--check"]:
        return 0 if OUT.read_text() == text else 1
    if not OUT.exists() or OUT.read_text() != text:
        write_atomic(OUT, text)
        print(f"{OUT.relative_to(ROOT)} regenerated")
    return 0


if __name__ == "__main__":
    importlib.invalidate_caches()
    raise SystemExit(main(sys.argv[1:]))
