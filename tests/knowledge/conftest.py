"""Fixtures: real SQLite knowledge bases holding the example knowledge."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from kb_examples import teach_examples

from knowledge import KnowledgeBase


@pytest.fixture
def db_path(tmp_path: Path) -> Path:
    """Where a test's knowledge base lives: a real SQLite file."""
    return tmp_path / "knowledge.sqlite"


@pytest.fixture
def kb(db_path: Path) -> Iterator[KnowledgeBase]:
    """A knowledge base holding the example knowledge."""
    base = KnowledgeBase(str(db_path))
    teach_examples(base)
    yield base
    base.close()


@pytest.fixture
def empty_kb(tmp_path: Path) -> Iterator[KnowledgeBase]:
    """A second, empty knowledge base (the robot knowledge is moved to)."""
    base = KnowledgeBase(str(tmp_path / "other.sqlite"))
    yield base
    base.close()
