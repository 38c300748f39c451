"""Why-answers that say where a problem came from (its origin) or what it leads to (its
consequence): the classification on the real pipeline, storage, export, ASP and the words."""

from __future__ import annotations

import json
from datetime import datetime
from pathlib import Path

import pytest

from apprentice.knowledge.graph import build_graph
from apprentice.knowledge.records import CONSEQUENCE, ORIGIN, Concept, Teaching
from apprentice.knowledge.store import KnowledgeBase
from apprentice.knowledge.transfer import export_file, import_file
from apprentice.nlp.analysis import SemanticAnalyser
from apprentice.nlp.fit import another_problem, cause_relation, fits_cause
from apprentice.presentation.formats import render
from apprentice.rules.reasoner import Reasoner, RuleBook
from apprentice.rules.schema import Exposure, Situation, triple_facts

AT = datetime(2026, 12, 14, 9)
BACK = Concept("back hurt", "my back hurts", "state")
BAGS = Concept("bag carry heavy", "carry heavy bags")
TROLLEY = Concept("trolley use", "use a trolley")


ORIGINS = """I carried heavy bags. | I've been walking all day. | From carrying all the shopping.
I think I'm allergic to the glue they used. | The last guy never put it back on charge.
A rabbit bit him at the petting farm last summer. | the toddler sat on them in the car
It is the steam coming off the hot broth. | It's the music playing so loud.
These new boots aren't broken in yet. | The lift isn't fixed yet.
It's hot in here with all the heaters blasting. | It's from walking round all day.
There's a wedding party going on in the room next door. | Cos of these new shoes.
Forgot to charge it last night, didn't I. | That's because of the heavy bags.
Because I slept badly. | After all this walking. | I didn't sleep last night.
I had to stand for hours. | I was out in the rain all day. | Because of the heavy bags.
I lifted a heavy box yesterday. | I couldn't sleep last night. | I sat at my desk all day.
Well, I ate something bad at lunch. | I have been sitting on the train since six.
From the cold. | We walked all the way from the station. | Because the heating is off.
Because it's raining outside. | I forgot to charge it last night.
It must have fallen out of my pocket. | I might have left it on the bus.
They've only got one till open. | She's teething, poor thing. | He's got a temperature.
I think my ticket got wet and the machine can't read it. | My phone got wet in the rain.
because of the new washing powder I think | it's all the flashing lights in the arcade
I'm pregnant and I've been on my feet all day | it's the new washing powder
all them perfume testers, the smell's really strong | We got split up when the crowd surged.
I keep knocking it on the door frame. | We put too much butter in.
They brew it really strong here. | It's ten years old and I've never serviced it.
Slept funny on a hotel pillow. | It's roasting in this shopping centre.
He's been up since five o'clock this morning. | It's cheap paper, it's far too thin.
They're too small. | Some kid's been mashing all the buttons.
It's one of them cheap paperbacks.
It's made of cheap scratchy wool.
It must've fallen out of my pocket when I got my keys out.
It's an old machine that doesn't do contactless.
Because I've got the wide one with the child seat. | Everyone's panic-buying before Christmas.
It sits by the back door where the wind gets in. | It's twenty years old, the motor's worn.
There's no extractor fan so it gets steamy."""
CONSEQUENCES = """I will get cold. | I can't get home. | Because I'll be late. | I might get ill.
I nearly keeled over in the car park. | I almost fell down the stairs.
I won't catch my flight. | My hands are numb. | I'm going to miss my bus. | I would faint.
I can't carry my bags. | I got soaked. | My feet got wet. | I've got no umbrella.
Then I'll be grumpy all day. | Because I have to walk home. | Because I'm cold.
Because my feet get wet. | Because the shop will close. | He gets really grumpy.
The film starts in five minutes. | the little ones get trampled | I keep tripping over.
They're a present and they'll look a right mess. | I end up overpaying.
I'll end up with a blister. | That's a problem because I can't hear the music.
The gingerbread roof keeps collapsing. | The ball goes everywhere except the hole."""


def _said(texts: str, relation: str) -> list[tuple[str, str]]:
    return [(t.strip(), relation) for t in texts.replace("\n", " | ").split(" | ")]


