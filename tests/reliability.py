"""The reliability trials of issue 10, shared by tests/test_reliability.py (small sizes, pass or
fail) and bench/bench_reliability.py (full sizes, figures).

- kill: a process opening a knowledge base is SIGKILLed at a random moment of its first open (a
  new file) or of its upgrade 0001 -> head (a populated base); then the real store opens the file.
  And several processes open one new file at the same moment.
- visitors: visitors come, talk and go through the real Mind; threads and RSS are sampled.
- fuzz: fuzzed names and utterances (control characters, NUL, surrogates, markup) teach through
  the real Mind into a SQLite file; then every `apprentice graph` format is parsed back.
- hostile: every file people hand us (tests/data/hostile/) goes through each command that reads
  one, in a child process, measuring wall time and peak RSS and looking for tracebacks.
"""

from __future__ import annotations

import io
import json
import os
import random
import re
import shutil
import signal
import sqlite3
import statistics
import subprocess
import sys
import threading
import time
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from datetime import datetime, timedelta
from pathlib import Path

from alembic import command
from alembic.config import Config
from alembic.script import ScriptDirectory
from sqlalchemy import create_engine, text

from apprentice.knowledge.db import MIGRATIONS
from apprentice.knowledge.errors import ApprenticeError
from apprentice.knowledge.store import KnowledgeBase

HEAD = ScriptDirectory(str(MIGRATIONS)).get_current_head()
ROOT = Path(__file__).resolve().parent.parent
HOSTILE = ROOT / "tests" / "data" / "hostile"
DAY1 = datetime(2026, 12, 14, 9)
OPEN = ("import sys; from apprentice.knowledge.store import KnowledgeBase; "
        "print('ready', flush=True); KnowledgeBase(sys.argv[1]).close(); print('done')")



def child_env() -> dict[str, str]:
    """The environment of the processes started here: they import this checkout's apprentice,
    and no knowledge base from the environment."""
    env = {k: v for k, v in os.environ.items() if k != "APPRENTICE_DB"}
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    return env


# -- kill ----------------------------------------------------------------------------------------


def old_base(path: Path, concepts: int) -> int:
    """A knowledge base as the first release (0001) made it, populated: ``concepts`` concepts,
    half as many triples, each credited to one of 50 people. Returns the number of triples."""
    engine = create_engine(f"sqlite:///{path}")
    config = Config()
    config.set_main_option("script_location", str(MIGRATIONS))
    triples = concepts // 2
    with engine.begin() as connection:
        config.attributes["connection"] = connection
        command.upgrade(config, "0001")
        connection.execute(text("INSERT INTO concept (key, phrase, kind) VALUES (:k, :k, 'verb')"),
                           [{"k": f"word{i}"} for i in range(concepts)])
        connection.execute(text("INSERT INTO person (name, first_seen) VALUES (:n, :at)"),
                           [{"n": f"Person {i}", "at": DAY1} for i in range(50)])
        connection.execute(text("INSERT INTO triple (problem_id, cause_id, created_at) "
                                "VALUES (:p, :c, :at)"),
                           [{"p": 2 * i + 1, "c": 2 * i + 2, "at": DAY1} for i in range(triples)])
        connection.execute(text("INSERT INTO provenance (triple_id, part, person_id, at) "
                                "VALUES (:t, 'problem', :who, :at)"),
                           [{"t": i + 1, "who": i % 50 + 1, "at": DAY1} for i in range(triples)])
    engine.dispose()
    return triples


def revision(path: Path) -> str | None:
    """The schema revision a file is at (None: no schema yet, or no file)."""
    if not path.exists():
        return None
    with sqlite3.connect(path) as raw:
        try:
            row = raw.execute("SELECT version_num FROM alembic_version").fetchone()
        except sqlite3.OperationalError:  # no such table: the first migration never committed
            return None
    return str(row[0]) if row else None


def remove(path: Path) -> None:
    """A SQLite file and its write-ahead log."""
    for part in (path, path.with_name(path.name + "-wal"), path.with_name(path.name + "-shm")):
        part.unlink(missing_ok=True)


