"""`apprentice kb ...` and `apprentice graph` run through the command line on a real database."""

from __future__ import annotations

import builtins
from datetime import datetime
from pathlib import Path

import networkx as nx
import pytest

from apprentice.cli import main
from apprentice.inspection import forget, list_triples, reasoning_for, show_triple, why
from apprentice.knowledge import KnowledgeBase
from apprentice.knowledge.graph import Normaliser


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str]:
    code = main(list(argv))
    return code, capsys.readouterr().out


def test_list_is_a_table_of_triples(kb: KnowledgeBase, db_path: Path,
                                    capsys: pytest.CaptureFixture[str]) -> None:
    code, out = run(capsys, "kb", "list", "--db", str(db_path))
    assert code == 0
    header, rule, *rows = out.splitlines()
    assert header.split()[:2] == ["id", "problem"]
    cells = [row.split("  ") for row in rows]
    first = [c.strip() for c in cells[0] if c.strip()]
    assert first == ["1", "freezing → get cold → wear a coat", "Max", "2026-12-14 10:00", "2",
                     "temperature"]
    assert [r.split()[0] for r in rows] == ["1", "2", "3"]


def test_show_quotes_the_log_confirmations_and_rules(kb: KnowledgeBase) -> None:
    text = show_triple(kb, 1, compile_rules=lambda t: f"solves({t.id}).\nsupport({t.support}).")
    assert 'problem:    Max, 2026-12-14 10:00  "It is freezing."' in text
    assert 'solution:   Max, 2026-12-14 10:00  "By wearing a coat."' in text
    assert "confirmed:  Tina, 2026-12-15 16:30" in text
    assert "  solves(1).\n  support(2)." in text
    assert "RETRACTED" not in text


def test_show_through_the_command_prints_compiled_rules(kb: KnowledgeBase, db_path: Path,
                                                         capsys: pytest.CaptureFixture[str]
                                                         ) -> None:
    pytest.importorskip("apprentice.rules.compiler")
    code, out = run(capsys, "kb", "show", "3", "--db", str(db_path))
    assert code == 0
    rules = out.split("ASP rules compiled from it:\n", 1)[1]
    assert "catch cold" in rules and rules.strip().endswith(".")


def test_show_of_a_missing_triple_is_an_error(kb: KnowledgeBase, db_path: Path,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["kb", "show", "99", "--db", str(db_path)]) == 1
    assert "no triple with id 99" in capsys.readouterr().err


def test_why_follows_the_chain_and_names_teachers(kb: KnowledgeBase, normalise: Normaliser) -> None:
    text = why(kb, "It is raining", normalise)
    lines = text.splitlines()
    assert lines[0] == "\"It is raining\" is understood as: raining  [key 'rain']"
    assert lines[1] == "The robot would suggest: take an umbrella (#2); also known: drink hot tea"
    assert any(line.strip().startswith("#2 raining → get wet → take an umbrella") for line in lines)
    chained = next(line for line in lines if "#3" in line)
    assert "and since get wet is a problem" in chained
    assert 'problem:    Bob, 2026-12-15 09:30  "Getting wet."' in text


def test_why_for_a_cause_and_for_nothing(kb: KnowledgeBase, normalise: Normaliser) -> None:
    assert "would suggest: wear a coat" in why(kb, "I will get cold", lambda t: "cold get")
    assert "knows nothing" in why(kb, "I am hungry", normalise)


def test_chain_stops_at_cycles(kb: KnowledgeBase) -> None:
    from apprentice.knowledge import Concept, Teaching
    kb.teach(Teaching(person="Eve", problem=Concept("catch cold", "catch a cold"),
                      cause=Concept("get wet", "get wet"), solution=None,
                      at=datetime(2026, 12, 14)))
    chain = reasoning_for(kb.triples(), "rain").chain
    assert [(link.triple.id, link.depth, link.under) for link in chain] == [
        (2, 1, None), (3, 2, 2), (4, 3, 3)]


def test_forget_asks_then_retracts(kb: KnowledgeBase, db_path: Path,
                                   capsys: pytest.CaptureFixture[str],
                                   monkeypatch: pytest.MonkeyPatch, normalise: Normaliser) -> None:
    asked: list[str] = []

    def answer_no(question: str) -> str:
        asked.append(question)
        return "no"

    monkeypatch.setattr(builtins, "input", answer_no)
    assert main(["kb", "forget", "2", "--db", str(db_path)]) == 1
    assert "Forget #2 raining → get wet → take an umbrella" in asked[0]
    assert kb.triple(2).active
    code, out = run(capsys, "kb", "forget", "2", "--yes", "--reason", "umbrellas sold out",
                    "--db", str(db_path))
    assert code == 0 and "Forgot #2" in out
    _code, shown = run(capsys, "kb", "show", "2", "--db", str(db_path))
    assert "RETRACTED on" in shown and "umbrellas sold out" in shown
    assert "(none: retracted triples are not compiled)" in shown
    # the robot no longer suggests it, while the chain it started from is still known
    assert "take an umbrella" not in why(kb, "It is raining", normalise)
    assert "drink hot tea" in why(kb, "getting wet", normalise)
    assert [r.split()[0] for r in list_triples(kb).splitlines()[2:]] == ["1", "3"]


