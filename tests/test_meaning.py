"""Language learned from conversation: "Do you mean like being cold?" - the check, the stored
equivalence (store and migration), and `kb words` / `kb why` / `kb forget wID`."""

from __future__ import annotations

import subprocess
import sys
from datetime import datetime
from pathlib import Path

import pytest
from alembic import command
from alembic.config import Config
from conftest import Conversation
from sqlalchemy import create_engine, inspect

from apprentice.actors.system import Mind
from apprentice.knowledge.db import MIGRATIONS
from apprentice.knowledge.store import KnowledgeBase, KnowledgeError
from apprentice.nlp.meaning import close_keys, same_keys

AT = datetime(2026, 12, 14, 9)
COLD = ("I am cold.", "I will get ill.", "Yes.", "Drink a hot tea.")
CHECKED = ("check_meaning", "suggest")  # "Do you mean like being cold? If so, ..."
OFFER = "If so, in order to avoid getting ill, you should drink a hot tea."


def teach_cold(talk: Conversation) -> None:
    assert talk.meet("Eli").script(*COLD)[-1].acts == ("learned",)


# -- the measure --------------------------------------------------------------------------------

def test_a_word_wordnet_puts_beside_a_canonical_word_may_mean_it() -> None:
    assert close_keys("parky")[0] == "cold" and "freeze" in close_keys("frozen")
    assert "cold" in close_keys("feel shivery")  # "I feel cold" keys as cold
    assert "cold foot" in close_keys("foot parky")


def test_another_name_of_a_noun_or_a_verbs_opposite_negated_may_mean_it() -> None:
    assert "lift not work" in close_keys("elevator not work")
    assert "diaper need" in close_keys("nappy need")
    assert "lose wallet" in close_keys("find not wallet")  # "I can't find my wallet"
    assert "find not wallet" in close_keys("lose wallet")
    assert "forget name" in close_keys("name not remember")


def test_a_words_kin_may_mean_it() -> None:
    assert "coffee spill" in close_keys("spill tea")  # kinds of one thing: a drink
    assert "lose ticket" in close_keys("misplace ticket")  # a verb's other word
    assert "have headache" in close_keys("have migraine")  # a kind of headache
    assert "need toilet" in close_keys("need restroom")
    assert "cat thirsty" not in close_keys("dog thirsty")  # too far apart
    assert "down rain" in close_keys("rain") and "rain" in close_keys("down rain")  # pouring
    assert "key lose" not in close_keys("lose wallet")


def test_unrelated_and_negated_phrases_may_mean_nothing_known() -> None:
    assert close_keys("bored") == []
    assert "cold" not in close_keys("cold")  # the canonical word itself is no near miss
    assert close_keys("parky not") == []  # a negated state is no problem to check
    assert "cold" not in close_keys("not shivery")
    assert all("cold" not in key.split() for key in close_keys("lift order out"))


def test_other_forms_of_the_same_words_are_the_same_key() -> None:
    assert "freeze" in same_keys("frozen") and "frozen" in same_keys("freeze")
    assert "cancel train" in same_keys("cancelled get train")  # "my train got cancelled"
    assert "spill tea" in same_keys("spilt tea") and "steal wallet" in same_keys("stolen wallet")
    assert "have headache" in same_keys("head hurt") and "back hurt" in same_keys("backache have")
    assert "lift not work" in same_keys("broken lift") and "broken lift" in same_keys(
        "lift not work")
    assert same_keys("hungry") == ["food need"]  # needing food is being hungry, no other form
    assert all("dead" in k or "battery" in k or "charge" in k
               for k in same_keys("dead phone"))  # its battery, its charge
    assert "cold" not in same_keys("cold get")  # getting cold is not being cold
    assert "cancel training" not in same_keys("cancel train")  # a noun is no verb form
    # a thing not doing what it is for is not working, with any verb of its working
    assert "key not work" in same_keys("key not turn") and "car not work" in same_keys(
        "car not start") and "broken key" in same_keys("key not turn")
    assert "not shoe work" not in same_keys("fit not shoe")  # "fit" is no working
    assert "head pound" in same_keys("have headache")  # and back
    assert "dead phone" in same_keys("battery left not phone")  # "no battery left"
    # "my watch has died on me", "it isn't ticking": it has stopped
    assert "stopped watch" in same_keys("dead watch") and "stopped watch" in same_keys(
        "not tick watch") and "stopped phone" not in same_keys("dead phone")


