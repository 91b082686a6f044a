"""The `certify` command line: `certify bound`, `certify verify`, `certify intersect`, `certify flatten`,
`certify arrange`, `certify check` (which imports nothing but :mod:`certify.check`).

Each subcommand lives in its own module of this package (`bound`, `verify`, `intersect`, `flatten`, `arrange`)
exposing
`add_parser(subparsers)` and `run(args) -> int`, printing through :mod:`.output`. Bad input ends with one
line on stderr and exit code 2; Ctrl-C with one line and exit 130 (SIGTERM 143); a closed pipe exits with
the command's own code (0), as `certify verify`.
"""
from __future__ import annotations

import argparse
import importlib
import sys

from ..errors import CertifyError
from .output import MAX_DIGITS, limit_message, silence_stdout

#: every subcommand with its one-line summary (the list of `certify --help`)
SUBCOMMANDS = {
    "bound": "every height bound of the paper for one curve, certified",
    "verify": "check the claims ledger (or your own claims file)",
    "intersect": "certified intersections of two planar curves (unique / cluster boxes, overlaps)",
    "flatten": "a certified polyline within eps of a curve (exact vertices on the curve)",
    "arrange": "every certified intersection among many curves (SVG, font glyphs, JSON), on one core or a cluster",
    "check": "re-check certificate files exactly (the checker alone)",
}


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The parser of `certify`, complete for ``command`` (every subcommand when ``None``); the others are
    listed with their summaries only, so that a command pays for its own imports alone."""
    parser = argparse.ArgumentParser(
        prog="certify",
        description=(
            "Certified height bounds and intersections of rational Bezier curves, and a machine-checked "
            "ledger of the claims of Zhang & Wang (2003)."
        ),
    )
    from .. import __version__

    parser.add_argument("--version", action="version", version=f"certify {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, summary in SUBCOMMANDS.items():
        if command is None or name == command:
            importlib.import_module(f"certify.cli.{name}").add_parser(sub)
        else:
            sub.add_parser(name, help=summary, add_help=False)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["check"]:  # the checker alone: none of the other subcommands' (numeric) imports
        from .. import check

        return check.main(argv[1:])
    command = argv[0] if argv[:1] and argv[0] in SUBCOMMANDS else ""
    parser = build_parser(command)
    args = parser.parse_args(argv)
    if not getattr(args, "command", None):
        parser.print_help()
        return 2
    from .signals import exit_code, handle_signals

    old_digits = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(MAX_DIGITS)  # 10 000-digit integers are input; the limit is said, not leaked
    try:
        with handle_signals():
            return _run(args)
    except KeyboardInterrupt as exc:  # Ctrl-C (or SIGTERM) anywhere, also outside a command's own handling
        code, name = exit_code(exc)
        _error(args, f"interrupted by {name}", prefix="")
        return code
    finally:
        sys.set_int_max_str_digits(old_digits)


def _run(args) -> int:
    try:
        code = int(args.run(args) or 0)
        sys.stdout.flush()  # a closed pipe shows here, not in Python's flush at exit
        return code
    except BrokenPipeError:  # `certify ... | head`: the reader has what it wanted (as `certify verify`)
        silence_stdout()
        return 0
    except SystemExit as exc:  # rich's Console.on_broken_pipe: stdout already on /dev/null, exit 1
        if exc.code == 1 and _stdout_is_devnull():
            return 0
        raise
    except (CertifyError, OSError, ValueError, OverflowError) as exc:
        _error(args, limit_message(exc))
        return 2
    except RecursionError:
        _error(args, "the input nests too deeply")
        return 2


def _error(args, text: str, prefix: str = "error: ") -> None:
    try:
        print(f"certify {args.command}: {prefix}{text}", file=sys.stderr, flush=True)
    except (OSError, ValueError):
        pass


def _stdout_is_devnull() -> bool:
    import os

    try:
        return os.path.samestat(os.fstat(sys.stdout.fileno()), os.stat(os.devnull))
    except (OSError, ValueError):
        return False
