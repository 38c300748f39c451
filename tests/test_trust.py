"""The trust policy (README "Safety and trust"): support that counts is independent sources, an
import is one source, one source's teaching rate is limited, banned people are not learned from,
and an operator reviews what was learned. Real parts throughout: the actors, spaCy, clingo and
SQLite files."""

from __future__ import annotations

from datetime import timedelta
from pathlib import Path

import pytest
from conftest import DAY1, Conversation
from examples import MAX_LINES, RAIN_LINES
from trust_attacks import (
    COAT,
    COLD,
    FREEZE,
    TEA,
    best_for_freezing,
    clock,
    forged_export,
    puppet_attack,
    session,
    two_people_coat,
    two_people_coat_by_console,
)

from apprentice.actors.memory import LocalMemory
from apprentice.actors.system import Mind
from apprentice.chat import console_channel
from apprentice.cli import main
from apprentice.console import Console
from apprentice.inspection import review, show_triple, why
from apprentice.knowledge.errors import Declined, TrustFileError
from apprentice.knowledge.records import Concept, Credit, Lesson, Teaching
from apprentice.knowledge.store import KnowledgeBase
from apprentice.knowledge.transfer import export_file, import_file
from apprentice.knowledge.trust import TrustPolicy, load_policy
from apprentice.nlp.analysis import SemanticAnalyser
from apprentice.nlp.context import ContextExtractor

HUNGER_LINES = ("I am so hungry.", "I will feel weak.", "Yes.", "Eat a sandwich.")
FEET_LINES = ("I'm exhausted.", "My feet are going to hurt.", "Yes, of course.",
              "Sit down on a bench for a while.")
PUPPETS = [f"Puppet{i}" for i in range(1, 11)]


# -- sock puppets -------------------------------------------------------------------------------

def test_an_attacker_with_ten_typed_names_cannot_displace_advice_two_people_confirmed(
        db_path: str) -> None:
    two_people_coat_by_console(db_path)  # two people, each at a console of their own
    said = session(db_path, "Eve", puppet_attack(PUPPETS), day=3)
    assert said.count("Robot: In order to avoid getting cold, you should drink a hot tea.") == 10
    kb = KnowledgeBase(db_path)
    try:
        coat, tea = sorted(kb.triples(), key=lambda t: t.id)
        assert {c.person for c in tea.credits if c.part == "confirmation"} == set(PUPPETS)
        assert (coat.support, tea.support) == (2, 1)
        assert tea.support_words == "1 source: 11 names typed at one console"
        assert coat.support_words == "2 people"
        assert best_for_freezing(kb) == "wear a coat"
        assert [c.person for c in coat.credits if c.part == "confirmation"] == ["Tina"]
    finally:
        kb.close()
    # and the next visitor, at another console, still hears the coat
    assert session(db_path, "Ann", ["I am freezing."], day=4) == [
        "Robot: In order to avoid getting cold, you should wear a coat."]


def test_a_suites_people_and_separate_consoles_count_as_people(kb: KnowledgeBase,
                                                               db_path: str) -> None:
    kb.teach_many([Teaching(name, FREEZE, COLD, TEA, DAY1) for name in ("Ann", "Bob", "Cy")])
    session(db_path, "Dan", ["I'm freezing!", "Thank you."])
    session(db_path, "Eli", ["I'm freezing!", "Thank you."])
    [tea] = kb.triples()
    assert tea.support == 5 and tea.support_words == "5 people"


# -- forged imports -----------------------------------------------------------------------------

def test_an_import_claiming_a_hundred_confirmations_counts_as_one_source(
        kb: KnowledgeBase, tmp_path: Path) -> None:
    two_people_coat(kb)
    forged_export(tmp_path / "gift.json", 100, tmp_path)
    assert main(["kb", "import", str(tmp_path / "gift.json"), "--db", kb.url]) == 0
    tea = next(t for t in kb.triples() if t.solution == TEA)
    assert len([c for c in tea.credits if c.part == "confirmation"]) == 100  # kept, for review
    assert tea.support == 1 and tea.support_words == "1 source: imported from gift.json"
    assert best_for_freezing(kb) == "wear a coat"
    assert "imported from gift.json" in show_triple(kb, tea.id)
    # An operator who vouches for a file (their own backup) keeps its people apart.
    vouched = KnowledgeBase(str(tmp_path / "restored.sqlite"))
    try:
        import_file(vouched, tmp_path / "gift.json", vouched=True)
        assert vouched.triples()[0].support == 101
    finally:
        vouched.close()