def test_a_trouble_said_more_exactly_meets_the_trouble_but_not_back() -> None:
    # "My throat's all scratchy and sore": either state alone
    assert "sore throat" in same_keys("scratchy sore throat")
    assert "scratchy sore throat" not in same_keys("sore throat")
    # "my lower back is killing me": the back hurts
    assert "back hurt" in same_keys("back hurt low") and "back hurt low" not in same_keys(
        "back hurt")
    assert "floor flood" not in same_keys("floor flood lower")  # a floor is no part of the body


def test_an_animals_trouble_meets_an_animals_never_a_persons(talk: Conversation) -> None:
    assert "pet thirsty" in same_keys("drink need pet")  # "he needs a drink", of the pup
    assert "thirsty" not in same_keys("pet thirsty") and "pet thirsty" not in same_keys(
        "thirsty")
    replies = talk.meet("Eli").script("My guide dog is thirsty.", "He'll get tired.", "Yes.",
                                      "Ask the staff for a water bowl.")
    assert replies[-1].acts == ("learned",)
    reply = talk.meet("Ada", day=2).say("The dog's parched, poor thing.")
    assert reply.acts == ("suggest",) and "water bowl" in reply.text
    reply = talk.meet("Bo", day=3).say("I'm really thirsty.")
    assert "water bowl" not in reply.text and reply.acts != ("suggest",)
    # a name or "he" may be the dog: the animal's trouble is met
    reply = talk.meet("Cy", day=3).say("Poor Rex's tongue is hanging out, he's not had a "
                                       "drink since breakfast.")
    assert reply.acts == ("suggest",) and "water bowl" in reply.text


def test_other_forms_of_the_same_words_meet_the_known_problem_unasked(
        talk: Conversation, kb: KnowledgeBase) -> None:
    lessons = [("It's freezing in this shop.", "I'll catch a cold.", "Yes.", "Put on a jumper."),
               ("My train got cancelled.", "I can't get home.", "Yes.", "Take the bus."),
               ("I've got a splitting headache.", "I can't think.", "Yes.",
                "Take a paracetamol.")]
    for lesson in lessons:
        assert talk.meet("Eli").script(*lesson)[-1].acts == ("learned",)
    for said, solution in (("I'm absolutely frozen.", "put on a jumper"),
                           ("They've cancelled my train!", "take the bus"),
                           ("My head is killing me.", "take a paracetamol")):
        reply = talk.meet("Ada", day=2).say(said)
        assert reply.acts == ("suggest",) and solution in reply.text, said
    assert kb.equivalences() == []  # nothing to learn: these are the same words
    assert talk.meet("Bo", day=3).say("My laptop got stolen.").acts == ("ask_why",)


# -- the dialogue -------------------------------------------------------------------------------

def test_yes_stores_who_said_it_and_when_and_the_next_person_is_not_asked(
        talk: Conversation, kb: KnowledgeBase) -> None:
    teach_cold(talk)
    check = talk.meet("Ada", day=2).say("I'm so parky.")
    assert (check.text, check.acts) == (f"Do you mean like being cold? {OFFER}", CHECKED)
    assert kb.equivalences() == []  # nothing is stored before the yes
    reply = talk.say("Yes.")
    assert reply.acts == ("suggest",) and "drink a hot tea" in reply.text
    [word] = kb.equivalences()
    assert (word.phrase_key, word.phrase, word.concept.key, word.person) == (
        "parky", "parky", "cold", "Ada")
    assert word.at.date() == datetime(2026, 12, 15).date()
    again = talk.meet("Ben", day=3).say("It is really parky.")
    assert again.acts == ("suggest",) and "drink a hot tea" in again.text


