"""data/dialogue.yaml is checked against the code when it is loaded, and it alone drives the talk.

Each broken definition is the shipped file with one edit, loaded with the real registries of
nlp/actions.py and nlp/events.py: the error is one line naming the file and the key path.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import DAY1

from apprentice.actors.memory import LocalMemory
from apprentice.knowledge.errors import DocumentError
from apprentice.nlp.actions import ACTIONS
from apprentice.nlp.analysis import SemanticAnalyser
from apprentice.nlp.context import ContextExtractor
from apprentice.nlp.dialogue import LearningDialogue
from apprentice.nlp.events import RECOGNISERS, SIGNALS
from apprentice.nlp.script import Script, Transition, load_script, script

SHIPPED = Path(__file__).resolve().parent.parent / "data" / "dialogue.yaml"


def variant(tmp_path: Path, old: str, new: str) -> Path:
    """The shipped definition with `old` (which occurs exactly once) replaced by `new`."""
    text = SHIPPED.read_text(encoding="utf-8")
    assert text.count(old) == 1, f"{old!r} is not in the shipped file exactly once"
    path = tmp_path / "dialogue.yaml"
    path.write_text(text.replace(old, new), encoding="utf-8")
    return path


def load_error(path: Path) -> DocumentError:
    with pytest.raises(DocumentError) as caught:
        load_script(path)
    error = caught.value
    assert "\n" not in str(error) and str(error).startswith(f"{path}: {error.path}: ")
    return error


def every_transition(d: Script) -> list[Transition]:
    tables = [d.general, d.asking, *(s.events for s in d.states.values()), *d.actions.values()]
    found: list[Transition] = []
    while tables:
        for transition in tables.pop().values():
            found.append(transition)
            tables.append(transition.outcomes)
    return found


def test_the_shipped_definition_uses_every_action_and_maps_every_outcome() -> None:
    d = script()
    assert {t.do for t in every_transition(d) if t.do} == set(ACTIONS)
    assert {name: set(table) for name, table in d.actions.items()} == {
        name: set(a.outcomes) for name, a in ACTIONS.items()}
    assert set(d.events) == set(RECOGNISERS) and tuple(d.signals) == SIGNALS
    assert "nothing_better" not in d.prompts  # a prompt nothing said is gone


@pytest.mark.parametrize(("old", "new", "path", "words"), [
    ("problem: {do: learn_cause}", "problem: {do: learn_caus}",
     "states.ask_why.events.problem.do", "unknown action 'learn_caus'"),
    ('"yes": {say: ask_solution, then: ask_solution}',
     '"yes": {say: ask_solution, then: ask_solutoin}',
     "states.ask_solvable.events.yes.then", "unknown state 'ask_solutoin'"),
    ("      thanks: {do: confirm_suggestion}", "      thank: {do: confirm_suggestion}",
     "states.suggested.events.thank", "unknown event 'thank'"),
    ("  - content          #", "  - contents         #",
     f"events[{script().events.index('content')}]",
     "the event 'contents' has no recogniser"),
    ("  - content          #", "  #", "events",
     "the event 'content' has a recogniser in nlp/events.py but is not listed"),
    ("  thanks: {say: welcome, then: idle}", "  thanks: {say: welcom, then: idle}",
     "general.thanks.say", "unknown prompt 'welcom'"),
    ("  ask_bothered:\n    prompt: ask_bothered", "  ask_bothered:\n    prompt: ask_botherd",
     "states.ask_bothered.prompt", "unknown prompt 'ask_botherd'"),
    ("    new: {say: ask_why, then: ask_why}", "    fresh: {say: ask_why, then: ask_why}",
     "actions.consider_problem.fresh", "the action never returns 'fresh'"),
    ("    activity: {say: nice_time}", "",
     "actions.consider_statement", "no transition for the outcome 'activity'"),
    ("outcomes: {thanked:", "outcomes: {thank:",
     "states.suggested.events.thanks_goodbye.outcomes.thank",
     "the action 'confirm_suggestion' has no outcome 'thank'"),
    ("      lack: {do: lack_after_suggestion}\n", "",
     "actions.lack_after_suggestion", "'lack_after_suggestion' (nlp/actions.py) is run by no"),
    ("    new_problem: {do: consider_problem}", "    new_problem: {do: lack_after_suggestion}",
     "actions.lack_after_suggestion", "lead back to the action 'lack_after_suggestion'"),
    ('  welcome: "You\'re welcome."', '  welcome: "You\'re welcome."\n  unused: "Never said."',
     "acts.unused", "the prompt has no dialogue act"),
    ("  welcome: welcome\n", "  welcome: welcome\n  nothing_better: sympathize\n",
     "acts.nothing_better", "unknown prompt 'nothing_better'"),
    ("  negated: {say: glad, then: idle}", "  negated: {say: glad, do: consider_problem}",
     "general.negated", "either says and goes on"),
    ("  adopted: {then: suggested}\n", "",
     "general", "must handle every event; missing: adopted"),
    ("  - adopted ", "  - adopt ", "signals[1]", "'adopt' is not a signal the robot raises"),
])
def test_a_broken_definition_fails_at_load_naming_the_key_path(
        tmp_path: Path, old: str, new: str, path: str, words: str) -> None:
    error = load_error(variant(tmp_path, old, new))
    assert error.path == path and words in str(error)


def test_a_typo_gets_the_nearest_name_as_a_hint(tmp_path: Path) -> None:
    error = load_error(variant(tmp_path, "problem: {do: learn_cause}",
                               "problem: {do: learn_caus}"))
    assert error.hint == "did you mean 'learn_cause'?"


def test_a_prompt_no_transition_says_is_dead(tmp_path: Path) -> None:
    path = variant(tmp_path, '  welcome: "You\'re welcome."\n',
                   '  welcome: "You\'re welcome."\n  never: "Nobody says this."\n')
    text = path.read_text(encoding="utf-8").replace("  welcome: welcome\n",
                                                    "  welcome: welcome\n  never: chat\n")
    path.write_text(text, encoding="utf-8")
    error = load_error(path)
    assert (error.path, error.why) == ("prompts.never", "no transition says this prompt")


def test_an_unquoted_yes_is_refused_with_a_hint(tmp_path: Path) -> None:
    error = load_error(variant(tmp_path, '  "yes": {say: chat_ok, then: idle}',
                               "  yes: {say: chat_ok, then: idle}"))
    assert error.path.startswith("general") and "quote it" in str(error)


def test_a_behaviour_is_added_in_the_data_alone(
        tmp_path: Path, memory: LocalMemory, analyser: SemanticAnalyser,
        extractor: ContextExtractor) -> None:
    # While a question is open, "How are you?" is answered and the question asked again.
    path = variant(tmp_path, "  greeting: {say: greet_again, reprompt: true}\n",
                   "  greeting: {say: greet_again, reprompt: true}\n"
                   "  how_are_you: {say: how_are_you, reprompt: true}\n")

    def conversation(definition: Script | None) -> list[tuple[str, ...]]:
        dialogue = LearningDialogue("Max", memory, definition)
        lines = ("It is freezing.", "How are you?", "I will get cold.")
        return [dialogue.respond(analysis, extractor.extract(analysis), DAY1).acts
                for analysis in map(analyser.analyse, lines)]

    # The shipped definition: the question is dropped, and the cause is taken as a new problem.
    assert conversation(None) == [("ask_why",), ("chat",), ("ask_why",)]
    assert conversation(load_script(path)) == [("ask_why",), ("chat", "ask_why"),
                                               ("ask_solvable",)]
