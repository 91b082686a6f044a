"""How every `certify` command prints: one convention for tables, lines, JSON, errors and progress.

* On a terminal: rich tables and colours; a column folds a long number onto a second line, never cuts it.
* Otherwise (a file, a pipe, a CI log): a plain table, columns padded to their widest cell, titles on one
  line: nothing cut or wrapped at 80 columns, whatever ``COLUMNS`` says.
* A closed pipe (``certify ... | head``) is not an error: the rest of the output is dropped and the command
  ends with the exit code it would have had (as ``certify verify``).
* An empty result is one line (``no intersections``), never an empty table.
* Progress goes to stderr: a rich bar on a terminal, else a plain line now and then, only for work that
  has run for a couple of seconds.
* :func:`context` prefixes an error with the file (and curve) it is about.

A command makes one :class:`Output` and prints through it::

    out = Output()
    out.table("intersections of a.json and b.json", [("#", "right"), ("t", "left")], rows,
              empty="no intersections")
    out.line(("complete: true", "bold"), "   3 pairs")
"""
from __future__ import annotations

import json
import os
import sys
import time
from contextlib import contextmanager

#: a cell or a line part: plain text, or (text, rich style)
STYLED = (tuple, list)


def _text(part) -> str:
    return part[0] if isinstance(part, STYLED) else str(part)


