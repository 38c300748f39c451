"""A mind that stays fast as it learns: the real mind on realistic knowledge bases of 100 to
100,000 triples (issue 11).

For each size, in a fresh process (so start-up and RSS are the mind's own):

- builds the knowledge base with `shape.teachings` (Zipf causes, chains, 10 % unsolved, 20 %
  taught twice) through the store's one way of learning, `KnowledgeBase.merge` in one batch,
  and reports the import rate; then times single teaching steps on that base (knowledge-base
  time only);
- starts the real mind (`Mind(db)`: spaCy, clingo, SQLite, actors) and times it to the first
  reply; replays visitors whose utterances reach the data, interleaved with the bare spaCy
  parse of the same utterances; prints median and p99 of all turns and of reasoning turns
  (replies that suggest or tell), the ratio of reasoning turns to the bare parse of their own
  utterances, and RSS;
- talks to the one mind from 100 threads at once (`Mind.talk(person)`: one conversation each),
  1,000 conversations in all, and checks that every visitor got the replies of its own script:
  the throughput at saturation, next to the bare parser's ceiling;
- then 100 visitors at once who pause between turns as people do, speaking in all at half that
  throughput: the latency each of them feels (p99 target 250 ms). With no pause, 100 people
  waiting on one parser wait ~100 turns' time whatever the mind does.

    .venv/bin/python bench/bench_scale.py [--sizes 100,10000,100000] [--reps 30] [--runs 1000]

Start-up is timed to the first reply ("Hello."); the planner's index is built after it, beside
the first turns, and `ready s` is the time to the first suggestion, which waits for the index.

The last line reads: ``100000 triples: reasoning median <ms> ms = <ratio>x bare parse, p99 <ms>
ms, start-up <s> s, rss <MB> MB`` (for the largest size measured).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE))

AT = datetime(2026, 12, 16, 10)
# A visitor's turns: (utterance, what the sensors report first). They reach the head of the
# shape's popularity curve: freezing, rain, hunger, tiredness.
VISIT = [("I am freezing.", None), ("Thank you.", None), ("It is raining and I hate it.", None),
         ("I'm starving.", None), ("I am so tired.", None),
         ("I'm going out.", ("weather", "rain")), ("Thank you.", None)]
REASONING = {"suggest", "tell"}
# The paced crowd speaks at this share of the throughput the mind reaches at saturation.
PACE = 0.5
# Scripts of the concurrent visitors: different kinds of turns, so crossed wires show.
SCRIPTS = [["I am freezing.", "Thank you."], ["Hello.", "How are you?"],
           ["I'm starving.", "Thank you."], ["It is so annoying.", "No."],
           ["I am so tired."], ["Who are you?"]]


def _rss_mb() -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    import resource
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _pct(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(len(ordered) * q))] if ordered else float("nan")


def build(path: str, size: int) -> dict[str, float]:
    """The knowledge base of `size` triples, merged in one batch; then single teaching steps."""
    from shape import teachings

    from apprentice.knowledge.records import Concept, Teaching
    from apprentice.knowledge.store import KnowledgeBase

    lessons = list(teachings(size))
    kb = KnowledgeBase(path)
    started = time.perf_counter()
    kb.teach_many(lessons)
    seconds = time.perf_counter() - started
    steps = []
    cold, coat = Concept("cold get", "get cold"), Concept("coat wear", "wear a coat")
    for i in range(40):  # the dialogue's two commits: problem and cause, then the solution
        problem = Concept(f"chill{i} feel", f"feel chill{i}")
        for solution in (None, coat):
            started_step = time.perf_counter()
            kb.teach(Teaching(f"visitor{i}", problem, cold, solution, AT, ("temperature",),
                              parts=("solution",) if solution else ()))
            steps.append((time.perf_counter() - started_step) * 1000)
    count = kb.count()
    kb.close()
    return {"triples": count, "lessons": len(lessons), "import_s": seconds,
            "import_rate": size / seconds, "teach_ms": statistics.median(steps),
            "teach_p99_ms": _pct(steps, 0.99)}


def measure(path: str, reps: int, runs: int, visitors: int) -> dict[str, Any]:
    """Start the mind on a built knowledge base and time visitors, alone and at once."""
    from apprentice.actors.system import Mind
    from apprentice.nlp.pipeline import load_pipeline

    started = time.perf_counter()
    mind = Mind(path).start()
    try:
        first = mind.talk("warmup").hear("Hello.", AT)
        startup = time.perf_counter() - started
        assert first.text, first
        nlp = load_pipeline()
        turns: list[float] = []
        reasoning: list[float] = []
        bare: list[float] = []
        bare_reasoning: list[float] = []
        ready: float | None = None
        for rep in range(reps):
            talk = mind.talk(f"visitor{rep}", resume=False)
            for line, world in VISIT:
                if world is not None:
                    mind.perceive(*world)
                began = time.perf_counter()
                reply = talk.hear(line, AT + timedelta(minutes=rep))
                heard = time.perf_counter()
                took = (heard - began) * 1000
                turns.append(took)
                began = time.perf_counter()
                nlp(line)
                bare.append((time.perf_counter() - began) * 1000)
                if REASONING & set(reply.acts):  # against the parse of the same utterances
                    reasoning.append(took)
                    bare_reasoning.append(bare[-1])
                    if ready is None:  # the first suggestion: the planner's index was needed
                        ready = heard - started
            talk.end()
            mind.perceive("weather", None)
        rss = _rss_mb()
        crowd = concurrent(mind, runs, visitors)
        crowd.update(paced(mind, visitors, crowd["crowd_rate"] * PACE, runs))
        ceiling = _parse_rate(nlp)
    finally:
        mind.stop()
    bare_median = statistics.median(bare_reasoning or bare)
    return {
        "startup_s": startup, "ready_s": ready, "rss_mb": rss, "turns": len(turns),
        "median_ms": statistics.median(turns), "p99_ms": _pct(turns, 0.99),
        "reasoning_turns": len(reasoning),
        "reasoning_median_ms": statistics.median(reasoning) if reasoning else float("nan"),
        "reasoning_p99_ms": _pct(reasoning, 0.99), "bare_median_ms": bare_median,
        "bare_all_median_ms": statistics.median(bare),
        "ratio": (statistics.median(reasoning) if reasoning else float("nan")) / bare_median,
        "parse_ceiling": ceiling, **crowd}


def _parse_rate(nlp: Any) -> float:
    """Turns per second of the bare parse of the visitors' utterances, on one thread."""
    lines = [line for script in SCRIPTS for line in script] * 5
    began = time.perf_counter()
    for line in lines:
        nlp(line)
    return len(lines) / (time.perf_counter() - began)


