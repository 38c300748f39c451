"""Knowledge entries as people write them in files: suites, scenarios and imports share this shape.

    - {problem: raining, cause: get wet, solution: take an umbrella, context: [weather],
       taught_by: Anna}
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from apprentice.knowledge.errors import ScenarioError

__all__ = ["KnowledgeSpec"]


@dataclass(frozen=True)
class KnowledgeSpec:
    """One piece of knowledge a scenario pre-teaches, written as people say it.

    The same shape as a dialogue suite's ``knowledge`` entries::

        - {problem: raining, cause: get wet, solution: take an umbrella, context: [weather],
           taught_by: Anna}
    """

    problem: str
    cause: str
    solution: str | None = None
    context: tuple[str, ...] = ()
    taught_by: str = "scenario"

    @classmethod
    def from_yaml(cls, raw: Mapping[str, Any]) -> KnowledgeSpec:
        """Build a spec from a scenario's ``knowledge`` list item."""
        context = raw.get("context") or ()
        if isinstance(context, str):
            context = (context,)
        if isinstance(context, Mapping):
            raise ScenarioError(f"knowledge {dict(raw)}: context is a list of tags, e.g. "
                                "[weather]; when it applies is what the learned rules decide")
        solution = raw.get("solution")
        return cls(str(raw["problem"]), str(raw["cause"]),
                   None if solution is None else str(solution),
                   tuple(str(c) for c in context), str(raw.get("taught_by", "scenario")))
