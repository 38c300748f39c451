"""Export and import: knowledge moves between robots with its provenance, without duplicates."""

from __future__ import annotations

import json
from datetime import datetime
from pathlib import Path

import pytest

from apprentice.cli import main
from apprentice.inspection import list_triples, show_triple, why
from apprentice.knowledge import Concept, KnowledgeBase, KnowledgeError, Teaching
from apprentice.knowledge.graph import Normaliser
from apprentice.knowledge.records import Lesson
from apprentice.knowledge.transfer import (
    export_file,
    export_knowledge,
    import_file,
    import_knowledge,
)

MAX_DAY = datetime(2026, 12, 14, 10, 0)  # the day Max teaches (see conftest)
TINA_DAY = datetime(2026, 12, 15, 16, 30)
NOW = datetime(2026, 12, 20, 12, 0)


def screened(lessons: list[Lesson]) -> list[Lesson]:
    """The safety screen `apprentice kb import` hands in (knowledge it does not screen is
    stored as not screened yet, and is never suggested until it is)."""
    from apprentice.nlp.pipeline import load_pipeline
    from apprentice.nlp.safety import screen_for, vet

    return vet(lessons, screen_for(load_pipeline()))


def moved(source: KnowledgeBase, target: KnowledgeBase, tmp_path: Path,
          vouched: bool = True) -> str:
    """Export and import, vouched for by the operator (each credit keeps its source) unless
    said otherwise: an unvouched file is one source (tests/test_trust.py)."""
    path = tmp_path / "knowledge.json"
    export_file(source, path, NOW)
    return import_file(target, path, vet=screened, vouched=vouched).text()


def test_round_trip_reproduces_list_show_and_why(kb: KnowledgeBase, empty_kb: KnowledgeBase,
                                                 tmp_path: Path, normalise: Normaliser) -> None:
    report = moved(kb, empty_kb, tmp_path)
    assert report.startswith("added 3, merged 0, skipped 0")
    assert list_triples(empty_kb) == list_triples(kb)
    assert show_triple(empty_kb, 1) == show_triple(kb, 1)  # utterances and times included
    for words in ("I am freezing", "It is raining", "getting wet"):
        assert why(empty_kb, words, normalise) == why(kb, words, normalise)
    assert empty_kb.concept("coat wear") == kb.concept("coat wear")
    assert empty_kb.forms("freeze") == ["It is freezing."]


def test_round_trip_of_fifty_triples_through_the_command(many_kb: KnowledgeBase, tmp_path: Path,
                                                         capsys: pytest.CaptureFixture[str]
                                                         ) -> None:
    source, target = many_kb.url, tmp_path / "b.sqlite"
    path = tmp_path / "k.json"
    assert main(["kb", "export", str(path), "--db", str(source)]) == 0
    assert main(["kb", "import", str(path), "--vouch", "--db", str(target)]) == 0
    assert "added 50, merged 0, skipped 0" in capsys.readouterr().out
    main(["kb", "list", "--db", str(source)])
    before = capsys.readouterr().out
    main(["kb", "list", "--db", str(target)])
    assert capsys.readouterr().out == before


def test_importing_twice_skips_everything(kb: KnowledgeBase, empty_kb: KnowledgeBase,
                                          tmp_path: Path) -> None:
    moved(kb, empty_kb, tmp_path)
    again = moved(kb, empty_kb, tmp_path)
    assert again.startswith("added 0, merged 0, skipped 3")
    assert "(already known)" in again
    assert empty_kb.count() == 3
    assert empty_kb.triple(1).support == 2
    assert len(empty_kb.triple(1).credits) == 4  # three parts and one confirmation, once each


def test_import_merges_new_provenance_into_known_triples(kb: KnowledgeBase,
                                                         empty_kb: KnowledgeBase,
                                                         tmp_path: Path) -> None:
    # The other robot learned the same coat advice from Zoe, and something new from Zoe.
    coat = Teaching(person="Zoe", problem=Concept("freeze", "freezing"),
                    cause=Concept("cold get", "get cold"),
                    solution=Concept("coat wear", "wear a coat"), at=TINA_DAY,
                    contexts=("weather",))
    empty_kb.teach(coat)
    empty_kb.teach(Teaching(person="Zoe", problem=Concept("noise", "noise"),
                            cause=Concept("headache get", "get a headache"),
                            solution=None, at=TINA_DAY))
    report = moved(kb, empty_kb, tmp_path)
    assert report.startswith("added 2, merged 1, skipped 0")
    merged = next(line for line in report.splitlines() if line.startswith("  merged"))
    assert "context temperature" in merged and "problem by Max" in merged \
        and "confirmation by Tina" in merged
    record = empty_kb.triple(1)
    assert {c.person for c in record.credits} == {"Zoe", "Max", "Tina"}
    assert record.support == 3
    assert record.contexts == ("temperature", "weather")
    max_solution = next(c for c in record.credits if c.person == "Max" and c.part == "solution")
    assert (max_solution.at, max_solution.said) == (MAX_DAY, "By wearing a coat.")
    assert empty_kb.count() == 4


