"""The lines a person types at the console (with history and editing) or pipes in."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TextIO

import platformdirs

__all__ = ["line_history", "read_lines"]


def line_history() -> None:
    """Line editing and a persistent history, where the platform has readline."""
    try:
        import readline
    except ImportError:
        return
    import atexit

    path = Path(platformdirs.user_data_dir("apprentice")) / "history"
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        readline.read_history_file(path)
    except OSError:
        pass
    readline.set_history_length(1000)
    atexit.register(readline.write_history_file, path)


def read_lines(interactive: bool, prompt: Callable[[], str], stdin: TextIO) -> Iterator[str]:
    """The lines a person types (with a prompt) or pipes in, until end of input."""
    while True:
        try:
            text = input(prompt()) if interactive else stdin.readline()
        except EOFError:
            return
        if not interactive and text == "":
            return  # end of piped input
        yield text.rstrip("\n")