def test_no_makes_it_a_new_problem_and_stores_nothing(talk: Conversation,
                                                      kb: KnowledgeBase) -> None:
    teach_cold(talk)
    talk.meet("Cy", day=2)
    assert talk.say("I feel shivery.").acts == CHECKED
    reply = talk.say("No.")
    assert reply.acts == ("ask_why",) and "why feeling shivery is a problem" in reply.text
    assert kb.equivalences() == []
    assert talk.meet("Dee", day=3).say("I feel shivery.").acts == CHECKED


def test_thanks_for_the_offer_on_a_meaning_stores_it_and_confirms_the_suggestion(
        talk: Conversation, kb: KnowledgeBase) -> None:
    teach_cold(talk)
    assert talk.meet("Ada", day=2).say("I'm so parky.").acts == CHECKED
    assert talk.say("Thanks, I'll do that.").acts == ("welcome",)
    [word] = kb.equivalences()
    assert (word.phrase_key, word.concept.key, word.person) == ("parky", "cold", "Ada")
    [triple] = kb.triples()
    assert triple.support == 2  # the teacher's and Ada's
    assert talk.meet("Ben", day=3).say("I am parky.").acts == ("suggest",)


def test_a_known_problem_without_a_solution_is_only_checked(
        talk: Conversation, kb: KnowledgeBase) -> None:
    assert talk.meet("Eli").script("I am cold.", "I will get ill.", "No.")[-1].acts == (
        "sympathize",)
    check = talk.meet("Ada", day=2).say("I'm so parky.")
    assert (check.text, check.acts) == ("Do you mean like being cold?", ("check_meaning",))


def test_kin_of_a_known_problem_is_offered_on_that_condition(
        talk: Conversation, kb: KnowledgeBase) -> None:
    # (A spilt drink is one mishap whatever the drink: "spilt tea" meets "spilt coffee" unasked.)
    talk.meet("Ruth").script("Oh no, I've run out of coffee.", "I'll be grumpy all day.", "Yes",
                             "Buy some at the café upstairs.")
    check = talk.meet("Jamal", day=2).say("Damn, I've run out of tea.")
    assert check.acts == CHECKED and "buy some at the café upstairs" in check.text
    assert talk.say("No.").acts == ("ask_why",)  # a no: a problem of its own, asked about
    assert kb.equivalences() == []


def test_nothing_close_known_means_no_check(talk: Conversation, kb: KnowledgeBase) -> None:
    teach_cold(talk)
    # Close to tired, which nobody taught: the usual question, no check.
    assert talk.meet("Fay").say("I'm so whacked.").acts != ("check_meaning",)
    # Unrelated to anything known: no check either.
    reply = talk.meet("Gus").say("The lift is out of order.")
    assert "check_meaning" not in reply.acts and "ask_why" in reply.acts
    assert kb.equivalences() == []


def test_a_known_phrase_is_never_checked(talk: Conversation) -> None:
    teach_cold(talk)
    assert talk.meet("Hal").say("I am cold.").acts == ("suggest",)


def test_through_the_actors_on_postgresql_a_yes_serves_the_next_robot(pg_url: str) -> None:
    with Mind(pg_url, robot="atrium") as mind:
        mind.meet("Eli")
        assert [mind.hear(line, AT).acts for line in COLD][-1] == ("learned",)
        mind.meet("Ada")
        assert mind.hear("I'm so parky.", AT).text == f"Do you mean like being cold? {OFFER}"
        assert "drink a hot tea" in mind.hear("Yes.", AT).text
    with Mind(pg_url, robot="gate") as mind:  # another robot on the same knowledge
        mind.meet("Ben")
        reply = mind.hear("I am parky.", AT)
        assert reply.acts == ("suggest",) and "drink a hot tea" in reply.text
    kb = KnowledgeBase(pg_url)
    try:
        [word] = kb.equivalences()
        assert (word.person, word.robot, word.concept.key) == ("Ada", "atrium", "cold")
    finally:
        kb.close()


