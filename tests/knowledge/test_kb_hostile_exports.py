"""Conversation text cannot break an export: every format, fed hostile text, is parsed back by its
own reader (networkx for GraphML/GEXF, pydot for DOT, a JSON parser for the page's data, an XML
parser for SVG), and the text tree shows escape codes instead of obeying them."""

from __future__ import annotations

import io
import json
import random
import re
import xml.etree.ElementTree as ET
from datetime import datetime

import networkx as nx
import pydot
import pytest

from apprentice.knowledge.graph import build_graph
from apprentice.knowledge.records import Concept, Credit, TripleRecord
from apprentice.presentation.formats import render

AT = datetime(2026, 12, 14, 9)
NASTY = ["\x00", "\x1b[2J", "\x07", "\x0b", "\x7f", "\x85", "\ud800", "\udcff", "\ufffe",
         "</script>", "%SCRIPT%", "%DATA%", "]]>", "<b>", "&amp;", '"', "'", "\\", "\\n", "\n",
         "{", "}", "->", ";", "é", "\u202e", "🙂", "\t", "digraph", "%"]


def _hostile(rng: random.Random) -> str:
    return "".join(rng.choice(NASTY + ["cold", "get", " "]) for _ in range(rng.randint(1, 6)))


def _graph(seed: int, size: int = 25) -> nx.MultiDiGraph:
    rng = random.Random(seed)
    triples = []
    for tid in range(1, size + 1):
        p, c, s = (_hostile(rng) for _ in range(3))
        triples.append(TripleRecord(
            tid, Concept(f"p{tid}{p}", p), Concept(f"c{tid}{c}", c),
            Concept(f"s{tid}{s}", s) if tid % 3 else None, (_hostile(rng),), AT,
            (Credit(_hostile(rng) or "x", "problem", AT, _hostile(rng)),
             Credit(_hostile(rng) or "y", "confirmation", AT))))
    return build_graph(triples, {})


@pytest.mark.parametrize("seed", range(4))
def test_every_export_of_hostile_text_parses_back(seed: int) -> None:
    graph = _graph(seed)
    nodes = graph.number_of_nodes()
    graphml = render(graph, "graphml")
    assert isinstance(graphml, str)
    assert nx.read_graphml(io.BytesIO(graphml.encode("utf-8"))).number_of_nodes() == nodes
    gexf = render(graph, "gexf")
    assert isinstance(gexf, str)
    assert nx.read_gexf(io.BytesIO(gexf.encode("utf-8"))).number_of_nodes() == nodes
    dot = render(graph, "dot")
    assert isinstance(dot, str)
    [parsed] = pydot.graph_from_dot_data(dot) or [None]
    assert parsed is not None and len(parsed.get_nodes()) >= nodes
    data = json.loads(str(render(graph, "json")))
    assert len(data["nodes"]) == nodes
    page = str(render(graph, "html"))
    [payload] = re.findall(r'<script id="knowledge" type="application/json">(.*?)</script>',
                           page, re.DOTALL)
    json.loads(payload)
    ET.fromstring(str(render(graph, "svg")).encode("utf-8"))
    text = str(render(graph, "text"))
    assert "\x1b" not in text and "\x00" not in text and "\x07" not in text
    text.encode("utf-8")


@pytest.mark.parametrize("fmt", ["png", "svg"])
def test_dollar_signs_are_drawn_as_said_not_read_as_mathtext(fmt: str) -> None:
    said = ["${x}']sleep{'lost", "$\\frac{", "costs $5 or $6", "$$", "^_^ $_$"]
    triples = [TripleRecord(i + 1, Concept(f"p{i}", text), Concept(f"c{i}", "get cold"), None,
                            (), AT, (Credit("Max", "problem", AT),))
               for i, text in enumerate(said)]
    picture = render(build_graph(triples, {}), fmt)
    if fmt == "svg":
        shown = "".join(ET.fromstring(str(picture).encode("utf-8")).itertext())
        assert all(text in shown for text in said), shown
    else:
        assert isinstance(picture, bytes) and picture.startswith(b"\x89PNG")


def test_kb_commands_show_escape_codes_instead_of_obeying_them(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    from apprentice.cli import main
    from apprentice.knowledge.records import Teaching
    from apprentice.knowledge.store import KnowledgeBase

    db = str(tmp_path / "kb.sqlite")
    kb = KnowledgeBase(db)  # imported or older knowledge: never cleaned as it entered
    kb.teach(Teaching("Mal\x1b]0;owned\x07", Concept("freeze", "freeze\x1b[2J"),
                      Concept("cold get", "get cold"), Concept("coat wear", "wear a coat"), AT))
    kb.close()
    for argv in (["kb", "list"], ["kb", "show", "1"], ["kb", "stats"], ["graph"]):
        assert main([*argv, "--db", db]) == 0
        out = capsys.readouterr().out
        assert "\x1b" not in out and "\x07" not in out, argv
        assert "\\x1b" in out or "\ufffd" in out, argv  # shown, as an escape or a mark
