"""Privacy: the log is kept for a retention period, long texts are stored bounded, and
`kb erase-person NAME` removes what a person said and their name, keeping anonymous support.

Real SQLite files; the commands run in-process through `apprentice.cli.main`.
"""

from __future__ import annotations

import io
import json
from datetime import datetime, timedelta
from pathlib import Path

import pytest

from apprentice import cli
from apprentice.kb_command import prune_at_start
from apprentice.knowledge.records import Concept, Teaching
from apprentice.knowledge.store import KnowledgeBase
from apprentice.knowledge.text import MAX_STORED
from apprentice.knowledge.transfer import export_file, import_file

NOW = datetime.now().replace(microsecond=0)
OLD = NOW - timedelta(days=45)
FREEZING = Concept("freezing", "freezing", "state")
COLD = Concept("cold", "cold", "state")
COAT = Concept("coat wear", "wear a coat")


def said(kb: KnowledgeBase, person: str, text: str, at: datetime) -> int:
    """A conversation in which a person says one thing and the robot answers."""
    conversation = kb.start_conversation(person, at)
    entry = kb.log(conversation, person, text, (), at)
    kb.log(conversation, "Robot", f"You said: {text}", (), at)
    return entry


def log_texts(kb: KnowledgeBase) -> list[str]:
    from sqlalchemy import select

    from apprentice.knowledge.store import LOG

    with kb.engine.connect() as connection:
        return list(connection.scalars(select(LOG.c.text).order_by(LOG.c.id)))


@pytest.fixture
def visited(kb: KnowledgeBase) -> KnowledgeBase:
    return visit(kb)


def visit(kb: KnowledgeBase) -> KnowledgeBase:
    """Ann taught freezing -> cold long ago (quoted), Bob confirmed it lately, Cy chatted."""
    entry = said(kb, "Ann", "I am freezing", OLD)
    [merged] = kb.merge([Teaching("Ann", FREEZING, COLD, COAT, OLD).lesson()])
    kb.confirm(merged.triple.id, "Ann", OLD, entry)
    kb.confirm(merged.triple.id, "Bob", NOW, said(kb, "Bob", "thanks", NOW))
    said(kb, "Cy", "hello", NOW)
    return kb


def test_the_retention_deletes_old_entries_and_keeps_who_and_when(
        visited: KnowledgeBase) -> None:
    assert visited.prune_log(NOW - timedelta(days=30)) == 2  # Ann's words and the reply
    assert log_texts(visited) == ["thanks", "You said: thanks", "hello", "You said: hello"]
    [triple] = visited.triples()
    ann = [c for c in triple.credits if c.person == "Ann"]
    assert ann and all(c.said is None for c in ann)  # the credit stays, the words go
    assert triple.support == 2
    assert visited.prune_log(NOW - timedelta(days=30)) == 0


def test_chat_applies_the_retention_when_it_starts(visited: KnowledgeBase) -> None:
    prune_at_start(visited.url, None)  # forever
    assert len(log_texts(visited)) == 6
    prune_at_start(visited.url, 30)
    assert len(log_texts(visited)) == 4


def test_long_texts_are_stored_bounded(kb: KnowledgeBase, tmp_path: Path) -> None:
    long = "freezing " * 11_112  # 100,000 characters
    said(kb, "Ann", long, NOW)
    assert [len(t) for t in log_texts(kb)] == [MAX_STORED, MAX_STORED]
    assert log_texts(kb)[0].endswith("…")
    triple = kb.teach(Teaching("Ann", FREEZING, COLD, None, NOW))
    export = tmp_path / "export.json"
    export_file(kb, export, NOW)
    assert len(kb.retract(triple.id, NOW, "x" * 100_000).retracted_reason or "") == 500
    data = json.loads(export.read_text(encoding="utf-8"))
    for item in data["triples"]:
        for credit in item["credits"]:
            credit["said"] = long
    export.write_text(json.dumps(data), encoding="utf-8")
    other = KnowledgeBase(str(tmp_path / "other.sqlite"))
    try:
        import_file(other, export)
        assert log_texts(other) and all(len(t) <= MAX_STORED for t in log_texts(other))
    finally:
        other.close()


