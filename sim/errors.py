"""Errors raised by the simulated body.

``SimError`` is the root of this package's errors, in the project's ``ApprenticeError`` tree.
"""

from __future__ import annotations

from knowledge.errors import ApprenticeError

__all__ = ["SimError", "ScenarioError"]


class SimError(ApprenticeError):
    """A problem with the simulation: bad map, bad scene, bad scenario."""


class ScenarioError(SimError):
    """A scenario file is malformed or refers to something that does not exist."""
