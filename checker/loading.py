"""The user's files: the only place where the project touches the disk, to read inputs
and to write outputs (atomically), and where standard output is let go when its reader
leaves.

Every failure becomes a :class:`UserError` whose text is one line the command line
prints as it is (``FILE:LINE:COL: message`` for bad text).


    >>> try:
    ...     read_text("no/such.bas")
    ... except UserError as e:
    ...     print(e)
    no/such.bas: no such file
"""

from __future__ import annotations

import contextlib
import itertools
import os
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, BinaryIO, TextIO

from semantics.errors import BigraphError, Position, RuleError, SourceError
from semantics.readings import parse_choice

if TYPE_CHECKING:  # the readers are imported where they read: every command imports this module
    from semantics.bigactors.system import System
    from semantics.bigraphs.bgm import Model
    from semantics.bigraphs.bigraph import Bigraph
    from semantics.bigraphs.signature import Signature


class UserError(Exception):
    """Bad input or usage: printed as one line, exit status 2 — and, for text read from
    a file, the line it is at with a caret under the column (:func:`excerpt`)."""

    def __init__(self, message: str, position: Position | None = None) -> None:
        super().__init__(message)
        self.position = position


def from_source(e: SourceError) -> UserError:
    """A SourceError as the command line says it: its message, and where."""
    return UserError(str(e), e.position)


def excerpt(position: Position | None) -> str:
    """The line of a file at ``position`` and a caret under its column, or "" (no such
    file: a query given on the command line, a spec given as text)."""
    if position is None or position.line < 1:
        return ""
    try:
        with open(position.source, encoding="utf-8", errors="replace") as f:
            text = next(itertools.islice(f, position.line - 1, None), None)
    except (OSError, ValueError):
        return ""
    if text is None:
        return ""
    text = text.rstrip("\n")
    if len(text) > 200:  # a minified line: the excerpt would be noise
        return ""
    lead = "".join(c if c == "\t" else " " for c in text[: position.column - 1])
    return f"    {text}\n    {lead}^"


def silence_stdout() -> None:
    """The reader of standard output has gone (``| head``): what is still written, and
    flushed at exit, goes nowhere instead of failing."""
    os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())


MAX_INPUT = 256 * 1024 * 1024
"""The most bytes an input file may hold by default (a device like /dev/zero never ends)."""
_input_limit = MAX_INPUT


def limit_inputs(limit: int) -> None:
    """Read no input larger than ``limit`` bytes from now on (``--max-input``)."""
    global _input_limit
    _input_limit = limit


def input_limit() -> int:
    """The ``--max-input`` bound: the most bytes of a file read whole, of a line of one
    read as a stream (a trace)."""
    return _input_limit


def open_input(path: str) -> BinaryIO:
    """A file opened to be read, or a UserError saying why it cannot be: missing, a
    directory, a name the system refuses (NUL, too long)."""
    try:
        return open(path, "rb")
    except FileNotFoundError:
        raise UserError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise UserError(f"{path}: is a directory, not a file") from None
    except ValueError:  # a NUL in the name
        raise UserError(f"{path!r}: a file name cannot hold a NUL character") from None
    except OSError as e:
        raise UserError(f"{path}: cannot read it ({e.strerror})") from None


def read_text(path: str, limit: int | None = None) -> str:
    """A file's text, or a UserError saying why it cannot be had (:func:`open_input`'s
    reasons), not UTF-8, larger than ``limit`` bytes (by default, the ``--max-input``
    bound)."""
    limit = _input_limit if limit is None else limit
    with open_input(path) as f:
        try:
            data = f.read(limit + 1)
        except OSError as e:  # a directory on some systems, an I/O error
            raise UserError(f"{path}: cannot read it ({e.strerror})") from None
    if len(data) > limit:
        size = f"{limit // (1024 * 1024)} MiB" if limit >= 1024 * 1024 else f"{limit} bytes"
        raise UserError(f"{path}: larger than {size}, more than an input may be (--max-input MB raises the bound)")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise UserError(f"{path}: not UTF-8 text (byte {e.start})") from None


def write_text(path: str, text: str, what: str = "it") -> None:
    """Write ``text`` to ``path`` whole or not at all (:func:`open_output`)."""
    with open_output(path, what) as f:
        f.write(text)


