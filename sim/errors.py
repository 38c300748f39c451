"""Errors raised by the simulated body.

``SimError`` is the root of this package's errors; when the project-wide ``ApprenticeError``
tree lands it should become ``SimError``'s base class.
"""

from __future__ import annotations

__all__ = ["SimError", "ScenarioError"]


class SimError(Exception):
    """A problem with the simulation: bad map, bad scene, bad scenario."""


class ScenarioError(SimError):
    """A scenario file is malformed or refers to something that does not exist."""
