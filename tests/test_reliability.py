"""The reliability properties of issue 10 at small sizes (bench/bench_reliability.py measures
them at full size with the same machinery, tests/reliability.py): a killed open never leaves a
broken file, processes opening one new file at once all succeed, visitors who come and go cost
no threads or memory, fuzzed conversation never breaks an export, and hostile files are refused
in one clean line, quickly, within bounds.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest
import reliability

from apprentice.actors.system import Mind


@pytest.fixture
def quiet() -> Iterator[None]:
    logging.disable(logging.WARNING)  # declined or garbled turns are logged; counted here
    yield
    logging.disable(logging.NOTSET)


def test_a_kill_during_a_first_open_never_leaves_a_file_that_does_not_open(
        tmp_path: Path) -> None:
    got = reliability.kill_trials(tmp_path, trials=3, seed=1)
    assert got.passed, got.problems
    assert got.trials == 3


def test_a_kill_during_an_upgrade_keeps_the_old_schema_or_the_new_and_every_triple(
        tmp_path: Path) -> None:
    template = tmp_path / "populated.sqlite"
    triples = reliability.old_base(template, concepts=2_000)
    got = reliability.kill_trials(tmp_path, trials=3, seed=2, template=template,
                                  triples=triples)
    assert got.passed, got.problems
    assert reliability.revision(template) == "0001"


def test_four_processes_opening_one_new_file_at_once_all_succeed(tmp_path: Path) -> None:
    assert reliability.race_trials(tmp_path, trials=1) == []


def test_visitors_who_come_and_go_cost_no_threads_or_memory(tmp_path: Path, quiet: None) -> None:
    before = threading.active_count()
    with Mind(str(tmp_path / "kb.sqlite"), max_open=20) as mind:
        samples = reliability.visitors(mind, 200, every=40)
        assert all(s.open <= 20 for s in samples)  # walked away: reaped, not kept
    assert [s.visitors for s in samples] == [40, 80, 120, 160, 200]
    assert reliability.growth([s.threads for s in samples]) <= 1.10, samples
    assert reliability.growth([s.rss_mb for s in samples]) <= 1.10, samples
    assert threading.active_count() <= before  # every actor stopped with the Mind


def test_fuzzed_conversation_never_breaks_a_turn_or_an_export(tmp_path: Path,
                                                              quiet: None) -> None:
    db = str(tmp_path / "kb.sqlite")
    with Mind(db) as mind:
        got = reliability.fuzz(mind, 200, seed=3)
        said = "".join(t.problem.phrase + t.cause.phrase for t in mind.triples())
    assert got.utterances == 200 and got.errors == []
    assert got.triples >= 5  # much of it was learned, and markup with it: the readers see it
    assert set(said) & set("<>&\"\\{}[];`"), said
    problems = reliability.export_problems(db, tmp_path)
    assert list(problems) == list(reliability.GRAPH_FORMATS)
    assert {fmt: p for fmt, p in problems.items() if p} == {}


def test_every_hostile_file_is_refused_by_every_command_in_one_clean_line(
        tmp_path: Path) -> None:
    files = reliability.hostile_files(tmp_path)
    runs = reliability.handle_all(files, tmp_path)
    assert len(runs) == 3 * len(files) >= 3 * 20
    assert [r for r in runs if r.traceback] == []
    assert [(r.file, r.command, r.output) for r in runs if not r.refused] == []
    assert [(r.file, r.command, r.output) for r in runs if not r.printable] == []
    assert max(r.seconds for r in runs) < 5.0
    assert max(r.rss_mb for r in runs) < 300
