"""Hostile files (tests/data/hostile/) fed to every loader: one line each, quickly, never more.

Each loader reads a file people hand us: a dialogue suite, a scenario, a mall map, a knowledge
export for `kb import`, the lexicons and a pattern file. Whatever the file holds, the loader
raises the DocumentError of its floor with one line that names the file, within seconds (a
generous bound: this is a safety property, not a benchmark), and an import changes nothing.
"""

from __future__ import annotations

import argparse
import io
import json
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from apprentice.knowledge.errors import (
    ApprenticeError,
    DocumentError,
    ExportFileError,
    ScenarioFileError,
)
from apprentice.knowledge.store import KnowledgeBase
from apprentice.knowledge.transfer import import_file
from apprentice.nlp.lexicon import (
    LexiconFileError,
    load_context_lexicon,
    load_lexicon,
    load_patterns,
)
from apprentice.rules.mall.mallmap import load_map
from apprentice.sim.scenario import load_scenario
from apprentice.suite_command import run_command
from apprentice.suite_format import SuiteError, load_suite

HOSTILE = Path(__file__).resolve().parent / "data" / "hostile"
FILES = sorted(p for p in HOSTILE.iterdir() if p.suffix in (".yaml", ".json"))
EXAMPLE = Path(__file__).resolve().parent.parent / "data/dialogues/example_max_and_tina.yaml"
SECONDS = 5.0

Loader = Callable[[Path, KnowledgeBase], object]
LOADERS: dict[str, tuple[Loader, type[DocumentError]]] = {
    "suite": (lambda path, kb: load_suite(path), SuiteError),
    "scenario": (lambda path, kb: load_scenario(path), ScenarioFileError),
    "map": (lambda path, kb: load_map(path), ScenarioFileError),
    "import": (lambda path, kb: import_file(kb, path), ExportFileError),
    "lexicon": (lambda path, kb: load_lexicon(path), LexiconFileError),
    "contexts": (lambda path, kb: load_context_lexicon(path), LexiconFileError),
    "patterns": (lambda path, kb: load_patterns(path), LexiconFileError),
}


@pytest.fixture(scope="module")
def kb(tmp_path_factory: pytest.TempPathFactory) -> Iterator[KnowledgeBase]:
    base = KnowledgeBase(str(tmp_path_factory.mktemp("hostile") / "kb.sqlite"))
    yield base
    base.close()


@pytest.fixture(scope="module")
def big_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """3 MB of export that looks right until its last triple (made here, not committed)."""
    concept = {"key": "rain", "phrase": "it is raining", "kind": "verb", "subject": "",
               "forms": ["It is raining."]}
    triple = {"id": 1, "problem": concept, "cause": concept, "solution": None, "contexts": [],
              "created_at": "2026-12-14T10:00:00", "retracted_at": None,
              "retracted_reason": None,
              "credits": [{"person": "Max", "part": "problem", "at": "2026-12-14T10:00:00",
                           "said": "It is raining."}]}
    size = len(json.dumps(triple))
    triples = [triple] * (3_000_000 // size + 1) + [{**triple, "credits": "Max"}]
    path = tmp_path_factory.mktemp("big") / "big.json"
    path.write_text(json.dumps({"format": "apprentice-knowledge", "version": 1,
                                "triples": triples}))
    assert path.stat().st_size > 3_000_000
    return path


def refused(loader: str, path: Path, kb: KnowledgeBase) -> DocumentError:
    load, kind = LOADERS[loader]
    started = time.perf_counter()
    with pytest.raises(ApprenticeError) as caught:
        load(path, kb)
    seconds = time.perf_counter() - started
    error = caught.value
    assert isinstance(error, DocumentError) and isinstance(error, kind), repr(error)
    line = str(error)
    assert "\n" not in line and line.startswith(str(path)), line
    assert len(line) < 1000
    assert seconds < SECONDS, f"{loader} took {seconds:.1f} s on {path.name}"
    return error


@pytest.mark.parametrize("loader", LOADERS)
@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_every_loader_refuses_every_hostile_file_in_one_line(loader: str, path: Path,
                                                              kb: KnowledgeBase) -> None:
    refused(loader, path, kb)
    assert kb.count() == 0


@pytest.mark.parametrize("loader", LOADERS)
def test_a_3_mb_file_is_refused_in_one_line(loader: str, big_file: Path,
                                            kb: KnowledgeBase) -> None:
    error = refused(loader, big_file, kb)
    if loader == "import":  # exports may be large: read, checked, and the bad triple named
        assert error.path.endswith("].credits") and error.why == "expected a list, got a string"
    else:
        assert error.why == "the file is larger than 2,000,000 bytes"
    assert kb.count() == 0


@pytest.mark.parametrize(("name", "loader", "path", "why"), [
    ("wrong_types.yaml", "suite", "format", "unknown key"),
    ("wrong_types.yaml", "lexicon", "name", "unknown key"),
    ("import_wrong_types.json", "import", "exported_at", "expected a string, got a number"),
    ("deep_nesting.yaml", "suite", "", "nested deeper than 40 levels"),
    ("deep_nesting.json", "import", "", "nested deeper than 20 levels"),
    ("alias_bomb.yaml", "scenario", "", "more than 200,000 values once aliases are expanded "
                                        "(refused unexpanded)"),
    ("duplicate_keys.yaml", "map", "line 2, column 1", "the key 'name' is given twice"),
    ("escape_codes.yaml", "scenario", "\\x1b]0;owned\\x07\\x1b[2J\\u202eeman", "unknown key"),
])
def test_the_line_says_where_and_why(name: str, loader: str, path: str, why: str,
                                     kb: KnowledgeBase) -> None:
    error = refused(loader, HOSTILE / name, kb)
    assert error.path == path and error.why.startswith(why), str(error)


def test_bad_suites_fail_alone_and_the_others_still_run() -> None:
    out = io.StringIO()
    paths = [HOSTILE / "deep_nesting.yaml", HOSTILE / "alias_bomb.yaml",
             HOSTILE / "wrong_types.yaml", EXAMPLE]
    args = argparse.Namespace(paths=[str(p) for p in paths], junit_xml=None, jobs=1,
                              update=False)
    assert run_command(args, out) == 1
    text = out.getvalue()
    assert "nested deeper than 40 levels" in text
    assert "RecursionError" not in text and "Traceback" not in text
    assert text.splitlines()[-1] == "1 passed, 3 failed"