def test_an_import_adds_one_source_to_what_is_known_here(kb: KnowledgeBase,
                                                         tmp_path: Path) -> None:
    two_people_coat(kb)
    path = tmp_path / "backup.json"
    export_file(kb, path, DAY1)
    target = KnowledgeBase(str(tmp_path / "target.sqlite"))
    try:
        target.teach(Teaching("Ann", FREEZE, COLD, COAT, DAY1))
        import_file(target, path)
        [coat] = target.triples()
        assert coat.support == 2 and coat.support_words == "2 sources: 1 person; imported " \
            "from backup.json"
    finally:
        target.close()


# -- the rate of teaching -----------------------------------------------------------------------

@pytest.fixture
def limited(tmp_path: Path, analyser: SemanticAnalyser,
            extractor: ContextExtractor) -> Conversation:
    kb = KnowledgeBase(str(tmp_path / "limited.sqlite"), trust=TrustPolicy(teachings_per_hour=2))
    return Conversation(LocalMemory(kb), analyser, extractor)


def test_one_speakers_teaching_rate_is_limited_in_words_and_nothing_is_stored(
        limited: Conversation) -> None:
    kb = limited.memory.kb
    limited.meet("Max").script(*MAX_LINES)
    replies = limited.script(*RAIN_LINES)  # the second completes: a step of a triple begun
    assert replies[-1].text == "OK, good to know."
    hungry, weak = limited.script(*HUNGER_LINES[:2])
    assert hungry.acts == ("ask_why",)
    assert weak.acts == ("decline",) and weak.text.startswith(
        "I have learned a lot from you in the last hour, so I will not learn more from you "
        "right now.")
    assert kb.count() == 2
    assert limited.meet("Ben").script(*HUNGER_LINES)[-1].acts == ("learned",)  # others may
    limited.meet("Max", day=2)  # an hour later Max may teach again
    assert limited.script(*FEET_LINES)[-1].acts == ("learned",)
    assert kb.count() == 4


def test_names_typed_at_one_console_share_one_allowance(db_path: str, tmp_path: Path) -> None:
    policy = tmp_path / "trust.yaml"
    policy.write_text("teachings_per_hour: 1\n", encoding="utf-8")
    with Mind(db_path, robot="mall", channel=console_channel("mall"),
              trust=load_policy(policy)) as mind:
        console = Console(mind, "Max", clock=clock(DAY1))
        for line in MAX_LINES:
            console.handle(line)
        console.handle("/user Mia")
        out = [console.handle(line).reply for line in RAIN_LINES[:2]]
        assert out[-1] is not None and out[-1].acts == ("decline",)
        assert len(mind.triples()) == 1


# -- banned and trusted people, review ------------------------------------------------------------

def test_a_banned_persons_teachings_and_thanks_are_not_learned(
        tmp_path: Path, analyser: SemanticAnalyser, extractor: ContextExtractor) -> None:
    kb = KnowledgeBase(str(tmp_path / "b.sqlite"), trust=TrustPolicy.of(
        _policy_file(tmp_path, "banned: [' eve ']\n")))
    talk = Conversation(LocalMemory(kb), analyser, extractor)
    replies = talk.meet("Eve").script(*RAIN_LINES)
    assert replies[1].acts == ("decline",) and replies[1].text == (
        "I am sorry, I cannot learn from you.")
    assert kb.count() == 0
    talk.meet("Max").script(*MAX_LINES)
    suggestion, thanks = talk.meet("Eve", day=2).script("I am freezing.", "Thank you.")
    assert suggestion.acts == ("suggest",) and thanks.acts == ("welcome",)
    assert kb.triples()[0].support == 1