@pytest.mark.parametrize(("text", "relation"),
                         _said(ORIGINS, ORIGIN) + _said(CONSEQUENCES, CONSEQUENCE))
def test_what_happened_before_is_an_origin_what_follows_a_consequence(
        analyser: SemanticAnalyser, text: str, relation: str) -> None:
    a = analyser.analyse(text)
    assert fits_cause(a)
    assert cause_relation(a) == relation


@pytest.mark.parametrize("text", [
    "My feet hurt after all this walking.",
    "I'm exhausted from all the walking.",
    "My head hurts after the loud music.",
    "I am soaked from the rain.",
])
def test_another_problem_with_its_own_origin_is_no_cause(analyser: SemanticAnalyser,
                                                         text: str) -> None:
    a = analyser.analyse(text)
    assert another_problem(a) and not fits_cause(a)
    assert a.came_from is not None


def test_a_time_after_from_is_no_origin(analyser: SemanticAnalyser) -> None:
    """ "for a while", "after a minute" only say when: no origin of its own."""
    assert analyser.analyse("My back hurts after a while.").came_from is None


def _teach(kb: KnowledgeBase, relation: str, person: str = "Max") -> int:
    return kb.teach(Teaching(person, BACK, BAGS, TROLLEY, AT, relation=relation)).id


def test_an_origin_and_a_consequence_of_the_same_pair_are_two_triples(
        kb: KnowledgeBase) -> None:
    first, second = _teach(kb, ORIGIN), _teach(kb, CONSEQUENCE, "Ann")
    assert first != second
    relations = {t.id: t.relation for t in kb.triples()}
    assert relations == {first: ORIGIN, second: CONSEQUENCE}
    assert {t.relation for t in kb.rule_rows()} == {ORIGIN, CONSEQUENCE}
    assert _teach(kb, ORIGIN, "Bob") == first  # taught again: support, not a new triple
    assert kb.triple(first).support == 2


def test_export_keeps_the_relation_and_old_files_read_as_consequences(
        kb: KnowledgeBase, tmp_path: Path) -> None:
    _teach(kb, ORIGIN)
    path = tmp_path / "export.json"
    export_file(kb, path, AT)
    data = json.loads(path.read_text())
    assert data["triples"][0]["relation"] == ORIGIN
    other = KnowledgeBase(str(tmp_path / "other.sqlite"))
    try:
        import_file(other, path)
        assert [t.relation for t in other.triples()] == [ORIGIN]
        del data["triples"][0]["relation"]  # a file from before relations were kept
        old = tmp_path / "old.json"
        old.write_text(json.dumps(data))
        third = KnowledgeBase(str(tmp_path / "third.sqlite"))
        try:
            import_file(third, old)
            assert [t.relation for t in third.triples()] == [CONSEQUENCE]
        finally:
            third.close()
    finally:
        other.close()


def test_the_graph_labels_an_origin_edge(kb: KnowledgeBase) -> None:
    _teach(kb, ORIGIN)
    graph = build_graph(kb.triples())
    [edge] = [d for _u, _v, d in graph.edges(data=True) if d["kind"] == "causes"]
    assert edge["relation"] == ORIGIN and edge["label"] == "comes from"


def test_asp_says_comes_from_and_suggests_the_origin_one_link_away(kb: KnowledgeBase) -> None:
    triple = kb.triple(_teach(kb, ORIGIN))
    names = {f.name for f in triple_facts(triple)}
    assert "comes_from" in names and "leads_to" not in names
    reasoner = Reasoner(RuleBook(kb.rule_rows()), Exposure())
    reasoning = reasoner.reason(Situation("Tina", said=(("back hurt", True),)), explain=True)
    assert reasoning.suggestion is not None
    assert reasoning.suggestion.triple.id == triple.id and reasoning.suggestion.depth == 1
    assert [link.triple.id for link in reasoning.chain] == [triple.id]


