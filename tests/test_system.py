"""The whole actor system: real actors, spaCy, SQLite and clingo, as the console uses them."""

from __future__ import annotations

import gc
import io
import signal
import sqlite3
import sys
import threading
from collections.abc import Iterator
from datetime import datetime, timedelta

import pykka
import pytest
from examples import MAX_LINES, MAX_REPLIES, RAIN_LINES, TINA_REPLY

from apprentice.actors import shell
from apprentice.actors.messages import Ping
from apprentice.actors.shell import Shell, Tracer, stop_every_actor
from apprentice.actors.system import Mind
from apprentice.knowledge.records import Concept, Teaching
from apprentice.knowledge.store import KnowledgeBase

DAY1 = datetime(2026, 12, 14, 9)


@pytest.fixture
def mind(db_path: str) -> Iterator[Mind]:
    with Mind(db_path) as running:
        yield running
    assert pykka.ActorRegistry.get_all() == []


def say_all(mind: Mind, person: str, lines: tuple[str, ...], day: int = 1) -> list[str]:
    mind.meet(person)
    at = DAY1 + timedelta(days=day - 1)
    return [mind.hear(line, at + timedelta(seconds=i)).text for i, line in enumerate(lines)]


def test_both_example_conversations_verbatim(mind: Mind) -> None:
    assert say_all(mind, "Max", MAX_LINES) == list(MAX_REPLIES)
    assert say_all(mind, "Tina", ("I am freezing.", "Thank you."), day=2) == [
        TINA_REPLY, "You're welcome."]
    [triple] = mind.triples()
    assert triple.support == 2


def test_rain_scenario_through_the_actors(mind: Mind) -> None:
    say_all(mind, "Anna", RAIN_LINES)
    mind.perceive("weather", "raining")
    assert say_all(mind, "Tina", ("I'm going out.",), day=2) == [
        "In order to avoid getting wet, you should take an umbrella."]
    mind.perceive("weather", "sunny")
    [sunny] = say_all(mind, "Tom", ("I'm going out.",), day=3)
    assert "umbrella" not in sunny


def test_a_database_error_is_reported_in_words_and_the_talk_goes_on(mind: Mind,
                                                                     db_path: str) -> None:
    say_all(mind, "Max", MAX_LINES[:4])
    with sqlite3.connect(db_path) as raw:
        raw.execute("ALTER TABLE concept RENAME TO concept_away")
    reply = mind.hear("Yes.", DAY1)
    assert reply.text == "How?"
    failed = mind.hear("By wearing a coat.", DAY1)
    assert "apologize" in failed.acts and "sorry" in failed.text.lower()
    assert "Traceback" not in failed.text
    with sqlite3.connect(db_path) as raw:
        raw.execute("ALTER TABLE concept_away RENAME TO concept")
    # the dialogue kept its place: the same answer is learned now
    assert mind.hear("By wearing a coat.", DAY1).text == "OK, good to know."
    assert mind.hear("Hello", DAY1).acts == ("chat",)


def test_trace_prints_messages_between_actors(db_path: str) -> None:
    stream = io.StringIO()
    Tracer.stream = stream
    try:
        with Mind(db_path, trace=True) as mind:
            mind.meet("Max")
            mind.hear("It is freezing.", DAY1)
    finally:
        Tracer.enabled = False
    out = stream.getvalue()
    for line in ("→ dialogue: Hear(", "→ semantic-analyser: Understand(",
                 "→ log: Log(", "→ planner: Reason("):
        assert line in out


def test_knowledge_persists_across_restarts(db_path: str) -> None:
    with Mind(db_path) as first:
        say_all(first, "Max", MAX_LINES)
    with Mind(db_path) as second:
        assert say_all(second, "Tina", ("I am freezing.",), day=2) == [TINA_REPLY]