def opening(path: Path, kill_after: float | None = None) -> tuple[bool, float]:
    """Open ``path`` in a new process; SIGKILL it ``kill_after`` seconds after it is ready (None:
    let it finish). Returns whether it finished and how long it ran after being ready."""
    process = subprocess.Popen([sys.executable, "-c", OPEN, str(path)], stdout=subprocess.PIPE,
                               text=True, env=child_env())
    assert process.stdout is not None
    assert process.stdout.readline().strip() == "ready"
    started = time.perf_counter()
    if kill_after is not None:
        time.sleep(kill_after)  # the moment of the kill: before, during or after the migration
        process.send_signal(signal.SIGKILL)
    out, _ = process.communicate()
    return "done" in out, time.perf_counter() - started


@dataclass
class KillFigures:
    """What `kill_trials` found."""

    trials: int = 0
    killed: int = 0  # killed before the open finished
    between: int = 0  # a schema that is neither the old one nor the head (must be 0)
    unopenable: int = 0  # the real store could not open the file afterwards (must be 0)
    lost: int = 0  # opened, but with fewer triples than before (must be 0)
    problems: list[str] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        """No file left broken, half-migrated or with knowledge lost."""
        return self.between == self.unopenable == self.lost == 0


def kill_trials(folder: Path, trials: int, seed: int, template: Path | None = None,
                triples: int = 0) -> KillFigures:
    """Kill processes opening a copy of ``template`` (None: a new file) at random moments, spread
    over how long an undisturbed open typically takes (the median of three, so that one slow
    open does not put most kills after the end); then open every file with the real store."""
    rng, figures = random.Random(seed), KillFigures()
    start = revision(template) if template else None
    window = statistics.median(_open_seconds(folder, template) for _ in range(3)) * 0.9
    for trial in range(trials):
        path = folder / f"kill{seed}-{trial}.sqlite"
        if template is not None:
            shutil.copyfile(template, path)
        finished, _ = opening(path, rng.uniform(0, window))
        figures.trials += 1
        figures.killed += not finished
        if revision(path) not in (start, HEAD):
            figures.between += 1
            figures.problems.append(f"{path.name}: revision {revision(path)}")
        _reopen(path, triples, figures)
        remove(path)
    return figures


def _open_seconds(folder: Path, template: Path | None) -> float:
    path = folder / "undisturbed.sqlite"
    if template is not None:
        shutil.copyfile(template, path)
    finished, seconds = opening(path)
    assert finished and revision(path) == HEAD
    remove(path)
    return seconds


def _reopen(path: Path, triples: int, figures: KillFigures) -> None:
    try:
        kb = KnowledgeBase(str(path))
    except ApprenticeError as exc:
        figures.unopenable += 1
        figures.problems.append(f"{path.name}: {exc}")
        return
    try:
        count = len(kb.triples(include_retracted=True))
    finally:
        kb.close()
    if count != triples or revision(path) != HEAD:
        figures.lost += 1
        figures.problems.append(f"{path.name}: {count} of {triples} triples")


def race_trials(folder: Path, trials: int, processes: int = 4) -> list[str]:
    """``processes`` processes open one new file at the same moment, ``trials`` times. Returns
    what went wrong (empty: every process opened it and the schema is current)."""
    failures = []
    for trial in range(trials):
        path = folder / f"race{trial}.sqlite"
        running = [subprocess.Popen([sys.executable, "-c", OPEN, str(path)],
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                    env=child_env())
                   for _ in range(processes)]
        for process in running:
            _, err = process.communicate(timeout=120)
            if process.returncode != 0:
                failures.append(f"trial {trial}: exit {process.returncode}: "
                                + (err.strip().splitlines() or ["?"])[-1])
        if revision(path) != HEAD:
            failures.append(f"trial {trial}: revision {revision(path)}")
        remove(path)
    return failures


# -- visitors ------------------------------------------------------------------------------------

GREETINGS = ("Hello.", "I am freezing.", "It is so annoying.", "Thank you.", "What?")


@dataclass(frozen=True)
class Sample:
    """The process after some visitors."""

    visitors: int
    threads: int
    rss_mb: float
    open: int  # conversations still open (walked away, not yet reaped)


def rss_mb() -> float:
    """This process's resident set size now, in MB."""
    pages = int(Path("/proc/self/statm").read_text().split()[1])
    return pages * 4096 / 1e6


