"""/save: a recorded conversation replays as a passing suite, whatever day it was recorded on."""

from __future__ import annotations

import argparse
import io
from datetime import datetime
from pathlib import Path

from apprentice.actors.system import Mind
from apprentice.console import Console
from apprentice.knowledge.records import Concept, Teaching
from apprentice.knowledge.store import KnowledgeBase
from apprentice.recorder import Recorder, known_now
from apprentice.suite_command import run_command

SPRING = datetime(2027, 3, 5, 15, 30)  # not the suite clock's day 1


def test_recorded_on_another_day_with_two_teachers_and_support(tmp_path: Path) -> None:
    db, saved = str(tmp_path / "kb.sqlite"), tmp_path / "saved.yaml"
    kb = KnowledgeBase(db)
    freeze, cold = Concept("freeze", "freeze"), Concept("cold get", "get cold")
    # the scarf is older, so only support (Lena's and Tina's) makes the coat the suggestion
    kb.teach(Teaching("Omar", freeze, cold, Concept("scarf wear", "wear a scarf"), SPRING))
    kb.teach(Teaching("Max", freeze, cold, None, SPRING))
    coat = kb.teach(Teaching("Lena", freeze, cold, Concept("coat wear", "wear a coat"), SPRING,
                             parts=("solution",)))
    kb.confirm(coat.id, "Tina", SPRING)
    kb.close()
    with Mind(db) as mind:
        console = Console(mind, "Ben", clock=lambda: SPRING, recorder=Recorder(known_now(mind)))
        suggestion = console.handle("I am freezing.").reply
        explained = console.handle("Why?").reply
        console.handle(f"/save {saved}")
    assert suggestion and suggestion.text.endswith("wear a coat.")  # support 2 beats 1
    assert explained and "Lena told me on 5 March 2027" in explained.text
    out = io.StringIO()
    args = argparse.Namespace(paths=[str(saved)], junit_xml=None, jobs=1, update=False)
    assert run_command(args, out) == 0, out.getvalue()


def test_a_recorded_origin_replays_as_an_origin(tmp_path: Path) -> None:
    db, saved = str(tmp_path / "kb.sqlite"), tmp_path / "saved.yaml"
    kb = KnowledgeBase(db)
    kb.teach(Teaching("Max", Concept("back hurt", "my back hurts", "state"),
                      Concept("bag carry heavy", "carry heavy bags"),
                      Concept("trolley use", "use a trolley"), SPRING, relation="origin"))
    kb.close()
    with Mind(db) as mind:
        console = Console(mind, "Ben", clock=lambda: SPRING, recorder=Recorder(known_now(mind)))
        suggestion = console.handle("My back hurts.").reply
        console.handle(f"/save {saved}")
    assert suggestion and suggestion.text == ("If it comes from carrying heavy bags, you should "
                                              "use a trolley.")
    assert "relation: origin" in saved.read_text()
    out = io.StringIO()
    args = argparse.Namespace(paths=[str(saved)], junit_xml=None, jobs=1, update=False)
    assert run_command(args, out) == 0, out.getvalue()