class Output:
    """A text file being written: a write that fails is a UserError saying so."""

    def __init__(self, f: TextIO, path: str, what: str) -> None:
        self._f, self._path, self._what = f, path, what

    def write(self, text: str) -> None:
        try:  # not self.failing(): a context manager per write costs more than the write (a derivation's million lines)
            self._f.write(text)
        except OSError as e:
            raise self._error(e) from None

    def _error(self, e: OSError) -> UserError:
        return UserError(f"{self._path}: cannot write {self._what} ({e.strerror})")

    @contextlib.contextmanager
    def failing(self) -> Iterator[None]:
        try:
            yield
        except OSError as e:
            raise self._error(e) from None


@contextlib.contextmanager
def open_output(path: str, what: str = "it") -> Iterator[Output]:
    """A file to write, written whole or not at all: into a new file beside it, renamed
    over it when the body ends — also when a bound or a signal ended it (what was
    written is kept), not when it fails — so a full disk or a crash leaves the old file
    (or none), never half of one.  A path that is not a regular file (a FIFO,
    /dev/stdout) is written directly: there is nothing to rename over."""
    shown = Output(sys.stdout, path, what)  # for the errors of opening, renaming
    with shown.failing():
        try:
            direct = os.path.exists(path) and not os.path.isfile(path)
            directory, name = os.path.split(os.path.abspath(path))
            temporary = path if direct else os.path.join(directory, f".{name}.{os.getpid()}.partial")
            f = open(temporary, "w", encoding="utf-8")
        except ValueError:  # a NUL in the name
            raise UserError(f"{path!r}: a file name cannot hold a NUL character") from None
    try:
        output = Output(f, path, what)
        try:
            yield output
        except BaseException:
            with contextlib.suppress(OSError):
                f.close()
            raise
        with output.failing():  # a full disk may show only here, as the last bytes go out
            f.flush()
            if not direct:
                os.fsync(f.fileno())
            f.close()
        if not direct:
            with shown.failing():
                os.replace(temporary, path)
    except BaseException:
        if not direct:
            with contextlib.suppress(OSError):
                os.unlink(temporary)
        raise


def load_model(path: str, *, bigmc: bool = False) -> Model:
    """Read a BGM model file, or raise :class:`UserError`."""
    from semantics.bigraphs.bgm import read_model

    text = read_text(path)
    try:
        return read_model(text, path, bigmc=bigmc)
    except SourceError as e:
        raise from_source(e) from None
    except (RuleError, BigraphError) as e:
        raise UserError(str(e)) from None


@dataclass(frozen=True)
class StateLine:
    """One state of a state log: its line number and the bigraph written there."""

    line: int
    bigraph: Bigraph


def read_state_log(
    path: str,
    *,
    signature: Signature | None = None,
    bigmc: bool = True,
) -> list[StateLine]:
    """The states of a state log (one term per line, as the original runtime wrote
    them; TRACE_FORMAT.md, *State logs*).  Blank lines are skipped.  By default each
    ``id_Control`` token is a control, as BigMC read it; with no signature the controls
    are inferred, consistently across all lines."""
    from semantics.bigraphs.syntax import parse
    from semantics.bigraphs.terms import TermReader

    reader = TermReader(signature, bigmc=bigmc)
    states = []
    for number, line in enumerate(read_text(path).split("\n"), start=1):
        if not line.strip():
            continue
        try:
            states.append(StateLine(number, reader.read(parse(line, "term", path, number)).bigraph))
        except SourceError as e:
            raise from_source(e) from None
    if not states:
        raise UserError(f"{path}: no state in it (a state log has a bigraph term on each line)")
    return states


def load_system(path: str, readings: Sequence[str] = ()) -> System:
    """Read a spec, and choose the readings given as ``NAME=VALUE`` (``--reading``) over
    the spec's own."""
    from specs.language import load_spec

    try:
        system = load_spec(path)
        chosen = system.readings.choose_all(parse_choice(text) for text in readings)
    except SourceError as e:
        raise from_source(e) from None
    except ValueError as e:
        raise UserError(str(e)) from None
    return replace(system, readings=chosen) if chosen != system.readings else system
