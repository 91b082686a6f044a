"""``certify check DIR``: re-check certificate files with the exact checker alone (:mod:`certify.check`,
standard library only: no solver, no floating point, none of the engine)."""
from __future__ import annotations


def add_parser(subparsers):
    """Register ``check``."""
    from . import SUBCOMMANDS
    from .. import check

    p = subparsers.add_parser("check", help=SUBCOMMANDS["check"],
                              description=check.__doc__.split("\n\n")[0])
    check.arguments(p)
    p.set_defaults(run=run)
    return p


def run(args) -> int:
    from .. import check

    return check.run(args)
