"""Two robots in the mall on one PostgreSQL database: Max teaches the robot at the entrance, the
robot at the exit suggests to Tina and says it was its colleague who learned it."""

from __future__ import annotations

from apprentice.actors.body_link import run_fleet_on_mind
from apprentice.knowledge.store import KnowledgeBase
from apprentice.sim.scenario import SCENARIO_DIR


def test_two_bodies_share_what_they_learn_on_postgresql(pg_url: str) -> None:
    result = run_fleet_on_mind(SCENARIO_DIR / "two_robots.yaml", db=pg_url)
    assert result.passed, result.report()
    said = [e.text for e in result.run("exit").timeline if e.kind == "said"]
    assert any("Max told my colleague at the entrance on 4 March 2025" in s for s in said), said
    kb = KnowledgeBase(pg_url)
    try:
        [triple] = kb.triples()
    finally:
        kb.close()
    assert {(c.part, c.person, c.robot) for c in triple.credits} >= {
        ("problem", "Max", "entrance"), ("solution", "Max", "entrance"),
        ("confirmation", "Tina", "exit")}