def test_a_phrase_another_running_robot_learns_serves_this_one_from_its_next_turn(
        pg_url: str) -> None:
    # Dialogues look learned phrases up in memory (nlp.meaning.Meanings): the change feed
    # must bring in what another robot learned while both run.
    with Mind(pg_url, robot="atrium") as atrium, Mind(pg_url, robot="gate") as gate:
        atrium.meet("Eli")
        assert [atrium.hear(line, AT).acts for line in COLD][-1] == ("learned",)
        atrium.meet("Ben")  # a conversation in progress while the other robot learns
        assert atrium.hear("Hello.", AT).text
        gate.meet("Ada")
        assert gate.hear("I'm so parky.", AT).acts == CHECKED
        assert "drink a hot tea" in gate.hear("Yes.", AT).text
        reply = atrium.hear("I am parky.", AT)
        assert reply.acts == ("suggest",) and "drink a hot tea" in reply.text


def test_erasing_the_person_keeps_the_phrase_credited_to_a_marker(talk: Conversation,
                                                                   kb: KnowledgeBase) -> None:
    teach_cold(talk)
    talk.meet("Ada").script("I'm so parky.", "Yes.")
    erased = kb.erase_person("Ada")
    assert erased is not None
    [word] = kb.equivalences()
    assert (word.person, word.concept.key) == (erased.marker, "cold")


# -- the store ----------------------------------------------------------------------------------

def test_the_store_keeps_forgets_and_refuses_an_unknown_concept(talk: Conversation,
                                                                db_path: str) -> None:
    teach_cold(talk)
    kb = KnowledgeBase(db_path, robot="atrium")
    try:
        first = kb.learn_meaning("parky", "parky", "cold", "Ada", AT)
        assert (first.robot, kb.meaning("parky")) == ("atrium", first)
        # A phrase already learned keeps what it meant first.
        assert kb.learn_meaning("parky", "parky", "hungry", "Bo", AT) == first
        with pytest.raises(KnowledgeError, match="no concept"):
            kb.learn_meaning("peckish thing", "peckish thing", "no such concept", "Bo", AT)
        assert kb.forget_meaning(first.id) == first
        assert (kb.meaning("parky"), kb.equivalences(), kb.forget_meaning(first.id)) == (
            None, [], None)
    finally:
        kb.close()


def test_migration_0008_adds_and_removes_the_table(tmp_path: Path) -> None:
    path = tmp_path / "old.sqlite"
    engine = create_engine(f"sqlite:///{path}")
    config = Config()
    config.set_main_option("script_location", str(MIGRATIONS))
    with engine.begin() as connection:
        config.attributes["connection"] = connection
        command.upgrade(config, "0007")
        assert "concept_equivalence" not in inspect(connection).get_table_names()
        command.upgrade(config, "0008")
        columns = {c["name"] for c in inspect(connection).get_columns("concept_equivalence")}
        assert columns == {"id", "phrase_key", "phrase", "concept_id", "person_id", "at",
                           "robot"}
        command.downgrade(config, "0007")
        assert "concept_equivalence" not in inspect(connection).get_table_names()
    engine.dispose()
    kb = KnowledgeBase(str(path))  # opening it upgrades it again
    assert kb.equivalences() == []
    kb.close()


# -- kb words, kb why, kb forget wID ------------------------------------------------------------

def _kb(*argv: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "apprentice", "kb", *argv], capture_output=True,
                          text=True, timeout=300)


def test_kb_words_why_and_forget(talk: Conversation, kb: KnowledgeBase, db_path: str) -> None:
    teach_cold(talk)
    talk.meet("Ada").script("I'm so parky.", "Yes.")
    words = _kb("words", "--db", db_path)
    assert words.returncode == 0 and "w1" in words.stdout and "parky" in words.stdout
    assert "Ada" in words.stdout
    why = _kb("why", "I am parky", "--db", db_path)
    assert why.returncode == 0, why.stderr
    assert "'parky' means being cold: Ada said so on 14 December 2026" in why.stdout
    assert "drink a hot tea" in why.stdout
    wrong = _kb("forget", "wx", "--db", db_path)
    assert wrong.returncode == 2 and wrong.stderr.count("\n") == 1
    missing = _kb("forget", "w9", "--yes", "--db", db_path)
    assert missing.returncode == 1 and "no learned phrase w9" in missing.stderr
    forgot = _kb("forget", "w1", "--yes", "--db", db_path)
    assert forgot.returncode == 0 and "Forgot w1" in forgot.stdout
    assert kb.equivalences() == [] and len(kb.triples()) == 1  # the triple stays
    assert talk.meet("Ben", day=2).say("I am parky.").acts == CHECKED


