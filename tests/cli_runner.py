"""`certify ARGS` run in this process: :func:`certify.cli.main` with stdin, stdout and stderr replaced by
in-memory pipes (not terminals, as under `subprocess.run(..., capture_output=True)`), the environment and the
working directory set for the call and restored after it.

A test uses :func:`run_cli` where what it checks is the command's behaviour (output, exit code, error lines);
a process of its own is needed only where the process is the point — signals, a pipe closed by the reader,
the installed entry point — and those tests keep `subprocess`. :func:`run_cli` is stricter than a
subprocess in one way: an exception that escapes ``main`` (which a user would see as a traceback) fails the
test where it is raised. It also checks that ``main`` leaves the process as it found it (Arb precision, the
integer digit limit, the signal handlers), since an API user may call it in a longer-lived program.
"""
from __future__ import annotations

import io
import os
import signal
import sys
from contextlib import contextmanager
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


class _Pipe(io.TextIOWrapper):
    """A text stream over bytes, with ``buffer``, as a pipe; not a terminal, no file descriptor."""

    def __init__(self, data: bytes = b""):
        super().__init__(io.BytesIO(data), encoding="utf-8", errors="strict", write_through=True)

    def value(self) -> str:
        self.flush()
        return self.buffer.getvalue().decode("utf-8")


@contextmanager
def _environment(env: dict | None, cwd):
    old_env = dict(os.environ)
    old_cwd = os.getcwd()
    try:
        if env:
            os.environ.update({k: str(v) for k, v in env.items()})
        os.chdir(cwd)
        yield
    finally:
        os.chdir(old_cwd)
        os.environ.clear()
        os.environ.update(old_env)


def _process_state():
    from flint import ctx

    return (ctx.prec, sys.get_int_max_str_digits(), signal.getsignal(signal.SIGINT),
            signal.getsignal(signal.SIGTERM))


def run_cli(args, stdin: bytes | str | None = None, env: dict | None = None, cwd=ROOT) -> tuple[int, str, str]:
    """(exit code, stdout, stderr) of `certify ARGS` run in this process, as `subprocess.run([sys.executable,
    "-m", "certify", *args], input=stdin, capture_output=True, cwd=cwd, env=os.environ | env)` gives them."""
    from certify.cli import main

    if isinstance(stdin, str):
        stdin = stdin.encode("utf-8")
    fin, fout, ferr = _Pipe(stdin or b""), _Pipe(), _Pipe()
    before = _process_state()
    saved = sys.stdin, sys.stdout, sys.stderr
    sys.stdin, sys.stdout, sys.stderr = fin, fout, ferr
    try:
        with _environment(env, cwd):
            try:
                code = main([str(a) for a in args])
            except SystemExit as exc:  # argparse: --help (0), a usage error (2)
                code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    finally:
        sys.stdin, sys.stdout, sys.stderr = saved
    assert _process_state() == before, "certify.cli.main left the process changed"
    return int(code or 0), fout.value(), ferr.value()


def completed(args, stdin: bytes | str | None = None, env: dict | None = None, cwd=ROOT):
    """:func:`run_cli` as a :class:`subprocess.CompletedProcess` with text output (``returncode``, ``stdout``,
    ``stderr``), for tests written against ``subprocess.run(..., capture_output=True, text=True)``."""
    import subprocess

    code, out, err = run_cli(args, stdin=stdin, env=env, cwd=cwd)
    return subprocess.CompletedProcess(["certify", *map(str, args)], code, out, err)