def test_a_restarted_mind_reasons_with_what_the_database_holds(db_path: str) -> None:
    with Mind(db_path) as first:
        say_all(first, "Max", MAX_LINES)
        say_all(first, "Anna", RAIN_LINES)
    with Mind(db_path) as second:  # indexed from rows: records are made when asked for
        stored = second.triples()
        assert second.known_ids() == {t.id for t in stored} and len(stored) == 2
        assert [(t.id, t.problem, t.cause, t.solution, t.contexts, t.created_at, t.support)
                for t in second.known()] == [
            (t.id, t.problem, t.cause, t.solution, t.contexts, t.created_at, t.support)
            for t in stored]


def test_the_index_built_after_start_up_serves_the_first_turns_and_then_steps_aside(
        db_path: str) -> None:
    # Start-up answers before the planner's index is built; a turn that needs it waits for
    # it, a lesson taught meanwhile is not lost, and once it is built the interpreter switches
    # threads and collects cycles as before.
    with Mind(db_path) as first:
        say_all(first, "Max", MAX_LINES)
    interval, collecting = sys.getswitchinterval(), gc.isenabled()
    with Mind(db_path) as second:
        second.meet("Anna")  # a lesson told to the planner before its index exists
        second.hear("It is raining.", DAY1)
        second.hear("I will get wet.", DAY1)
        second.hear("Yes.", DAY1)
        assert second.hear("By taking an umbrella.", DAY1).text == "OK, good to know."
        assert say_all(second, "Tina", ("I am freezing.",), day=2) == [TINA_REPLY]
        assert len(second.known_ids()) == 2
        assert (sys.getswitchinterval(), gc.isenabled()) == (interval, collecting)


def test_thanks_for_the_bodys_suggestion_confirm_it(mind: Mind) -> None:
    say_all(mind, "Anna", RAIN_LINES)
    [triple] = mind.triples()
    mind.meet("Tina")
    assert mind.suggested(triple.id, DAY1)  # the body said the umbrella suggestion
    assert mind.hear("Oh, thank you!", DAY1).acts == ("welcome",)
    assert mind.triples()[0].support == 2
    mind.meet("Tom")
    assert not mind.suggested(999, DAY1)  # an unknown triple is not adopted
    assert mind.hear("Why?", DAY1).acts == ("chat",)


def test_two_people_taking_turns_keep_their_conversations(mind: Mind) -> None:
    mind.meet("Max")
    assert mind.hear("It is freezing.", DAY1).acts == ("ask_why",)
    mind.meet("Tina", resume=True)
    assert mind.hear("Hello!", DAY1).acts == ("chat",)
    mind.meet("Max", resume=True)  # Max goes on where he was: this is his cause
    assert mind.hear("I will get cold.", DAY1).acts == ("ask_solvable",)
    mind.meet("Max")  # without resume, a new conversation
    assert mind.hear("Yes.", DAY1).acts == ("chat",)


def test_a_new_conversation_sees_what_another_process_changed(mind: Mind, db_path: str) -> None:
    say_all(mind, "Max", MAX_LINES)
    other = KnowledgeBase(db_path)  # e.g. `apprentice kb forget 1` in another terminal
    other.retract(mind.triples()[0].id, DAY1, "wrong")
    [reply] = say_all(mind, "Tina", ("I am freezing.",), day=2)
    assert reply.startswith("I have no solution for this")  # the coat is forgotten
    other.teach(Teaching("Anna", Concept("rain", "rain"), Concept("get wet", "get wet"),
                         Concept("take umbrella", "take an umbrella"), DAY1))
    other.close()
    mind.perceive("weather", "rain")
    [umbrella] = say_all(mind, "Tom", ("I'm going out.",), day=2)
    assert umbrella.endswith("take an umbrella.")