def test_a_noun_by_another_name_is_checked_and_a_thing_not_found_is_one_lost(
        talk: Conversation, kb: KnowledgeBase) -> None:
    talk.meet("Kate").script("My pushchair is broken.", "I can't carry my son all day.",
                             "Yes", "Borrow one from the customer desk.")
    check = talk.meet("Kevin", day=2).say("My stroller is broken.")
    assert check.acts == CHECKED and check.text.startswith(
        "Do you mean like your pushchair being broken? If so, "), check.text
    assert "borrow one from the customer desk" in talk.say("Yes.").text
    talk.meet("Sam").script("I lost my wallet.", "I can't pay for anything.", "Yes",
                            "Go to the lost property office.")
    met = talk.meet("Megan", day=2).say("I can't find my wallet anywhere.")
    assert met.acts == ("suggest",) and "lost property office" in met.text  # not asked
    assert {e.phrase_key for e in kb.equivalences()} == {"broken stroller"}


def test_an_ailment_one_cannot_stop_is_one_has_and_a_pounding_head_aches() -> None:
    assert "have hiccup" in same_keys("hiccup not stop")
    assert "hiccup not stop" in same_keys("have hiccup")
    assert "have headache" in same_keys("head pound")
    assert not any("have" in k.split() for k in same_keys("not stop talk"))
    assert "cry" in same_keys("cry not stop")  # "won't stop crying" is crying
    assert "cold have" in same_keys("catch cold") and "cold have" not in same_keys("cold get")
    assert "cough have" in same_keys("cough")  # "this cough" is one had
    assert "broken phone screen" in same_keys("phone screen smash")


@pytest.mark.parametrize(("known", "said"), [
    ("nappy out", "have left nappy not"), ("dead phone", "battery out phone run"),
    ("massive queue", "line long"), ("coffee spill", "latte spill"),
    ("need toilet", "toilet use"), ("card cash machine swallow", "card cash debit eat machine"),
    ("battery car flat", "car dead"), ("have headache", "head pounding"),
    ("card declined", "card machine reject"), ("phone screen smash", "cracked phone screen"),
    ("dead phone", "battery low"),
    ("key lose", "find key not"), ("find key not", "key miss"), ("lost", "miss"),
    ("ache leg", "kill leg"), ("hurt leg", "leg sore"), ("back hurt", "back sore"),
    ("break nail", "broken down nail"), ("broken nail", "break nail off"),
    ("not tape", "gone tape"), ("have not phone signal", "have not signal"),
    ("hungry", "eaten not"), ("change", "fresh nappy need"),
    ("broken machine ticket", "give machine not ticket"),
    ("thirsty", "drink had not"), ("cry not stop", "cry"),
])
def test_the_same_trouble_in_other_words_is_one_key_away(known: str, said: str) -> None:
    assert known in same_keys(said), said


def test_other_troubles_stay_apart() -> None:
    assert "coffee spill" not in same_keys("phone drop")
    assert "long queue" not in same_keys("long wait")
    assert "dead phone" not in same_keys("dead car")
    assert not any(k in same_keys("bus miss") for k in ("bus lose", "bus find not"))
    assert "hurt leg" not in same_keys("leg shaky")
    assert "hungry" not in same_keys("eat not")  # "I can't eat" is no hunger


def test_one_sense_is_never_close_to_another() -> None:
    # WordNet makes "hear" kin to "see" (to learn of something); not hearing is no trouble seeing
    assert "not see stage" not in close_keys("hear not stage")
    assert "film not see" not in close_keys("film hear not")
