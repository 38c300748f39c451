"""Any SQLAlchemy URL: the learning dialogue on a real PostgreSQL server.

The server is a throwaway cluster the `pg_url` fixture starts from the installed binaries
(tests/pg_server.py); CI installs PostgreSQL, so these run on every CI run.
"""

from __future__ import annotations

from datetime import datetime

from examples import MAX_LINES, MAX_REPLIES, TINA_REPLY

from apprentice.actors.system import Mind


def test_example_conversations_on_postgresql(pg_url: str) -> None:
    at = datetime(2026, 12, 14, 9)
    with Mind(pg_url) as mind:
        mind.meet("Max")
        assert [mind.hear(line, at).text for line in MAX_LINES] == list(MAX_REPLIES)
    with Mind(pg_url) as mind:  # a new process would see the same
        mind.meet("Tina")
        assert mind.hear("I am freezing.", at).text == TINA_REPLY
        [triple] = mind.triples()
        assert triple.credits[0].said == "It is freezing."
