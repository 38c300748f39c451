"""The house's floors, checked on the source: no import goes upward, no modules import in a circle.

The floor order is data (``[tool.apprentice] floors`` in pyproject.toml, shown in the README).
Every import counts, including those inside functions and under ``TYPE_CHECKING``: a lazy import
upward is still a dependency upward.
"""

from __future__ import annotations

import ast
import tomllib
from collections.abc import Iterable, Mapping
from pathlib import Path

import networkx as nx

ROOT = Path(__file__).resolve().parent.parent
FLOORS: list[str] = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["apprentice"][
    "floors"]


def source_modules() -> dict[str, str]:
    """Module name → source text, for every module of every floor (read from the folders).

    A package is named with a trailing ``.__init__`` removed; :func:`imports` tells packages
    from modules by the ``packages`` set when it resolves relative imports.
    """
    modules = {}
    for floor in FLOORS:
        folder = ROOT / floor
        for path in sorted(folder.rglob("*.py")):
            relative = path.relative_to(folder)
            if any(part in FLOORS for part in relative.parts[:1]) and floor == "apprentice":
                continue  # apprentice/<floor> are links to the floors' own folders
            parts = ["apprentice"] + ([] if floor == "apprentice" else [floor])
            parts += list(relative.with_suffix("").parts)
            name = ".".join(parts).removesuffix(".__init__")
            modules[name] = path.read_text(encoding="utf-8")
            if path.name == "__init__.py":
                PACKAGES.add(name)
    return modules


PACKAGES: set[str] = {"apprentice"}


def imports(name: str, text: str, known: Iterable[str]) -> set[str]:
    """The project modules a module imports (``from a.b import c`` counts a.b.c if a module)."""
    known = set(known)
    package = name if name in PACKAGES else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(text)):
        targets: list[str] = []
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in known else base
                       for a in node.names]
        found.update(t for t in targets if t.split(".")[0] == "apprentice")
    return {t for t in found if t != name}


def floor_of(module: str) -> int:
    """The floor index of a module: ``apprentice.<floor>...`` or the root floor."""
    parts = module.split(".")
    if len(parts) > 1 and parts[1] in FLOORS:
        return FLOORS.index(parts[1])
    return FLOORS.index("apprentice")


def upward(graph: nx.DiGraph) -> list[str]:
    """Every import from a floor to a higher one, as 'a (floor) -> b (floor)'."""
    return [f"{a} ({FLOORS[floor_of(a)]}) -> {b} ({FLOORS[floor_of(b)]})"
            for a, b in sorted(graph.edges) if floor_of(b) > floor_of(a)]


def circles(graph: nx.DiGraph) -> list[list[str]]:
    """Groups of modules that import each other, directly or round a circle."""
    return sorted(sorted(c) for c in nx.strongly_connected_components(graph) if len(c) > 1)


def import_graph(modules: Mapping[str, str]) -> nx.DiGraph:
    """Modules as nodes, imports as edges (a module's package ``__init__`` is not implied)."""
    graph = nx.DiGraph()
    for name, text in modules.items():
        graph.add_node(name)
        for target in imports(name, text, modules):
            if target in modules:
                graph.add_edge(name, target)
    return graph


def test_no_floor_imports_a_higher_floor() -> None:
    assert upward(import_graph(source_modules())) == []


def test_no_modules_import_each_other_in_a_circle() -> None:
    assert circles(import_graph(source_modules())) == []


def test_every_floor_has_modules_and_the_root_is_last() -> None:
    graph = import_graph(source_modules())
    assert FLOORS[-1] == "apprentice" and FLOORS[0] == "knowledge"
    for floor in FLOORS[:-1]:
        assert any(m.startswith(f"apprentice.{floor}.") for m in graph), floor


def test_the_checks_see_an_upward_import_a_lazy_one_and_a_circle() -> None:
    modules = {
        "apprentice.knowledge.store": "def f():\n    from apprentice.nlp import analysis\n",
        "apprentice.nlp.analysis": "from apprentice.nlp.concepts import x\n",
        "apprentice.nlp.concepts": "from . import analysis\n",
        "apprentice.nlp": "",
    }
    PACKAGES.add("apprentice.nlp")
    graph = import_graph(modules)
    assert upward(graph) == ["apprentice.knowledge.store (knowledge) -> apprentice.nlp.analysis"
                             " (nlp)"]
    assert circles(graph) == [["apprentice.nlp.analysis", "apprentice.nlp.concepts"]]
