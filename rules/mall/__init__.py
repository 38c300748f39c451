"""ASP planning for the robot's body in the mall: encodings (*.lp) and the planner."""

from apprentice.rules.mall.planner import ENCODING, MallPlanner, NoPlan, Plan

__all__ = ["ENCODING", "MallPlanner", "NoPlan", "Plan"]
