"""A robot whose database goes away keeps talking, apologises for what it cannot save, and goes
on by itself once the server is back, with nothing it acknowledged lost."""

from __future__ import annotations

from collections.abc import Iterator
from datetime import datetime

import pytest
from examples import MAX_LINES, MAX_REPLIES, RAIN_LINES, TINA_REPLY
from pg_server import PostgresServer

from apprentice.actors.system import Mind
from apprentice.knowledge.store import KnowledgeBase

AT = datetime(2026, 12, 14, 9)


@pytest.fixture
def own_server(postgres_server: PostgresServer) -> Iterator[PostgresServer]:
    """A server of this test's own, to stop and start (the session's stays up)."""
    server = PostgresServer().start()
    try:
        yield server
    finally:
        server.close()


def test_a_robot_keeps_talking_while_postgresql_is_away_and_recovers_by_itself(
        own_server: PostgresServer) -> None:
    url = own_server.create_database("faults")
    with Mind(url) as mind:
        max_ = mind.talk("Max")
        assert [max_.hear(line, AT).text for line in MAX_LINES] == list(MAX_REPLIES)
        own_server.stop()
        tina = mind.talk("Tina")  # the database is away
        assert tina.hear("I am freezing.", AT).text == TINA_REPLY  # from what it holds
        anna = mind.talk("Anna")
        away = [anna.hear(line, AT).text for line in RAIN_LINES]
        assert any("could not save that. I cannot remember new things right now: I cannot "
                   "reach my memory" in text for text in away), away
        assert not any("good to know" in text for text in away)
        own_server.start()
        anna = mind.talk("Anna", resume=False)
        back = [anna.hear(line, AT).text for line in RAIN_LINES[:2]]
        assert "could not save" not in " ".join(back), back
        assert [anna.hear(line, AT).text for line in RAIN_LINES[2:]][-1] == "OK, good to know."
    kb = KnowledgeBase(url)
    try:
        assert sorted(t.solution.key for t in kb.triples() if t.solution) == [
            "coat wear", "take umbrella"]
    finally:
        kb.close()
