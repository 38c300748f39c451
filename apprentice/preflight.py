"""Options checked before a command does any long work: where it will write, what it needs.

A command that would fail only after its whole run (a simulation, every suite, loading the
language model) because it cannot write its report, or cannot encode its video, is refused at
once instead, as a usage error (exit 2): ``apprentice: --junit-xml /proc/x.xml: cannot write
there (No such file or directory)``. Each ``check_*`` function takes the parsed arguments; the
command tree (:mod:`apprentice.cli`) calls it before anything else. Only the standard library
is imported here.
"""

from __future__ import annotations

import argparse
import importlib.util
import tempfile
from pathlib import Path

from apprentice.cli import UsageError

__all__ = ["check_graph", "check_sim", "check_test", "writable_file", "writable_folder"]


def _existing(folder: Path) -> Path:
    """The folder itself or its nearest ancestor that exists (the rest would be created)."""
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    return folder


def _can_create_in(folder: Path) -> str | None:
    """Why no file can be created in an existing folder, or None if one can (tried, since
    permission bits do not tell: a read-only disk, /proc, root's capabilities)."""
    if not folder.is_dir():
        return f"{folder} is not a folder"
    try:
        with tempfile.TemporaryFile(dir=folder, prefix=".apprentice-check-"):
            return None
    except OSError as exc:
        return f"{folder}: {exc.strerror or type(exc).__name__}"


def writable_folder(option: str, value: str) -> None:
    """Refuse a folder option (created if missing) that no file can be written to."""
    folder = Path(value).expanduser()
    if folder.exists() and not folder.is_dir():
        raise UsageError(f"{option} {value}: is a file, not a folder")
    why = _can_create_in(_existing(folder.absolute()))
    if why is not None:
        raise UsageError(f"{option} {value}: cannot write there ({why})")


def writable_file(option: str, value: str) -> None:
    """Refuse a file option that cannot be written (its folder is created if missing)."""
    path = Path(value).expanduser()
    if path.is_dir():
        raise UsageError(f"{option} {value}: is a folder, not a file")
    why = _can_create_in(_existing(path.absolute().parent))
    if why is None and path.exists():
        try:  # an existing file: open it for appending, which changes nothing
            with path.open("ab"):
                pass
        except OSError as exc:
            why = exc.strerror or type(exc).__name__
    if why is not None:
        raise UsageError(f"{option} {value}: cannot write there ({why})")


def _video_encoder_missing(value: str) -> str | None:
    """Why a video file cannot be encoded here, or None: a GIF always can (Pillow); any
    other format needs imageio with an ffmpeg (or PyAV) plugin."""
    if Path(value).suffix.lower() == ".gif":
        return None
    if importlib.util.find_spec("imageio") is None or (
            importlib.util.find_spec("imageio_ffmpeg") is None
            and importlib.util.find_spec("av") is None):
        return (f"--video {value}: {Path(value).suffix or 'this format'} needs imageio[ffmpeg] "
                "(pip install 'imageio[ffmpeg]'); a .gif file needs nothing more")
    return None


def check_sim(args: argparse.Namespace) -> None:
    """``sim``: --render DIR and --video FILE can be written, the video encoded."""
    if args.render:
        writable_folder("--render", args.render)
    if args.video:
        missing = _video_encoder_missing(args.video)
        if missing is not None:
            raise UsageError(missing)
        writable_file("--video", args.video)


def check_test(args: argparse.Namespace) -> None:
    """``test``: the --junit-xml report can be written."""
    if args.junit_xml:
        writable_file("--junit-xml", args.junit_xml)


def check_graph(args: argparse.Namespace) -> None:
    """``graph``: the --out file can be written."""
    if args.out is not None:
        writable_file("--out", str(args.out))
