"""The robot's simulated body in a MuJoCo mall: scene, controllers, people, perception, skills,
executive and scenario runner.

Names are re-exported lazily, so ``import rules.mall`` (which needs ``sim.mallmap``) does not pull
in the whole simulation, and no import cycle arises.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "MallMap": "sim.mallmap", "load_map": "sim.mallmap",
    "World": "sim.world", "Percept": "sim.perception", "Perception": "sim.perception",
    "RobotBody": "sim.controllers", "Executive": "sim.executive", "GoalChooser": "sim.goals",
    "ProactiveSuggestion": "sim.suggestions", "SuggestionSource": "sim.suggestions",
    "ConversationSource": "sim.suggestions", "LearnedSuggestions": "sim.suggestions",
    "SpokenReply": "sim.suggestions", "MindLink": "sim.mind_link",
    "scenario_mind": "sim.mind_link", "KnowledgeSpec": "sim.mind_link",
    "ScenarioSession": "sim.scenario", "run_scenario": "sim.scenario",
    "load_scenario": "sim.scenario", "RunResult": "sim.scenario",
    "TimelineEntry": "sim.events", "Failure": "sim.events", "SkillStatus": "sim.events",
    "SimError": "sim.errors", "ScenarioError": "sim.errors",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    """Import a re-exported name from its module on first use."""
    if name not in _EXPORTS:
        raise AttributeError(f"module 'sim' has no attribute {name!r}")
    return getattr(importlib.import_module(_EXPORTS[name]), name)