def test_many_visitors_at_once_never_cross_wires(mind: Mind) -> None:
    # Each visitor complains about something else; every reply must belong to its own script.
    scripts = {f"Visitor{i}": (topic, f"why {'' if topic[-3:] == 'ing' else 'being '}{topic} is")
               for i, topic in enumerate(["freezing", "raining", "hungry", "tired", "bored",
                                          "thirsty"])}
    sentences = {"freezing": "It is freezing.", "raining": "It is raining.",
                 "hungry": "I am hungry.", "tired": "I am tired.", "bored": "I am bored.",
                 "thirsty": "I am thirsty."}
    replies: dict[str, list[str]] = {}

    def visit(person: str) -> None:
        conversation = mind.talk(person)
        topic, _ = scripts[person]
        replies[person] = [conversation.hear(line, DAY1).text
                           for line in ("It is so Annoying.", "Yes.", sentences[topic])]

    threads = [threading.Thread(target=visit, args=(p,)) for p in scripts]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=120)
    for person, (topic, question) in scripts.items():
        bothered, problem, why = replies[person]
        assert (bothered, problem) == ("Is something bothering you?", "So what is the problem?")
        assert question in why and all(f" {t} " not in why for t in sentences if t != topic)


class StartedUnderCtrlC(Shell):
    """An actor Ctrl-C reaches inside pykka's start: registered, its thread not yet started."""

    def _start_actor_loop(self) -> None:
        signal.raise_signal(signal.SIGINT)
        super()._start_actor_loop()


def test_ctrl_c_inside_an_actors_start_comes_once_the_actor_runs() -> None:
    with pytest.raises(KeyboardInterrupt):
        StartedUnderCtrlC.start()
    (ref,) = pykka.ActorRegistry.get_by_class(StartedUnderCtrlC)
    try:
        assert ref.ask(Ping(), timeout=30) is True  # it runs: its stop will be answered
    finally:
        stop_every_actor()
    assert pykka.ActorRegistry.get_all() == []


def test_stopping_gives_up_on_an_actor_without_a_thread(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(shell, "STOP_SECONDS", 0.2)
    never_started = StartedUnderCtrlC()
    pykka.ActorRegistry.register(never_started.actor_ref)  # what Ctrl-C used to leave
    stopping = threading.Thread(target=stop_every_actor)
    stopping.start()
    stopping.join(timeout=60)
    assert not stopping.is_alive()
    assert pykka.ActorRegistry.get_all() == []


def test_ended_and_idle_conversations_stop_their_actors(db_path: str) -> None:
    before = threading.active_count()
    with Mind(db_path, idle_seconds=0.0) as mind:
        started = threading.active_count()
        for i in range(30):
            mind.meet(f"Visitor{i}")  # each newcomer ends the conversations left idle
            mind.hear("Hello.", DAY1)
        assert mind.open_conversations == 1  # only the current visitor's
        assert threading.active_count() <= started + 1
        mind.end("Visitor29")
        assert mind.open_conversations == 0
        assert mind.person is not None  # the console's current person stays named...
        with pytest.raises(pykka.ActorDeadError):  # ...but its ended conversation is over
            mind.hear("Hello?", DAY1)
    assert threading.active_count() <= before


def test_a_conversation_resumes_where_it_was(mind: Mind) -> None:
    max_talk = mind.talk("Max")
    assert max_talk.hear("It is so Annoying.", DAY1).text == "Is something bothering you?"
    mind.talk("Tina").hear("Hello.", DAY1)
    assert mind.talk("Max") is max_talk
    assert max_talk.hear("Yes.", DAY1).text == "So what is the problem?"


def test_hostile_characters_are_cleaned_before_anything_is_logged(mind: Mind,
                                                                   db_path: str) -> None:
    mind.meet("Mal\x00lory\u202e")
    reply = mind.hear("It is \x00freez\udcffing\x1b[2J", DAY1)
    assert reply.text and "\x00" not in reply.text
    with sqlite3.connect(db_path) as raw:
        logged = [row[0] for row in raw.execute("SELECT text FROM log_entry")]
        names = [row[0] for row in raw.execute("SELECT name FROM person")]
    assert names == ["Mallory"]
    assert logged and all("\x00" not in t and "\x1b" not in t for t in logged)
