"""Problems recognised from structure and the lexical classes derived from WordNet and VADER
(nlp/situations.py), with the real spaCy pipeline; concepts that meet across degree words."""

from __future__ import annotations

import pytest

from apprentice.nlp.analysis import SemanticAnalyser
from apprentice.nlp.lexicon import lexicon
from apprentice.nlp.spelling import correct, respelt


def detected(analyser: SemanticAnalyser, text: str) -> bool:
    analysis = analyser.analyse(text)
    return analysis.problem or analysis.maybe_problem or analysis.lack


@pytest.mark.parametrize("text", [
    "Our pushchair has a puncture.",          # having a mishap (WordNet: puncture < mishap)
    "My cat has fleas.",                      # having parasites
    "My wife has a migraine.",                # having an ailment
    "I think I've been overcharged.",         # a harm, in the passive
    "I've been bitten by a mosquito.",
    "We've been ripped off at the market.",   # a phrasal harm (WordNet rip_off)
    "My husband's wandered off again.",       # astray, and "'s" read as "has"
    "The hamster's escaped.",
    "There's water leaking from the ceiling.",
    "My sandwich is stale.",                  # antonym of a good state (fresh)
    "I feel awful.",                          # VADER valence
    "The traffic is horrendous.",
    "The queue is massive.",                  # excess of a burden
    "The train was horribly overcrowded.",
    "The bus never turned up.",
    "My trolley has a broken wheel.",
])
def test_problems_from_structure(analyser: SemanticAnalyser, text: str) -> None:
    assert detected(analyser, text)


@pytest.mark.parametrize("text", [
    "It's warm and sunny.",                   # a positive word beside a discomfort
    "It's nice and cool in here.",
    "The puppy is so cute.",
    "The storm has passed.",                  # a trouble that eased
    "The queue's gone down.",
    "I dropped by to say hi.",                # a visit, not a drop
    "The shop is huge.",                      # size of what is no burden
    "I'm not hungry any more.",
    "My dog loves the snow.",
    "The kids ran off to play.",              # gone on purpose, not astray
    "My husband went off to get the car.",
])
def test_looks_like_a_problem_but_is_none(analyser: SemanticAnalyser, text: str) -> None:
    assert not detected(analyser, text)


@pytest.mark.parametrize(("text", "other"), [
    ("My sister is freezing cold.", "I'm freezing."),   # the stronger close word names it
    ("I've got a rotten cold.", "I have a cold."),      # degree before an ailment dropped
    ("My son's got a horrid rash.", "I have a rash."),
    ("My boy's starving.", "I'm hungry."),              # "'s" is "is"; a boy is a person
    ("We're shattered.", "I'm tired."),                 # British sense, data/lexicon.yaml
])
def test_paraphrases_meet(analyser: SemanticAnalyser, text: str, other: str) -> None:
    said, known = analyser.analyse(text).content, analyser.analyse(other).content
    assert said is not None and known is not None
    assert said.key == known.key


def test_whom_it_is_about_after_a_clitic(analyser: SemanticAnalyser) -> None:
    assert analyser.analyse("My mate's knackered.").person == "my mate"
    assert analyser.analyse("my wife doesnt feel well").person == "my wife"
    assert analyser.analyse("My husband's coat is wet.").content.subject == "my husband's coat"


def test_stretched_words_and_dropped_g() -> None:
    assert respelt("soooo") == "so"
    assert respelt("Coooold") == "Cold"
    assert respelt("leakin") == "leaking"
    assert respelt("brrr") == "brr"  # a filler our lexicon knows
    assert respelt("qwxzin") is None


def test_a_letter_written_once_for_twice_is_the_word_meant() -> None:
    assert correct("the lift is stoped") == "the lift is stopped"  # not "stoked"
    assert correct("my sholder hurts") == "my shoulder hurts"


@pytest.mark.parametrize(("said", "plain"), [
    ("My coffee's gone cold.", "My coffee is cold."),  # the change is done: a state
    ("My mince pies have gone stone cold.", "My mince pies are cold."),
    ("The chips went soggy.", "The chips are soggy."),
    ("My tea is going cold.", "My tea is getting cold."),
    ("The battery in my hearing aid has gone dead.", "The battery in my hearing aid has gone."),
    ("My spray tan has gone streaky.", "My spray tan is streaky."),  # tagged as an adverb
])
def test_a_state_one_has_gone_into_is_that_state(analyser: SemanticAnalyser, said: str,
                                                 plain: str) -> None:
    assert analyser.analyse(said).content.key == analyser.analyse(plain).content.key


def test_derived_classes_are_shipped() -> None:
    words = lexicon()
    assert {"puncture", "migraine", "flea"} <= words.ailments
    assert {"overcharge", "rip_off", "sting"} <= words.harms
    assert "stale" in words.bad_states and "small" not in words.bad_states
    assert "horrendous" in words.negative and "sunny" in words.positive
