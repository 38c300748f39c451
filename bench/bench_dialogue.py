"""Latency of the learning dialogue through the real actor system, by knowledge-base size.

Replays the two example conversations (Max teaches, Tina benefits) through all actors, the real
spaCy pipeline, SQLite (WAL, synchronous=FULL) and clingo, with the knowledge base pre-filled with
synthetic triples, and prints startup time and median / p99 latency per turn.

    .venv/bin/python bench/bench_dialogue.py [--sizes 100 1000 10000] [--reps 20]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from datetime import datetime, timedelta
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from apprentice.actors.messages import Retract  # noqa: E402
from apprentice.actors.shell import request  # noqa: E402
from apprentice.actors.system import Mind  # noqa: E402
from apprentice.knowledge.records import Concept, Teaching  # noqa: E402
from apprentice.knowledge.store import KnowledgeBase  # noqa: E402

MAX = ["It is so Annoying.", "Yes.", "It is freezing.", "I will get cold.", "Yes.",
       "By wearing a coat."]
TINA = ["I am freezing.", "Thank you."]
AT = datetime(2026, 12, 1, 9)


def fill(path: str, size: int) -> float:
    """Pre-fill a knowledge base with `size` synthetic triples; returns the seconds it took.

    The filler is reachable from the measured utterances: every filler triple is another
    problem that makes you get cold, so Tina's "I am freezing." (freezing -> getting cold)
    grounds all of them. None is solved yet (the robot would otherwise suggest a way to avoid
    getting cold as soon as Max says it) and none is about freezing itself, so Max is still
    asked why freezing is a problem and taught how to avoid getting cold.
    """
    started = time.perf_counter()
    kb = KnowledgeBase(path)
    cold = Concept("cold get", "get cold")
    kb.teach_many(
        Teaching(person=f"teacher{i % 50}", problem=Concept(f"problem{i}", f"have problem{i}"),
                 cause=cold, solution=None, at=AT,
                 contexts=("temperature",) if i % 7 == 0 else ())
        for i in range(size))
    kb.close()
    return time.perf_counter() - started


def replay(mind: Mind, reps: int) -> list[float]:
    """Milliseconds per turn over `reps` replays of both conversations."""
    times: list[float] = []
    at = AT + timedelta(days=13)
    for rep in range(reps):
        for person, lines in ((f"Max{rep}", MAX), (f"Tina{rep}", TINA)):
            mind.meet(person)
            for line in lines:
                started = time.perf_counter()
                reply = mind.hear(line, at)
                times.append((time.perf_counter() - started) * 1000)
        assert reply.acts == ("welcome",), reply
        learned = [t for t in mind.triples() if t.problem.key == "freeze"]
        for triple in learned:  # forget it, so the next replay learns it again
            request(mind.refs["kb"], Retract(triple.id, at, "benchmark"))
    return times


def main() -> None:
    """Run the benchmark and print one table row per size."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 1000, 10000])
    parser.add_argument("--reps", type=int, default=20)
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for size in args.sizes:
            path = str(Path(folder) / f"kb{size}.sqlite")
            filled = fill(path, size)
            started = time.perf_counter()
            with Mind(path) as mind:
                startup = time.perf_counter() - started
                mind.meet("warmup")
                mind.hear("Hello", AT)
                times = sorted(replay(mind, args.reps))
            p99 = times[min(len(times) - 1, int(len(times) * 0.99))]
            rows.append((size, filled, startup, statistics.median(times), p99, len(times)))
    print(f"{'triples':>8} {'fill s':>7} {'startup s':>9} {'median ms':>9} {'p99 ms':>7} "
          f"{'turns':>6}")
    for size, filled, startup, median, p99, turns in rows:
        print(f"{size:>8} {filled:>7.1f} {startup:>9.2f} {median:>9.1f} {p99:>7.1f} {turns:>6}")
    base = rows[0][3]
    print(f"largest/smallest median: {rows[-1][3] / base:.2f}x")


if __name__ == "__main__":
    main()