def visitors(mind: object, count: int, every: int) -> list[Sample]:
    """``count`` visitors each say one thing to the running Mind; every other one says goodbye
    (ends the conversation), the others walk away (the Mind reaps them). A sample after each
    ``every`` visitors."""
    samples = []
    for visitor in range(1, count + 1):
        conversation = mind.talk(f"Visitor {visitor}")  # type: ignore[attr-defined]
        conversation.hear(GREETINGS[visitor % len(GREETINGS)], DAY1)
        if visitor % 2:
            conversation.end()
        if visitor % every == 0:
            samples.append(Sample(visitor, threading.active_count(), rss_mb(),
                                  mind.open_conversations))  # type: ignore[attr-defined]
    return samples


def growth(values: Sequence[float]) -> float:
    """The largest value over the first: 1.0 is flat."""
    return max(values) / values[0]


# -- fuzz ----------------------------------------------------------------------------------------

NASTY = ["\x00", "\x01", "\x07", "\x08", "\x0b", "\x0c", "\x1b[2J", "\x1b]0;owned\x07", "\x7f",
         "\x85", "\x9b", "\ud800", "\udcff", "\udfff", "\ufffe", "\uffff", "\u202e", "\u2066",
         "\u200b", "\ufeff", "\u2028", "</script>", "<script>alert(1)</script>", "<!--", "-->",
         "]]>", "<![CDATA[", "&amp;", "&#0;", "&#x1b;", "<b>", '"', "'", "`", "\\", "\\n", "\r\n",
         "\t", "{", "}", "[", "]", "->", "--", ";", "digraph", "%DATA%", "%SCRIPT%", "{{x}}",
         "${x}", "é", "e\u0301", "🙂", "\U0010ffff", "ẞ", "Ω"]
WORDS = ["rain", "freeze", "cold", "wet", "coat", "umbrella", "hungry", "eat", "tired", "sleep",
         "bag", "heavy", "lost", "map", "late", "bus", "noise", "quiet", "shoes", "hurt"]
SHAPES = {  # what the robot asks -> how the fuzzed answer is shaped
    "ask_bothered": ["Yes.", "Yes{x}.", "{x}"],
    "ask_problem": ["It is {w}{x}ing.", "I am {w} {x}.", "My {w}{x} is {w}."],
    "ask_why": ["I will get {w}{x}.", "Because I {x}{w}.", "The {w} {x}{w}s."],
    "ask_solvable": ["Yes.", "Yes {x}."],
    "ask_solution": ["By taking a {w}{x}.", "Take the {x}{w}.", "You can {w} a {w}{x}."],
}


def fuzzed(rng: random.Random, shape: str | None = None) -> str:
    """A hostile utterance: a teaching answer with nasty pieces inside its words, or (no shape)
    a line of nasty pieces and words alone."""
    def nasty() -> str:
        return "".join(rng.choice(NASTY) for _ in range(rng.randint(1, 3)))

    if shape is None:
        return "".join(rng.choice(NASTY + WORDS + [" "]) for _ in range(rng.randint(1, 12)))
    out = re.sub(r"\{w\}", lambda _m: rng.choice(WORDS), shape)
    return re.sub(r"\{x\}", lambda _m: nasty() if rng.random() < 0.7 else "", out)


@dataclass
class FuzzFigures:
    """What `fuzz` did."""

    utterances: int = 0
    errors: list[str] = field(default_factory=list)  # a turn that raised (must be none)
    triples: int = 0


def fuzz(mind: object, count: int, seed: int) -> FuzzFigures:
    """``count`` fuzzed utterances from fuzzed names, answering the robot's questions so that
    much of it is learned."""
    rng, figures, at = random.Random(seed), FuzzFigures(), DAY1
    while figures.utterances < count:
        name = fuzzed(rng) if rng.random() < 0.5 else rng.choice(WORDS).title() + fuzzed(rng)
        conversation = mind.talk(name)  # type: ignore[attr-defined]
        line = fuzzed(rng, "It is so annoying{x}.")
        for _ in range(min(7, count - figures.utterances)):
            at += timedelta(seconds=10)
            figures.utterances += 1
            try:
                reply = conversation.hear(line, at)
            except Exception as exc:  # noqa: BLE001 - counted: a turn must never raise
                figures.errors.append(f"{line!r}: {exc.__class__.__name__}: {exc}")
                break
            shapes = [SHAPES[a] for a in reply.acts if a in SHAPES]
            line = fuzzed(rng, rng.choice(shapes[0])) if shapes and rng.random() < 0.9 \
                else fuzzed(rng)
        conversation.end()
    figures.triples = len(mind.triples())  # type: ignore[attr-defined]
    return figures