def test_forget_without_anyone_to_answer_keeps_the_triple(
        kb: KnowledgeBase, db_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def closed_stdin(_question: str) -> str:
        raise EOFError  # what input() raises when run from a script or a pipe

    monkeypatch.setattr(builtins, "input", closed_stdin)
    assert main(["kb", "forget", "1", "--db", str(db_path)]) == 1
    assert kb.triple(1).active
    assert forget(kb, 1, datetime.now())[0] is True  # no confirm function: already confirmed
    assert forget(kb, 1, datetime.now())[1].startswith("#1 was already retracted")


def test_stats_counts_people_days_and_unconfirmed(kb: KnowledgeBase, db_path: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    code, out = run(capsys, "kb", "stats", "--db", str(db_path))
    assert code == 0
    assert out.startswith("3 active triples (0 retracted): 3 problems, 3 causes, 3 solutions, "
                          "2 contexts")
    rows = {line.split()[0]: line.split()[1:] for line in out.splitlines() if line.split()}
    assert rows["Tina"] == ["0", "1"] and rows["Max"] == ["1", "0"]
    assert rows["2026-12-14"] == ["2", "0"] and rows["2026-12-15"] == ["1", "1"]
    most = out.split("Most supported:\n", 1)[1].splitlines()[0]
    assert most.strip().startswith("#1 freezing") and most.endswith("support 2")
    never = out.split("Never confirmed (2):\n", 1)[1]
    assert "#2 rain" in never and "#3 get wet" in never and "#1" not in never


def test_graph_command_writes_graphml(kb: KnowledgeBase, db_path: Path, tmp_path: Path) -> None:
    out = tmp_path / "k.graphml"
    assert main(["graph", "--db", str(db_path), "--format", "graphml", "--out", str(out)]) == 0
    graph = nx.read_graphml(out)
    assert graph.has_edge("concept:freeze", "concept:cold get")
    assert graph.has_edge("concept:cold get", "concept:coat wear")


def test_graph_around_with_the_real_normaliser(kb: KnowledgeBase, db_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("apprentice.nlp.analysis")
    for words in ("freezing", "I am freezing", "freeze"):
        code, out = run(capsys, "graph", "--db", str(db_path), "--around", words, "--depth", "2")
        assert code == 0
        assert out.splitlines()[2].startswith("freezing → get cold → wear a coat")
        assert "rain" not in out


def test_database_from_environment(kb: KnowledgeBase, db_path: Path,
                                   capsys: pytest.CaptureFixture[str],
                                   monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("APPRENTICE_DB", str(db_path))
    code, out = run(capsys, "kb", "list")
    assert code == 0 and "freezing → get cold → wear a coat" in out


def test_missing_database_is_not_created(tmp_path: Path,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    missing = tmp_path / "typo.sqlite"
    assert main(["kb", "list", "--db", str(missing)]) == 1
    assert "no knowledge base at" in capsys.readouterr().err
    assert not missing.exists()


def test_empty_knowledge_base_says_so(empty_kb: KnowledgeBase,
                                      capsys: pytest.CaptureFixture[str]) -> None:
    for command in ("list", "stats"):
        assert main(["kb", command, "--db", empty_kb.url]) == 0
        assert capsys.readouterr().out == "The robot has learned nothing yet.\n"
    assert main(["graph", "--db", empty_kb.url]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == "(nothing learned yet)"


def test_import_of_a_missing_file_creates_nothing(tmp_path: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    target = tmp_path / "new.sqlite"
    assert main(["kb", "import", str(tmp_path / "typo.json"), "--db", str(target)]) == 1
    assert "there is no file" in capsys.readouterr().err
    assert not target.exists()


def test_why_explains_the_chain_the_reasoner_follows_to_its_depth_limit(
        empty_kb: KnowledgeBase) -> None:
    from apprentice.knowledge import Concept, Teaching
    from apprentice.knowledge.graph import graph_of
    from apprentice.presentation.formats import render
    from apprentice.rules.schema import MAX_DEPTH

    # k0 -> k1 -> ... -> k7, solved at the deepest link followed and at the one beyond
    for n in range(1, MAX_DEPTH + 3):
        solution = Concept(f"s{n}", f"do s{n}") if n in (MAX_DEPTH, MAX_DEPTH + 1) else None
        empty_kb.teach(Teaching(person="Eve", problem=Concept(f"k{n - 1}", f"be k{n - 1}"),
                                cause=Concept(f"k{n}", f"be k{n}"), solution=solution,
                                at=datetime(2026, 12, 14)))
    reasoning = reasoning_for(empty_kb.triples(), "k0")
    assert reasoning.suggestion is not None
    assert reasoning.suggestion.triple.id == MAX_DEPTH
    text = why(empty_kb, "be k0")
    assert text.splitlines()[1] == f"The robot would suggest: do s{MAX_DEPTH} (#{MAX_DEPTH})"
    explained = [int(line.split("#")[1].split()[0]) for line in text.splitlines() if "#" in line
                 and "→" in line]
    assert explained == [link.triple.id for link in reasoning.chain] == list(
        range(1, MAX_DEPTH + 1))
    # the graph's text tree follows the same chain, and starts anew where the reasoner stops
    tree = str(render(graph_of(empty_kb), "text")).splitlines()[2:]
    levels = [line.index("be") // 2 - line.startswith(" ") for line in tree]
    assert levels == [*range(MAX_DEPTH), 0, 1]
