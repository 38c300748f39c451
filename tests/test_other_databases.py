"""Any SQLAlchemy URL: the learning dialogue on a real PostgreSQL server, when one is given.

Set APPRENTICE_TEST_POSTGRES_URL (e.g. postgresql+psycopg://postgres@127.0.0.1:5433/test) to an
empty database to run these; without it they are skipped.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from datetime import datetime

import pytest
from examples import MAX_LINES, MAX_REPLIES, TINA_REPLY
from sqlalchemy import create_engine, text

from apprentice.actors.system import Mind
from apprentice.knowledge.models import Base

URL = os.environ.get("APPRENTICE_TEST_POSTGRES_URL")
pytestmark = pytest.mark.skipif(not URL, reason="APPRENTICE_TEST_POSTGRES_URL is not set")


@pytest.fixture
def empty_postgres() -> Iterator[str]:
    assert URL
    engine = create_engine(URL)
    with engine.begin() as connection:  # start from an empty database every time
        Base.metadata.drop_all(connection)
        connection.execute(text("DROP TABLE IF EXISTS alembic_version"))
    engine.dispose()
    yield URL


def test_example_conversations_on_postgresql(empty_postgres: str) -> None:
    at = datetime(2026, 12, 14, 9)
    with Mind(empty_postgres) as mind:
        mind.meet("Max")
        assert [mind.hear(line, at).text for line in MAX_LINES] == list(MAX_REPLIES)
    with Mind(empty_postgres) as mind:  # a new process would see the same
        mind.meet("Tina")
        assert mind.hear("I am freezing.", at).text == TINA_REPLY
        [triple] = mind.triples()
        assert triple.credits[0].said == "It is freezing."
