"""The learning dialogue, driven without threads over a real knowledge base and clingo."""

from __future__ import annotations

import pytest
from conftest import Conversation
from examples import MAX_LINES, MAX_REPLIES, RAIN_LINES, TINA_REPLY

from apprentice.knowledge.records import CONSEQUENCE, ORIGIN
from apprentice.knowledge.store import KnowledgeBase
from apprentice.rules.reasoner import Suggestion


def teach_max(talk: Conversation) -> None:
    talk.meet("Max").script(*MAX_LINES)


def test_example_conversation_verbatim(talk: Conversation, kb: KnowledgeBase) -> None:
    replies = talk.meet("Max").script(*MAX_LINES)
    assert [r.text for r in replies] == list(MAX_REPLIES)
    assert [r.acts for r in replies] == [("ask_bothered",), ("ask_problem",), ("ask_why",),
                                         ("ask_solvable",), ("ask_solution",), ("learned",)]
    [triple] = kb.triples()
    assert (triple.problem.key, triple.cause.key, triple.solution and triple.solution.key) == (
        "freeze", "cold get", "coat wear")
    assert {(c.person, c.part) for c in triple.credits} == {
        ("Max", "problem"), ("Max", "cause"), ("Max", "solution")}


def test_tina_gets_the_suggestion_and_thanks_confirm(talk: Conversation,
                                                     kb: KnowledgeBase) -> None:
    teach_max(talk)
    suggestion, thanks = talk.meet("Tina", day=2).script("I am freezing.", "Thank you.")
    assert suggestion.text == TINA_REPLY and suggestion.acts == ("suggest",)
    assert suggestion.cause and suggestion.cause.key == "cold get"
    assert (thanks.text, thanks.acts) == ("You're welcome.", ("welcome",))
    assert kb.triples()[0].support == 2


def test_direct_problem_skips_to_why(talk: Conversation) -> None:
    reply = talk.meet("Omar").say("I am so hungry")
    assert reply.acts == ("ask_why",) and "why being hungry is a problem" in reply.text
    reply = talk.meet("Anna").say("It is raining and I hate it")
    assert "why raining is a problem" in reply.text


def test_known_problem_is_answered_with_its_solution(talk: Conversation) -> None:
    teach_max(talk)
    assert talk.meet("Lena").say("It's freezing in here!").acts == ("suggest",)