def test_erasing_a_person_removes_their_words_and_name_and_keeps_support(
        visited: KnowledgeBase) -> None:
    [before] = visited.triples()
    assert visited.erase_person("Ann", dry_run=True) is not None
    assert len(log_texts(visited)) == 6  # a dry run changes nothing
    erased = visited.erase_person("Ann")
    assert erased is not None
    assert (erased.marker, erased.entries, erased.conversations, erased.triples) == \
        ("someone #1", 2, 1, 1)
    assert "I am freezing" not in " ".join(log_texts(visited))
    assert "Ann" not in [name for name, _ in visited.people()]
    [after] = visited.triples()
    assert after.support == before.support == 2
    assert {c.person for c in after.credits} == {"someone #1", "Bob"}
    assert visited.erase_person("Ann") is None
    visited.erase_person("Bob")
    [after] = visited.triples()
    assert after.support == 2  # two anonymous people are still two


def test_a_person_erased_who_comes_back_is_someone_new(visited: KnowledgeBase) -> None:
    visited.erase_person("Ann")
    said(visited, "Ann", "hello again", NOW)
    names = [name for name, _ in visited.people()]
    assert names.count("Ann") == 1 and "someone #1" in names


def test_kb_erase_person_asks_first_and_says_what_it_erased(
        visited: KnowledgeBase, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    db = visited.url
    monkeypatch.setattr("sys.stdin", io.StringIO("n\n"))
    assert cli.main(["kb", "erase-person", "Ann", "--db", db]) == cli.FAILURE
    assert "Nothing was erased" in capsys.readouterr().out
    assert len(log_texts(visited)) == 6
    monkeypatch.setattr("sys.stdin", io.StringIO("y\n"))
    assert cli.main(["kb", "erase-person", "Ann", "--db", db]) == cli.OK
    out = capsys.readouterr().out
    assert "Erased what Ann said (2 log entries in 1 conversation)" in out
    assert "credited to 'someone #1'" in out
    assert cli.main(["kb", "erase-person", "Ann", "--db", db, "--yes"]) == cli.FAILURE
    assert "no one called 'Ann' is known here" in capsys.readouterr().err


def test_kb_prune_log_and_its_setting(visited: KnowledgeBase, monkeypatch: pytest.MonkeyPatch,
                                      capsys: pytest.CaptureFixture[str]) -> None:
    db = visited.url
    assert cli.main(["kb", "prune-log", "--db", db, "--log-retention", "forever"]) == cli.OK
    assert len(log_texts(visited)) == 6
    assert cli.main(["kb", "prune-log", "--db", db, "--log-retention", "0"]) == cli.USAGE
    monkeypatch.setenv("APPRENTICE_LOG_RETENTION", "40")
    assert cli.main(["kb", "prune-log", "--db", db]) == cli.OK
    assert "deleted 2 log entries older than 40 days" in capsys.readouterr().out
    monkeypatch.setenv("APPRENTICE_LOG_RETENTION", "soon")
    assert cli.main(["kb", "prune-log", "--db", db]) == cli.USAGE
    assert "invalid number of days" in capsys.readouterr().err


def test_retention_and_erasure_on_postgresql(pg_url: str) -> None:
    kb = visit(KnowledgeBase(pg_url))
    try:
        assert kb.prune_log(NOW - timedelta(days=30)) == 2
        erased = kb.erase_person("Bob")
        assert erased is not None and (erased.entries, erased.conversations) == (2, 1)
        assert log_texts(kb) == ["hello", "You said: hello"]
        [triple] = kb.triples()
        assert triple.support == 2
        assert {c.person for c in triple.credits} == {"Ann", erased.marker}
    finally:
        kb.close()
