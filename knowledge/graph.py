"""The knowledge graph: one networkx view of the knowledge base, built from it on demand.

There is no second store: the graph is rebuilt from the triples each time it is needed, read
through the knowledge base's own methods.

Nodes are identified by kind and name (``concept:cold get``, ``context:weather``,
``person:Max``) and carry ``kind`` and ``label``; concepts also carry ``concept_key``,
``concept_kind`` (verb, state, thing), ``roles``, ``forms`` and ``triples``.
A concept is a single node whatever role it plays, so a cause that is also some triple's problem
links two triples into a chain (rain -> get wet -> catch a cold).

Edges (a ``MultiDiGraph``, one edge per triple, so provenance is never merged away):

- ``causes``: problem -> cause, with the triple's ``relation`` (``consequence``: what the
  problem leads to; ``origin``: where it came from) and a ``label`` saying it ("leads to",
  "comes from"); an origin links no chain
- ``solved_by``: cause -> solution, with the triple id and its problem key
- ``in_context``: problem -> context
- ``taught_by``: concept -> person, with the part, the time and the triple's support
- ``confirmed_by``: solution (or cause) -> person, with the time and support
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping

import networkx as nx

from apprentice.knowledge.records import CONSEQUENCE, ORIGIN, Concept, TripleRecord
from apprentice.knowledge.store import KnowledgeBase, KnowledgeError

# The order roles are preferred in when a concept plays several: a chain link (cause of one
# triple, problem of another) is drawn as a cause, since that is where the chain turns.
ROLE_ORDER = ("solution", "cause", "problem")
CONCEPT_EDGES = ("causes", "solved_by")
# How a cause edge says what the cause is to the problem.
RELATION_LABELS = {CONSEQUENCE: "leads to", ORIGIN: "comes from"}

Normaliser = Callable[[str], "str | None"]


def concept_id(key: str) -> str:
    """The node id of a concept."""
    return f"concept:{key}"


def context_id(tag: str) -> str:
    """The node id of a context tag."""
    return f"context:{tag}"


def person_id(name: str) -> str:
    """The node id of a person."""
    return f"person:{name}"


def build_graph(triples: Iterable[TripleRecord],
                forms: Mapping[str, list[str]] | None = None) -> nx.MultiDiGraph:
    """Build the knowledge graph of some triples.

    Args:
        triples: the triples to show (normally the active ones).
        forms: surface forms per concept key, kept on the concept nodes for matching.

    Returns:
        A MultiDiGraph with the nodes and edges described in the module docstring.
    """
    graph = nx.MultiDiGraph()
    for triple in triples:
        _add_triple(graph, triple, forms or {})
    for _node, data in graph.nodes(data=True):
        if data["kind"] == "concept":
            data["kind"] = next(r for r in ROLE_ORDER if r in data["roles"])
    return graph


def graph_of(kb: KnowledgeBase) -> nx.MultiDiGraph:
    """The knowledge graph of every active triple of a knowledge base."""
    return build_graph(kb.triples(), kb.concept_forms())


def _add_concept(graph: nx.MultiDiGraph, concept: Concept, role: str,
                 forms: Mapping[str, list[str]]) -> str:
    node = concept_id(concept.key)
    if node not in graph:
        graph.add_node(node, kind="concept", label=concept.label, concept_key=concept.key,
                       concept_kind=concept.kind, roles=[],
                       forms=list(forms.get(concept.key, [])), triples=[])
    if role not in graph.nodes[node]["roles"]:
        graph.nodes[node]["roles"].append(role)
    return node


def _add_triple(graph: nx.MultiDiGraph, triple: TripleRecord,
                forms: Mapping[str, list[str]]) -> None:
    tid, support = triple.id, triple.support
    problem = _add_concept(graph, triple.problem, "problem", forms)
    cause = _add_concept(graph, triple.cause, "cause", forms)
    graph.add_edge(problem, cause, key=f"causes/{tid}", kind="causes", triple=tid,
                   relation=triple.relation, label=RELATION_LABELS[triple.relation])
    parts = {"problem": problem, "cause": cause}
    last = cause
    if triple.solution is not None:
        last = parts["solution"] = _add_concept(graph, triple.solution, "solution", forms)
        graph.add_edge(cause, last, key=f"solved_by/{tid}", kind="solved_by", triple=tid,
                       problem=triple.problem.key, support=support,
                       at=triple.created_at.isoformat())
    for node in set(parts.values()):
        graph.nodes[node]["triples"].append(tid)
    for tag in triple.contexts:
        graph.add_node(context_id(tag), kind="context", label=tag)
        graph.add_edge(problem, context_id(tag), key=f"in_context/{tid}", kind="in_context",
                       triple=tid)
    for n, credit in enumerate(triple.credits):
        who = person_id(credit.person)
        graph.add_node(who, kind="person", label=credit.person)
        common = {"triple": tid, "at": credit.at.isoformat(), "support": support}
        if credit.part == "confirmation":
            graph.add_edge(last, who, key=f"confirmed_by/{tid}/{n}", kind="confirmed_by",
                           **common)
        elif credit.part in parts:
            graph.add_edge(parts[credit.part], who, key=f"taught_by/{tid}/{credit.part}/{n}",
                           kind="taught_by", part=credit.part, said=credit.said or "", **common)


def find_concept(graph: nx.MultiDiGraph, text: str,
                 normalise: Normaliser | None = None) -> str:
    """The concept node a person's words refer to.

    The words are matched the way the dialogue matches them: by canonical key, through the
    normaliser. The raw text is also tried as a key, a phrase and a surface form, so the
    command still works for an exact name when no normaliser is available.

    Raises:
        KnowledgeError: no concept matches, with the nearest names in the message.
    """
    wanted = text.strip()
    keys = [normalise(wanted)] if normalise else []
    keys.append(wanted.lower())
    for key in keys:
        if key and concept_id(key) in graph:
            return concept_id(key)
    for node, data in graph.nodes(data=True):
        if "concept_key" in data and wanted.lower() in (
                [data["label"].lower()] + [f.lower() for f in data["forms"]]):
            return str(node)
    names = sorted(d["label"] for _n, d in graph.nodes(data=True) if "concept_key" in d)
    raise KnowledgeError(f"no learned concept matches {text!r}; known: {', '.join(names)}")


def around(graph: nx.MultiDiGraph, node: str, depth: int) -> nx.MultiDiGraph:
    """The neighbourhood of a concept: concepts within `depth` concept edges, either way.

    Depth counts only problem/cause/solution edges (walking through a person would pull in
    everything that person ever taught); the contexts and people of the triples that are
    wholly inside the neighbourhood come along.
    """
    concepts = nx.MultiDiGraph()
    concepts.add_nodes_from(n for n, d in graph.nodes(data=True) if "concept_key" in d)
    concepts.add_edges_from((u, v, k) for u, v, k, kind in graph.edges(keys=True, data="kind")
                            if kind in CONCEPT_EDGES)
    near = set(nx.single_source_shortest_path_length(concepts.to_undirected(as_view=True),
                                                     node, cutoff=depth))
    triples = {d["triple"] for u, v, d in graph.edges(data=True)
               if d["kind"] in CONCEPT_EDGES and u in near and v in near}
    keep = set(near)
    keep.update(v for u, v, d in graph.edges(data=True)
                if d["kind"] not in CONCEPT_EDGES and d["triple"] in triples)
    view = graph.subgraph(keep).copy()
    view.remove_edges_from([(u, v, k) for u, v, k, t in view.edges(keys=True, data="triple")
                            if t not in triples])
    return view


def counts(graph: nx.MultiDiGraph) -> dict[str, int]:
    """How many nodes of each kind, and how many triples, a graph shows."""
    result = {kind: 0 for kind in ("problem", "cause", "solution", "context", "person")}
    for _node, data in graph.nodes(data=True):
        for role in data.get("roles", [data["kind"]]):
            result[role] += 1
    result["triple"] = len({t for _u, _v, t in graph.edges(data="triple")})
    return result
