"""The situation the robot perceives or has been told about, for the day."""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import date


@dataclass
class World:
    """What holds now, by context: perceived (sensors, `/world`) or told by people.

    Perceived values hold until they are changed. Told values ("It is raining") hold for the
    day they were told on, and a perceived value for the same context wins over them.
    """

    perceived: dict[str, str] = field(default_factory=dict)
    told: dict[str, tuple[str, date]] = field(default_factory=dict)

    def perceive(self, context: str, value: str | None) -> None:
        """Set (or with None, clear) what the sensors report for a context."""
        if value is None:
            self.perceived.pop(context, None)
        else:
            self.perceived[context] = value

    def tell(self, context: str, value: str, day: date) -> None:
        """Someone said that a context has a value today."""
        self.told[context] = (value, day)

    def facts(self, day: date) -> tuple[tuple[str, str], ...]:
        """(context, value) pairs that hold on a day."""
        now = {c: v for c, (v, d) in self.told.items() if d == day}
        now.update(self.perceived)
        return tuple(sorted(now.items()))
