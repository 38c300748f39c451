"""Every output format of the knowledge graph, parsed back and checked."""

from __future__ import annotations

import io
import json
import re
import xml.etree.ElementTree as ET
from datetime import datetime
from html.parser import HTMLParser
from pathlib import Path

import networkx as nx
import numpy as np
import pytest
from matplotlib import image

from apprentice.knowledge import KnowledgeBase
from apprentice.knowledge.graph import graph_of
from apprentice.presentation.formats import render

MAX_DAY = datetime(2026, 12, 14, 10, 0)  # the day Max teaches (see conftest)

TRIPLE_NODES = {"concept:freeze": "problem", "concept:cold get": "cause",
                "concept:coat wear": "solution", "concept:rain": "problem",
                "concept:get wet": "cause", "concept:take umbrella": "solution"}


def assert_example_graph(graph: nx.Graph) -> None:
    """The problem, cause and solution nodes with their kinds and the edges between them."""
    for node, kind in TRIPLE_NODES.items():
        assert graph.nodes[node]["kind"] == kind
    for u, v in [("concept:freeze", "concept:cold get"), ("concept:cold get", "concept:coat wear"),
                 ("concept:rain", "concept:get wet"), ("concept:get wet", "concept:take umbrella"),
                 ("concept:get wet", "concept:catch cold"), ("concept:rain", "context:weather"),
                 ("concept:coat wear", "person:Max"), ("concept:coat wear", "person:Tina")]:
        assert graph.has_edge(u, v), (u, v)


def test_text_tree_has_counts_and_one_line_per_triple(kb: KnowledgeBase) -> None:
    lines = str(render(graph_of(kb), "text")).splitlines()
    assert lines[0] == ("3 triples: 3 problems, 3 causes, 3 solutions, 2 contexts, 4 people")
    assert "freezing → get cold → wear a coat   (Max, 2026-12-14; support 2)  [temperature]" \
        in lines
    rain = lines.index("raining → get wet → take an umbrella   (Ann, 2026-12-14; support 1)"
                       "  [weather]")
    # the chain continues under the triple whose cause it starts from
    assert lines[rain + 1].startswith("  └ get wet → catch a cold → drink hot tea   (Bob,")


def test_json_is_node_link(kb: KnowledgeBase) -> None:
    data = json.loads(render(graph_of(kb), "json"))
    graph = nx.node_link_graph(data, edges="edges")
    assert_example_graph(graph)
    assert graph.nodes["concept:get wet"]["roles"] == ["cause", "problem"]


def test_graphml_reads_back_with_flat_attributes(kb: KnowledgeBase, tmp_path: Path) -> None:
    path = tmp_path / "k.graphml"
    path.write_text(str(render(graph_of(kb), "graphml")), encoding="utf-8")
    graph = nx.read_graphml(path)
    assert_example_graph(graph)
    assert graph.nodes["concept:get wet"]["roles"] == "cause | problem"
    kinds = {d["kind"] for _u, _v, d in graph.edges(data=True)}
    assert kinds == {"causes", "solved_by", "in_context", "taught_by", "confirmed_by"}


def test_gexf_reads_back_with_labels(kb: KnowledgeBase) -> None:
    graph = nx.read_gexf(io.BytesIO(str(render(graph_of(kb), "gexf")).encode("utf-8")))
    assert_example_graph(graph)
    assert graph.nodes["concept:coat wear"]["label"] == "wear a coat"


DOT_NODE = re.compile(r'^\s*"((?:[^"\\]|\\.)*)" \[label="((?:[^"\\]|\\.)*)", kind="(\w+)"')
DOT_EDGE = re.compile(r'^\s*"((?:[^"\\]|\\.)*)" -> "((?:[^"\\]|\\.)*)" \[kind="(\w+)"')


def test_dot_quotes_ids_with_colons(kb: KnowledgeBase) -> None:
    text = str(render(graph_of(kb), "dot"))
    nodes = {m[1]: m[3] for line in text.splitlines() if (m := DOT_NODE.match(line))}
    edges = {(m[1], m[2], m[3]) for line in text.splitlines() if (m := DOT_EDGE.match(line))}
    for node, kind in TRIPLE_NODES.items():
        assert nodes[node] == kind
    assert ("concept:freeze", "concept:cold get", "causes") in edges
    assert ("concept:cold get", "concept:coat wear", "solved_by") in edges
    # no id is left bare, where Graphviz would read "concept:freeze" as node concept, port freeze
    assert not re.search(r"(^|[\s>])concept:", text.replace('"concept:', '"'))


