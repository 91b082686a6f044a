"""The `certify` command line: `certify bound`, `certify verify`, `certify intersect`, `certify flatten`,
`certify arrange`, `certify check` (which imports nothing but :mod:`certify.check`).

Each subcommand lives in its own module of this package (`bound`, `verify`, `intersect`, `flatten`, `arrange`)
exposing
`add_parser(subparsers)` and `run(args) -> int`. Bad input ends with one line on stderr and exit code 2.
"""
from __future__ import annotations

import argparse
import importlib
import sys

from ..errors import CertifyError, MissingDependency

SUBCOMMANDS = ("bound", "verify", "intersect", "flatten", "arrange", "check")


def build_parser() -> argparse.ArgumentParser:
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
    for name in SUBCOMMANDS:
        importlib.import_module(f"certify.cli.{name}").add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["check"]:  # the checker alone: none of the other subcommands' (numeric) imports
        from .. import check

        return check.main(argv[1:])
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "command", None):
        parser.print_help()
        return 2
    try:
        code = int(args.run(args) or 0)
        sys.stdout.flush()  # a closed pipe shows here, not in Python's flush at exit
        return code
    except BrokenPipeError:  # `certify ... | head`: the reader closed the pipe; no traceback, no more output
        _silence_stdout()
        return 1  # as rich does for its tables (Console.on_broken_pipe)
    except CertifyError as exc:
        print(f"certify {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except (OSError, ValueError) as exc:
        print(f"certify {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except RecursionError:
        print(f"certify {args.command}: error: the input nests too deeply", file=sys.stderr)
        return 2
    except MissingDependency as exc:
        print(f"certify {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("certify: interrupted", file=sys.stderr)
        return 130




def _silence_stdout() -> None:
    """Point stdout at /dev/null, so that Python's flush at exit does not fail again on the closed pipe."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