def _policy_file(tmp_path: Path, text: str):  # type: ignore[no-untyped-def]
    from apprentice.knowledge.documents import load
    from apprentice.knowledge.trust import TrustFile

    path = tmp_path / "policy.yaml"
    path.write_text(text, encoding="utf-8")
    return load(TrustFile, path)


def test_review_lists_the_unapproved_newest_first_and_approve_records_who(
        kb: KnowledgeBase, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    policy = tmp_path / "trust.yaml"
    policy.write_text("trusted: [Max]\n", encoding="utf-8")
    kb.teach(Teaching("Max", FREEZE, COLD, COAT, DAY1))
    kb.teach(Teaching("Ann", Concept("rain", "raining"), Concept("wet get", "get wet"),
                      Concept("umbrella take", "take an umbrella"), DAY1))
    kb.teach(Teaching("Bob", FREEZE, COLD, TEA, DAY1 + timedelta(days=1)))
    assert main(["kb", "review", "--trust", str(policy), "--db", kb.url]) == 0
    out = capsys.readouterr().out
    assert out.startswith("2 triples not reviewed")
    rows = [line for line in out.splitlines() if line[:1].isdigit() and "→" in line]
    assert [row.split()[0] for row in rows] == ["3", "2"]  # newest first; Max is trusted
    assert "Bob" in rows[0] and "1 person" in rows[0]
    assert main(["kb", "approve", "3", "--by", "Operator Olga", "--db", kb.url]) == 0
    assert "Approved #3" in capsys.readouterr().out
    assert kb.triple(3).approved_by == "Operator Olga"
    assert review(kb, load_policy(policy)).splitlines()[-1].split()[0] == "2"
    assert "reviewed:  approved by Operator Olga" in show_triple(kb, 3)
    assert "reviewed:  trusted (Max)" in show_triple(kb, 1, trust=load_policy(policy))
    kb.retract(2, DAY1, "wrong")
    assert main(["kb", "approve", "2", "--db", kb.url]) == 1
    assert "retracted" in capsys.readouterr().err
    assert review(kb, load_policy(policy)) == "Nothing is waiting for review.\n"


def test_kb_why_says_how_well_supported(kb: KnowledgeBase) -> None:
    two_people_coat(kb)
    assert "#1 freezing → get cold → wear a coat   (support 2: 2 people)" in why(kb, "freezing")


def test_a_bad_policy_file_is_one_line_naming_the_key(tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "trust.yaml"
    bad.write_text("teachings_per_hour: many\nbaned: [Eve]\n", encoding="utf-8")
    with pytest.raises(TrustFileError, match=r"trust.yaml: baned"):
        load_policy(bad)
    assert main(["kb", "review", "--trust", str(bad), "--db",
                 str(tmp_path / "none.sqlite")]) == 1
    err = capsys.readouterr().err
    assert err.startswith("apprentice: ") and "baned" in err and err.count("\n") == 1


def counted_the_same_way(kb: KnowledgeBase) -> None:
    """The planner's slim rows count support in SQL by the same rule as the records, and the
    rate limit counts a console's names together."""
    lesson = Lesson(FREEZE, COLD, TEA, DAY1, credits=(
        Credit("Eve", "solution", DAY1, channel="console mall 1"),
        *(Credit(p, "confirmation", DAY1, channel="console mall 1") for p in PUPPETS),
        Credit("Ann", "confirmation", DAY1), Credit("Ann", "confirmation", DAY1 + timedelta(1))))
    kb.merge([lesson])
    [full], [slim] = kb.triples(), kb.rule_rows()
    assert full.support == slim.support == 2
    limited = KnowledgeBase(kb.url, channel="console mall 1",
                            trust=TrustPolicy(teachings_per_hour=1))
    try:
        with pytest.raises(Declined, match="limited"):
            limited.teach(Teaching("Mia", Concept("rain", "raining"),
                                   Concept("wet get", "get wet"), None, DAY1))
    finally:
        limited.close()


def test_support_counts_sources_in_sql_as_in_the_records(kb: KnowledgeBase) -> None:
    counted_the_same_way(kb)


def test_support_counts_sources_on_postgresql(pg_url: str) -> None:
    kb = KnowledgeBase(pg_url)
    try:
        counted_the_same_way(kb)
    finally:
        kb.close()