def test_dot_escapes_quotes_in_phrases(db_path: Path) -> None:

    from apprentice.knowledge import Concept, Teaching

    kb = KnowledgeBase(str(db_path))
    kb.teach(Teaching(person='Ann "the boss"', problem=Concept("noise", 'the "noise"'),
                      cause=Concept("headache", "headache"), solution=None, at=MAX_DAY))
    text = str(render(graph_of(kb), "dot"))
    nodes = {m[1]: m[2] for line in text.splitlines() if (m := DOT_NODE.match(line))}
    assert nodes["concept:noise"] == 'the \\"noise\\"'
    assert 'person:Ann \\"the boss\\"' in nodes
    kb.close()


def test_png_decodes_to_a_coloured_picture(kb: KnowledgeBase) -> None:
    png = render(graph_of(kb), "png")
    assert isinstance(png, bytes)
    pixels = image.imread(io.BytesIO(png), format="png")
    height, width = pixels.shape[:2]
    assert width > height > 200  # wide: the flow runs left to right
    # the problem colour (#e57373) fills some boxes
    red = np.all(np.abs(pixels[..., :3] - np.array([0xE5, 0x73, 0x73]) / 255) < 0.02, axis=-1)
    assert red.sum() > 500


def svg_texts(svg: str) -> list[str]:
    root = ET.fromstring(svg)
    return ["".join(t.itertext()).strip() for t in root.iter("{http://www.w3.org/2000/svg}text")]


def test_svg_has_every_label_and_the_legend(kb: KnowledgeBase) -> None:
    texts = svg_texts(str(render(graph_of(kb), "svg")))
    for label in ("freezing", "get cold", "wear a coat", "get wet", "drink hot tea", "Max",
                  "weather", "problem", "solution", "cause that is also a problem (chain)"):
        assert label in texts


def test_svg_of_fifty_triples_keeps_boxes_apart(many_kb: KnowledgeBase) -> None:
    graph = graph_of(many_kb)
    svg = str(render(graph, "svg"))
    texts = svg_texts(svg)
    assert all(d["label"] in texts for _n, d in graph.nodes(data=True))
    # labels in one column (same centre x) are at least a box height apart (0.3 in = 21.6 pt)
    labels = {d["label"] for _n, d in graph.nodes(data=True)}
    positions = [(float(x), float(y)) for x, y, text
                 in re.findall(r'<text [^>]*x="([\d.]+)" y="([\d.]+)"[^>]*>([^<]*)', svg)
                 if text.strip() in labels]
    assert len(positions) == graph.number_of_nodes()
    columns: dict[float, list[float]] = {}
    for x, y in positions:
        columns.setdefault(x, []).append(y)
    for ys in columns.values():
        ys.sort()
        assert all(b - a >= 21.6 for a, b in zip(ys, ys[1:], strict=False))


class PageReader(HTMLParser):
    """Collects what could reach the network, and the embedded data."""

    def __init__(self) -> None:
        super().__init__()
        self.references: list[str] = []
        self.tags: list[str] = []
        self.data: dict[str, str] = {}
        self._in: str | None = None

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.append(tag)
        self.references += [v or "" for k, v in attrs if k in ("src", "href", "xlink:href")]
        self._in = dict(attrs).get("id")

    def handle_data(self, data: str) -> None:
        if self._in:
            self.data[self._in] = self.data.get(self._in, "") + data


def test_html_is_one_self_contained_page(kb: KnowledgeBase) -> None:
    page = str(render(graph_of(kb), "html"))
    reader = PageReader()
    reader.feed(page)
    assert reader.references == []
    assert "link" not in reader.tags and "iframe" not in reader.tags
    assert not re.search(r"https?:|//[a-z]|@import|fetch\(|XMLHttpRequest|url\((?!#)", page)
    data = json.loads(reader.data["knowledge"])
    labels = {n["label"]: n for n in data["nodes"]}
    assert {"freezing", "get cold", "wear a coat", "Max"} <= set(labels)
    first = data["triples"][str(labels["wear a coat"]["triples"][0])]
    assert (first["problem"], first["solution"]) == ("freezing", "wear a coat")
    assert {"part": "solution", "person": "Max", "at": "2026-12-14 10:00",
            "said": "By wearing a coat."} in first["credits"]
    assert any(c["part"] == "confirmation" and c["person"] == "Tina" for c in first["credits"])


def test_html_cannot_be_closed_by_a_taught_phrase(db_path: Path) -> None:

    from apprentice.knowledge import Concept, Teaching

    kb = KnowledgeBase(str(db_path))
    kb.teach(Teaching(person="Eve", problem=Concept("x", "</script><script>alert(1)"),
                      cause=Concept("y", "y"), solution=None, at=MAX_DAY))
    page = str(render(graph_of(kb), "html"))
    assert page.count("</script>") == 2  # the data block's and the code's, nothing else
    kb.close()


def test_unknown_format_is_refused(kb: KnowledgeBase) -> None:
    with pytest.raises(ValueError, match="unknown format"):
        render(graph_of(kb), "pdf")