def test_no_chain_goes_on_from_an_origin(kb: KnowledgeBase,
                                         caplog: pytest.LogCaptureFixture) -> None:
    """Where a problem came from is no risk that leads further: back hurt <- carry heavy bags,
    and carrying heavy bags leads to tired arms, does not make tired arms a risk of a sore back
    (and retrieval agrees with the encoding: it does not offer the rest for tired arms)."""
    kb.teach(Teaching("Max", BACK, BAGS, None, AT, relation=ORIGIN))
    arms = Concept("arm tired", "tired arms", "state")
    kb.teach(Teaching("Ann", BAGS, arms, Concept("rest", "rest"), AT))
    reasoner = Reasoner(RuleBook(kb.rule_rows()), Exposure())
    reasoning = reasoner.reason(Situation("Tina", said=(("back hurt", True),)))
    assert reasoning.suggestion is None
    assert [t.relation for t in reasoning.unsolved] == [ORIGIN]
    assert "was not chosen" not in caplog.text


def test_every_picture_of_the_graph_shows_an_origin(kb: KnowledgeBase) -> None:
    """Origins beside chains, and an origin's cause that is another origin's problem: the text
    tree shows each triple once (and ends), every format renders."""
    _teach(kb, ORIGIN)
    kb.teach(Teaching("Ann", BAGS, Concept("car not have", "not have a car"), None, AT,
                      relation=ORIGIN))
    kb.teach(Teaching("Bob", BACK, Concept("work not", "not work"), None, AT))
    graph = build_graph(kb.triples())
    text = render(graph, "text")
    assert isinstance(text, str)
    assert "my back hurts ← carry heavy bags → use a trolley" in text
    assert "carry heavy bags ← not have a car" in text
    assert "my back hurts → not work" in text
    assert len([line for line in text.splitlines() if "(" in line and "support" in line]) == 3
    assert 'label="comes from"' in str(render(graph, "dot"))
    for fmt in ("json", "graphml", "gexf", "html"):
        assert render(graph, fmt)


def test_small_talk_is_no_cause(analyser: SemanticAnalyser) -> None:
    assert not fits_cause(analyser.analyse("Lovely weather today, isn't it?"))
    assert not fits_cause(analyser.analyse("what a lovely tree"))  # an exclamation
    assert fits_cause(analyser.analyse("I start eating sweets all the time."))
    # a question back, then a remark that names no one: talk of something else
    assert not fits_cause(analyser.analyse("Have you seen the rugby? Dreadful referee."))
    assert fits_cause(analyser.analyse("Did you see the rain? My shoes are soaked."))
    # a complaint asked as a question is a trouble of its own, no answer to why
    assert not fits_cause(analyser.analyse("Why is the music in here so loud?"))


@pytest.mark.parametrize("text", ["Nice shoes in that window.", "Those lovely flowers there."])
def test_a_remark_on_something_in_view_is_neither_cause_nor_solution(
        analyser: SemanticAnalyser, text: str) -> None:
    from apprentice.nlp.fit import fits_solution

    analysis = analyser.analyse(text)
    assert not fits_cause(analysis) and not fits_solution(analysis)
    assert fits_solution(analyser.analyse("A warm coat."))  # a fragment naming a way still is


def test_a_fact_about_a_kind_of_thing_is_no_cause(analyser: SemanticAnalyser) -> None:
    assert not fits_cause(analyser.analyse("Bananas are yellow."))
    assert fits_cause(analyser.analyse("Trains are always late."))  # a trouble, said in general


@pytest.mark.parametrize(("problem", "text", "relation"), [
    (Concept("confused", "confused", "state", "my wife"),
     "It's her dementia, it gets worse when it's noisy.", ORIGIN),
    (Concept("card not pay station take", "not take my card", "verb", "the pay station"),
     "The chip on my card's all scratched.", ORIGIN),
    (Concept("blind come down not", "not come down", "verb", "the blinds"),
     "The sun's right in my eyes all afternoon.", CONSEQUENCE),
    (Concept("stop suck vacuum", "stop sucking", "verb", "my vacuum"),
     "The seats stay dirty and my customers complain.", CONSEQUENCE),
    (Concept("raman salty", "salty", "state", "the ramen"), "Cook. Too much soy.", ORIGIN),
    (Concept("cry", "crying", "verb", "my son"), "Everyone in the queue is staring at us.",
     CONSEQUENCE),
])
def test_what_it_is_or_what_is_damaged_is_an_origin_what_reaches_one_a_consequence(
        analyser: SemanticAnalyser, problem: Concept, text: str, relation: str) -> None:
    a = analyser.analyse(text)
    assert fits_cause(a) and cause_relation(a, problem) == relation, (text, a)
