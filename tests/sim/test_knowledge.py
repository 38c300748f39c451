"""Suggestions from the learned knowledge: wording, shop items, caching, pre-teaching, the mind."""

from __future__ import annotations

from datetime import datetime
from pathlib import Path

import pytest
from examples import MAX_LINES, MAX_REPLIES, TINA_REPLY

from apprentice.actors.body_link import preteach, scenario_mind
from apprentice.knowledge.errors import ScenarioError
from apprentice.knowledge.records import Concept, Credit, TripleRecord
from apprentice.knowledge.store import KnowledgeBase
from apprentice.nlp.lexicon import context_lexicon
from apprentice.nlp.normaliser import Normaliser
from apprentice.nlp.pipeline import load_pipeline
from apprentice.rules.mall.mallmap import load_map
from apprentice.rules.planner import Planner
from apprentice.sim.scenario import SCENARIO_DIR, load_scenario
from apprentice.sim.suggestions import (
    LearnedSuggestions,
    SimClock,
    item_for,
    planner_reasoner,
    suggestion_text,
)

TAUGHT = datetime(2025, 3, 2, 20, 0)
RAIN = TripleRecord(7, Concept("rain", "rain"), Concept("get wet", "get wet"),
                    Concept("take umbrella", "take an umbrella"), ("weather",), TAUGHT,
                    (Credit("Anna", "problem", TAUGHT), Credit("Anna", "solution", TAUGHT)))


@pytest.fixture(scope="module")
def normaliser() -> Normaliser:
    return Normaliser(load_pipeline())


def test_suggestions_are_worded_by_the_dialogues_own_prompt() -> None:
    text = suggestion_text(Concept("cold get", "get cold"), Concept("coat wear", "wear a coat"))
    assert text == TINA_REPLY


@pytest.mark.parametrize(("phrase", "key", "item"), [
    ("take an umbrella", "take umbrella", "umbrella"),
    ("wear a coat", "coat wear", "coat"),
    ("put on boots", "boot on put", "boots"),
    ("drink some tea", "drink tea", None),
])
def test_the_item_comes_from_the_solution_and_the_shops(phrase: str, key: str,
                                                        item: str | None) -> None:
    assert item_for(Concept(key, phrase), load_map()) == item


def test_rain_and_going_out_suggest_the_umbrella_once_per_situation() -> None:
    planner = Planner([RAIN], context_lexicon().exposure)
    learned = LearnedSuggestions(planner_reasoner(planner), load_map(), SimClock())
    rain = {"weather": "rain"}
    found = learned.suggestions_for("Tina", rain, ["going_out"], 10.0)
    assert [(s.person, s.text, s.solution, s.item, s.triple_id) for s in found] == [
        ("Tina", "In order to avoid getting wet, you should take an umbrella.",
         "take an umbrella", "umbrella", 7)]
    assert learned.suggestions_for("Tina", {"weather": "sun"}, ["going_out"], 10.0) == ()
    assert learned.suggestions_for("Tina", rain, [], 10.0) == ()
    solves = learned.solves
    for name in (f"P{i}" for i in range(10)):  # ten people in the same situation: no new solve
        assert learned.suggestions_for(name, rain, ["going_out"], 11.0)[0].person == name
    assert learned.solves == solves
    learned.invalidate()
    learned.suggestions_for("Ben", rain, ["going_out"], 12.0)
    assert learned.solves == solves + 1


def test_preteach_writes_the_knowledge_base_once(tmp_path: Path, normaliser: Normaliser) -> None:
    db = str(tmp_path / "kb.sqlite")
    specs = load_scenario(SCENARIO_DIR / "rainy_exit.yaml").knowledge
    assert preteach(db, specs, normaliser, TAUGHT) == 1
    assert preteach(db, specs, normaliser, TAUGHT) == 0  # a second run adds nothing
    kb = KnowledgeBase(db)
    try:
        [triple] = kb.triples()
    finally:
        kb.close()
    assert (triple.problem.key, triple.cause.key, triple.solution and triple.solution.key) == (
        "rain", "get wet", "take umbrella")
    assert triple.contexts == ("weather",) and triple.taught_by == "Anna"


def test_knowledge_context_is_a_list_of_tags(tmp_path: Path) -> None:
    path = tmp_path / "when.yaml"
    path.write_text("knowledge:\n  - {problem: rain, cause: get wet, context: {weather: rain}}\n")
    with pytest.raises(ScenarioError, match=r"when.yaml: knowledge\[0\].context: .*list of tags"):
        load_scenario(path)


def test_the_mind_link_teaches_and_suggests_through_the_running_mind() -> None:
    """Max teaches through the link's dialogue; the planner actor then suggests it proactively."""
    scenario = load_scenario(SCENARIO_DIR / "freezing_talk.yaml")
    with scenario_mind(scenario) as link:
        assert link.conversation is not None and link.triples() == ()
        replies = [link.conversation.answer("Max", line, 5.0 + i)
                   for i, line in enumerate(MAX_LINES)]
        assert [r.text for r in replies if r] == list(MAX_REPLIES)
        [triple] = link.triples()
        assert triple.taught_by == "Max" and triple.solution is not None
        tina = link.conversation.answer("Tina", "I am freezing.", 30.0)
        assert tina is not None and tina.text == TINA_REPLY
        assert (tina.solution, tina.item) == ("wear a coat", "coat")
        # Max said it is freezing today: someone going out gets the coat without asking.
        found = link.source.suggestions_for("Ben", {"weather": "sun"}, ["going_out"], 40.0)
        assert [s.text for s in found] == [TINA_REPLY]


def test_preteach_merges_as_teaching_does_and_refuses_unreadable_words(
        tmp_path: Path, normaliser: Normaliser) -> None:
    from apprentice.knowledge.entries import ScenarioKnowledge
    from apprentice.knowledge.errors import LanguageError

    db = str(tmp_path / "kb.sqlite")
    rain = {"problem": "It is raining.", "cause": "I will get wet.",
            "solution": "Take an umbrella.", "context": ("weather",)}
    anna, ben = ScenarioKnowledge(**rain, taught_by="Anna"), ScenarioKnowledge(**rain,
                                                                               taught_by="Ben")
    # the same knowledge from a second person is one triple with more support, as in a dialogue
    assert preteach(db, [anna, ben], normaliser, TAUGHT) == 1
    unreadable = ScenarioKnowledge(problem="It is raining.", cause="!!!", taught_by="Anna")
    with pytest.raises(LanguageError, match="cannot read knowledge .*cause: !!!"):
        preteach(db, [ScenarioKnowledge(problem="Hungry.", cause="I faint."), unreadable],
                 normaliser, TAUGHT)
    kb = KnowledgeBase(db)
    try:
        [triple] = kb.triples()  # nothing of the refused entries was taught
    finally:
        kb.close()
    assert triple.support == 2 and [c.person for c in triple.credits] == ["Anna"] * 3 + ["Ben"] * 3
    assert triple.problem.label == "raining"  # the label the language floor made, kept
