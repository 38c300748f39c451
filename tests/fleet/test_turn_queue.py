"""A turn does not queue behind another conversation's teaching, which on a fleet waits for the
other robots' (one writer at a time): the log has an actor of its own (actors/kb.py).

The test takes the fleet's write lock itself, as another robot in the middle of a teaching step
would: Max's teaching step waits for it, and meanwhile Tina's conversation, open already, is
logged, understood and answered on the same robot, and so is a visitor the robot has never
met: opening a conversation creates the person and conversation rows without the lock.
"""

from __future__ import annotations

import threading
import time
from datetime import datetime

from examples import MAX_LINES

from apprentice.actors.system import Mind
from apprentice.knowledge.db import WRITE_LOCK
from apprentice.nlp.replies import Reply

AT = datetime(2026, 12, 14, 9)
WAIT = 60.0


def test_a_turn_is_answered_while_another_conversations_teaching_waits(pg_url: str) -> None:
    import psycopg

    with Mind(pg_url, robot="exit") as mind, \
            psycopg.connect(pg_url.replace("postgresql+psycopg://", "postgresql://"),
                            autocommit=True) as other_robot:
        max_ = mind.talk("Max")
        for line in MAX_LINES[:-1]:
            max_.hear(line, AT)
        tina = mind.talk("Tina")
        hello = tina.hear("Hello.", AT).text
        other_robot.execute("SELECT pg_advisory_lock(%s)", (WRITE_LOCK,))
        replies: list[Reply] = []
        teaching = threading.Thread(target=lambda: replies.append(max_.hear(MAX_LINES[-1], AT)))
        teaching.start()
        deadline = time.monotonic() + WAIT
        while other_robot.execute("SELECT count(*) FROM pg_stat_activity WHERE wait_event = "
                                  "'advisory'").fetchone() != (1,):
            assert time.monotonic() < deadline, "Max's teaching never waited for the lock"
            time.sleep(0.05)
        assert mind.talk("Tina") is tina  # talk() catches up first, on the log actor: no wait
        assert tina.hear("Hello.", AT).text == hello == "Hello! How can I help you?"
        newcomer = mind.talk("Pia")  # a person row and a conversation, under the held lock
        assert newcomer.hear("Hello.", AT).text == hello
        assert teaching.is_alive() and not replies  # still waiting: nothing acknowledged yet
        other_robot.execute("SELECT pg_advisory_unlock(%s)", (WRITE_LOCK,))
        teaching.join(timeout=WAIT)
    assert [r.text for r in replies] == ["OK, good to know."]
