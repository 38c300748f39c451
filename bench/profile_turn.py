"""Where a reasoning turn's time goes, on a realistic knowledge base (issue 11).

Builds the knowledge base once (`bench_scale.build`, kept at PATH for the next run), starts the
real mind on it, replays `bench_scale.VISIT` and, for the turns that reason (suggest or tell),
prints the median time of each step on the turn's path, the bare parse of the same utterance,
and what is left for the actor hops and everything not timed. Steps are timed by wrapping the
real functions; nothing is replaced.

    .venv/bin/python bench/profile_turn.py [--size 100000] [--path /tmp/kb100k.sqlite]
                                           [--reps 30]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import threading
import time
from collections import defaultdict
from collections.abc import Callable
from datetime import timedelta
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE))

from bench_scale import AT, REASONING, VISIT, build  # noqa: E402

_spans: list[tuple[str, float]] = []
_lock = threading.Lock()


def _timed(owner: Any, attribute: str, name: str) -> None:
    """Wrap `owner.attribute` so each call's duration is recorded as `name`."""
    original: Callable[..., Any] = getattr(owner, attribute)

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        began = time.perf_counter()
        try:
            return original(*args, **kwargs)
        finally:
            with _lock:
                _spans.append((name, (time.perf_counter() - began) * 1000))

    setattr(owner, attribute, wrapper)


def instrument() -> list[str]:
    """Wrap the steps of a turn's path; returns their names in path order."""
    from apprentice.actors import dialogue, kb
    from apprentice.knowledge import store
    from apprentice.nlp import analysis, context, talk
    from apprentice.nlp import dialogue as learning
    from apprentice.rules import reasoner

    steps = [
        (dialogue.DialogueActor, "hear", "dialogue actor"),
        (analysis.SemanticAnalyser, "analyse", "analyse (parse+analysis)"),
        (context.ContextExtractor, "extract", "context extraction"),
        (kb.Follower, "follow", "follow the change feed"),
        (store.KnowledgeBase, "log", "log commit"),
        (learning.LearningDialogue, "respond", "respond (dialogue)"),
        (talk.Talk, "meant", "learned meaning lookup"),
        (reasoner.Reasoner, "reason", "reasoning"),
        (reasoner, "solve", "clingo solve"),
    ]
    for owner, attribute, name in steps:
        _timed(owner, attribute, name)
    return [name for _, _, name in steps]


def profile(path: str, reps: int) -> None:
    """Replay visits on the mind and print the median of every step of reasoning turns."""
    names = instrument()
    from apprentice.actors.system import Mind
    from apprentice.nlp.pipeline import load_pipeline

    per_step: dict[str, list[float]] = defaultdict(list)
    totals: list[float] = []
    bare: list[float] = []
    with Mind(path) as mind:
        mind.talk("warmup").hear("Hello.", AT)
        nlp = load_pipeline()
        for rep in range(reps):
            talk = mind.talk(f"visitor{rep}", resume=False)
            for line, world in VISIT:
                if world is not None:
                    mind.perceive(*world)
                with _lock:
                    _spans.clear()
                began = time.perf_counter()
                reply = talk.hear(line, AT + timedelta(minutes=rep))
                took = (time.perf_counter() - began) * 1000
                with _lock:
                    spans = list(_spans)
                began = time.perf_counter()
                nlp(line)
                parse = (time.perf_counter() - began) * 1000
                if not REASONING & set(reply.acts):
                    continue
                totals.append(took)
                bare.append(parse)
                sums: dict[str, float] = defaultdict(float)
                for name, ms in spans:
                    sums[name] += ms
                for name in names:
                    per_step[name].append(sums.get(name, 0.0))
            talk.end()
            mind.perceive("weather", None)
    print(f"{len(totals)} reasoning turns on {path}")
    print(f"  {'turn (as the caller waits)':<30} {statistics.median(totals):6.2f} ms "
          f"(p99 {sorted(totals)[int(len(totals) * 0.99)]:.2f})")
    print(f"  {'bare spaCy parse':<30} {statistics.median(bare):6.2f} ms "
          f"-> {statistics.median(totals) / statistics.median(bare):.2f}x")
    for name in names:
        print(f"  {name:<30} {statistics.median(per_step[name]):6.2f} ms")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=100_000)
    parser.add_argument("--path", default=None, help="the knowledge base, built if missing")
    parser.add_argument("--reps", type=int, default=30)
    args = parser.parse_args()
    path = args.path or f"/tmp/apprentice-profile-{args.size}.sqlite"
    if not Path(path).exists():
        print(build(path, args.size))
    profile(path, args.reps)


if __name__ == "__main__":
    main()
