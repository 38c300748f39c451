"""Shared fixtures: the real spaCy pipeline (loaded once), real SQLite knowledge bases."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Iterator
from datetime import datetime, timedelta
from pathlib import Path

import pytest
from pg_server import ENABLE as PG_ENABLE
from pg_server import PostgresServer
from pg_server import missing as pg_missing

from apprentice.actors.memory import LocalMemory
from apprentice.knowledge.store import KnowledgeBase
from apprentice.nlp.analysis import SemanticAnalyser
from apprentice.nlp.context import ContextExtractor
from apprentice.nlp.dialogue import LearningDialogue
from apprentice.nlp.pipeline import load_pipeline
from apprentice.nlp.replies import Reply

# Every test, and every process a test starts, logs into this session's own folder, never into
# the user's log. Set when pytest loads this file, before the test modules (some copy os.environ
# for their subprocesses when imported).
LOG_DIR = tempfile.mkdtemp(prefix="apprentice-test-log-")
os.environ["APPRENTICE_LOG_DIR"] = LOG_DIR


def pytest_unconfigure(config: pytest.Config) -> None:
    shutil.rmtree(LOG_DIR, ignore_errors=True)


DAY1 = datetime(2026, 12, 14, 9, 0)


@pytest.fixture(scope="session")
def nlp():  # type: ignore[no-untyped-def]
    return load_pipeline()


@pytest.fixture(scope="session")
def analyser(nlp) -> SemanticAnalyser:  # type: ignore[no-untyped-def]
    return SemanticAnalyser(nlp)


@pytest.fixture(scope="session")
def extractor(nlp) -> ContextExtractor:  # type: ignore[no-untyped-def]
    return ContextExtractor(nlp.vocab)


@pytest.fixture(scope="session")
def postgres_server() -> Iterator[PostgresServer]:
    """A throwaway PostgreSQL server for this session (tests/pg_server.py).

    Without PostgreSQL the tests that use it skip, saying how to enable them; in CI
    (CI=true) they fail instead, since CI installs PostgreSQL (.ci/run).
    """
    reason = pg_missing()
    if reason is not None:
        message = f"fleet tests need PostgreSQL: {reason}; {PG_ENABLE}"
        if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
            pytest.fail(message)
        pytest.skip(message)
    server = PostgresServer().start()
    try:
        yield server
    finally:
        server.close()


@pytest.fixture
def pg_url(postgres_server: PostgresServer) -> str:
    """The URL of a new, empty database on the session's PostgreSQL server."""
    return postgres_server.create_database()


@pytest.fixture
def db_path(tmp_path: Path) -> str:
    return str(tmp_path / "knowledge.sqlite")


@pytest.fixture
def kb(db_path: str) -> Iterator[KnowledgeBase]:
    base = KnowledgeBase(db_path)
    yield base
    base.close()


@pytest.fixture
def memory(kb: KnowledgeBase) -> LocalMemory:
    return LocalMemory(kb)


class Conversation:
    """Drives a `LearningDialogue` over a real knowledge base, without threads."""

    def __init__(self, memory: LocalMemory, analyser: SemanticAnalyser,
                 extractor: ContextExtractor) -> None:
        self.memory = memory
        self.analyser = analyser
        self.extractor = extractor
        self.at = DAY1
        self.dialogue: LearningDialogue | None = None

    def meet(self, person: str, day: int = 1, **world: str) -> Conversation:
        self.dialogue = LearningDialogue(person, self.memory)
        self.at = DAY1 + timedelta(days=day - 1)
        for key, value in world.items():
            self.memory.planner.world.perceive(key, value)
        return self

    def say(self, text: str) -> Reply:
        assert self.dialogue is not None
        analysis = self.analyser.analyse(text)
        self.at += timedelta(seconds=10)
        return self.dialogue.respond(analysis, self.extractor.extract(analysis), self.at)

    def script(self, *lines: str) -> list[Reply]:
        return [self.say(line) for line in lines]


@pytest.fixture
def talk(memory: LocalMemory, analyser: SemanticAnalyser,
         extractor: ContextExtractor) -> Conversation:
    return Conversation(memory, analyser, extractor)
