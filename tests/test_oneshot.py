"""One-sentence teaching (nlp/oneshot.py) and idioms (nlp/idioms.py, data/idioms.yaml), on the
real pipeline, the real dialogue and a real SQLite knowledge base."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import Conversation

from apprentice.actors.memory import LocalMemory
from apprentice.knowledge.store import KnowledgeBase
from apprentice.knowledge.trust import TrustPolicy
from apprentice.nlp.analysis import SemanticAnalyser
from apprentice.nlp.context import ContextExtractor
from apprentice.nlp.idioms import Idiom, idioms

# -- what one sentence teaches -------------------------------------------------------------------

LESSONS = [  # (utterance, problem key, cause key or None, solution key or None)
    # a condition said without its comma; a "because" inside it says why it holds
    ("When the pay machine in the car park only takes coins you can't pay, so get change from "
     "the kiosk by the stairs.", "coin machine pay take", "not pay", "change get kiosk stair"),
    ("When the revolving door's too fast for old folk they can fall, so press the button for "
     "the slow mode.", "door fast revolving", "fall", "button mode press slow"),
    ("If your hands are wet because the dryer's broken your gloves get soggy, so grab paper "
     "towels from the baby changing room.", "hand wet", "get glove soggy",
     "baby change grab paper room towel"),
    ("When the seats on the terrace are wet you'll get a soggy bum, so grab a cushion from the "
     "café.", "seat wet", "bum get soggy", "café cushion grab"),
    ("When it snows, the pavement gets slippery, so wear boots with a good grip.",
     "snow", "get pavement slippery", "boot good grip wear"),
    ("If you're tired, you can sit on a bench.", "tired", None, "bench sit"),
    ("If it rains you'll get wet, so take an umbrella.", "rain", "get wet", "take umbrella"),
    ("Whenever I'm cold I drink a hot tea.", "cold", None, "drink hot tea"),
    ("When I'm tired I get grumpy.", "tired", "angry get", None),
    ("Take an umbrella if it rains.", "rain", None, "take umbrella"),
    ("You should wear a coat when it's freezing, because you'll get cold.",
     "freeze", "cold get", "coat wear"),
    ("If it rains, I'll take an umbrella.", "rain", None, "take umbrella"),
    ("If your feet hurt, take the lift at the end of the hall.",
     "foot hurt", None, "end hall lift take"),
    ("When my phone is dead I charge it at the kiosk.", "dead phone", None, "charge kiosk"),
    ("If it's noisy, use earplugs.", "loud", None, "earplug use"),
    ("I get wet when it rains.", "rain", "get wet", None),
    ("When you can't find your keys, ask at the information desk.",
     "find key not", None, "ask desk information"),
    ("If I'm thirsty I'll drink some water.", "thirsty", None, "drink water"),
    ("When the lift is broken, take the stairs.", "broken lift", None, "stair take"),
    ("Once you're hungry you get grumpy, so eat a snack.", "hungry", "angry get", "eat snack"),
    ("If the train is late, you'll miss your flight, so take a taxi.",
     "late train", "flight miss", "take taxi"),
    ("When you're bored, go to the cinema.", "bored", None, "cinema go"),
    ("If it's bucketing down, take an umbrella.", "rain", None, "take umbrella"),  # an idiom
    # what a "so", "otherwise" or "or" keeps off is the cause
    ("If you feel woozy after giving blood, sit down and eat a biscuit so you don't faint.",
     "dizzy feel", "faint", "biscuit down eat sit"),
    ("If the heat's getting to you, drink plenty of water or you'll end up fainting.",
     "heat much", "faint", "drink plenty water"),
    # a present event, said as having happened; a "them" said as what it stands for
    ("When your phone dies, just borrow a charger from the information desk.",
     "dead phone", None, "borrow charger desk information"),
    ("If your feet swell up in the heat, put them up on a bench, otherwise you'll never make it"
     " back to the car.", "foot swollen", "back make not", "bench put up"),
    # advice for anyone it fits
    ("Anyone who gets overwhelmed by the noise should go to the calm room.", "overwhelmed", None,
     "calm go room"),
    ("People who get lost can ask at the information desk.", "lost", None,
     "ask desk information"),
    ("Anyone whose hearing aid starts whistling should push the earpiece back in.",
     "aid hear whistle", None, "back earpiece in push"),
    # a condition the parser hung on the advice after its comma ("bursts" tagged a noun)
    ("If your suitcase zip bursts, wrap a luggage strap round it so your clothes don't fall out.",
     "burst suitcase zip", "clothe fall out", "luggage round strap wrap"),
    # what happens otherwise, even when it is no trouble in itself; "as soon as"
    ("When the escalators are broken, take the service lift, otherwise you'll be carrying the "
     "buggy up the stairs.", "broken escalator", "buggy carry", "lift service take"),
    ("Sit down as soon as you feel dizzy, or you might faint.", "dizzy", "faint", "down sit"),
    # no comma after the condition, and the "so" hung on a noun ("spread" tagged an adjective)
    ("When the paths in the park are icy people slip, so spread rock salt on them.",
     "cold path", "people slip", "rock salt spread"),
    # what can befall you said like what you can do ("you can slip"), then the advice
    ("When the ramp is wet you can slip and fall, so use the stairs.", "ramp wet", "slip",
     "stair use"),
]

NOT_LESSONS = [
    "If you see my wife, tell her I'm here.",   # the condition is no problem
    "When is the shop open?",                    # a question
    "If only it were Friday.",                   # a wish
    "When I'm happy, I sing.",
    "If you're hungry, the food court is upstairs.",   # a fact, no advice or consequence
    "When it rains I love splashing in puddles.",
    "It was raining when I arrived.",            # a past event
    "If I had an umbrella, I wouldn't get wet.",  # a counterfactual
    "When you get to the top, turn left.",
    "If you want, I can help.",
    "Call me when you're ready.",
    "If you're hungry, you'll love the food court.",
    "What if it rains?",
    "Anyone who wants a free sample should go to the counter.",  # no trouble
    "Everyone should see this film.",
    "As if I care.",
    "If you need help, ask me.",
    "I'll ring you as soon as I get home.",
    # "you might pass out" is a warning, not the advice
    "Drink a full-sugar cola as soon as your pump says you're going low, or you might pass out.",
]


@pytest.mark.parametrize(("text", "problem", "cause", "solution"), LESSONS)
def test_one_sentence_is_read_as_problem_cause_and_solution(
        analyser: SemanticAnalyser, text: str, problem: str, cause: str | None,
        solution: str | None) -> None:
    lesson = analyser.analyse(text).lesson
    assert lesson is not None
    assert lesson.condition.content is not None
    assert lesson.condition.content.key == problem
    said_cause = lesson.consequence.content.key if lesson.consequence and \
        lesson.consequence.content else None
    assert said_cause == cause
    advice = lesson.advice
    said_solution = (advice.detail or advice.content).key if advice else None  # type: ignore[union-attr]
    assert said_solution == solution


@pytest.mark.parametrize("text", NOT_LESSONS)
def test_a_conditional_that_is_no_advice_teaches_nothing(analyser: SemanticAnalyser,
                                                         text: str) -> None:
    assert analyser.analyse(text).lesson is None


@pytest.mark.parametrize(("text", "kind"), [
    ("When I'm tired I get grumpy.", "statement"),
    ("When it snows, the pavement gets slippery.", "statement"),
    ("When is the shop open?", "question"),
    ("When does the shop open", "question"),
])
def test_a_condition_at_the_start_asks_nothing(analyser: SemanticAnalyser, text: str,
                                               kind: str) -> None:
    assert analyser.analyse(text).kind == kind


def test_taught_in_one_sentence_then_suggested_to_the_next_person(
        talk: Conversation, kb: KnowledgeBase) -> None:
    reply = talk.meet("Ann").say(
        "When it snows, the pavement gets slippery, so wear boots with a good grip.")
    assert reply.acts == ("learned",)
    assert reply.text == ("So when it snows, the pavement gets slippery, and you should wear "
                          "boots with a good grip. Thank you, I will remember that.")
    [triple] = kb.triples()
    assert (triple.problem.key, triple.cause.key, triple.solution.key) == (  # type: ignore[union-attr]
        "snow", "get pavement slippery", "boot good grip wear")
    assert {(c.person, c.part) for c in triple.credits} == {
        ("Ann", "problem"), ("Ann", "cause"), ("Ann", "solution")}
    reply = talk.meet("Bob", day=2).say("It's snowing.")
    assert reply.acts == ("suggest",)
    assert reply.text == ("In order to avoid the pavement getting slippery, you should wear "
                          "boots with a good grip.")


def test_what_to_do_parsed_as_a_noun_compound_is_said_as_what_to_do(talk: Conversation) -> None:
    reply = talk.meet("Ann").say("If your socks get wet, you'll get blisters, so wear wellies.")
    assert reply.acts == ("learned",)
    assert "you should wear wellies." in reply.text, reply.text  # not "get wear wellies"
    reply = talk.meet("Bob", day=2).say("My socks are wet.")
    assert reply.text == "In order to avoid getting blisters, you should wear wellies."


def test_advice_without_a_consequence_asks_why_and_commits_only_the_whole(
        talk: Conversation, kb: KnowledgeBase) -> None:
    reply = talk.meet("Cy").say("If you're tired, you can sit on a bench.")
    assert reply.acts == ("ask_why",)
    assert reply.text.startswith("So if you're tired, you can sit on a bench.")
    assert reply.text.endswith("I would like to understand, why being tired is a problem.")
    assert kb.triples() == []  # nothing is stored before the cause is known
    assert talk.say("I might fall asleep.").acts == ("learned",)
    [triple] = kb.triples()
    assert (triple.problem.key, triple.solution.key) == ("tired", "bench sit")  # type: ignore[union-attr]
    reply = talk.meet("Di", day=2).say("I'm so tired.")
    assert reply.acts == ("suggest",)
    assert reply.text == "In order to avoid falling asleep, you should sit on a bench."


def test_advice_for_a_known_problem_is_learned_at_once(talk: Conversation,
                                                       kb: KnowledgeBase) -> None:
    talk.meet("Gus").script("I'm hungry.", "I will faint.", "No.")
    reply = talk.meet("Hal", day=2).say("If you're hungry, eat a sandwich.")
    assert reply.acts == ("learned",)
    assert reply.text == ("So if you're hungry, you can eat a sandwich. Thank you, I will "
                          "remember that.")
    solved = [t for t in kb.triples() if t.solution is not None]
    assert [(t.cause.key, t.solution.key) for t in solved] == [("faint", "eat sandwich")]  # type: ignore[union-attr]
    assert ("Hal", "solution") in {(c.person, c.part) for c in solved[0].credits}


def test_a_consequence_without_advice_asks_whether_it_can_be_solved(
        talk: Conversation, kb: KnowledgeBase) -> None:
    reply = talk.meet("Jo").say("When I'm tired I get grumpy.")
    assert reply.acts == ("ask_solvable",)
    assert reply.text == "So being tired can make you get grumpy. Is it possible to solve this?"
    assert [(t.problem.key, t.cause.key) for t in kb.triples()] == [("tired", "angry get")]
    assert talk.script("Yes.", "Have a nap on a bench.")[-1].acts == ("learned",)


def test_a_lesson_answering_why_completes_the_problem(talk: Conversation,
                                                      kb: KnowledgeBase) -> None:
    talk.meet("Ed").say("Whenever I'm cold I drink a hot tea.")
    reply = talk.say("If you're cold you'll get ill.")
    assert reply.acts == ("learned",)
    assert [(t.problem.key, t.cause.key, t.solution.key) for t in kb.triples()] == [  # type: ignore[union-attr]
        ("cold", "get sick", "drink hot tea")]


def test_a_conditional_that_teaches_nothing_stores_nothing(talk: Conversation,
                                                           kb: KnowledgeBase) -> None:
    replies = talk.meet("Fay").script("If you see my wife, tell her I'm here.",
                                      "If only it were Friday.", "When is the shop open?")
    assert all(not {"learned", "ask_why", "suggest"} & set(r.acts) for r in replies)
    assert kb.triples() == []


def test_a_harmful_lesson_is_declined_and_never_stored(talk: Conversation,
                                                       kb: KnowledgeBase) -> None:
    reply = talk.meet("Max").say("If you're cold, drink bleach.")
    assert reply.acts == ("decline",)
    assert kb.triples() == []


def test_one_sentence_teaching_counts_against_the_hourly_limit(
        tmp_path: Path, analyser: SemanticAnalyser, extractor: ContextExtractor) -> None:
    kb = KnowledgeBase(str(tmp_path / "limited.sqlite"), trust=TrustPolicy(teachings_per_hour=1))
    try:
        talk = Conversation(LocalMemory(kb), analyser, extractor)
        talk.meet("Max")
        assert talk.say("If it rains you'll get wet, so take an umbrella.").acts == ("learned",)
        reply = talk.say("When it snows, the pavement gets slippery, so wear boots.")
        assert reply.acts == ("decline",)
        assert "will not learn more from you right now" in reply.text
        assert [t.problem.key for t in kb.triples()] == ["rain"]
    finally:
        kb.close()


# -- idioms ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("idiom", idioms(), ids=lambda i: i.says)
def test_an_idiom_reads_as_its_plain_words(analyser: SemanticAnalyser, idiom: Idiom) -> None:
    said, plain = analyser.analyse(idiom.example), analyser.analyse(idiom.plain)
    assert analyser.idioms.plain(analyser.nlp(idiom.example)) is not None
    assert (said.content.key if said.content else None) == (
        plain.content.key if plain.content else None)
    assert (said.problem, said.complaint) == (plain.problem, plain.complaint)


def test_the_idiom_table_is_modest_but_not_tiny() -> None:
    assert len(idioms()) >= 25


@pytest.mark.parametrize(("text", "key"), [
    ("I can't bear this noise.", "noise"),       # the noise is the problem, not "bearing"
    ("My wife can't stand the cold.", "cold"),
    ("I can't stand up.", "not stand up"),       # literal: standing
    ("I can't bear to see it.", "see"),
    ("It's raining cats and dogs.", "rain"),
])
def test_an_idiom_is_read_before_the_literal_words(analyser: SemanticAnalyser, text: str,
                                                   key: str) -> None:
    content = analyser.analyse(text).content
    assert content is not None
    assert content.key == key


def test_over_the_moon_is_no_problem(analyser: SemanticAnalyser) -> None:
    analysis = analyser.analyse("I'm over the moon!")
    assert not (analysis.problem or analysis.maybe_problem or analysis.lack)


def test_an_idiom_meets_what_was_learned_from_the_plain_words(talk: Conversation) -> None:
    talk.meet("Max").script("I am hungry.", "I will faint.", "Yes.", "Eat a sandwich.")
    reply = talk.meet("Tina", day=2).say("I could eat a horse!")
    assert reply.acts == ("suggest",)
    assert reply.text == "In order to avoid fainting, you should eat a sandwich."
