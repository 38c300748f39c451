"""Fleet load: robot processes sharing one knowledge base, each with many conversations at once.

Every robot is a process with its own `Mind` (all actors, spaCy, clingo) on one knowledge base: a
throwaway PostgreSQL server (started from the installed binaries, tests/pg_server.py) or one
SQLite file. Each robot holds `--conversations` slots at once, each a teacher thread and a
visitor thread. In each round a slot's teacher teaches a new problem -> cause -> solution ("I
can't find my red umbrella" -> "I will lose my red umbrella" -> "Ask at the information desk"),
and the visitor of that slot on the *next* robot, whose conversation is already open and who is
waiting, says that problem as soon as the teacher heard "OK, good to know." (the
acknowledgement travels through this benchmark's queues): the time from that acknowledgement to
the other robot's suggestion is the commit-to-use latency, printed with its parts (the
acknowledgement reaching the visitor, the visitor's turn). That visitor then thanks the robot
(a confirmation, another write).

Printed per backend: turns/s, p50/p99 turn latency, p50/p99/max commit-to-use latency, uses
that needed a second try, turns that failed, and acknowledged teachings missing from the
knowledge base at the end (must be 0); on stderr, what the robot said in every case counted as
never served or given up. With `--fault`, the PostgreSQL server is stopped in the middle of the
run and started again; robots apologise while it is away and go on by themselves. Each robot
logs into the run's temporary folder (`--logs DIR` keeps the files), never the user's.

    .venv/bin/python bench/bench_fleet.py [--robots 4] [--conversations 25] [--rounds 2]
        [--backends postgresql sqlite] [--fault] [--logs DIR]
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import queue
import random
import sys
import tempfile
import threading
import time
from datetime import datetime
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(1, str(ROOT / "tests"))

COLOURS = ["red", "blue", "green", "black", "white", "yellow", "brown", "pink", "grey",
           "orange", "small", "silver", "old", "new", "purple", "golden"]
THINGS = ["umbrella", "scarf", "wallet", "phone", "watch", "bag", "jacket", "hat", "key",
          "ticket", "glove", "book", "bottle", "card", "charger", "camera"]
SOLUTION = "Ask at the information desk."
RETRY_SECONDS = 0.2  # how long a conversation waits before it tries again after an apology
USE_DEADLINE = 30.0  # a use that has not worked by then counts as never
MAX_ATTEMPTS = 50  # teachings given up after this many apologies (counted, never hidden)


def thing(robot: int, conversation: int, round_: int, robots: int, conversations: int) -> str:
    index = (round_ * robots + robot) * conversations + conversation  # unique within a run
    return f"{COLOURS[(index // len(THINGS)) % len(COLOURS)]} {THINGS[index % len(THINGS)]}"


def percentile(values: list[float], share: float) -> float:
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(share * len(ordered)))]


class Robot:
    """One robot process: a Mind, and per slot a teacher thread and a visitor thread."""

    def __init__(self, index: int, url: str, robots: int, conversations: int, rounds: int,
                 inbox: Any, outbox: Any, think: float) -> None:
        from apprentice.actors.system import Mind

        self.index, self.robots, self.think = index, robots, think
        self.conversations, self.rounds = conversations, rounds
        self.inbox, self.outbox = inbox, outbox
        self.mind = Mind(url, max_open=4 * conversations + 10).start()
        self.turns: list[float] = []
        self.failed = 0
        self.uses: list[float] = []  # acknowledgement on one robot -> suggestion on this one
        self.transits: list[float] = []  # of which: the acknowledgement reaching the visitor
        self.use_turns: list[float] = []  # of which: the visitor's turn that got it
        self.retried = 0
        self.never = 0
        self.unlearned = 0
        self.unacknowledged = 0  # saved, though the teacher heard an apology (see teach)
        self.stories: list[str] = []  # what the robot said in each case counted as never/unlearned
        self.lock = threading.Lock()
        self.random = random.Random(index)  # the same pauses on every run
        self.mailboxes = [queue.Queue[tuple[str, float]]() for _ in range(conversations)]

    def pause(self) -> float:
        """Seconds a person takes to read a reply and say the next line: `think` on average,
        between half and one and a half times it, so people do not speak in step."""
        with self.lock:
            return self.think * self.random.uniform(0.5, 1.5)

    def hear(self, conversation: Any, line: str, think: bool = True) -> Any:
        if think and self.think:
            time.sleep(self.pause())  # the person reads the reply and says the next line
        started = time.perf_counter()
        reply = conversation.hear(line, datetime.now())
        with self.lock:
            self.turns.append(time.perf_counter() - started)
            if "apologize" in reply.acts:  # the database was away: "I am sorry, ..."
                self.failed += 1
        return reply

    def talk(self, person: str) -> Any:
        while True:
            try:
                return self.mind.talk(person)
            except Exception:  # noqa: BLE001 - the database is away: try again shortly
                time.sleep(RETRY_SECONDS)

    def teach(self, slot: int, round_: int) -> None:
        what = thing(self.index, slot, round_, self.robots, self.conversations)
        said: list[str] = []
        for attempt in range(1, MAX_ATTEMPTS + 1):
            person = f"Teacher{self.index}x{slot}x{round_}x{attempt}"
            conversation = self.talk(person)
            # Answer what the robot asks: after an outage it may already know the problem and
            # its cause (saved before the solution could not be), and asks only what is missing.
            answers = {"ask_why": f"I will lose my {what}.", "ask_solvable": "Yes.",
                       "ask_solution": SOLUTION}
            reply = self.hear(conversation, f"Oh no, I can't find my {what}!")
            if "suggest" in reply.acts and what in reply.text:
                # An earlier attempt was committed, but the server went away before the commit
                # was confirmed: the robot apologised (it acknowledges nothing it has not seen
                # committed), and now it knows. Saved, not acknowledged: not counted as missing.
                conversation.end()
                with self.lock:
                    self.unacknowledged += 1
                self.outbox.put(("known", self.index, slot, round_, what, time.time()))
                return
            for _ in range(4):
                act = next((a for a in reply.acts if a in answers), None)
                if act is None:
                    break
                reply = self.hear(conversation, answers[act])
            said.append(f"{reply.text[:70]!r} {reply.acts}")
            conversation.end()
            if "learned" in reply.acts:
                self.outbox.put(("ack", self.index, slot, round_, what, person, time.time()))
                return
            time.sleep(RETRY_SECONDS)  # an apology somewhere: teach it again
        with self.lock:
            self.unlearned += 1
            self.stories.append(f"unlearned {what!r} on robot {self.index}: {said[:3]} ...")
        self.outbox.put(("unlearned", self.index, slot, round_, what))

    def use(self, visitor: Any, slot: int) -> None:
        what, acknowledged = self.mailboxes[slot].get(timeout=600)
        if not what:  # the teacher gave up
            return
        arrived = time.time()
        tries = 0
        said: list[str] = []
        while time.time() - acknowledged < USE_DEADLINE:
            tries += 1
            # The visitor is waiting with the words ready: no thinking inside the measurement.
            started = time.perf_counter()
            reply = self.hear(visitor, f"I cannot find my {what}.", think=tries > 1)
            said.append(f"{time.time() - acknowledged:.1f}s {reply.text[:70]!r} {reply.acts}")
            if "suggest" in reply.acts and what.split()[1] in reply.text:
                with self.lock:
                    self.uses.append(time.time() - acknowledged)
                    self.transits.append(arrived - acknowledged)
                    self.use_turns.append(time.perf_counter() - started)
                    self.retried += tries > 1
                self.hear(visitor, "Thank you.")
                return
            self.hear(visitor, "Goodbye.")  # not known yet here: end that exchange, ask again
        with self.lock:
            self.never += 1
            self.stories.append(f"never {what!r} on robot {self.index}: {said[:4]} ...")

    def teacher(self, slot: int) -> None:
        with self.lock:  # people arrive one by one, not all in the same instant
            arrival = self.random.uniform(0, self.think * 2)
        time.sleep(arrival)
        for round_ in range(self.rounds):
            self.teach(slot, round_)

    def visitor(self, slot: int) -> None:
        # Its own thread, so it is waiting (its conversation open) whenever the knowledge comes.
        for round_ in range(self.rounds):
            visitor = self.talk(f"Visitor{self.index}x{slot}x{round_}")
            self.hear(visitor, "Hello.")  # in progress before the knowledge exists
            self.use(visitor, slot)
            visitor.end()

    def run(self) -> None:
        self.outbox.put(("ready", self.index))
        assert self.inbox.get() == "go"
        router = threading.Thread(target=self.route, daemon=True)
        router.start()
        threads = [threading.Thread(target=work, args=(slot,))
                   for slot in range(self.conversations) for work in (self.teacher, self.visitor)]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        self.outbox.put(("done", self.index, self.turns, self.failed, self.uses, self.retried,
                         self.never, self.unlearned, self.stories, self.transits,
                         self.use_turns, self.unacknowledged))
        self.mind.stop()

    def route(self) -> None:
        while True:
            slot, what, acknowledged = self.inbox.get()
            self.mailboxes[slot].put((what, acknowledged))


def robot_main(index: int, url: str, robots: int, conversations: int, rounds: int,
               inbox: Any, outbox: Any, think: float) -> None:
    from apprentice.settings import LOG_DIR_VARIABLE, setup_logging

    # Each robot logs (an outage logs a warning per turn and connection) into a folder of its
    # own under the run's temporary folder (APPRENTICE_LOG_DIR, set by main), never the user's.
    os.environ[LOG_DIR_VARIABLE] = str(Path(os.environ[LOG_DIR_VARIABLE]) / f"robot{index}")
    setup_logging(verbose=False)
    Robot(index, url, robots, conversations, rounds, inbox, outbox, think).run()


def run(url: str, robots: int, conversations: int, rounds: int, think: float = 0.0,
        fault: Any = None) -> dict[str, Any]:
    """Run the fleet on one knowledge base; returns the figures."""
    from apprentice.knowledge.store import KnowledgeBase

    KnowledgeBase(url).close()  # migrate once, before the robots start
    context = multiprocessing.get_context("spawn")
    outbox = context.Queue()
    inboxes = [context.Queue() for _ in range(robots)]
    processes = [context.Process(target=robot_main, args=(i, url, robots, conversations,
                                                         rounds, inboxes[i], outbox, think))
                 for i in range(robots)]
    for process in processes:
        process.start()
    for _ in range(robots):
        assert outbox.get(timeout=600)[0] == "ready"
    started = time.perf_counter()
    for inbox in inboxes:
        inbox.put("go")
    acknowledged: list[tuple[str, str]] = []
    results: list[tuple[Any, ...]] = []
    fault_thread = None
    if fault is not None:
        fault_thread = threading.Thread(target=fault, daemon=True)
        fault_thread.start()
    while len(results) < robots:
        message = outbox.get(timeout=900)
        if message[0] == "ack":
            _, robot, slot, _round, what, person, at = message
            acknowledged.append((person, what))
            inboxes[(robot + 1) % robots].put((slot, what, at))
        elif message[0] == "known":
            _, robot, slot, _round, what, at = message
            inboxes[(robot + 1) % robots].put((slot, what, at))
        elif message[0] == "unlearned":
            inboxes[(message[1] + 1) % robots].put((message[2], "", 0.0))
        elif message[0] == "done":
            results.append(message)
    elapsed = time.perf_counter() - started
    for process in processes:
        process.join(timeout=120)
    if fault_thread is not None:
        fault_thread.join(timeout=120)
    kb = KnowledgeBase(url)
    solved = {(credit.person, triple.problem.key) for triple in kb.triples()
              for credit in triple.credits if credit.part == "solution"}
    kb.close()
    # Each acknowledged teacher is credited with the solution of a problem naming the thing.
    credited = {person for person, _key in solved}
    missing = [(person, what) for person, what in acknowledged if person not in credited]
    misfiled = [(person, what) for person, what in acknowledged if person in credited and
                not any(p == person and all(word in key.split() for word in what.split())
                        for p, key in solved)]
    for story in (story for r in results for story in r[8]):
        print(f"  {story}", file=sys.stderr)
    for person, what in missing:
        print(f"  missing: {person} taught '{what}'", file=sys.stderr)
    for person, what in misfiled:
        keys = [key for p, key in solved if p == person]
        print(f"  misfiled: {person} taught '{what}', stored as {keys}", file=sys.stderr)
    turns = [t for r in results for t in r[2]]
    uses = [u for r in results for u in r[4]]
    transits = [u for r in results for u in r[9]]
    use_turns = [u for r in results for u in r[10]]
    return {"turns": len(turns), "seconds": elapsed, "turns/s": len(turns) / elapsed,
            "p50": percentile(turns, 0.5), "p99": percentile(turns, 0.99),
            "use p50": percentile(uses, 0.5), "use p99": percentile(uses, 0.99),
            "transit p99": percentile(transits, 0.99), "use turn p50": percentile(use_turns, 0.5),
            "use turn p99": percentile(use_turns, 0.99),
            "unacknowledged": sum(r[11] for r in results),
            "use max": max(uses, default=float("nan")), "uses": len(uses),
            "retried": sum(r[5] for r in results), "never": sum(r[6] for r in results),
            "failed turns": sum(r[3] for r in results), "acknowledged": len(acknowledged),
            "unlearned": sum(r[7] for r in results),
            "missing": len(missing), "misfiled": len(misfiled)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=4)
    parser.add_argument("--conversations", type=int, default=25)
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--backends", nargs="+", default=["postgresql", "sqlite"],
                        choices=["postgresql", "sqlite"])
    parser.add_argument("--think", type=float, default=3.0,
                        help="seconds a person takes on average to read a reply and say the "
                             "next line, drawn between half and 1.5 times it (0: as fast as "
                             "possible)")
    parser.add_argument("--fault", action="store_true",
                        help="stop the PostgreSQL server mid-run for a few seconds")
    parser.add_argument("--outage", type=float, default=3.0, help="seconds it stays away")
    parser.add_argument("--fault-after", type=float, default=8.0,
                        help="seconds into the run the server is stopped")
    parser.add_argument("--logs", metavar="DIR",
                        help="keep each robot's apprentice.log in DIR/<backend>/robot<i> "
                             "(default: in the run's temporary folder, removed afterwards)")
    args = parser.parse_args()
    if args.robots * args.conversations * args.rounds > 64 * args.conversations or \
            args.robots * args.conversations * args.rounds > len(COLOURS) * len(THINGS):
        parser.error("too many teachings for the distinct things this benchmark can name")
    print(f"{args.robots} robots x {args.conversations} conversations x {args.rounds} rounds "
          f"(each round: greet 1 turn, teach 4 turns, use 2 turns); {args.think:g} s "
          "on average before each line")
    from apprentice.settings import LOG_DIR_VARIABLE

    for backend in args.backends:
        with tempfile.TemporaryDirectory() as folder:
            # The robots' log files: never in the user's log folder (see robot_main).
            logs = Path(args.logs) if args.logs else Path(folder) / "log"
            os.environ[LOG_DIR_VARIABLE] = str(logs / backend)
            fault = None
            server = None
            if backend == "postgresql":
                from pg_server import PostgresServer

                server = PostgresServer().start()
                url = server.create_database("fleet")
                if args.fault:
                    def fault(server: Any = server) -> None:
                        time.sleep(args.fault_after)  # into the run, after the first turns
                        server.stop("immediate")
                        print(f"  [fault] PostgreSQL stopped for {args.outage:.0f} s",
                              flush=True)
                        time.sleep(args.outage)
                        server.start()
                        print("  [fault] PostgreSQL started again", flush=True)
            else:
                url = str(Path(folder) / "fleet.sqlite")
            try:
                figures = run(url, args.robots, args.conversations, args.rounds, args.think,
                              fault)
            finally:
                if server is not None:
                    server.close()
        print(f"{backend:10} {figures['turns']} turns in {figures['seconds']:.1f} s: "
              f"{figures['turns/s']:.1f} turns/s; turn p50 {figures['p50'] * 1000:.0f} ms, "
              f"p99 {figures['p99'] * 1000:.0f} ms; commit-to-use on another robot "
              f"p50 {figures['use p50'] * 1000:.0f} ms, p99 {figures['use p99'] * 1000:.0f} ms, "
              f"max {figures['use max'] * 1000:.0f} ms ({figures['uses']} uses, "
              f"{figures['retried']} needed a second try, {figures['never']} never; "
              f"acknowledgement to the waiting visitor p99 {figures['transit p99'] * 1000:.0f} "
              f"ms, the visitor's turn p50 {figures['use turn p50'] * 1000:.0f} ms, p99 "
              f"{figures['use turn p99'] * 1000:.0f} ms); "
              f"failed turns {figures['failed turns']}; acknowledged teachings "
              f"{figures['acknowledged']} ({figures['unlearned']} given up, "
              f"{figures['unacknowledged']} saved though the teacher heard an apology), "
              f"missing {figures['missing']} (and {figures['misfiled']} stored under another "
              f"problem)", flush=True)


if __name__ == "__main__":
    main()
