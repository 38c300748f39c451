"""A left-to-right layered layout of the knowledge graph, shared by the pictures and the page.

Columns, left to right: contexts, then concepts by how far along a chain they are (problem,
cause, solution, and further when a cause is another triple's problem), then people. Within a
column nodes are ordered by the barycentre of their neighbours, a few sweeps each way, which is
the usual Sugiyama-style heuristic for fewer crossings.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import networkx as nx

from apprentice.knowledge.graph import CONCEPT_EDGES

SWEEPS = 4
DUMMY_HEIGHT = 0.5  # of a row
COLOURS = {"problem": "#e57373", "cause": "#ffb74d", "solution": "#81c784",
           "context": "#64b5f6", "person": "#ba68c8"}
EDGE_STYLES = {  # kind: (colour, line style, width, legend text)
    "causes": ("#555555", "-", 1.4, "causes"),
    "solved_by": ("#2e7d32", "-", 1.8, "solved by"),
    "in_context": ("#1e88e5", ":", 1.1, "in context"),
    "taught_by": ("#8e24aa", "--", 0.9, "solution taught by"),
    "confirmed_by": ("#d81b60", "--", 0.9, "confirmed by"),
}


Edge = tuple[str, str]


@dataclass(frozen=True)
class Layout:
    """Where each node goes, and where each long edge passes.

    Attributes:
        positions: node -> (column, row); rows are floats so short columns sit centred.
        routes: for each edge spanning more than one column, the (column, row) of the free
            slot it passes through in each column between its ends, so it never runs behind a
            box.
        columns: how many columns there are.
        rows: the height of the tallest column, in rows.
    """

    positions: dict[str, tuple[int, float]]
    routes: dict[Edge, list[tuple[int, float]]]
    columns: int
    rows: int


def _concept_depths(graph: nx.MultiDiGraph) -> dict[str, int]:
    """Longest distance of each concept from a problem nobody reaches as a cause."""
    flow = nx.DiGraph()
    flow.add_nodes_from(n for n, d in graph.nodes(data=True) if "concept_key" in d)
    flow.add_edges_from((u, v) for u, v, kind in graph.edges(data="kind") if kind in CONCEPT_EDGES)
    if not nx.is_directed_acyclic_graph(flow):
        # A cycle (someone taught "a causes b" and "b causes a") has no longest path; drop the
        # edges that close cycles, found depth-first, and lay out the rest.
        flow.remove_edges_from(_back_edges(flow))
    depth = {n: 0 for n in flow}
    for node in nx.topological_sort(flow):
        for succ in flow.successors(node):
            depth[succ] = max(depth[succ], depth[node] + 1)
    # Solutions that lead nowhere share the last column, so a reader finds every suggestion
    # in one place and the edges to the people who taught them stay short.
    last = max(depth.values(), default=0)
    for node in flow:
        if graph.nodes[node]["roles"] == ["solution"] and flow.out_degree(node) == 0:
            depth[node] = last
    return depth


def _back_edges(flow: nx.DiGraph) -> list[tuple[str, str]]:
    back = []
    state: dict[str, int] = {}
    for root in sorted(flow):
        if root in state:
            continue
        state[root] = 1
        stack = [(root, iter(sorted(flow.successors(root))))]
        while stack:
            node, children = stack[-1]
            child = next(children, None)
            if child is None:
                state[node] = 2
                stack.pop()
            elif state.get(child) == 1:
                back.append((node, child))
            elif child not in state:
                state[child] = 1
                stack.append((child, iter(sorted(flow.successors(child)))))
    return back


def _columns(graph: nx.MultiDiGraph) -> dict[str, int]:
    depth = _concept_depths(graph)
    has_context = any(d["kind"] == "context" for _n, d in graph.nodes(data=True))
    first = 1 if has_context else 0
    last = first + max(depth.values(), default=-1) + 1
    column = {}
    for node, data in graph.nodes(data=True):
        if data["kind"] == "context":
            column[node] = 0
        elif data["kind"] == "person":
            column[node] = last
        else:
            column[node] = first + depth[node]
    return column


def _first_triple(graph: nx.MultiDiGraph, node: str) -> int:
    triples = [d["triple"] for _u, _v, d in graph.edges(node, data=True)]
    triples += [d["triple"] for _u, _v, d in graph.in_edges(node, data=True)]
    return min(triples, default=0)


def layered(graph: nx.MultiDiGraph, edges: list[Edge]) -> Layout:
    """Lay the graph out in columns flowing problem -> cause -> solution, left to right.

    Args:
        graph: the knowledge graph.
        edges: the (from, to) pairs that will be drawn, left to right; long ones get slots.
    """
    column = _columns(graph)
    count = max(column.values(), default=-1) + 1
    order: list[list[str]] = [[] for _ in range(count)]
    for node in sorted(graph, key=lambda n: (_first_triple(graph, n), n)):
        order[column[node]].append(node)
    links = nx.Graph()
    links.add_nodes_from(graph)
    dummies: dict[Edge, list[str]] = {}
    for u, v in edges:
        chain = [u]
        for col in range(column[u] + 1, column[v]):  # the classic Sugiyama dummy nodes
            dummy = f"\0{u}\0{v}\0{col}"
            column[dummy] = col
            order[col].append(dummy)
            chain.append(dummy)
        chain.append(v)
        links.add_edges_from(zip(chain, chain[1:], strict=False))
        dummies[(u, v)] = chain[1:-1]
    _sweep(order, links, column)
    row = _rows(order)
    positions = {node: (column[node], row[node]) for node in graph}
    routes = {edge: [(column[d], row[d]) for d in chain] for edge, chain in dummies.items()
              if chain}
    return Layout(positions=positions, routes=routes, columns=count,
                  rows=math.ceil(max(row.values(), default=-1.0) + 1))


def _sweep(order: list[list[str]], links: nx.Graph, column: dict[str, int]) -> None:
    """Reorder each column by the mean row of its neighbours, sweeping both ways."""
    count = len(order)
    for sweep in range(SWEEPS):
        # Ties keep the old order (the sort is stable), so the result is deterministic.
        span = range(1, count) if sweep % 2 == 0 else range(count - 2, -1, -1)
        for col in span:
            row = _rows(order)

            def centre(node: str, row: dict[str, float] = row, col: int = col) -> float:
                near = [row[n] for n in links[node] if column[n] != col]
                return sum(near) / len(near) if near else row[node]

            order[col].sort(key=centre)


def _rows(order: list[list[str]]) -> dict[str, float]:
    """Each node's row, with shorter columns centred against the tallest.

    A dummy slot takes half a row: it only has to keep a line clear of the boxes.
    """
    def height(node: str) -> float:
        return DUMMY_HEIGHT if node.startswith("\0") else 1.0

    tallest = max((sum(map(height, nodes)) for nodes in order), default=0.0)
    rows: dict[str, float] = {}
    for nodes in order:
        y = (tallest - sum(map(height, nodes))) / 2
        for node in nodes:
            rows[node] = y + (height(node) - 1) / 2
            y += height(node)
    return rows


def drawn_edges(graph: nx.MultiDiGraph) -> list[tuple[str, str, str]]:
    """The edges pictures draw, once per pair: concept flow, contexts, solution credits.

    In_context edges are turned round, since contexts are drawn left of their problems.
    """
    last: dict[int, str] = {}  # triple -> its solution, or its cause while unsolved
    for _u, v, d in graph.edges(data=True):
        if d["kind"] == "solved_by" or (d["kind"] == "causes" and d["triple"] not in last):
            last[d["triple"]] = v
    seen: dict[tuple[str, str], str] = {}
    for u, v, d in graph.edges(data=True):
        kind = d["kind"]
        if kind in ("taught_by", "confirmed_by") and u != last.get(d["triple"]):
            continue
        if kind == "in_context":
            u, v = v, u  # drawn from the context on the left into the problem
        # taught_by wins over confirmed_by when one person did both
        if seen.get((u, v)) != "taught_by":
            seen[(u, v)] = kind
    return [(u, v, kind) for (u, v), kind in seen.items()]