def test_import_fills_in_a_missing_solution(kb: KnowledgeBase, empty_kb: KnowledgeBase,
                                            tmp_path: Path) -> None:
    empty_kb.teach(Teaching(person="Zoe", problem=Concept("rain", "rain"),
                            cause=Concept("get wet", "get wet"), solution=None, at=MAX_DAY))
    report = moved(kb, empty_kb, tmp_path)
    assert "(+ its solution" in report
    solution = empty_kb.triple(1).solution
    assert solution is not None and solution.key == "take umbrella"


def test_retracted_knowledge_is_not_revived(kb: KnowledgeBase, empty_kb: KnowledgeBase,
                                            tmp_path: Path) -> None:
    moved(kb, empty_kb, tmp_path)
    empty_kb.retract(2, NOW, "umbrellas sold out")  # this robot decided #2 was wrong
    kb.retract(3, NOW, "bad advice")  # the other robot decided #3 was
    report = moved(kb, empty_kb, tmp_path)
    assert "#2 raining → get wet → take an umbrella (retracted here)" in report
    assert "get wet → catch a cold → drink hot tea (retracted where it came from)" in report
    assert [t.id for t in empty_kb.triples()] == [1, 3]


def test_export_marks_retractions_and_keeps_provenance(kb: KnowledgeBase) -> None:
    kb.retract(2, NOW, "wrong")
    data = json.loads(json.dumps(export_knowledge(kb, NOW)))
    by_id = {t["id"]: t for t in data["triples"]}
    assert by_id[2]["retracted_reason"] == "wrong"
    assert by_id[1]["retracted_at"] is None
    assert by_id[1]["credits"][0] == {"person": "Max", "part": "problem",
                                      "at": "2026-12-14T10:00:00", "said": "It is freezing.",
                                      "channel": None}
    assert by_id[1]["problem"]["forms"] == ["It is freezing."]
    assert {p["name"] for p in data["people"]} == {"Max", "Tina", "Ann", "Bob"}


@pytest.mark.parametrize("content, message", [
    ("not json", "bad.json: line 1, column 1: not valid JSON"),
    ('{"format": "something else"}', "format: not an exported knowledge file"),
    ('{"format": "apprentice-knowledge", "version": 9, "triples": []}',
     "version: cannot import version 9"),
    ('{"format": "apprentice-knowledge", "version": 1, "triples": [{"problem": {}}]}',
     r"triples\[0\]\.problem\.key: required, but missing"),
    ('{"format": "apprentice-knowledge", "version": 1, "triples": [{"problem": {"key": 1}}]}',
     r"triples\[0\]\.problem\.key: expected a string, got a number$"),
])
def test_bad_files_are_refused_and_change_nothing(empty_kb: KnowledgeBase, tmp_path: Path,
                                                  content: str, message: str) -> None:
    path = tmp_path / "bad.json"
    path.write_text(content, encoding="utf-8")
    with pytest.raises(KnowledgeError, match=message):
        import_file(empty_kb, path)
    assert empty_kb.count() == 0


def test_a_failing_import_rolls_back_as_one_transaction(kb: KnowledgeBase,
                                                        empty_kb: KnowledgeBase) -> None:
    data = export_knowledge(kb, NOW)
    data["triples"][2]["credits"][0]["at"] = "yesterday"  # the last triple cannot be read
    with pytest.raises(KnowledgeError, match="not a time"):
        import_knowledge(empty_kb, data)
    assert empty_kb.count() == 0


def test_import_merges_as_teaching_does(kb: KnowledgeBase, empty_kb: KnowledgeBase,
                                        tmp_path: Path) -> None:
    """Importing Max's coat advice where Zoe taught a hat for the same problem ends as if Max
    had taught it here: a new solution keeps who taught the problem here, each person is
    credited once per part, and teaching it again afterwards adds nothing."""
    hat = Teaching(person="Zoe", problem=Concept("freeze", "freezing"),
                   cause=Concept("cold get", "get cold"),
                   solution=Concept("hat wear", "wear a hat"), at=TINA_DAY)
    empty_kb.teach(hat)
    moved(kb, empty_kb, tmp_path)
    imported = next(t for t in empty_kb.triples() if t.solution and t.solution.key == "coat wear")

    taught_here = KnowledgeBase(str(tmp_path / "taught.sqlite"))
    try:
        taught_here.teach(hat)
        source = kb.triple(1)
        taught = taught_here.teach(Teaching(person="Max", problem=source.problem,
                                            cause=source.cause, solution=source.solution,
                                            at=source.created_at))
        taught = taught_here.confirm(taught.id, "Tina", TINA_DAY)
    finally:
        taught_here.close()
    assert [(c.person, c.part) for c in imported.credits] == [
        (c.person, c.part) for c in taught.credits] == [
        ("Zoe", "problem"), ("Zoe", "cause"), ("Max", "problem"), ("Max", "cause"),
        ("Max", "solution"), ("Tina", "confirmation")]
    assert imported.support == taught.support == 2
    # the provenance came along: Max's words and times, not the import's
    assert next(c for c in imported.credits if c.person == "Max").said == "It is freezing."
    again = empty_kb.teach(Teaching(person="Max", problem=source.problem, cause=source.cause,
                                    solution=source.solution, at=NOW))
    assert again.id == imported.id and again.credits == imported.credits