GRAPH_FORMATS = ("text", "json", "graphml", "gexf", "dot", "png", "svg", "html")
PAGE_DATA = re.compile(r'<script id="knowledge" type="application/json">(.*?)</script>',
                       re.DOTALL)
UNPRINTABLE = re.compile("[\x00-\x09\x0b-\x1f\x7f-\x9f\ud800-\udfff]")


def export_problems(db: str, folder: Path,
                    formats: Iterable[str] = GRAPH_FORMATS) -> dict[str, str | None]:
    """Each format of `apprentice graph --db DB --format F --out FILE`, parsed back by its own
    reader; per format None when it is valid, else what is wrong."""
    from apprentice.cli import main

    found: dict[str, str | None] = {}
    nodes: int | None = None
    for fmt in formats:
        out = folder / f"graph.{fmt}"
        code = main(["graph", "--db", db, "--format", fmt, "--out", str(out)])
        try:
            if code != 0:
                raise ValueError(f"exit {code}")
            count = READERS[fmt](out.read_bytes())
            if nodes is None:
                nodes = count
            if count is not None and count != nodes:
                raise ValueError(f"{count} nodes read back, {nodes} in the first format")
            found[fmt] = None
        except Exception as exc:  # noqa: BLE001 - an invalid output is counted, not raised
            found[fmt] = f"{exc.__class__.__name__}: {exc}"[:300]
    return found


def _text(data: bytes) -> None:
    shown = data.decode("utf-8")
    if UNPRINTABLE.search(shown):
        raise ValueError(f"a control character: {UNPRINTABLE.search(shown)!r}")


def _dot(data: bytes) -> int:
    import pydot

    parsed = pydot.graph_from_dot_data(data.decode("utf-8"))
    if not parsed:
        raise ValueError("pydot read no graph")
    return len([n for n in parsed[0].get_nodes() if n.get_name() not in ("node", "edge")])


def _png(data: bytes) -> None:
    from PIL import Image

    Image.open(io.BytesIO(data)).verify()


def _page(data: bytes) -> int:
    [payload] = PAGE_DATA.findall(data.decode("utf-8"))
    return len(json.loads(payload)["nodes"])


def _graphml(data: bytes) -> int:
    import networkx as nx

    return int(nx.read_graphml(io.BytesIO(data)).number_of_nodes())


def _json(data: bytes) -> int:
    import networkx as nx

    graph = nx.node_link_graph(json.loads(data.decode("utf-8")), edges="edges")
    return int(graph.number_of_nodes())


def _gexf(data: bytes) -> int:
    import networkx as nx

    return int(nx.read_gexf(io.BytesIO(data)).number_of_nodes())


READERS: dict[str, Callable[[bytes], int | None]] = {
    "text": lambda d: _text(d),  # type: ignore[func-returns-value]
    "json": _json,
    "graphml": _graphml, "gexf": _gexf, "dot": _dot,
    "png": lambda d: _png(d),  # type: ignore[func-returns-value]
    "svg": lambda d: (ET.fromstring(d), None)[1],
    "html": _page,
}


# -- hostile -------------------------------------------------------------------------------------

