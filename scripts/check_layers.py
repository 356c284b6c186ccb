"""The import layers of ctlib, checked: a module imports only its own layer or lower ones.

Layers, bottom to top::

    core          ctlib.constants errors validation rng data params formatting cache (and ctlib)
    models        physics soil energy screening economics lca layout fields_io compaction
                  competitors uncertainty variants envelope narrative farm verification
    presentation  plotting schematics figures
    audit         ctlib.audit
    book          ctlib.book
    cli           ctlib.cli and ctlib.__main__

Every ``import``/``from ... import`` of a ``ctlib`` module is read with :mod:`ast`, including
the ones inside functions (a lazy import is still a dependency). ``python scripts/check_layers.py``
prints each upward import and each import cycle between modules and exits with 1 if there is
one; ``make lint`` runs it and ``tests/test_layers.py`` tests the checker itself.
"""

from __future__ import annotations

import ast
import sys
from collections.abc import Iterable, Mapping
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LAYERS = ("core", "models", "presentation", "audit", "book", "cli")
#: Module prefix -> layer; the longest matching prefix wins.
PREFIX_LAYER: dict[str, str] = {
    "ctlib._bundled": "core",
    "ctlib._jit": "core",
    "ctlib.constants": "core",
    "ctlib.errors": "core",
    "ctlib.validation": "core",
    "ctlib.rng": "core",
    "ctlib.data": "core",
    "ctlib.params": "core",
    "ctlib.formatting": "core",
    "ctlib.cache": "core",
    **{
        f"ctlib.{m}": "models"
        for m in (
            "physics soil energy screening economics lca layout fields_io compaction "
            "competitors uncertainty variants envelope narrative farm verification"
        ).split()
    },
    "ctlib.plotting": "presentation",
    "ctlib.schematics": "presentation",
    "ctlib.figures": "presentation",
    "ctlib.audit": "audit",
    "ctlib.book": "book",
    "ctlib.cli": "cli",
    "ctlib.__main__": "cli",
}


def layer_of(module: str) -> str | None:
    """The layer of a dotted ctlib module name (None for a module outside ctlib)."""
    if module == "ctlib":
        return "core"
    parts = module.split(".")
    for n in range(len(parts), 1, -1):
        prefix = ".".join(parts[:n])
        if prefix in PREFIX_LAYER:
            return PREFIX_LAYER[prefix]
    # a new model module (what `make new-chapter` adds) needs no entry: models is the default
    return "models" if parts[0] == "ctlib" else None


def module_name(path: Path, package_root: Path) -> str:
    """Dotted module name of a source file under ``package_root`` (the folder holding ctlib)."""
    rel = path.relative_to(package_root).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imports_of(source: str, module: str, is_package: bool = False) -> set[str]:
    """The ctlib modules that ``source`` (the text of ``module``) imports, at any depth."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == "ctlib"}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # relative import: resolve against this module's package
                pkg = module.split(".") if is_package else module.split(".")[:-1]
                pkg = pkg[: len(pkg) - (node.level - 1)]
                base = ".".join([*pkg, base] if base else pkg)
            if base.split(".")[0] != "ctlib":
                continue
            # "from ctlib import economics" imports the module ctlib.economics
            found |= {f"{base}.{a.name}" for a in node.names} | {base}
    return found


def graph(package_root: Path) -> dict[str, set[str]]:
    """Module -> the ctlib modules it imports, for every source file of ctlib."""
    out: dict[str, set[str]] = {}
    for path in sorted((package_root / "ctlib").rglob("*.py")):
        name = module_name(path, package_root)
        src = path.read_text(encoding="utf-8")
        out[name] = imports_of(src, name, path.name == "__init__.py")
    known = set(out)
    # keep only names that are modules (drop "ctlib.economics.npv_eur"-style attribute names)
    return {m: {i for i in deps if i in known and i != m} for m, deps in out.items()}


def upward_imports(deps: Mapping[str, Iterable[str]]) -> list[str]:
    """One line per import from a lower layer into a higher one."""
    bad = []
    for mod, targets in sorted(deps.items()):
        lm = layer_of(mod)
        for t in sorted(targets):
            lt = layer_of(t)
            if lm and lt and LAYERS.index(lt) > LAYERS.index(lm):
                bad.append(f"{mod} ({lm}) imports {t} ({lt})")
    return bad


def cycles(deps: Mapping[str, Iterable[str]]) -> list[list[str]]:
    """The import cycles (strongly connected components of more than one module, Tarjan).

    A package's ``__init__`` importing its own sub-modules is not a cycle by itself; an
    edge from a module to the package that contains it is ignored for that reason.
    """
    edges = {m: [t for t in ts if not m.startswith(t + ".")] for m, ts in deps.items()}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []
    counter = [0]

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(edges):
        if v not in index:
            visit(v)
    return sorted(out)


def check(package_root: Path = ROOT) -> list[str]:
    """Every problem as a line: upward imports and import cycles."""
    deps = graph(package_root)
    problems = upward_imports(deps)
    problems += [f"import cycle: {' -> '.join(c)}" for c in cycles(deps)]
    return problems


def main() -> int:
    problems = check()
    for line in problems:
        print("check_layers:", line, file=sys.stderr)
    if not problems:
        print(f"check_layers: {len(graph(ROOT))} modules, layers respected, no import cycle")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