def silence_stdout() -> None:
    """After a closed pipe: point stdout at /dev/null, so that the final flush does not fail again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass


class Output:
    """Standard output of one command run (``terminal``: rich formatting; default: stdout is a tty).

    ``closed`` becomes True when the reader has closed the pipe; every later print is dropped."""

    def __init__(self, terminal: bool | None = None):
        self.terminal = sys.stdout.isatty() if terminal is None else terminal
        self.closed = False
        self._console = None

    @property
    def console(self):
        if self._console is None:
            from rich.console import Console

            self._console = Console(highlight=False)
        return self._console

    def _write(self, text: str) -> None:
        if self.closed:
            return
        try:
            sys.stdout.write(text + "\n")
            sys.stdout.flush()
        except BrokenPipeError:
            self.closed = True
            silence_stdout()

    def line(self, *parts) -> None:
        """One line of text: ``parts`` are strings or (string, rich style) pairs (the style only on a terminal)."""
        if self.closed:
            return
        if self.terminal:
            from rich.text import Text

            text = Text()
            for p in parts:
                if isinstance(p, STYLED):
                    text.append(p[0], style=p[1])
                else:
                    text.append(str(p))
            self.console.print(text, soft_wrap=True)
        else:
            self._write("".join(_text(p) for p in parts))

    def json(self, obj) -> None:
        self._write(json.dumps(obj, indent=2))

    def table(self, title: str, columns, rows, *, empty: str) -> None:
        """A table of ``rows`` (lists of cells: strings or (string, style)) under ``columns``, a list of
        (heading, "left" | "right"); ``empty``: the line printed instead when there is no row."""
        rows = list(rows)
        if not rows:
            self.line(empty)
            return
        if self.terminal:
            self._rich_table(title, columns, rows)
        else:
            self._write(plain_table(title, columns, rows))

    def _rich_table(self, title, columns, rows) -> None:
        from rich.table import Table
        from rich.text import Text

        table = Table(title=title)
        for head, justify in columns:
            table.add_column(head, justify=justify, overflow="fold")
        for row in rows:
            table.add_row(*(Text(c[0], style=c[1]) if isinstance(c, STYLED) else Text(str(c)) for c in row))
        self.console.print(table)


def plain_table(title: str, columns, rows) -> str:
    """The table as plain text: the title, then columns padded to their widest cell, nothing cut."""
    cells = [[h for h, _ in columns]] + [[_text(c) for c in row] for row in rows]
    widths = [max(len(r[k]) for r in cells) for k in range(len(columns))]

    def fmt(row):
        return "  ".join(c.rjust(w) if j == "right" else c.ljust(w)
                         for c, w, (_, j) in zip(row, widths, columns)).rstrip()

    lines = [title, fmt(cells[0]), "  ".join("-" * w for w in widths)] + [fmt(r) for r in cells[1:]]
    return "\n".join(lines)


def note(command: str, text: str) -> None:
    """One line on stderr, ``certify COMMAND: text`` (dropped when stderr is closed)."""
    try:
        print(f"certify {command}: {text}", file=sys.stderr, flush=True)
    except (BrokenPipeError, OSError, ValueError):
        pass


class _Tracker:
    """What a progress display knows: ``done`` of ``total`` (None: unknown), since ``t0``."""

    def __init__(self, total):
        self.total, self.done, self.t0 = total, 0, time.monotonic()

    def __call__(self, done=None, total=None) -> None:
        if done is not None:
            self.done = done
        if total is not None:
            self.total = total
        self.show(time.monotonic())


class _PlainProgress(_Tracker):
    """Plain progress lines on stderr: the first after ``delay`` seconds of work, then every ``every``."""

    def __init__(self, command: str, what: str, total, delay: float = 2.0, every: float = 10.0):
        super().__init__(total)
        self.command, self.what = command, what
        delay = progress_delay(delay)
        self.next = self.t0 + delay
        self.every = every
        self.said = False

    def show(self, now) -> None:
        if now >= self.next:
            self.next = now + self.every
            self.said = True
            note(self.command, self._status(now))

    def _status(self, now) -> str:
        count = f" {self.done}/{self.total}" if self.total else (f" {self.done}" if self.done else "")
        return f"{self.what}{count} ({now - self.t0:.0f} s)"

    def finish(self) -> None:
        if self.said:
            note(self.command, self._status(time.monotonic()).replace(" (", ", done (", 1))


class _Bar(_Tracker):
    """A rich bar (a spinner while the total is unknown) on stderr, started only once the work has run for
    ``delay`` seconds, so that quick commands do not flicker."""

    def __init__(self, command: str, what: str, total, delay: float = 1.0):
        super().__init__(total)
        self.label = f"{command}: {what}"
        self.start_at = self.t0 + progress_delay(delay)
        self.prog = None

    def show(self, now) -> None:
        if self.prog is None:
            if now < self.start_at:
                return
            from rich.console import Console
            from rich.progress import (BarColumn, MofNCompleteColumn, Progress, SpinnerColumn, TextColumn,
                                       TimeElapsedColumn)

            self.prog = Progress(SpinnerColumn(), TextColumn(self.label), BarColumn(), MofNCompleteColumn(),
                                 TimeElapsedColumn(), console=Console(stderr=True), transient=True)
            self.prog.start()
            self.task = self.prog.add_task("", total=self.total)
        self.prog.update(self.task, completed=self.done, total=self.total)

    def stop(self) -> None:
        if self.prog is not None:
            self.prog.stop()


PROGRESS_DELAY = "CERTIFY_PROGRESS_DELAY"


def progress_delay(default: float) -> float:
    """Seconds of work before the first progress line or bar: ``default``, or the environment variable
    ``CERTIFY_PROGRESS_DELAY`` (a number >= 0; 0 shows progress from the start, e.g. in a CI log)."""
    text = os.environ.get(PROGRESS_DELAY)
    if text is None or not text.strip():
        return default
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not value >= 0 or value == float("inf"):
        from ..errors import CertifyError

        raise CertifyError(f"{PROGRESS_DELAY} must be a number of seconds >= 0, got {text!r}")
    return value


@contextmanager
def progress(command: str, what: str, total: int | None = None, *, enabled: bool = True):
    """Progress of a long piece of work on stderr; yields ``update(done=None, total=None)`` to call as the
    work advances (or just now and then, to show it is alive). A rich bar (or spinner when the total is not
    known) on a terminal after a second; otherwise a plain line after two seconds and every ten seconds
    after that (the first after ``CERTIFY_PROGRESS_DELAY`` seconds if that is set, see
    :func:`progress_delay`). ``enabled=False``: silent (``--json``, ``--quiet``)."""
    if not enabled:
        yield lambda done=None, total=None: None
        return
    if sys.stderr.isatty():
        bar = _Bar(command, what, total)
        try:
            yield bar
        finally:
            bar.stop()
        return
    plain = _PlainProgress(command, what, total)
    yield plain
    plain.finish()


@contextmanager
def context(where: str):
    """Errors raised inside name ``where`` (a file, ``FILE#ID``): ``where: message``, unless the message
    already names it. A number too long for Python's int/str conversion says the limit."""
    from ..errors import CertifyError, InvalidCurveError

    try:
        yield
    except (CertifyError, ValueError, OverflowError, ArithmeticError) as exc:
        message = limit_message(exc)
        if where in message and message == str(exc):
            raise
        if where not in message:
            message = f"{where}: {message}"
        cls = type(exc) if isinstance(exc, CertifyError) else InvalidCurveError
        try:
            new = cls(message)
        except TypeError:
            new = InvalidCurveError(message)
        raise new from exc


#: the longest integer (decimal digits) the command line converts to or from text
MAX_DIGITS = 100_000  # = certify.kernel.numbers.MAX_DIGITS (tested), not imported: no flint at start-up


def limit_message(exc: BaseException) -> str:
    """``str(exc)``, with Python's int/str conversion limit said in certify's terms."""
    text = str(exc)
    if "integer string conversion" in text or "int_max_str_digits" in text:
        return f"a number has more than {MAX_DIGITS} digits, the limit of certify's command line"
    if isinstance(exc, OverflowError):
        return f"a number is out of the range this step can handle ({text})"
    return text


def ball_text(x, digits: int = 12) -> str:
    """A ball for a table: ``mid ± rad`` (``mid`` alone when exact), decimals from Arb (any exponent,
    ``1e+400`` too); ``unbounded`` when the ball is not finite (never ``nan ± inf``)."""
    if not x.is_finite():
        return "unbounded"
    mid = x.mid().str(digits, radius=False)
    mid = _trim(mid)
    if x.rad() == 0:
        return mid
    return f"{mid} ± {_trim(x.rad().str(2, radius=False))}"


def _trim(s: str) -> str:
    """``0.500000000000`` -> ``0.5``, ``2.00000000000e+5`` -> ``2e+5``."""
    mant, e, exp = s.partition("e")
    if "." in mant:
        mant = mant.rstrip("0").rstrip(".")
    return mant + (e + exp if e else "")