# A process that imports the command line and the commands' modules and loads the spaCy model
# (which each of these commands loads before it reads the file) once, then forks one child per
# command line it reads (JSON on stdin): each child runs `apprentice.cli.main` with its output
# in a file, and the parent reports the exit code, the wall time and the child's peak RSS
# (wait4: it counts what the child inherited), one JSON line each. A fresh interpreter per run
# would spend 2-3 s on imports and the model before it reads the file; the fork measures
# handling the file.
FORKER = r"""
import json, os, signal, sys, threading, time, traceback
import apprentice.cli, apprentice.nlp.pipeline
import apprentice.actors.body_link, apprentice.kb_command, apprentice.suite_command
import apprentice.suite_run
apprentice.nlp.pipeline.load_pipeline()
limit = float(sys.argv[1])
for line in sys.stdin:
    job = json.loads(line)
    started = time.perf_counter()
    pid = os.fork()
    if pid == 0:
        out = os.open(job["out"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
        os.dup2(out, 1); os.dup2(out, 2); os.close(out)
        code = 1
        try:
            code = apprentice.cli.main(job["argv"])
        except BaseException:
            traceback.print_exc()
        finally:
            sys.stdout.flush(); sys.stderr.flush()
            os._exit(code)
    timer = threading.Timer(limit, os.kill, (pid, signal.SIGKILL))
    timer.start()
    _, status, usage = os.wait4(pid, 0)
    timer.cancel()
    print(json.dumps({"code": os.waitstatus_to_exitcode(status), "rss_kb": usage.ru_maxrss,
                      "seconds": time.perf_counter() - started}), flush=True)
"""
HOSTILE_COMMANDS: dict[str, Callable[[Path, Path], list[str]]] = {
    "test": lambda path, folder: ["test", str(path)],
    "sim": lambda path, folder: ["sim", str(path), "--db", str(folder / "sim.sqlite")],
    "kb import": lambda path, folder: ["kb", "import", str(path), "--db",
                                       str(folder / "import.sqlite")],
}
SHOWN_UNSAFE = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069]")
TRACEBACK = re.compile(r"Traceback \(most recent call last\)|RecursionError|MemoryError")


@dataclass(frozen=True)
class Handled:
    """How one command handled one hostile file."""

    file: str
    command: str
    code: int
    seconds: float
    rss_mb: float
    output: str  # what it printed (standard output and error)

    @property
    def traceback(self) -> bool:
        """A traceback (or a recursion or memory error) reached the person."""
        return bool(TRACEBACK.search(self.output))

    @property
    def printable(self) -> bool:
        """Nothing a terminal would obey (escape codes, other controls, bidi overrides)."""
        return not SHOWN_UNSAFE.search(self.output)

    @property
    def refused(self) -> bool:
        """Refused in words: exit 1, and the file named in a line that says why."""
        return self.code == 1 and any(self.file in line and ("apprentice:" in line
                                                             or "invalid" in line)
                                      for line in self.output.splitlines())


def hostile_files(folder: Path) -> list[Path]:
    """Every hostile file (tests/data/hostile/), and two too big to commit, made in ``folder``:
    a 1.9 MB string (just under the 2 MB limit of the files that are not exports) and a JSON
    array of 3.9 million values (just under the 4 million an import reads)."""
    huge = folder / "huge_string.yaml"
    huge.write_text("name: " + "x" * 1_900_000 + "\nsessions: []\n")
    wide = folder / "huge_array.json"
    wide.write_text("[" + ",".join(["1"] * 3_900_000) + "]")
    return sorted(p for p in HOSTILE.iterdir() if p.suffix in (".yaml", ".json")) + [huge, wide]


def handle_all(files: Iterable[Path], folder: Path, limit: float = 60.0,
               commands: Iterable[str] = HOSTILE_COMMANDS) -> list[Handled]:
    """Every file through every command, one forked child each (see `FORKER`)."""
    jobs = [(path, name) for path in files for name in commands]
    lines = []
    for index, (path, name) in enumerate(jobs):
        lines.append(json.dumps({"argv": HOSTILE_COMMANDS[name](path, folder),
                                 "out": str(folder / f"out{index}.txt")}))
    done = subprocess.run([sys.executable, "-c", FORKER, str(limit)], input="\n".join(lines),
                          capture_output=True, text=True, env=child_env(),
                          timeout=limit * len(jobs),
                          check=True)
    reports = [json.loads(line) for line in done.stdout.splitlines()]
    return [Handled(path.name, name, r["code"], r["seconds"], r["rss_kb"] / 1000,
                    (folder / f"out{i}.txt").read_text(errors="replace"))
            for i, ((path, name), r) in enumerate(zip(jobs, reports, strict=True))]
