"""The knowledge graph as text a person or a graph tool reads: text tree, JSON, GraphML, GEXF, DOT.

Pictures (png, svg) are in `apprentice.presentation.picture` and the interactive page in
`apprentice.presentation.page`;
`render` dispatches to all of them so the command line has one entry point.
"""

from __future__ import annotations

import io
import json
from collections.abc import Callable
from datetime import datetime
from typing import Any

import networkx as nx

from apprentice.knowledge.graph import CONCEPT_EDGES, concept_id, counts
from apprentice.knowledge.records import CONSEQUENCE, ORIGIN
from apprentice.presentation.safe import clean_graph, printable
from apprentice.rules.reasoner import follow_chains

FORMATS = ("text", "json", "graphml", "gexf", "dot", "png", "svg", "html")
BINARY_FORMATS = ("png",)


def render(graph: nx.MultiDiGraph, fmt: str) -> str | bytes:
    """The graph in one of `FORMATS`: bytes for png, text for the others.

    Raises:
        ValueError: the format is not one of `FORMATS`.
    """
    graph = clean_graph(graph)  # every format gets text it can hold
    # Imported here: matplotlib takes a second to import and most commands never draw.
    if fmt in ("png", "svg"):
        from apprentice.presentation.picture import draw
        return draw(graph, fmt)
    if fmt == "html":
        from apprentice.presentation.page import page
        return page(graph)
    writers: dict[str, Callable[[nx.MultiDiGraph], str]] = {
        "text": lambda g: printable(to_text(g)), "json": to_json, "graphml": to_graphml,
        "gexf": to_gexf, "dot": to_dot}
    if fmt not in writers:
        raise ValueError(f"unknown format {fmt!r}; choose one of {', '.join(FORMATS)}")
    return writers[fmt](graph)


# -- text tree ------------------------------------------------------------------------------


def _day(iso: str) -> str:
    return datetime.fromisoformat(iso).date().isoformat()


def _triple_lines(graph: nx.MultiDiGraph) -> dict[str, list[dict[str, Any]]]:
    """Per problem node, one summary per triple: cause, solution, teacher, day, support."""
    rows: dict[str, list[dict[str, Any]]] = {}
    teachers: dict[int, list[tuple[str, str, int, str]]] = {}
    for _u, person, data in graph.edges(data=True):
        if data["kind"] == "taught_by":
            teachers.setdefault(data["triple"], []).append(
                (data["at"], graph.nodes[person]["label"], data["support"], data["part"]))
    solutions = {d["triple"]: v for _u, v, d in graph.edges(data=True)
                 if d["kind"] == "solved_by"}
    contexts: dict[int, list[str]] = {}
    for _u, v, d in graph.edges(data=True):
        if d["kind"] == "in_context":
            contexts.setdefault(d["triple"], []).append(graph.nodes[v]["label"])
    for problem, cause, data in graph.edges(data=True):
        if data["kind"] != "causes":
            continue
        tid = data["triple"]
        solution = solutions.get(tid)
        # The person named is who taught the solution, the advice the robot passes on.
        who = sorted(teachers.get(tid, []), key=lambda t: (t[3] != "solution", t[0]))
        rows.setdefault(problem, []).append({
            "triple": tid, "cause": cause, "solution": solution,
            "relation": data.get("relation", CONSEQUENCE),
            "teacher": who[0][1] if who else "unknown",
            "day": _day(who[0][0]) if who else "", "support": who[0][2] if who else 0,
            "contexts": sorted(contexts.get(tid, []))})
    for lines in rows.values():
        lines.sort(key=lambda r: int(str(r["triple"])))
    return rows


def _summary_line(graph: nx.MultiDiGraph) -> str:
    n = counts(graph)

    def plural(count: int, word: str) -> str:
        return f"{count} {word}" + ("" if count == 1 else ("es" if word.endswith("s") else "s"))

    kinds = ", ".join(plural(n[k], k) for k in ("problem", "cause", "solution", "context"))
    people = f"{n['person']} {'person' if n['person'] == 1 else 'people'}"
    return f"{plural(n['triple'], 'triple')}: {kinds}, {people}"