def _together(visitor: Any, visitors: int) -> float:
    """Run `visitor(n)` for n in range(visitors), each on a thread of its own; the seconds."""
    threads = [threading.Thread(target=visitor, args=(n,)) for n in range(visitors)]
    began = time.perf_counter()
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    return time.perf_counter() - began


def concurrent(mind: Any, runs: int, visitors: int) -> dict[str, float]:
    """`visitors` threads, `runs` conversations in all, each visitor following its script."""
    expected = {}
    for index, script in enumerate(SCRIPTS):  # each script's replies, said alone
        talk = mind.talk(f"reference{index}", resume=False)
        expected[index] = [talk.hear(line, AT).acts for line in script]
        talk.end()
    times: list[float] = []
    crossed: list[str] = []
    lock = threading.Lock()
    start = threading.Barrier(visitors)

    def visitor(number: int) -> None:
        index = number % len(SCRIPTS)
        start.wait()
        for run in range(runs // visitors):
            talk = mind.talk(f"crowd{number}", resume=False)
            for line, acts in zip(SCRIPTS[index], expected[index], strict=True):
                began = time.perf_counter()
                reply = talk.hear(line, AT + timedelta(seconds=run))
                took = (time.perf_counter() - began) * 1000
                with lock:
                    times.append(took)
                    if reply.acts != acts:
                        crossed.append(f"crowd{number} {line!r}: {reply.acts} != {acts}")
            talk.end()

    seconds = _together(visitor, visitors)
    for line in crossed[:5]:
        print("  crossed:", line, file=sys.stderr)
    return {"crowd_conversations": (runs // visitors) * visitors,
            "crowd_median_ms": statistics.median(times), "crowd_p99_ms": _pct(times, 0.99),
            "crowd_rate": len(times) / seconds, "crossed": len(crossed)}


def paced(mind: Any, visitors: int, rate: float, turns: int) -> dict[str, float]:
    """`visitors` people in the mall at once, each pausing between turns as people do (an
    exponential pause), so that together they say `rate` utterances a second: the latency a
    visitor feels at that load (`concurrent` measures the mind at saturation instead)."""
    import random

    pause = visitors / rate  # each visitor's mean pause, for `rate` turns/s in all
    times: list[float] = []
    lock = threading.Lock()
    per_visitor = max(1, turns // visitors)

    def visitor(number: int) -> None:
        chance = random.Random(number)
        script = SCRIPTS[number % len(SCRIPTS)]
        talk = mind.talk(f"paced{number}", resume=False)
        time.sleep(chance.uniform(0, pause))  # people arrive spread out, not all at once
        for turn in range(per_visitor):
            began = time.perf_counter()
            talk.hear(script[turn % len(script)], AT + timedelta(seconds=turn))
            took = (time.perf_counter() - began) * 1000
            with lock:
                times.append(took)
            time.sleep(chance.expovariate(1 / pause))
        talk.end()

    seconds = _together(visitor, visitors)
    return {"paced_offered": rate, "paced_rate": len(times) / seconds,
            "paced_median_ms": statistics.median(times), "paced_p99_ms": _pct(times, 0.99)}


def one(size: int, reps: int, runs: int, visitors: int) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as folder:
        path = str(Path(folder) / f"kb{size}.sqlite")
        built = subprocess.run([sys.executable, __file__, "--build", str(size), path],
                               check=True, capture_output=True, text=True)
        result = json.loads(built.stdout.strip().splitlines()[-1])
        measured = subprocess.run([sys.executable, __file__, "--measure", path, "--reps",
                                   str(reps), "--runs", str(runs), "--visitors", str(visitors)],
                                  check=True, stdout=subprocess.PIPE, text=True)
        result.update(json.loads(measured.stdout.strip().splitlines()[-1]))
    result["size"] = size
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="100,10000,100000")
    parser.add_argument("--reps", type=int, default=30, help="visits replayed per size")
    parser.add_argument("--runs", type=int, default=1000, help="concurrent conversations")
    parser.add_argument("--visitors", type=int, default=100)
    parser.add_argument("--build", nargs=2, metavar=("SIZE", "PATH"), help=argparse.SUPPRESS)
    parser.add_argument("--measure", metavar="PATH", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.build:
        print(json.dumps(build(args.build[1], int(args.build[0]))))
        return
    if args.measure:
        print(json.dumps(measure(args.measure, args.reps, args.runs, args.visitors)))
        return
    rows = []
    for size in (int(s) for s in args.sizes.split(",")):
        row = one(size, args.reps, args.runs, args.visitors)
        rows.append(row)
        print(f"{size} triples: import {row['import_rate']:.0f} triples/s "
              f"({row['lessons']} lessons in {row['import_s']:.1f} s), teaching step "
              f"{row['teach_ms']:.1f} ms (p99 {row['teach_p99_ms']:.1f}); start-up "
              f"{row['startup_s']:.2f} s (first suggestion {row['ready_s']:.2f} s), rss "
              f"{row['rss_mb']:.0f} MB; turns median "
              f"{row['median_ms']:.1f} ms p99 {row['p99_ms']:.1f}; reasoning "
              f"({row['reasoning_turns']}) median {row['reasoning_median_ms']:.1f} ms p99 "
              f"{row['reasoning_p99_ms']:.1f}; bare parse {row['bare_median_ms']:.1f} ms; "
              f"{args.visitors} visitors: median {row['crowd_median_ms']:.1f} ms p99 "
              f"{row['crowd_p99_ms']:.1f}, {row['crowd_rate']:.0f} turns/s (parser ceiling "
              f"{row['parse_ceiling']:.0f}/s), crossed {row['crossed']} in "
              f"{row['crowd_conversations']}; paced at {row['paced_offered']:.0f} turns/s: "
              f"median {row['paced_median_ms']:.1f} ms p99 {row['paced_p99_ms']:.1f}",
              flush=True)
    print()
    print(f"{'triples':>8} {'import/s':>8} {'teach ms':>8} {'start s':>7} {'ready s':>7} "
          f"{'rss MB':>6} "
          f"{'turn ms':>7} {'p99':>6} {'reason ms':>9} {'p99':>6} {'x parse':>7} "
          f"{'crowd p99':>9} {'turns/s':>7} {'ceiling':>7} {'crossed':>7} {'paced/s':>7} "
          f"{'paced p99':>9}")
    for r in rows:
        print(f"{r['size']:>8} {r['import_rate']:>8.0f} {r['teach_ms']:>8.1f} "
              f"{r['startup_s']:>7.2f} {r['ready_s']:>7.2f} {r['rss_mb']:>6.0f} "
              f"{r['median_ms']:>7.1f} "
              f"{r['p99_ms']:>6.1f} {r['reasoning_median_ms']:>9.1f} "
              f"{r['reasoning_p99_ms']:>6.1f} {r['ratio']:>7.2f} {r['crowd_p99_ms']:>9.1f} "
              f"{r['crowd_rate']:>7.0f} {r['parse_ceiling']:>7.0f} {r['crossed']:>7} "
              f"{r['paced_offered']:>7.0f} {r['paced_p99_ms']:>9.1f}")
    last = rows[-1]
    print(f"{last['size']} triples: reasoning median {last['reasoning_median_ms']:.1f} ms = "
          f"{last['ratio']:.2f}x bare parse, p99 {last['reasoning_p99_ms']:.1f} ms, start-up "
          f"{last['startup_s']:.2f} s, rss {last['rss_mb']:.0f} MB")


if __name__ == "__main__":
    main()
