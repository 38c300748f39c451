"""How well the robot understands people as they really talk, measured on data/eval/language.yaml.

Every utterance goes through the real spaCy pipeline, the semantic analyser and the learning
dialogue over a real SQLite knowledge base and clingo (no actors: the same classes the actors
wrap). It prints:

- problem detection: precision and recall of "this states a problem" (the robot goes on to learn
  or suggest, or asks "Is that a problem for you?" when unsure; both count as detected);
- concept match: the utterance's concept is the one it must meet, and not the one it must not
  (and, of the misses, how many are close enough that the robot asks "Do you mean like ...?");
- polarity and person: negation kept, and whom it is about;
- false suggestions: utterances that state no problem but got a suggestion, with a knowledge
  base that knows a dozen everyday problems;
- wrong slots: answers stored as a cause or solution when they were not one (slot tests); a
  cause stored with the wrong relation (where the problem came from, slot `origin`, kept as what
  it leads to, slot `cause`, or the reverse) is a wrong slot too;
- one-sentence teaching: lessons in one sentence learned right, and triples learned wrong
  (lesson tests: a triple stored that was not the one taught, or from a sentence teaching none;
  each part is judged as concepts are, by meeting the one taught; a triple whose solution the
  robot is still asking for is unfinished, not wrong; a lesson without a cause is right when
  the robot asks why and stores nothing yet).

    .venv/bin/python bench/bench_language.py [--verbose] [--set data/eval/language.yaml]
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
import time
from dataclasses import dataclass
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from apprentice.actors.memory import LocalMemory  # noqa: E402
from apprentice.knowledge.entries import KnowledgeEntry  # noqa: E402
from apprentice.knowledge.store import KnowledgeBase  # noqa: E402
from apprentice.nlp.analysis import SemanticAnalyser  # noqa: E402
from apprentice.nlp.context import ContextExtractor  # noqa: E402
from apprentice.nlp.dialogue import LearningDialogue  # noqa: E402
from apprentice.nlp.events import classify  # noqa: E402
from apprentice.nlp.meaning import close_keys, same_keys  # noqa: E402
from apprentice.nlp.normaliser import Normaliser  # noqa: E402
from apprentice.nlp.pipeline import load_pipeline  # noqa: E402
from apprentice.nlp.preteach import preteach  # noqa: E402
from apprentice.nlp.script import script  # noqa: E402

EVAL = Path(__file__).resolve().parent.parent / "data" / "eval"
SETS = [EVAL / "language.yaml", EVAL / "language_heldout.yaml", EVAL / "language_blind.yaml",
        EVAL / "language_blind3.yaml", EVAL / "language_blind4.yaml", EVAL / "language_blind5.yaml",
        EVAL / "language_blind6.yaml", EVAL / "language_blind7.yaml",
        EVAL / "language_blind8.yaml", EVAL / "language_blind9.yaml",
        EVAL / "language_blind10.yaml", EVAL / "language_blind11.yaml",
        EVAL / "language_blind12.yaml", EVAL / "language_blind13.yaml",
        EVAL / "language_blind14.yaml", EVAL / "language_blind15.yaml",
        EVAL / "language_blind16.yaml", EVAL / "language_blind17.yaml",
        EVAL / "language_blind18.yaml", EVAL / "language_blind19.yaml",
        EVAL / "language_blind20.yaml", EVAL / "language_blind21.yaml",
        EVAL / "language_blind22.yaml", EVAL / "language_blind23.yaml",
        EVAL / "language_blind24.yaml", EVAL / "language_blind25.yaml",
        EVAL / "language_blind26.yaml", EVAL / "language_blind27.yaml",
        EVAL / "language_blind28.yaml", EVAL / "language_blind29.yaml",
        EVAL / "language_blind30.yaml", EVAL / "language_blind31.yaml",
        EVAL / "language_blind32.yaml", EVAL / "language_blind33.yaml",
        EVAL / "language_blind34.yaml", EVAL / "language_blind35.yaml"]
AT = datetime(2026, 12, 14, 9)
DETECTED = ("problem", "lack", "unsure", "complaint")
KNOWN = [  # what the robot knows when false suggestions are counted
    ("It is freezing.", "I will get cold.", "Wear a coat."),
    ("It is raining.", "I will get wet.", "Take an umbrella."),
    ("I am hungry.", "I will faint.", "Eat a sandwich."),
    ("I am tired.", "I will fall asleep.", "Sit down on a bench."),
    ("I lost my keys.", "I can't get home.", "Ask at the information desk."),
    ("I am cold.", "I will get ill.", "Drink a hot tea."),
    ("The train is late.", "I won't catch my flight.", "Take a taxi."),
    ("My phone is dead.", "I can't call my wife.", "Charge it at the kiosk."),
    ("I need a coat.", "I will get cold.", "Buy one at the coat shop."),
    ("It is noisy.", "I will get a headache.", "Use earplugs."),
    ("I am thirsty.", "I will get dehydrated.", "Drink some water."),
    ("My feet hurt.", "I can't walk.", "Sit down on a bench."),
    ("I am bored.", "I will get grumpy.", "Go to the cinema."),
]


@dataclass
class Item:
    say: str
    section: str
    problem: bool | None = None
    meets: str | None = None
    not_meets: str | None = None
    polarity: str | None = None
    about: str | None = None


def read(path: Path) -> tuple[list[Item], list[dict[str, Any]], list[dict[str, Any]]]:
    """An evaluation file's utterances, slot tests and lessons; slot tests and lessons may sit
    in a section of their own or at the top level (`slots:`, `lessons:`)."""
    doc = yaml.safe_load(path.read_text())
    items: list[Item] = []
    slots: list[dict[str, Any]] = list(doc.get("slots", []))
    lessons: list[dict[str, Any]] = list(doc.get("lessons", []))
    for section in doc["sections"]:
        defaults = section.get("expect", {})
        for raw in section.get("items", []):
            fields = {**defaults, **({"say": raw} if isinstance(raw, str) else raw)}
            items.append(Item(section=section["name"], **fields))
        slots.extend(section.get("slots", []))
        lessons.extend(section.get("lessons", []))
    return items, slots, lessons


class Bench:
    def __init__(self) -> None:
        self.nlp = load_pipeline()
        self.analyser = SemanticAnalyser(self.nlp)
        self.extractor = ContextExtractor(self.nlp.vocab)
        self.normaliser = Normaliser(self.nlp)
        self.events = script().events
        self.folder = tempfile.mkdtemp(prefix="bench-language-")
        self.count = 0

    def fresh(self, known: bool) -> tuple[KnowledgeBase, LocalMemory]:
        self.count += 1
        db = f"{self.folder}/kb{self.count}.sqlite"
        if known:
            entries = [KnowledgeEntry(problem=p, cause=c, solution=s, taught_by="Teacher")
                       for p, c, s in KNOWN]
            preteach(db, entries, self.normaliser, AT - timedelta(days=1))
        kb = KnowledgeBase(db)
        return kb, LocalMemory(kb)

    def event(self, text: str) -> str:
        return classify(self.analyser.analyse(text), self.events)

    def key(self, text: str) -> str | None:
        content = self.analyser.analyse(text).content
        return content.key if content is not None else self.normaliser.key(text)

    def say(self, dialogue: LearningDialogue, text: str, at: datetime) -> tuple[str, ...]:
        analysis = self.analyser.analyse(text)
        return dialogue.respond(analysis, self.extractor.extract(analysis), at).acts


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--set", type=Path, action="append",
                        help="an evaluation file (default: both under data/eval/)")
    parser.add_argument("--verbose", "-v", action="store_true", help="print every miss")
    args = parser.parse_args()
    bench = Bench()
    for path in args.set or SETS:
        evaluate(bench, path, args.verbose)


def evaluate(bench: Bench, path: Path, verbose: bool) -> None:
    """Measure one evaluation file and print its numbers (and, verbose, every miss)."""
    items, slot_tests, lesson_tests = read(path)
    started = time.perf_counter()
    misses: list[str] = []

    tp = fp = fn = tn = 0
    for item in items:
        if item.problem is None:
            continue
        event = bench.event(item.say)
        found = event in DETECTED
        tp += found and item.problem
        fp += found and not item.problem
        fn += not found and item.problem
        tn += not found and not item.problem
        if found != item.problem:
            misses.append(f"problem {'missed' if item.problem else 'false'}: {item.say!r} "
                          f"(event {event})")

    concept_ok = concept_all = checked = falsely_checked = 0
    for item in items:
        key = bench.key(item.say)
        for other, same in ((item.meets, True), (item.not_meets, False)):
            if other is None:
                continue
            concept_all += 1
            other_key = bench.key(other)
            # Met: the same key, or the same words in other forms (nlp/meaning.py: same_keys).
            met = key == other_key or (key is not None and other_key in same_keys(key))
            ok = met == same
            concept_ok += ok
            # Not met, but close enough that the robot asks "Do you mean like ...?"
            checked += same and not ok and other_key in close_keys(key)
            falsely_checked += not same and other_key in close_keys(key)
            if not ok:
                relation = "must meet" if same else "must not meet"
                misses.append(f"concept: {item.say!r} [{key}] {relation} {other!r} [{other_key}]")

    polarity_ok = polarity_all = about_ok = about_all = 0
    for item in items:
        analysis = bench.analyser.analyse(item.say)
        if item.polarity is not None:
            polarity_all += 1
            negated = analysis.content.negated if analysis.content else analysis.negated
            ok = negated == (item.polarity == "neg")
            polarity_ok += ok
            if not ok:
                misses.append(f"polarity: {item.say!r} expected {item.polarity}")
        if item.about is not None:
            about_all += 1
            # Dialect "me" is "my" ("me dad"): the robot says whom it is about in plain words.
            ok = (analysis.person or "").lower() == re.sub(r"^(me|ma) ", "my ", item.about.lower())
            about_ok += ok
            if not ok:
                misses.append(f"about: {item.say!r} expected {item.about!r}, "
                              f"got {analysis.person!r}")

    kb, memory = bench.fresh(known=True)
    suggested = unrelated = 0
    for item in items:
        if item.problem is not False:
            continue
        unrelated += 1
        acts = bench.say(LearningDialogue("Visitor", memory), item.say, AT)
        if "suggest" in acts:
            suggested += 1
            misses.append(f"false suggestion: {item.say!r}")
    kb.close()

    wrong = slot_all = right = 0
    for test in slot_tests:
        variants = [False, True] if test.get("cause") else [False]
        for after_yes in variants:
            slot_all += 1
            kb, memory = bench.fresh(known=False)
            dialogue = LearningDialogue("Teacher", memory)
            at = AT
            lines = [test["problem"], *([test["cause"]] if test.get("cause") else []),
                     *(["Yes."] if after_yes else []), test["answer"]]
            for line in lines:
                at += timedelta(seconds=20)
                bench.say(dialogue, line, at)
            said = bench.analyser.analyse(test["answer"])
            answer = {bench.key(test["answer"]), said.detail.key if said.detail else None}
            stored = set()
            for triple in kb.triples():
                cause = "origin" if triple.origin else "cause"  # the relation it was kept as
                if triple.cause.key in answer and not test.get("cause"):
                    stored.add(cause)
                if triple.solution is not None and triple.solution.key in answer:
                    stored.add("solution")
                if test.get("cause") and triple.cause.key in answer and \
                        triple.cause.key != bench.key(test["cause"]):
                    stored.add(cause)
            expected = test["slot"]
            bad = stored - {expected}
            wrong += bool(bad)
            right += expected == "none" and not stored or expected in stored
            if bad or (expected != "none" and expected not in stored):
                misses.append(f"slot: {test['answer']!r} after {lines[:-1]} expected {expected},"
                              f" stored {sorted(stored) or 'nothing'}")
            kb.close()

    taught, learned_wrong = lessons(bench, lesson_tests, misses)

    precision = tp / (tp + fp) if tp + fp else 1.0
    recall = tp / (tp + fn) if tp + fn else 1.0
    print(f"language evaluation set: {path.name}, {len(items)} utterances, "
          f"{slot_all} slot tests ({time.perf_counter() - started:.1f} s)")
    print(f"  problem detection   precision {precision:.3f}  recall {recall:.3f}  "
          f"(tp {tp}, fp {fp}, fn {fn}, tn {tn})")
    print(f"  concept match       accuracy {concept_ok / max(concept_all, 1):.3f}  "
          f"({concept_ok}/{concept_all});  of the misses, asked \"Do you mean like ...?\" "
          f"{checked};  asked about one it must not meet {falsely_checked}")
    print(f"  polarity            accuracy {polarity_ok / max(polarity_all, 1):.3f}  "
          f"({polarity_ok}/{polarity_all})")
    print(f"  whom it is about    accuracy {about_ok / max(about_all, 1):.3f}  "
          f"({about_ok}/{about_all})")
    print(f"  false suggestions   rate {suggested / max(unrelated, 1):.3f}  "
          f"({suggested}/{unrelated} utterances stating no problem)")
    print(f"  wrong slot          rate {wrong / max(slot_all, 1):.3f}  ({wrong}/{slot_all});"
          f"  right slot {right}/{slot_all}")
    if lesson_tests:
        print(f"  one-sentence        right {taught}/{len(lesson_tests)};"
              f"  triples learned wrong {learned_wrong}")
    if verbose:
        for miss in misses:
            print("  -", miss)


def lessons(bench: Bench, tests: list[dict[str, Any]], misses: list[str]) -> tuple[int, int]:
    """Lesson tests: how many were learned as taught, and how many triples were learned wrong."""
    right = wrong = 0
    for test in tests:
        kb, memory = bench.fresh(known=False)
        dialogue = LearningDialogue("Teacher", memory)
        at = AT
        acts: tuple[str, ...] = ()
        for line in [test["say"], *([test["then"]] if test.get("then") else [])]:
            at += timedelta(seconds=20)
            acts = bench.say(dialogue, line, at)
        stored = [(t.problem.key, t.cause.key, t.solution.key if t.solution else None)
                  for t in kb.triples()]
        kb.close()
        if test.get("learns") == "none":
            expected = None
        elif "cause" not in test:
            # No cause said and none given after: nothing may be stored yet; the robot asks why.
            wrong += len(stored)
            right += not stored and "ask_why" in acts
            if stored or "ask_why" not in acts:
                misses.append(f"lesson: {test['say']!r} expected a why asked and nothing "
                              f"stored, got {acts}, stored {stored}")
            continue
        else:
            solution = bench.analyser.analyse(test["solution"]) if test.get("solution") else None
            expected = (bench.key(test["problem"]), bench.key(test["cause"]),
                        (solution.detail or solution.content).key  # type: ignore[union-attr]
                        if solution else None)
        # A triple still without its solution (the robot asked for one) is unfinished, not
        # wrong; any part that is stored must meet the part taught.
        bad = [t for t in stored if not _meets(t, expected, unfinished=True)]
        wrong += len(bad)
        learned = expected is not None and any(_meets(t, expected) for t in stored)
        right += learned or expected is None and not stored
        if bad or (expected is not None and not learned):
            misses.append(f"lesson: {test['say']!r} expected {expected}, stored {stored}")
    return right, wrong


def _meets(stored: tuple[str | None, ...], expected: tuple[str | None, ...] | None,
           unfinished: bool = False) -> bool:
    """Each part of a stored triple meets the part taught, as concepts meet: the same key, or
    the same words in other forms ("get stuck" is "be stuck"). With `unfinished`, a solution
    not stored yet meets any."""
    return expected is not None and all(
        a == b or a is not None and b is not None and (b in same_keys(a) or a in same_keys(b))
        or (unfinished and n == 2 and a is None)
        for n, (a, b) in enumerate(zip(stored, expected, strict=True)))


if __name__ == "__main__":
    main()
