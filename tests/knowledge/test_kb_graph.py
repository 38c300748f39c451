"""The knowledge graph built from a real knowledge base: nodes, edges, chains, neighbourhoods."""

from __future__ import annotations

import networkx as nx
import pytest

from apprentice.knowledge import KnowledgeBase, KnowledgeError
from apprentice.knowledge.graph import Normaliser, around, find_concept, graph_of
from apprentice.presentation.layout import drawn_edges, layered


def edge_kinds(graph: nx.MultiDiGraph, u: str, v: str) -> set[str]:
    return {d["kind"] for d in (graph.get_edge_data(u, v) or {}).values()}


def test_nodes_have_kinds_and_labels(kb: KnowledgeBase) -> None:
    graph = graph_of(kb)
    kinds = {n: d["kind"] for n, d in graph.nodes(data=True)}
    assert kinds["concept:freeze"] == "problem"
    assert kinds["concept:cold get"] == "cause"
    assert kinds["concept:coat wear"] == "solution"
    assert kinds["context:weather"] == "context"
    assert kinds["person:Max"] == "person"
    assert graph.nodes["concept:freeze"]["label"] == "freezing"
    assert graph.nodes["concept:freeze"]["forms"] == ["It is freezing."]


def test_edges_carry_provenance(kb: KnowledgeBase) -> None:
    graph = graph_of(kb)
    assert edge_kinds(graph, "concept:freeze", "concept:cold get") == {"causes"}
    solved = next(iter(graph.get_edge_data("concept:cold get", "concept:coat wear").values()))
    assert (solved["kind"], solved["triple"], solved["problem"]) == ("solved_by", 1, "freeze")
    assert edge_kinds(graph, "concept:freeze", "context:temperature") == {"in_context"}
    taught = [d for _u, _v, d in graph.edges("concept:coat wear", data=True)
              if d["kind"] == "taught_by"]
    assert [(d["part"], d["support"], d["said"]) for d in taught] == [
        ("solution", 2, "By wearing a coat.")]
    confirmed = graph.get_edge_data("concept:coat wear", "person:Tina")
    assert [d["at"][:10] for d in confirmed.values()] == ["2026-12-15"]


def test_chain_is_a_path_through_one_shared_node(kb: KnowledgeBase) -> None:
    graph = graph_of(kb)
    wet = graph.nodes["concept:get wet"]
    assert sorted(wet["roles"]) == ["cause", "problem"]
    flow = nx.DiGraph([(u, v) for u, v, k in graph.edges(data="kind")
                       if k in ("causes", "solved_by")])
    assert nx.shortest_path(flow, "concept:rain", "concept:drink hot tea") == [
        "concept:rain", "concept:get wet", "concept:catch cold", "concept:drink hot tea"]


def test_retracted_triples_leave_the_graph(kb: KnowledgeBase) -> None:
    from datetime import datetime

    kb.retract(1, datetime(2026, 12, 16), "wrong")
    assert "concept:coat wear" not in graph_of(kb)


@pytest.mark.parametrize("words", ["freezing", "I am freezing", "freeze", "It is freezing."])
def test_concept_found_by_canonical_key(kb: KnowledgeBase, words: str,
                                        normalise: Normaliser) -> None:
    assert find_concept(graph_of(kb), words, normalise) == "concept:freeze"


def test_exact_phrase_found_without_normaliser(kb: KnowledgeBase) -> None:
    assert find_concept(graph_of(kb), "take an umbrella") == "concept:take umbrella"


def test_unknown_concept_names_the_known_ones(kb: KnowledgeBase, normalise: Normaliser) -> None:
    with pytest.raises(KnowledgeError, match="known: .*freezing"):
        find_concept(graph_of(kb), "I am hungry", normalise)


def test_around_depth_counts_concept_edges_only(kb: KnowledgeBase) -> None:
    graph = graph_of(kb)
    one = around(graph, "concept:get wet", 1)
    concepts = {n for n, d in one.nodes(data=True) if "concept_key" in d}
    assert concepts == {"concept:rain", "concept:get wet", "concept:take umbrella",
                        "concept:catch cold"}
    # Max is not pulled in through a person, and the freezing triple stays out
    assert "person:Max" not in one and "concept:freeze" not in one
    assert {"person:Ann", "context:weather"} <= set(one)
    two = around(graph, "concept:get wet", 2)
    assert "concept:drink hot tea" in two and "person:Bob" in two


def test_around_freezing_keeps_its_whole_triple(kb: KnowledgeBase, normalise: Normaliser) -> None:
    graph = graph_of(kb)
    view = around(graph, find_concept(graph, "I am freezing", normalise), 2)
    assert set(view) == {"concept:freeze", "concept:cold get", "concept:coat wear",
                         "context:temperature", "person:Max", "person:Tina"}
    assert {d["triple"] for _u, _v, d in view.edges(data=True)} == {1}


def test_layout_flows_left_to_right_without_overlaps(kb: KnowledgeBase) -> None:
    graph = graph_of(kb)
    edges = drawn_edges(graph)
    layout = layered(graph, [(u, v) for u, v, _k in edges])
    col = {n: c for n, (c, _r) in layout.positions.items()}
    assert col["concept:rain"] < col["concept:get wet"] < col["concept:catch cold"] \
        < col["concept:drink hot tea"] < col["person:Bob"]
    assert col["context:weather"] == 0
    assert len(set(layout.positions.values())) == graph.number_of_nodes()
    # weather -> get wet skips the problem column, so it is routed through a free slot there
    route = layout.routes[("context:weather", "concept:get wet")]
    assert [c for c, _r in route] == [1]
    assert route[0] not in layout.positions.values()
