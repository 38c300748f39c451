"""Offscreen rendering in tests uses Mesa's EGL software renderer (no display, no GPU)."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
