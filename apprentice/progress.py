"""What a long operation shows while it works: one status line on a terminal, nothing when piped.

The line goes to stderr, so standard output stays what a script reads, and it is erased when the
work is done (or failed): what remains on the screen is the command's own output.

    with Status("Loading the language model…"):
        load_pipeline()

    with Progress("Importing", total) as progress:
        for done, item in enumerate(items, 1):
            ...
            progress(done)        # "Importing: 3 of 120"
"""

from __future__ import annotations

import sys
from types import TracebackType
from typing import Self, TextIO

__all__ = ["Progress", "Status", "on_terminal"]

_ERASE = "\r\x1b[K"  # back to the start of the line, clear it


def on_terminal(stream: TextIO) -> bool:
    """Whether ``stream`` is a terminal a person watches (not a pipe, file or closed stream)."""
    try:
        return stream.isatty()
    except (AttributeError, ValueError):  # no isatty, or a closed stream
        return False


class Status:
    """One line saying what is happening, shown only when ``stream`` is a terminal.

    Args:
        text: What is happening, e.g. "Loading the language model…".
        stream: Where it goes (default: stderr at the time of entering).
    """

    def __init__(self, text: str, stream: TextIO | None = None) -> None:
        self.text = text
        self._stream = stream
        self.shown = False

    @property
    def stream(self) -> TextIO:
        """The stream the line goes to."""
        return self._stream if self._stream is not None else sys.stderr

    def show(self, text: str) -> None:
        """Replace the line with ``text`` (on a terminal)."""
        if not on_terminal(self.stream):
            return
        self.stream.write(_ERASE + text)
        self.stream.flush()
        self.shown = True

    def __enter__(self) -> Self:
        self.show(self.text)
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        if self.shown:
            try:
                self.stream.write(_ERASE)
                self.stream.flush()
            except (OSError, ValueError):
                pass  # the terminal went away; there is nothing left to erase


class Progress(Status):
    """``what: N of M`` while ``M`` things are done one by one.

    Call the object with how many are done so far.
    """

    def __init__(self, what: str, total: int, stream: TextIO | None = None) -> None:
        super().__init__(f"{what}: 0 of {total}", stream)
        self.what, self.total = what, total

    def __call__(self, done: int, total: int | None = None) -> None:
        if total is not None:
            self.total = total
        # Redraw at most every 1/20 of the way (and at the end): a terminal line per item of a
        # 100,000-item import would cost more than the work.
        step = max(1, self.total // 20)
        if done % step == 0 or done == self.total:
            self.show(f"{self.what}: {done} of {self.total}")
