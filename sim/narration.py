"""Plans and failures in words: "What are you doing?" and "I could not reach Tina because..."."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

from clingo import Symbol

from apprentice.nlp.inflection import inflect
from apprentice.sim.events import Failure

__all__ = ["describe_plan", "give_up_sentence", "IDLE"]

IDLE = "I am looking out for visitors I could help."


def _phrase(action: Symbol, label: Callable[[str], str], messages: Mapping[int, str],
            ongoing: bool, listener: str | None = None) -> str:
    """Return an action as a verb phrase, in the -ing form if ``ongoing``.

    The person listening is "you": "I am telling you where to buy it", not "telling Tina".
    """
    name, args = action.name, action.arguments
    who = args[0].string if args and args[0].type.name == "String" else ""
    if listener is not None and who == listener:
        who = "you"
    if name == "goto":
        verb, rest = "go", f"to the {label(args[0].name)}"
    elif name == "approach":
        verb, rest = "walk", f"up to {who}"
    elif name == "face":
        verb, rest = "turn", f"to {who}"
    elif name == "point":
        verb, rest = "point", f"{who} to the {label(args[1].name)}"
    elif name == "guide":
        verb, rest = "take", f"{who} towards the {label(args[1].name)}"
    elif name == "wait":
        verb, rest = "wait", "for someone who is coming to me"
    elif args[1].name == "where":
        verb, rest = "tell", f"{who} where to buy it"
    else:
        verb, rest = "tell", f'{who}: "{messages.get(args[1].arguments[0].number, "")}"'
    return f"{inflect(verb, 'VBG') if ongoing else verb} {rest}"


def describe_plan(plan: Sequence[Symbol], label: Callable[[str], str],
                  messages: Mapping[int, str], listener: str | None = None) -> str:
    """Narrate a plan whose first action is under way.

    Args:
        plan: Remaining actions, the current one first.
        label: Spoken name of a map location.
        messages: Words of the plan's messages.
        listener: Who asked, addressed as "you".
    """
    if not plan:
        return IDLE
    now = _sentence(f"I am {_phrase(plan[0], label, messages, True, listener)}")
    later = [_phrase(a, label, messages, False, listener) for a in plan[1:]]
    if not later:
        return now
    if len(later) > 1:
        return f"{now} " + _sentence(f"Then I will {', '.join(later[:-1])} and {later[-1]}")
    return f"{now} " + _sentence(f"Then I will {later[0]}")


def _sentence(text: str) -> str:
    """End with a full stop, unless a quoted message already ends it."""
    return text if text.endswith(('."', '?"', '!"')) else text + "."


def give_up_sentence(person: str, guide_to: str | None, failure: Failure,
                     label: Callable[[str], str], pronoun: Callable[[str], str]) -> str:
    """Say why the robot gave up ("I could not reach Tina because the corridor is blocked.")."""
    what = f"take {person} to the {label(guide_to)}" if guide_to else f"reach {person}"
    return f"I could not {what} because {failure.words(label, pronoun)}."
