"""A progress line for the long commands (explore, bmc): one line on the terminal,
rewritten in place at most ten times a second, with what was found, its rate and the
memory held, and cleared before the report is printed.  Nothing at all when the
standard error is not a terminal (a pipe, a file, CI).

    >>> import io
    >>> line = ProgressLine(io.StringIO())  # not a terminal: quiet
    >>> line.show("12 states"); line.close(); line.stream.getvalue()
    ''
"""

from __future__ import annotations

import shutil
import time
from typing import TextIO

from checker.engine.budget import resident_mb

EVERY = 0.1
"""Seconds between two rewrites of the line."""


class ProgressLine:
    def __init__(self, stream: TextIO) -> None:
        # the line's own escape sequences go to the terminal as they are: the command's
        # Printable stream (checker/cli/main.py) shows those of the user's input instead
        self.stream = getattr(stream, "stream", stream)
        self.live = _is_terminal(self.stream)
        self.started = time.monotonic()
        self.last = 0.0
        self.shown = ""

    @property
    def elapsed(self) -> float:
        return time.monotonic() - self.started

    def show(self, text: str) -> None:
        """``text``, the time so far and the memory held, in place of the last line."""
        now = time.monotonic()
        if not self.live or now - self.last < EVERY:
            return
        self.last = now
        line = f"  {text}, {self.elapsed:.0f} s, {resident_mb():,.0f} MB"
        width = shutil.get_terminal_size().columns - 1
        line = line[:width]
        if line != self.shown:
            self._write("\r" + line + "\033[K")
            self.shown = line

    def close(self) -> None:
        """Clear the line (before the report goes where it was)."""
        if self.shown:
            self._write("\r\033[K")
            self.shown = ""

    def _write(self, text: str) -> None:
        try:
            self.stream.write(text)
            self.stream.flush()
        except OSError:  # the terminal has gone: the command goes on without its line
            self.live = False


def _is_terminal(stream: TextIO) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):  # a closed or unusual stream
        return False