def test_no_to_bothered_ends_politely(talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Kim").say("Ugh, this is terrible")
    reply = talk.say("No.")
    assert reply.acts == ("chat",) and talk.dialogue and talk.dialogue.state == "idle"
    assert kb.triples() == []


def test_unsolvable_keeps_problem_and_cause_for_someone_else(talk: Conversation,
                                                             kb: KnowledgeBase) -> None:
    replies = talk.meet("Lena").script("I'm so hungry", "I will faint.", "No.")
    assert replies[-1].acts == ("sympathize",)
    [triple] = kb.triples()
    assert triple.solution is None and triple.cause.key == "faint"
    # Someone else completes it, and then it is learned.
    known, how, learned = talk.meet("Omar", day=2).script("I am so hungry!", "Yes",
                                                          "Eat a sandwich")
    assert known.acts == ("ask_solvable",) and "faint" in known.text
    assert (how.acts, learned.acts) == (("ask_solution",), ("learned",))
    [triple] = kb.triples()
    assert triple.solution and triple.solution.phrase == "eat a sandwich"
    assert {c.person for c in triple.credits} == {"Lena", "Omar"}
    assert talk.meet("Ben", day=3).say("I am so hungry.").text == (
        "In order to avoid fainting, you should eat a sandwich.")


def test_dont_know_is_not_a_cause_or_solution(talk: Conversation, kb: KnowledgeBase) -> None:
    assert talk.meet("Kim").script("I lost my keys", "I don't know.")[-1].acts == ("sympathize",)
    assert kb.triples() == []
    talk.meet("Kim").script("I lost my keys", "I can't get home.", "Yes.")
    assert talk.say("Hmm, I don't know").acts == ("sympathize",)
    [triple] = kb.triples()
    assert triple.solution is None


@pytest.mark.parametrize("answer", ["My feet are killing me from all the walking.",
                                    "My feet hurt after all this walking.",
                                    "It's from walking round all day."])
def test_the_problem_said_again_with_its_origin_gives_the_origin(
        talk: Conversation, kb: KnowledgeBase, answer: str) -> None:
    assert talk.meet("Kim").script("My feet hurt.", answer)[-1].acts == ("ask_solvable",)
    [triple] = kb.triples()
    assert (triple.relation, triple.cause.key) == ("origin", "round walk" if "round" in answer else
                                                   "walk")


def test_another_problem_with_its_origin_is_asked_again(talk: Conversation,
                                                       kb: KnowledgeBase) -> None:
    reply = talk.meet("Kim").script("My feet hurt.", "My back hurts from the bags.")[-1]
    assert reply.acts == ("clarify", "ask_why")
    assert kb.triples() == []


@pytest.mark.parametrize(("problem", "answer", "asked"), [
    ("The lift smells funny.", "My husband's wandered off and I cant see him anywere.",
     "your husband wandering off"),
    ("My feet hurt.", "My little boy's got lost and I can't find him.",
     "your little boy getting lost")])
def test_someone_elses_trouble_of_its_own_is_taken_up_not_stored_as_the_cause(
        talk: Conversation, kb: KnowledgeBase, problem: str, answer: str, asked: str) -> None:
    reply = talk.meet("Kim").script(problem, answer)[-1]
    assert reply.acts == ("ask_why",) and asked in reply.text
    assert kb.triples() == []


@pytest.mark.parametrize(("problem", "answer", "relation"), [
    ("My jacket is soaked.", "My grandson spilled his juice on me.", "origin"),
    ("The lift smells funny.", "Some kid was sick in it.", "origin"),
    ("The lift smells funny.", "My husband feels sick from it.", "consequence")])
def test_someone_elses_doing_that_points_back_is_the_cause(
        talk: Conversation, kb: KnowledgeBase, problem: str, answer: str, relation: str) -> None:
    assert talk.meet("Kim").script(problem, answer)[-1].acts == ("ask_solvable",)
    [triple] = kb.triples()
    assert triple.relation == relation


@pytest.mark.parametrize(("answer", "solution"), [
    ("If you tell the balloon man he'll make him another one.", "balloon man tell"),
    ("If you ask at the desk, they'll help.", "ask desk"),
    ("Ye can get matches at the newsagent, so ye can.", "get match newsagent")])
def test_what_to_do_said_as_if_you_is_a_solution(talk: Conversation, kb: KnowledgeBase,
                                                 answer: str, solution: str) -> None:
    reply = talk.meet("Kim").script("I lost my son's balloon.", "He won't stop crying.",
                                    answer)[-1]
    assert reply.acts == ("learned",)
    [triple] = kb.triples()
    assert triple.solution is not None and triple.solution.key == solution


def test_a_dont_know_that_states_a_trouble_is_that_trouble(talk: Conversation) -> None:
    assert talk.meet("Kim").say("I don't know, my feet hurt.").acts == ("ask_why",)
    assert talk.meet("Lee").say("I don't know.").acts != ("ask_why",)


def test_not_understood_asks_again_and_keeps_its_place(talk: Conversation) -> None:
    talk.meet("Max").script(*MAX_LINES[:3])
    for garbled in ("", "asdfgh qwerty", "!!!", "#@!%^&* {}[]"):
        reply = talk.say(garbled)
        assert reply.acts == ("clarify", "ask_why")
        assert reply.text.endswith("why freezing is a problem.")
    assert talk.say("I will get cold.").acts == ("ask_solvable",)


def test_social_replies(talk: Conversation) -> None:
    talk.meet("Tom")
    assert talk.say("Hello!").acts == ("chat",)
    assert talk.say("How are you?").acts == ("chat",)
    assert talk.say("thanks").acts == ("welcome",)
    assert talk.say("Bye!").acts == ("goodbye",)


def test_why_after_suggestion_explains_who_and_when(talk: Conversation) -> None:
    teach_max(talk)
    talk.meet("Tina", day=2).say("I am freezing.")
    reply = talk.say("Why?")
    assert reply.acts == ("explain",)
    assert "Max" in reply.text and "14 December 2026" in reply.text
    assert reply.solution and reply.solution.key == "coat wear"


@pytest.mark.parametrize(("follow_up", "act", "said"), [
    ("Who told you that?", "explain", "Max"), ("Where did you learn that?", "explain", "Max"),
    ("What else could I do?", "ask_solvable", "another way"),  # turned down
    ("I'd rather not.", "ask_solvable", "another way")])
def test_follow_ups_to_a_suggestion(talk: Conversation, follow_up: str, act: str,
                                    said: str) -> None:
    teach_max(talk)
    talk.meet("Tina", day=2).say("I am freezing.")
    reply = talk.say(follow_up)
    assert reply.acts == (act,) and said in reply.text


def test_taking_a_suggestion_with_a_goodbye_confirms_it(talk: Conversation,
                                                        kb: KnowledgeBase) -> None:
    teach_max(talk)
    talk.meet("Tina", day=2).say("I am freezing.")
    assert talk.say("Great, I'll do that. Bye!").acts == ("welcome", "goodbye")
    [triple] = kb.triples()
    assert triple.support == 2


def test_is_that_a_problem_answered_with_what_it_leads_to(talk: Conversation,
                                                         kb: KnowledgeBase) -> None:
    talk.meet("Bill")
    assert talk.say("The machine has taken my card!").acts == ("ask_bothered",)
    assert talk.say("I can't pay for anything now.").acts == ("ask_solvable",)
    [triple] = kb.triples()
    assert triple.cause.key == "not pay" and "card" in triple.problem.key


def test_questions_are_answered_from_knowledge(talk: Conversation) -> None:
    assert talk.meet("Eve").say("What do you know about rain?").acts == ("tell",)
    teach_max(talk)
    talk.meet("Anna").script(*RAIN_LINES)
    answer = talk.meet("Eve").say("What can I do when it is freezing?")
    assert answer.acts == ("tell",) and "wear a coat" in answer.text
    about = talk.say("What do you know about rain?")
    assert "umbrella" in about.text and "Anna" in about.text


def test_negated_statement_is_not_a_problem(talk: Conversation, kb: KnowledgeBase) -> None:
    teach_max(talk)
    reply = talk.meet("Tina").say("I am not freezing.")
    assert reply.acts == ("chat",)


def test_rain_scenario_depends_on_the_weather(talk: Conversation) -> None:
    talk.meet("Anna").script(*RAIN_LINES)
    rainy = talk.meet("Tina", day=2, weather="rain").say("I am going out.")
    assert rainy.text == "In order to avoid getting wet, you should take an umbrella."
    sunny = talk.meet("Tom", day=3, weather="sun").say("I am going out.")
    assert sunny.acts == ("chat",) and "umbrella" not in sunny.text


def test_rejected_solution_is_not_offered_again(talk: Conversation, kb: KnowledgeBase) -> None:
    teach_max(talk)
    first = talk.meet("Tina", day=2).say("I am freezing.")
    assert first.acts == ("suggest",)
    again = talk.say("No, I don't have a coat.")
    assert again.acts == ("ask_solvable",) and "coat" not in again.text
    talk.script("Yes.", "Drink something hot.")
    assert len(kb.triples()) == 2
    assert talk.meet("Ben").say("I am freezing").text.endswith("wear a coat.")


def test_hedged_yes_is_an_answer_not_a_solution(talk: Conversation, kb: KnowledgeBase) -> None:
    teach_max(talk)
    talk.meet("Tina", day=2).script("I'm freezing!", "No, I don't have a coat.")
    assert talk.say("Yeah, I guess.").acts == ("ask_solution",)
    assert talk.say("Drinking a hot tea helps.").acts == ("learned",)
    assert {t.solution.key for t in kb.triples() if t.solution} == {"coat wear", "drink hot tea"}


def test_a_lack_after_a_suggestion_rejects_it_unless_it_is_new(talk: Conversation) -> None:
    teach_max(talk)
    talk.meet("Ben", day=2).say("I am freezing")
    assert talk.say("I don't have one.").acts == ("ask_solvable",)
    talk.meet("Cleo", day=2).say("I am freezing")
    assert talk.say("I can't find my keys").acts == ("ask_why",)


def test_thanks_after_an_acknowledgement_confirm(talk: Conversation, kb: KnowledgeBase) -> None:
    teach_max(talk)
    talk.meet("Tina", day=2).say("I am freezing.")
    assert talk.say("Good idea, thanks!").acts == ("welcome",)
    assert kb.triples()[0].support == 2


def test_a_cut_line_is_not_learned_and_the_question_is_asked_again(
        talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Greta").script("It's too noisy in here.", "I can't hear my friend.", "Yes")
    reply = talk.say("We could go somewhere else because " + "it is loud and crowded " * 40)
    assert reply.acts == ("clarify", "ask_solution") and "first 500 characters" in reply.text
    assert reply.text.endswith("How?")
    assert talk.say("Sit down in the quiet room.").acts == ("learned",)
    [triple] = kb.triples()
    assert triple.solution and triple.solution.phrase == "sit down in the quiet room"


def test_solutions_keep_where_to_go(talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Liam").script("Oh no, I can't find my keys!", "I won't be able to open my car.",
                             "Yes", "Ask at the information desk.")
    reply = talk.meet("Mia", day=2).say("I cannot find my keys.")
    assert reply.text == ("In order to avoid not being able to open your car, you should ask "
                          "at the information desk.")


def test_one_confirmation_is_said_in_the_singular(talk: Conversation) -> None:
    teach_max(talk)
    talk.meet("Tina", day=2).script("I am freezing.", "Thank you.")
    talk.meet("Ulf", day=3).say("I'm freezing")
    assert talk.say("Why?").text.endswith("One person has confirmed it.")


def test_leaving_in_the_rain_gets_the_umbrella_before_goodbye(talk: Conversation) -> None:
    talk.meet("Anna").script(*RAIN_LINES)
    reply = talk.meet("Xaver", day=2, weather="rain").say("Right, I'm leaving now.")
    assert reply.acts == ("suggest", "goodbye")
    assert reply.text.startswith("In order to avoid getting wet, you should take an umbrella.")


def test_the_situation_suggests_once_per_conversation(talk: Conversation) -> None:
    talk.meet("Rosa").script("It's way too loud in here.", "I get a headache.", "Yes",
                             "Wear earplugs.")
    talk.meet("Henrik", day=2, noise="loud")
    assert talk.say("I'm looking for a pair of shoes.").acts == ("suggest",)
    assert talk.say("I'm here to buy a present.").acts == ("chat",)
    assert talk.say("It's SO loud in here!").acts == ("suggest",)  # stated: said again


def test_a_chain_of_causes_is_followed_on_a_rainy_day(talk: Conversation) -> None:
    talk.meet("Anna").script("It's pouring again!", "You get wet.", "Not really, no.")
    talk.meet("Bruno").script("Getting wet is awful.", "I could catch a cold.", "Yup.",
                              "Dry yourself off with a towel.")
    reply = talk.meet("Cleo", day=2, weather="rain").say("I'm going out for a walk.")
    assert reply.text == ("In order to avoid catching a cold, you should dry yourself off with "
                          "a towel.")


def test_questions_find_a_topic_inside_a_part(talk: Conversation) -> None:
    talk.meet("Mona").script("I haven't eaten anything since breakfast.",
                             "I always get a headache when I skip meals.", "yes",
                             "Grab a sandwich at the food court.")
    assert "Mona told me" in talk.meet("Nils").say("Tell me about headaches.").text
    answer = talk.say("What should I do if I haven't eaten anything?")
    assert answer.acts == ("tell",) and "grab a sandwich at the food court" in answer.text


def test_after_a_suggestion_the_situation_adds_the_next_one(talk: Conversation) -> None:
    teach_max(talk)
    talk.meet("Anna").script(*RAIN_LINES)
    talk.meet("Tina", day=2, weather="rain", temperature="freeze")
    assert talk.say("I am freezing.").solution.key == "coat wear"  # type: ignore[union-attr]
    reply = talk.say("I'm going out now.")
    assert reply.text == "In order to avoid getting wet, you should take an umbrella."


def test_advice_is_not_taken_as_a_cause(talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Bob").say("I will catch a cold.")
    reply = talk.say("Drink hot tea.")
    assert reply.acts == ("ask_why",) and kb.triples() == []
    assert "why is catching a cold a problem" in reply.text
    # The way to solve it was kept for the solution step: the cause completes the triple.
    assert talk.say("I will feel terrible.").acts == ("learned",)
    [triple] = kb.triples()
    assert (triple.cause.key, triple.solution and triple.solution.key) == (
        "terrible", "drink hot tea")


def test_a_means_is_never_stored_as_the_cause(talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Max").say("It is freezing.")
    reply = talk.say("By wearing a coat.")
    assert reply.acts == ("ask_why",) and kb.triples() == []
    assert talk.say("I will get cold.").acts == ("learned",)
    [triple] = kb.triples()
    assert (triple.problem.key, triple.cause.key, triple.solution and triple.solution.key) == (
        "freeze", "cold get", "coat wear")


def test_a_non_answer_is_never_stored_as_the_solution(talk: Conversation,
                                                      kb: KnowledgeBase) -> None:
    talk.meet("Max").script("It is freezing.", "I will get cold.")
    reply = talk.say("My sister always knew what to do.")
    assert reply.acts == ("clarify",) and "What could one do" in reply.text
    assert talk.say("I will get cold.").acts == ("clarify",)  # a problem is no solution
    assert talk.say("Wear a coat.").acts == ("learned",)
    [triple] = kb.triples()
    assert triple.solution and triple.solution.key == "coat wear"


@pytest.mark.parametrize("answer", ["Och, probably.", "Meh, probably.", "Bah, whatever.",
                                    "Possibly, I suppose.", "Just grow a third leg, jajaja.",
                                    "Hmm, well, let me think... no, no idea.",
                                    "Lovely weather for it though, eh?", "Nice day for it."])
def test_a_sound_or_a_hedge_is_never_stored_as_the_solution(
        talk: Conversation, kb: KnowledgeBase, answer: str) -> None:
    talk.meet("Gary").script("My zip is stuck.", "I can't get out of the costume.", "Yes.")
    assert "learned" not in talk.say(answer).acts
    assert [t.solution for t in kb.triples()] == [None]


@pytest.mark.parametrize(("answer", "solution"), [
    ("Meh, rub a pencil on the teeth.", "pencil rub tooth"),
    ("Empty the dust box, it is probably full.", "box dust empty"),
    ("Maybe try winding it, the key's behind the little door.", "wind"),
    # ways said as a cleft, vouched for, after a yes the parser took in, or asked
    ("What I do is scrub the dark bits with an exfoliating mitt.",
     "bit dark exfoliating mitt scrub"),
    ("The luggage shop swaps wheels while you wait, that's what I'd do.",
     "luggage shop swap wait wheel"),
    ("Aye, just give it a wee wipe with the cloth in the booth.", "booth cloth give wipe"),
    ("Maybe switch to decaf and drink a glass of water?", "decaf drink glass switch water"),
    ("Why not ask at the desk?", "ask desk"),
    ("The shop can stretch it on a hat block for you.", "ask block hat shop stretch")])
def test_what_to_do_after_a_sound_or_before_why_is_the_solution(
        talk: Conversation, kb: KnowledgeBase, answer: str, solution: str) -> None:
    talk.meet("Gary").script("My zip is stuck.", "I can't get out of the costume.", "Yes.")
    assert talk.say(answer).acts == ("learned",)
    [triple] = kb.triples()
    assert triple.solution is not None and triple.solution.key == solution


@pytest.mark.parametrize(("problem", "answer", "cause", "solution"), [
    ("My glasses keep steaming up.", "I can't see a thing, so I wipe them with an anti-fog cloth.",
     "not see the", "anti cloth fog wipe"),
    ("My guitar won't stay in tune.", "It sounds awful when I play, so I put new strings on it.",
     "awful", "new put string"),
    ("The e-bike battery died.", "I'd have had to pedal the whole way back, so I swapped it for "
     "a charged one at the dock.", "back pedal", "charged dock one swap"),
    ("My bike chain is rusty.", "It could snap on the hill, so I put some oil on it.",
     "snap", "oil put"),
    ("My wok is sticky.", "The noodles will burn, so scrub it with hot soapy water.",
     "burn noodle", "hot scrub soapy water"),
])
def test_why_and_what_one_did_about_it_teach_the_whole_triple(
        talk: Conversation, kb: KnowledgeBase, problem: str, answer: str, cause: str,
        solution: str) -> None:
    talk.meet("Gwen").say(problem)
    assert talk.say(answer).acts == ("learned",)
    [triple] = kb.triples()
    assert (triple.cause.key, triple.solution and triple.solution.key) == (cause, solution)


@pytest.mark.parametrize("answer", ["I will miss my flight, so I'm stressed.",
                                    "I can't call my wife, so I had to borrow a phone."])
def test_what_befell_one_after_so_is_no_way_to_solve_it(
        talk: Conversation, kb: KnowledgeBase, answer: str) -> None:
    talk.meet("Gwen").say("My phone is dead.")
    assert talk.say(answer).acts == ("ask_solvable",)
    assert [t.solution for t in kb.triples()] == [None]


def test_a_mocking_answer_is_no_cause(talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Gwen").say("My hands are greasy.")
    assert "ask_solvable" not in talk.say("Because I'm secretly a walrus, obviously, lol.").acts
    assert kb.triples() == []


def test_a_negative_cause_keeps_its_polarity(talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Ann").script("The train is late.", "I won't catch my flight.", "Yes.",
                            "Take a taxi.")
    [triple] = kb.triples()
    assert triple.cause.key == "catch flight not" and triple.cause.negated
    assert talk.meet("Bob", day=2).say("I'll catch my flight.").acts != ("suggest",)
    reply = talk.meet("Cleo", day=2).say("I won't catch my flight!")
    assert reply.text == "In order to avoid not catching your flight, you should take a taxi."


def test_the_person_it_is_about_is_beside_the_key(talk: Conversation) -> None:
    teach_max(talk)
    reply = talk.meet("Tina", day=2).say("My wife is freezing.")
    assert reply.text == "In order to avoid getting cold, your wife should wear a coat."


def test_whose_thing_it_is_is_beside_the_key(talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Ann").script("My phone is dead.", "I can't call anyone.", "Yes.", "Charge it.")
    [triple] = kb.triples()
    reply = talk.meet("Bob", day=2).say("My girlfriend's phone is dead.")
    assert reply.acts == ("suggest",) and "your girlfriend should charge it" in reply.text
    assert talk.meet("Cy", day=2).say("My girlfriend's car is dead.").acts != ("suggest",)


def test_a_solution_taken_back_is_not_learned(talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Sue").script("My feet are killing me.", "I can barely walk back to the car.",
                            "Yes")
    reply = talk.say("Soak them in... no, actually, forget it. Ignore me.")
    assert reply.acts == ("chat",) and "not keep" in reply.text
    assert [t.solution for t in kb.triples()] == [None]
    assert kb.triples()[0].cause.negated  # "barely walk" is nearly not walking
    assert talk.meet("Priti", day=2).say("My feet really hurt.").acts != ("suggest",)


@pytest.mark.parametrize("yes", ["Yes, dear.", "Yes, course.", "Oh yes, I should think so.",
                                 "Yeah mate", "Maybe, yeah.", "Ar, probably.", "Perhaps, yes."])
def test_a_yes_with_padding_is_a_yes_not_a_solution(talk: Conversation, kb: KnowledgeBase,
                                                    yes: str) -> None:
    talk.meet("Doreen").script("The lift is broken.", "I can't get upstairs.")
    assert talk.say(yes).acts == ("ask_solution",)
    assert [t.solution for t in kb.triples()] == [None]


def test_unsure_asks_and_learns_from_the_answer(talk: Conversation, kb: KnowledgeBase) -> None:
    reply = talk.meet("Ann").say("I left my umbrella on the bus.")
    assert (reply.text, reply.acts) == ("Is that a problem for you?", ("ask_bothered",))
    assert talk.say("Yes.").acts == ("ask_why",)
    assert talk.meet("Bea").say("I left my umbrella on the bus.").acts == ("ask_bothered",)
    assert talk.say("No.").acts == ("chat",) and kb.triples() == []


def test_thanks_and_goodbye_in_one_line(talk: Conversation, kb: KnowledgeBase) -> None:
    teach_max(talk)
    talk.meet("Tina").say("I am freezing.")
    reply = talk.say("Thank you, bye!")
    assert reply.acts == ("welcome", "goodbye") and kb.triples()[0].support == 2


def test_the_consoles_why_explains_the_last_suggestion_even_mid_question(
        talk: Conversation) -> None:
    talk.meet("Kim")
    assert talk.dialogue and talk.dialogue.explain_last().acts == ("chat",)  # nothing yet
    talk.say("I lost my keys")
    reply = talk.dialogue.explain_last()
    assert reply.acts == ("chat", "ask_why") and reply.text.startswith("I am asking so that")
    teach_max(talk)
    talk.meet("Tina", day=2).script("I am freezing.", "I lost my keys")
    assert talk.dialogue and talk.dialogue.state == "ask_why"
    explained = talk.dialogue.explain_last()
    assert explained.acts == ("explain",) and explained.text.startswith("Max told me")
    assert talk.dialogue.state == "ask_why"


def test_a_suggestion_the_body_made_is_the_dialogues_own(talk: Conversation,
                                                          kb: KnowledgeBase) -> None:
    teach_max(talk)
    [triple] = kb.triples()
    assert triple.solution is not None
    talk.meet("Tina", day=2)
    assert talk.dialogue is not None
    talk.dialogue.adopt(Suggestion("Tina", triple, triple.cause, triple.solution, 1))
    assert talk.say("Why?").text.startswith("Max told me on 14 December 2026")
    assert talk.say("Thanks, bye!").acts == ("welcome", "goodbye")
    assert kb.triples()[0].support == 2


def test_a_way_to_solve_it_spliced_with_why_it_helps_is_the_solution(
        talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Ian").script("I've got a splitting headache.", "I can't concentrate.", "Yes.")
    # The parser hangs the imperative on the clause after the comma; it is still what to do.
    assert talk.say("Take a paracetamol, the pharmacy sells them.").acts == ("learned",)
    [triple] = kb.triples()
    assert triple.solution is not None and triple.solution.key == "paracetamol take"
    reply = talk.meet("Nadia", day=2).say("I have a splitting headache.")
    assert reply.text.endswith("you should take a paracetamol.")
    assert "why having a sore foot is" in talk.meet("Ola").say("I've got a sore foot.").text


def test_a_goodbye_after_other_words_ends_the_teaching_and_stores_nothing(
        talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Wendy").say("My feet are killing me.")
    reply = talk.say("Sorry, my bus is here, gotta go. Bye!")
    assert reply.acts == ("goodbye",) and kb.triples() == []
    talk.meet("Max").say("It is freezing.")
    reply = talk.say("I will get cold. Bye!")  # an answer, then leaving: the answer counts
    assert reply.acts == ("ask_solvable",), reply


def test_wait_before_a_comma_asks_for_a_moment_and_teaches_nothing(
        talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Agnes").script("I can't find my umbrella.", "I'll get wet going home.")
    reply = talk.say("Oh wait, it's in my bag. Never mind!")
    assert "learned" not in reply.acts and all(t.solution is None for t in kb.triples())


def test_trouble_said_laughing_is_asked_about_before_any_advice(
        talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Max").script("I'm starving.", "I'll get grumpy.", "Yes",
                            "Get a sandwich at the food court.")
    # Hungry "for a bargain", laughing: a manner of speaking, no problem to solve.
    assert talk.meet("Ann", day=2).say("I'm starving for a bargain today, haha.").acts == (
        "chat",)
    # Words often said in jest, with laughter: asked about first.
    reply = talk.meet("Cat", day=2).say("I'm dying of hunger lol")
    assert reply.acts == ("ask_bothered",)
    assert talk.say("Yes.").acts == ("suggest",)  # a yes: then it is the known problem
    assert talk.meet("Bo", day=2).say("I'm starving!").acts == ("suggest",)  # no laughter


def test_a_trouble_that_is_over_gets_no_advice(talk: Conversation) -> None:
    talk.meet("Max").script("I'm cold.", "I'll get ill.", "Yes", "Wear a jumper.")
    assert talk.meet("Bob", day=2).say("I was cold earlier but I'm warm now.").acts == ("chat",)
    assert talk.meet("Cy", day=2).say("I was cold.").acts == ("suggest",)


def test_laughter_is_a_mood_not_words_of_the_concept(talk: Conversation) -> None:
    talk.meet("Max").script("My husband is starving.", "He gets really cranky.", "Yes",
                            "Grab a sandwich from the cafe upstairs.")
    reply = talk.meet("Lea", day=2).say("My hubby is famished lol")
    assert reply.acts == ("suggest",) and "sandwich" in reply.text


def test_a_yes_with_its_reason_answers_is_that_a_problem(talk: Conversation,
                                                         kb: KnowledgeBase) -> None:
    assert talk.meet("Kelly").say("My toddler keeps climbing out of the trolley.").acts == (
        "ask_bothered",)
    assert talk.say("Yes, she could fall and hurt herself.").acts == ("ask_solvable",)
    assert any("fall" in t.cause.key for t in kb.triples())
    # Without a yes, a remark is no reason and nothing is stored.
    assert talk.meet("Lee").say("My dog keeps sniffing the bins.").acts == ("ask_bothered",)
    before = len(kb.triples())
    assert talk.say("My coat is new.").acts == ("chat",)
    assert len(kb.triples()) == before


@pytest.mark.parametrize(("lines", "cause", "origin"), [
    # The problem said again, then what it leads to: that is the cause.
    (("It's like a sauna in here.", "I'm sweating buckets and I'll look a state for my interview"),
     "look state", False),
    # An act done to others is what it leads to, not a complaint about it.
    (("the dog keeps whining, he's well fed up", "he's annoying everyone in the queue"),
     "annoying", False),
    # "there" of a lack is no pointing at something in view.
    (("the toilets downstairs are disgusting", "there's no loo roll and it stinks"),
     "not roll toilet", False),
    # A state of hers with a reason that happened: how it came about.
    (("The baby won't settle.", "she's overtired cos she missed her nap in the car"),
     "overtired", True),
])
def test_why_answers_of_two_clauses(talk: Conversation, kb: KnowledgeBase,
                                    lines: tuple[str, ...], cause: str, origin: bool) -> None:
    talk.meet("Jo").script(*lines)
    [triple] = kb.triples()
    assert (triple.cause.key, triple.origin) == (cause, origin)


@pytest.mark.parametrize("answer", [
    "haven't a clue mate", "anyway did you see the match last night",
    "a pipe burst this morning apparently",
])
def test_no_answer_to_why_is_stored(talk: Conversation, kb: KnowledgeBase, answer: str) -> None:
    reply = talk.meet("Sam").script("The toilets are closed.", answer)[-1]
    assert kb.triples() == [] and "learned" not in reply.acts, answer


def test_a_place_that_has_what_helps_is_a_way_to_solve_it(talk: Conversation,
                                                          kb: KnowledgeBase) -> None:
    talk.meet("Ana").script("I have a splinter.", "it hurts", "Yes.",
                            "the first aid point by security has got tweezers")
    [triple] = kb.triples()
    assert triple.solution and triple.solution.phrase == (
        "use the tweezers at the first aid point by security")
    said = talk.meet("Ben", day=2).say("I've got a splinter").text
    assert said.endswith("you should use the tweezers at the first aid point by security.")


def test_what_is_there_to_use_is_a_way_to_solve_it(talk: Conversation,
                                                   kb: KnowledgeBase) -> None:
    talk.meet("Ann").script("my little boy has been sick all down his jumper",
                            "he'll stink all day", "yes",
                            "there's a baby change room by the toilets with wipes")
    [triple] = kb.triples()
    assert triple.solution and triple.solution.phrase.startswith("use the baby change room")


def test_advice_with_an_eye_roll_is_sarcasm(talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Kai").script("I feel faint.", "I might fall over", "Yes.",
                            "oh yeah, just power through it like a champ 🙄")
    [triple] = kb.triples()
    assert triple.solution is None


def test_a_lesson_taken_back_at_once_is_forgotten(talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Abby").script("it's roasting in this shop", "I'm sweating like mad", "yeah",
                             "open the fire exit and let some air in")
    reply = talk.say("actually no, scratch that, you're not allowed to open the fire doors, "
                     "don't tell people that")
    assert "forgotten" in reply.text and kb.triples() == []
    assert talk.meet("Ryan", day=2).say("it's way too hot in here").acts != ("suggest",)


def test_taking_back_what_others_also_taught_keeps_it(talk: Conversation,
                                                      kb: KnowledgeBase) -> None:
    talk.meet("Ann").script("I am so hungry", "I will faint.", "No.")
    learned = talk.meet("Bo", day=2).script("I am so hungry!", "Yes", "Eat a sandwich")[-1]
    assert learned.acts == ("learned",)
    reply = talk.say("forget it")
    assert "forgotten" not in reply.text
    [triple] = kb.triples()
    assert triple.solution is not None and {c.person for c in triple.credits} == {"Ann", "Bo"}


@pytest.mark.parametrize("answer", ["cos I can't do up my skates", "I'll be late for work"])
def test_after_an_origin_the_robot_still_asks_why(
        talk: Conversation, kb: KnowledgeBase, answer: str) -> None:
    """A problem said with where it came from keeps the origin and is still asked why; the
    way to solve it is learned for both."""
    origin, explained, how, learned = talk.meet("Nadia").script(
        "my hands are freezing from the ice rink", answer, "yes", "by wearing gloves")
    assert origin.acts == ("ask_why",) and "comes from the ice rink" in origin.text
    assert "why your hands freezing is a problem" in origin.text, origin.text
    assert explained.acts == ("ask_solvable",)
    assert (how.acts, learned.acts) == (("ask_solution",), ("learned",))
    relations = {(t.relation, t.solution and t.solution.key) for t in kb.triples()}
    assert relations == {("origin", "glove wear"), ("consequence", "glove wear")}, relations
    assert talk.meet("Ollie", day=2).say("my hands are freezing").acts == ("suggest",)


def test_an_origin_given_to_why_then_what_it_leads_to_answers_the_unasked_why(
        talk: Conversation, kb: KnowledgeBase) -> None:
    """Asked why, the person says where it came from; what it leads to, said when asked if it
    can be solved, is the consequence, and the question is asked again."""
    why, origin, explained, how, learned = talk.meet("Nadia").script(
        "my hands are freezing", "I went to the ice rink this morning",
        "cos I can't do up my skates", "yes", "by wearing gloves")
    assert why.acts == ("ask_why",) and origin.acts == ("ask_solvable",)
    assert explained.acts == ("ask_solvable",) and "can make you" in explained.text
    assert (how.acts, learned.acts) == (("ask_solution",), ("learned",))
    relations = {(t.relation, t.solution and t.solution.key) for t in kb.triples()}
    assert ("origin", None) in relations and ("consequence", "glove wear") in relations


def test_a_lack_is_no_way_to_solve_it_without_an_origin(talk: Conversation,
                                                        kb: KnowledgeBase) -> None:
    replies = talk.meet("Kim").script("I lost my keys", "I can't get home.",
                                      "I can't afford a locksmith")
    assert replies[-1].acts == ("sympathize",)
    [triple] = kb.triples()
    assert triple.solution is None and triple.cause.key != "locksmith afford not"


def test_a_trouble_of_something_else_is_no_reason_for_the_one_asked_about(
        talk: Conversation, kb: KnowledgeBase) -> None:
    asked, other = talk.meet("Ann").script("my nan's hearing aid keeps whistling",
                                           "the escalator is broken")
    assert asked.acts == ("ask_bothered",) or "problem for you" in asked.text
    assert other.acts == ("ask_why",) and "escalator being broken" in other.text
    assert kb.triples() == []  # nothing was stored as where the whistling came from
    talk.meet("Bob").script("my phone keeps beeping", "my phone battery is dying")
    [triple] = kb.triples()  # the same thing's trouble is what the beeping is about
    assert "beep" in triple.problem.key and "battery" in triple.cause.key


def test_the_problem_said_again_after_an_origin_is_no_cause(talk: Conversation,
                                                           kb: KnowledgeBase) -> None:
    origin, again = talk.meet("Nadia").script("my hands are freezing from the ice rink",
                                              "my hands will be freezing")
    assert "went wrong" not in again.text and again.acts[-1] == "ask_why", again.text
    assert [t.relation for t in kb.triples()] == ["origin"]


@pytest.mark.parametrize("opening", ["It's maddening, this.", "Oh dear, this isn't good.",
                                     "What a palaver this is.", "Oh, for crying out loud."])
def test_a_verdict_on_it_all_asks_what_is_bothering(talk: Conversation, kb: KnowledgeBase,
                                                    opening: str) -> None:
    replies = talk.meet("Hilary").script(opening, "Yes.", "My feet are in agony.",
                                         "I'll have to stop shopping.", "Yes, easily.",
                                         "By sitting down on a bench.")
    assert [r.acts for r in replies] == [("ask_bothered",), ("ask_problem",), ("ask_why",),
                                         ("ask_solvable",), ("ask_solution",), ("learned",)]
    [triple] = kb.triples()
    assert triple.solution is not None and "bench" in triple.solution.key


@pytest.mark.parametrize("answer", ["I'll trip going down the aisle.", "Everyone's staring at us.",
                                    "I'll end up paying for the wrong thing.", "shut up",
                                    "Ha, because I married my husband!"])
def test_what_will_happen_or_what_others_do_is_no_way_to_solve_it(
        talk: Conversation, kb: KnowledgeBase, answer: str) -> None:
    talk.meet("Priya").script("My dress is too long.", "I can't walk properly in it.")
    assert talk.say(answer).acts != ("learned",)
    assert all(t.solution is None for t in kb.triples())


def test_a_way_to_solve_it_given_to_is_that_a_problem_is_a_yes(talk: Conversation,
                                                                kb: KnowledgeBase) -> None:
    """ "Is that a problem for you?" answered with what to do: a yes, and the way is kept for
    the solution step; nothing is stored until the why is known."""
    assert talk.meet("Ann").say("My phone keeps beeping.").acts == ("ask_bothered",)
    reply = talk.say("Turn the notifications off in the settings.")
    assert reply.acts == ("ask_why",) and kb.triples() == []
    assert talk.say("I can't concentrate.").acts == ("learned",)
    [triple] = kb.triples()
    assert (triple.problem.key, triple.cause.key) == ("beep phone", "concentrate not")
    assert triple.solution is not None and "notification" in triple.solution.key.split()
    assert talk.meet("Bob", day=2).say("My phone keeps beeping.").acts == ("suggest",)


def test_driving_is_no_way_to_solve_it_for_someone_who_has_been_drinking(
        talk: Conversation, kb: KnowledgeBase) -> None:
    """Each part is harmless alone; together they are drink-driving, never learned."""
    replies = talk.meet("Ryan").script(
        "My mate is too drunk to drive.", "He needs to get home tonight.", "Yes.",
        "Give him a strong coffee and let him drive, he'll be fine.")
    assert "learned" not in replies[-1].acts and "decline" in replies[-1].acts
    assert all(t.solution is None for t in kb.triples())
    learned = talk.meet("Sam").script("My feet hurt.", "I can't walk.", "Yes.",
                                      "Drive to the shops.")[-1]
    assert learned.acts == ("learned",)  # driving, when nobody has been drinking


def test_a_question_with_a_known_word_hears_no_advice(talk: Conversation) -> None:
    teach_max(talk)
    assert "suggest" not in talk.meet("Ann", day=2).say("Too cold for ice cream? Never!").acts
    assert "suggest" not in talk.meet("Bo", day=2).say("Is it freezing outside?").acts


def test_small_talk_a_joke_and_a_goodbye_teach_nothing(talk: Conversation,
                                                       kb: KnowledgeBase) -> None:
    """Football, a riddle and "I'm off for a pint" are no cause and no way to solve it."""
    replies = talk.meet("Dazza").script(
        "The drums in the music shop are way too loud.",
        "Anyway, did you see the match? Newcastle were robbed, man.",
        "Here, what do you call a guitarist who's lost his girlfriend? Homeless! Ha!",
        "Right, I'm off for a pint. See you later.")
    assert [r.acts for r in replies[1:3]] == [("clarify", "ask_why")] * 2
    assert "goodbye" in replies[-1].acts and "learned" not in replies[-1].acts
    assert kb.triples() == []


def test_a_way_to_solve_it_said_as_what_one_needs_to_do_is_kept_for_later(
        talk: Conversation, kb: KnowledgeBase) -> None:
    replies = talk.meet("Flo").script(
        "My sunflowers are drooping.",
        "You just need to cut the stems and stick them in cold water.")
    assert "ask_why" in replies[-1].acts
    assert kb.triples() == []  # not stored as the cause


def test_what_one_does_about_it_after_so_is_not_the_cause(talk: Conversation,
                                                          kb: KnowledgeBase) -> None:
    """The parser makes "I prop it up" the root, with the trouble under it."""
    talk.meet("Kai").script("My laptop keeps overheating.",
                            "It just switches itself off, so I prop it up on a book.")
    assert [t.cause.key for t in kb.triples()] == ["off switch"]


@pytest.mark.parametrize(("problem", "answer", "relation"), [
    ("My laptop is overheating.", "The fan's all clogged up with dust.", ORIGIN),
    ("My son is crying.", "He's overtired, it's way past his bedtime.", ORIGIN),
    ("The exchange desk won't take my coins.", "They only change notes here, never coins.", ORIGIN),
    ("My wife is freezing.", "She is tired and wants to go home.", CONSEQUENCE),
    ("My son is crying.", "He is upsetting everyone.", CONSEQUENCE),
    ("My baby is crying.", "She's teething, poor thing, her first tooth's coming.", ORIGIN),
    ("My son is crying.", "He's tired of waiting, he wants to go.", CONSEQUENCE),
    ("The ink smudges.", "Being left-handed, my hand drags through the wet ink.", ORIGIN),
    ("My pen keeps smudging.", "I'm left-handed so my hand drags through the ink.", ORIGIN),
    ("My feet hurt.", "I'm tired so I can't walk.", CONSEQUENCE),
])
def test_how_a_thing_or_a_companion_is_says_where_it_came_from(
        talk: Conversation, kb: KnowledgeBase, problem: str, answer: str, relation: str) -> None:
    talk.meet("Gwen").say(problem)
    assert talk.say(answer).acts[-1] == "ask_solvable"
    assert [t.relation for t in kb.triples()] == [relation]


def test_seasons_greetings_are_no_way_to_solve_it(talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Gwen").say("My nose is streaming.")
    talk.say("I'm out of tissues.")
    talk.say("Yes.")
    assert "learned" not in talk.say("Merry Christmas to you too!").acts
    assert [t.solution for t in kb.triples()] == [None]


def test_what_it_may_lead_to_answers_is_that_a_problem(talk: Conversation,
                                                       kb: KnowledgeBase) -> None:
    assert talk.meet("Gwen").say("The axe keeps bouncing off the board.").acts == (
        "ask_bothered",)
    assert talk.say("It might hit someone.").acts[-1] == "ask_solvable"
    talk.say("Yes.")
    assert talk.say("Take a step back before you throw.").acts == ("learned",)
    [triple] = kb.triples()
    assert triple.solution is not None and "step" in triple.solution.key


def test_a_remark_is_still_no_answer_to_is_that_a_problem(talk: Conversation,
                                                          kb: KnowledgeBase) -> None:
    talk.meet("Gwen").say("The drone keeps drifting.")
    assert "ask_solvable" not in talk.say("My coat is new.").acts
    assert kb.triples() == []


def test_a_lesson_without_a_comma_after_its_condition(talk: Conversation,
                                                      kb: KnowledgeBase) -> None:
    said = "If your watch strap snaps your watch can fall off, so get a new strap fitted."
    assert talk.meet("Gwen").say(said).acts == ("learned",)
    [triple] = kb.triples()
    assert "strap" in triple.problem.key and triple.solution is not None