def to_text(graph: nx.MultiDiGraph) -> str:
    """A readable tree per problem, with counts at the top.

    A cause that is itself a problem continues the chain on the next, indented line::

        raining → get wet → take an umbrella   (Ann, 2026-12-14; support 1)  [weather]
          └ get wet → catch a cold → drink hot tea   (Bob, 2026-12-14; support 1)

    The chains are the ones the ASP reasoner follows from each problem, as deep as it follows
    them; where it stops, what is left starts trees of its own.
    """
    rows = dict(sorted((int(str(r["triple"])), (problem, r))
                       for problem, lines in _triple_lines(graph).items() for r in lines))
    label = {n: d["label"] for n, d in graph.nodes(data=True)}
    key = {n: d.get("concept_key", n) for n, d in graph.nodes(data=True)}
    # Where a problem came from links no chain: the reasoner follows consequences only.
    links = [(tid, key[p], key[str(r["cause"])]) for tid, (p, r) in rows.items()
             if r["relation"] != ORIGIN]
    out = [_summary_line(graph), ""]
    shown: set[int] = set()
    while len(shown) < len(rows):
        left = {tid: pr for tid, pr in rows.items() if tid not in shown}
        problems = list(dict.fromkeys(p for p, _r in left.values()))
        causes = {r["cause"] for _p, r in left.values()}
        # Roots are problems nothing left reaches as a cause; a pure cycle has none.
        origins = sorted([p for p in problems if p not in causes] or problems[:1],
                         key=lambda n: label[n])
        chains = follow_chains(links, [key[o] for o in origins])
        for origin in origins:
            skipped: set[int] = set()
            for tid, depth, under in chains[key[origin]]:
                if tid in shown or under in skipped:  # shown already, with what follows it
                    skipped.add(tid)
                    continue
                shown.add(tid)
                out.append(_tree_line(label, *rows[tid], depth - 1))
            # Where the problem came from, beside its chain: an origin continues none.
            for tid, (problem, row) in left.items():
                if problem == origin and row["relation"] == ORIGIN and tid not in shown:
                    shown.add(tid)
                    out.append(_tree_line(label, problem, row, 0))
    if not rows:
        out.append("(nothing learned yet)")
    return "\n".join(out) + "\n"


def _tree_line(label: dict[str, str], problem: str, row: dict[str, Any], level: int) -> str:
    solution = label[str(row["solution"])] if row["solution"] else "? (no solution yet)"
    prefix = "  " * level + ("└ " if level else "")
    arrow = "←" if row["relation"] == ORIGIN else "→"  # an origin came before the problem
    text = f"{prefix}{label[problem]} {arrow} {label[str(row['cause'])]} → {solution}"
    tail = f"   ({row['teacher']}, {row['day']}; support {row['support'] or 0})"
    tags = f"  [{', '.join(row['contexts'])}]" if row["contexts"] else ""
    return text + tail + tags


# -- interchange formats --------------------------------------------------------------------


def flat(graph: nx.MultiDiGraph) -> nx.MultiDiGraph:
    """A copy whose list attributes are joined into strings.

    GraphML and GEXF writers reject list values; " | " is the separator since it appears in
    neither keys nor phrases.
    """
    copy = graph.copy()
    for _node, data in copy.nodes(data=True):
        for name, value in list(data.items()):
            if isinstance(value, list):
                data[name] = " | ".join(map(str, value))
    return copy


def to_json(graph: nx.MultiDiGraph) -> str:
    """networkx node-link JSON; read it back with `node_link_graph(data, edges="edges")`."""
    return json.dumps(nx.node_link_data(graph, edges="edges"), ensure_ascii=False, indent=2) + "\n"


def to_graphml(graph: nx.MultiDiGraph) -> str:
    """GraphML, for yEd, Cytoscape and Gephi."""
    return "\n".join(nx.generate_graphml(flat(graph))) + "\n"


def to_gexf(graph: nx.MultiDiGraph) -> str:
    """GEXF 1.2, Gephi's own format (node labels are the phrases)."""
    out = io.BytesIO()
    nx.write_gexf(flat(graph), out)
    return out.getvalue().decode("utf-8")


def _quote(text: object) -> str:
    # Always quoted: a bare ':' in an id would be read as a port ("concept:freeze").
    return '"' + str(text).replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


DOT_COLOURS = {"problem": "#f4a6a6", "cause": "#fbd38d", "solution": "#9ae6b4",
               "context": "#90cdf4", "person": "#d6bcfa"}
DOT_EDGE_STYLES = {"causes": "solid", "solved_by": "bold", "in_context": "dotted",
                   "taught_by": "dashed", "confirmed_by": "dashed"}


def to_dot(graph: nx.MultiDiGraph) -> str:
    """Graphviz DOT, left to right, every id quoted, nodes filled by kind."""
    lines = ["digraph knowledge {", "  rankdir=LR;",
             '  node [shape=box, style="rounded,filled", fontname="Helvetica"];']
    for node, data in sorted(graph.nodes(data=True)):
        lines.append(f"  {_quote(node)} [label={_quote(data['label'])}, kind={_quote(data['kind'])}"
                     f", fillcolor={_quote(DOT_COLOURS[data['kind']])}];")
    for u, v, data in graph.edges(data=True):
        label = data["kind"] if data["kind"] not in CONCEPT_EDGES else (
            "comes from" if data.get("relation") == ORIGIN else "")
        extra = f", label={_quote(label)}, fontsize=9" if label else ""
        lines.append(f"  {_quote(u)} -> {_quote(v)} [kind={_quote(data['kind'])}, "
                     f"triple={data['triple']}, style={DOT_EDGE_STYLES[data['kind']]}{extra}];")
    lines.append("}")
    return "\n".join(lines) + "\n"


__all__ = ["BINARY_FORMATS", "FORMATS", "concept_id", "flat", "render", "to_dot", "to_gexf",
           "to_graphml", "to_json", "to_text"]
