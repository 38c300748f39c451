"""Pictures of a run: a top-down view with names and the plan drawn in, and the head camera.

Rendering is offscreen through MuJoCo's ``Renderer`` (set ``MUJOCO_GL=egl``; Mesa's software
renderer needs no GPU). Names, the robot's plan and its last words are drawn onto the frames
with Pillow. Frames are saved at key moments of the timeline; a video samples the top-down
view at a steady rate (GIF with Pillow; MP4 when imageio is installed).
"""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
from PIL import Image, ImageDraw, ImageFont

from apprentice.knowledge.errors import SimError
from apprentice.sim.events import TimelineEntry
from apprentice.sim.executive import Executive
from apprentice.sim.scene import TOP_CAMERA
from apprentice.sim.world import World

__all__ = ["FrameRecorder", "KEY_MOMENTS"]

KEY_MOMENTS = {"planned", "said", "failed", "gave_up", "done", "dropped", "replanned"}
TOP_SIZE = (640, 400)  # width, height
HEAD_SIZE = (320, 240)
_VIDEO_EVERY = 0.5  # s of simulated time between video frames
_MAX_FRAMES = 60


class FrameRecorder:
    """Saves annotated frames of a running world.

    Args:
        world: The running world (already set up).
        executive: Whose plan and speech are drawn in.
        out_dir: Where PNG frames go (None: no frames).
        video: A .gif or .mp4 file for the top-down view (None: no video).
    """

    def __init__(self, world: World, executive: Executive, out_dir: str | Path | None,
                 video: str | Path | None) -> None:
        assert world.model is not None
        self.world, self.executive = world, executive
        self.out_dir = Path(out_dir) if out_dir is not None else None
        self.video = Path(video) if video is not None else None
        if self.out_dir is not None:
            self.out_dir.mkdir(parents=True, exist_ok=True)
        try:
            self._top = mujoco.Renderer(world.model, TOP_SIZE[1], TOP_SIZE[0])
            self._head = mujoco.Renderer(world.model, HEAD_SIZE[1], HEAD_SIZE[0])
        except Exception as error:  # no OpenGL context at all: say how to get one
            raise SimError(f"offscreen rendering failed ({error}); set MUJOCO_GL=egl") from error
        self._font = ImageFont.load_default(size=13)
        self._big = ImageFont.load_default(size=15)
        self.frames: list[Path] = []
        self._video: list[Image.Image] = []
        self._last_capture = -math.inf
        self._next_video = 0.0
        self._last_said = ""
        cam = world.model.camera(TOP_CAMERA)
        self._center = (float(cam.pos[0]), float(cam.pos[1]))
        self._scale = TOP_SIZE[1] / float(world.model.cam_fovy[cam.id])  # pixels per metre

    def _px(self, x: float, y: float) -> tuple[float, float]:
        return (TOP_SIZE[0] / 2 + (x - self._center[0]) * self._scale,
                TOP_SIZE[1] / 2 - (y - self._center[1]) * self._scale)

    def on_entry(self, entry: TimelineEntry) -> None:
        """Timeline listener: capture a frame at key moments."""
        if entry.kind == "said":
            self._last_said = entry.text
        if entry.kind in KEY_MOMENTS and self.out_dir is not None:
            if entry.time - self._last_capture >= 0.5 and len(self.frames) < _MAX_FRAMES:
                self._last_capture = entry.time
                self.capture(entry.kind)

    def tick(self) -> None:
        """Called every tick: sample a video frame when one is due."""
        if self.video is not None and self.world.time >= self._next_video:
            self._next_video += _VIDEO_EVERY
            self._video.append(self.top_view())

    def top_view(self) -> Image.Image:
        """Render the top-down view with the map labels, people, robot and plan drawn in."""
        self._top.update_scene(self.world.data, camera=TOP_CAMERA)
        image = Image.fromarray(self._top.render())
        draw = ImageDraw.Draw(image)
        mall = self.world.mall
        for loc in mall.locations.values():
            px, py = self._px(loc.x, loc.y)
            draw.text((px + 6, py + 4), loc.label, fill=(60, 60, 60), font=self._font)
        self._draw_plan(draw)
        for person in self.world.people.values():
            if person.mode == "gone":
                continue
            px, py = self._px(person.x, person.y)
            hx, hy = px + 14 * math.cos(person.yaw), py - 14 * math.sin(person.yaw)
            draw.ellipse((px - 7, py - 7, px + 7, py + 7), outline=(150, 20, 40), width=2)
            draw.line((px, py, hx, hy), fill=(150, 20, 40), width=2)
            draw.text((px + 9, py - 18), person.name, fill=(120, 0, 30), font=self._big)
        x, y, yaw = self.world.body.base.pose()
        px, py = self._px(x, y)
        draw.ellipse((px - 9, py - 9, px + 9, py + 9), fill=(30, 90, 200), outline=(0, 0, 0))
        draw.line((px, py, px + 18 * math.cos(yaw), py - 18 * math.sin(yaw)), fill=(0, 0, 0),
                  width=3)
        draw.text((px + 11, py + 6), "robot", fill=(10, 40, 120), font=self._big)
        if self.world.body.arm.target is not None:  # the arm is too thin to see from above
            arm = self.world.body.arm.pointing_yaw()
            tip = (px + 34 * math.cos(arm), py - 34 * math.sin(arm))
            draw.line((px, py, *tip), fill=(20, 120, 230), width=4)
            draw.text((tip[0] + 3, tip[1] - 14), "points", fill=(20, 90, 200), font=self._font)
        caption = _wrap(f"t={self.world.time:5.1f}s  {self.executive.narrate()}", 95)[:2]
        top = TOP_SIZE[1] - 4 - 16 * len(caption)
        draw.rectangle((0, top, TOP_SIZE[0], TOP_SIZE[1]), fill=(255, 255, 255))
        for i, line in enumerate(caption):
            draw.text((6, top + 2 + 16 * i), line, fill=(0, 0, 0), font=self._font)
        return image

    def _draw_plan(self, draw: ImageDraw.ImageDraw) -> None:
        """Draw the remaining plan: the route as a line, people it is about as dashes."""
        x, y, _ = self.world.body.base.pose()
        points = [self._px(x, y)]
        for action in self.executive.plan:
            if action.name in ("goto", "guide"):
                points.append(self._px(*self.world.mall.xy(action.arguments[-1].name)))
            elif action.arguments and action.arguments[0].type.name == "String":
                person = self.world.people.get(action.arguments[0].string)
                if person is not None and person.mode != "gone":
                    points.append(self._px(person.x, person.y))
                    break
        if len(points) > 1:
            draw.line(points, fill=(240, 140, 0), width=3)

    def head_view(self) -> Image.Image:
        """Render what the robot's head camera sees, with its last words."""
        self._head.update_scene(self.world.data, camera="head_cam")
        image = Image.fromarray(self._head.render())
        draw = ImageDraw.Draw(image)
        draw.rectangle((0, 0, HEAD_SIZE[0], 18), fill=(255, 255, 255))
        draw.text((4, 2), "robot's view", fill=(0, 0, 0), font=self._font)
        return image

    def capture(self, label: str) -> Path:
        """Save the top-down and head views side by side, with the last words below."""
        assert self.out_dir is not None
        frame = Image.new("RGB", (TOP_SIZE[0] + HEAD_SIZE[0], TOP_SIZE[1]), (255, 255, 255))
        frame.paste(self.top_view(), (0, 0))
        frame.paste(self.head_view(), (TOP_SIZE[0], 0))
        draw = ImageDraw.Draw(frame)
        words = _wrap(self._last_said, 42)
        for i, line in enumerate(words[:8]):
            draw.text((TOP_SIZE[0] + 6, HEAD_SIZE[1] + 8 + 17 * i), line, fill=(0, 0, 0),
                      font=self._big)
        path = self.out_dir / f"{len(self.frames):03d}_{self.world.time:06.1f}s_{label}.png"
        frame.save(path)
        self.frames.append(path)
        return path

    def finish(self) -> list[Path]:
        """Save the last frame and the video; return every file written."""
        written = list(self.frames)
        if self.out_dir is not None:
            written.append(self.capture("end"))
        if self.video is not None and self._video:
            written.append(self._write_video(self.video))
        return written

    def _write_video(self, path: Path) -> Path:
        path.parent.mkdir(parents=True, exist_ok=True)
        if path.suffix.lower() == ".gif":
            first, *rest = [im.quantize(colors=128) for im in self._video]
            first.save(path, save_all=True, append_images=rest, duration=100, loop=0)
            return path
        try:
            import imageio.v3 as iio  # optional: MP4 needs imageio with its ffmpeg plugin
        except ImportError as error:
            raise SimError("MP4 needs imageio[ffmpeg]; use a .gif file instead") from error
        iio.imwrite(path, np.stack([np.asarray(im) for im in self._video]), fps=10)
        return path

    def close(self) -> None:
        """Free the OpenGL contexts."""
        self._top.close()
        self._head.close()


def _wrap(text: str, width: int) -> list[str]:
    lines: list[str] = []
    for word in text.split():
        if lines and len(lines[-1]) + len(word) < width:
            lines[-1] += " " + word
        else:
            lines.append(word)
    return lines
