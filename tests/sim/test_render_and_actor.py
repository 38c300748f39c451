"""Rendered frames show the scene and the plan; the embodiment actor runs a scenario."""

from __future__ import annotations

import os
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pykka
import yaml
from PIL import Image

from apprentice.actors.body_link import run_on_mind, scenario_mind
from apprentice.actors.embodiment import EmbodimentActor
from apprentice.actors.messages import BodyEvent, ScenarioFinished, SkillProgress, WhatAreYouDoing
from apprentice.rules.mall.mallmap import DEFAULT_MAP
from apprentice.sim.scenario import SCENARIO_DIR, load_scenario


def test_frames_at_key_moments_show_map_plan_and_head_view(tmp_path: Path) -> None:
    result = run_on_mind(SCENARIO_DIR / "freezing_talk.yaml", render_dir=tmp_path)
    assert result.passed
    said = [p for p in result.frames if p.stem.endswith("_said")]
    assert said, result.frames
    image = np.asarray(Image.open(said[0]).convert("RGB"))
    assert image.shape == (400, 960, 3)
    top, head = image[:, :640], image[:240, 640:]
    # The plan line (orange) is drawn on the map; the head camera saw more than one colour.
    assert (np.abs(top.astype(int) - (240, 140, 0)).sum(axis=2) < 30).sum() > 20
    assert head.reshape(-1, 3).std(axis=0).max() > 20


def test_gif_video(tmp_path: Path) -> None:
    raw = yaml.safe_load((SCENARIO_DIR / "sunny_exit.yaml").read_text())
    raw.update(map=str(DEFAULT_MAP), duration=3, checks=[])
    scenario = tmp_path / "short.yaml"
    scenario.write_text(yaml.safe_dump(raw))
    video = tmp_path / "run.gif"
    run_on_mind(scenario, video=video)
    with Image.open(video) as gif:
        assert gif.n_frames == 6  # one every 0.5 s of simulated time


class Collector(pykka.ThreadingActor):
    def __init__(self, finished: threading.Event) -> None:
        super().__init__()
        self.finished, self.messages = finished, []

    def on_receive(self, message: object) -> None:
        self.messages.append(message)
        if isinstance(message, ScenarioFinished):
            self.finished.set()


def test_embodiment_actor_runs_a_scenario_and_reports_events() -> None:
    finished = threading.Event()
    path = SCENARIO_DIR / "rainy_exit.yaml"
    with scenario_mind(load_scenario(path)) as link:
        collector = Collector.start(finished)
        body = EmbodimentActor.start(path, link, [collector])
        try:
            assert isinstance(body.ask(WhatAreYouDoing(), timeout=10), str)
            assert finished.wait(timeout=60)
            messages = collector.proxy().messages.get(timeout=10)
        finally:  # our own actors first: the mind's stop ends every actor still running
            body.stop()
            collector.stop()
    assert messages[-1].passed, messages[-1].report
    progress = [m for m in messages if isinstance(m, SkillProgress)]
    assert ("approach(\"Tina\")", "running") in [(m.action, m.status) for m in progress]
    assert any(isinstance(m, BodyEvent) and "umbrella" in m.text for m in messages)
    # Tina's thanks went to the mind's learning dialogue, and its reply was said by the body.
    assert any(isinstance(m, BodyEvent) and m.kind == "said" and "You're welcome" in m.text
               for m in messages)


def test_the_sim_command_renders_the_rainy_exit(tmp_path: Path) -> None:
    """`apprentice sim data/scenarios/rainy_exit.yaml --render DIR`, as a person runs it."""
    out = tmp_path / "out"
    run = subprocess.run([sys.executable, "-m", "apprentice.cli", "sim",
                          str(SCENARIO_DIR / "rainy_exit.yaml"), "--render", str(out)],
                         capture_output=True, text=True, timeout=120,
                         env={**os.environ, "MUJOCO_GL": "egl"})
    assert run.returncode == 0, run.stdout + run.stderr
    timeline = run.stdout
    for step in ('started    approach("Tina")', 'started    face("Tina")', "take an umbrella",
                 "checks (10/10 passed)"):
        assert step in timeline
    assert sorted(p.suffix for p in out.iterdir()) and all(p.suffix == ".png"
                                                            for p in out.iterdir())
