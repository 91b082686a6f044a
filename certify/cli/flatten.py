"""`certify flatten CURVE.json --eps E`: a certified polyline within eps of a curve."""
from __future__ import annotations

import argparse
import json

from ..errors import InvalidCurveError
from ..kernel.optional import pyplot
from .inputs import INPUT_HELP, add_input_options, read_one

HELP = """\
Turn a rational Bezier curve into a polyline within eps of it, certified: the vertices are exact points
P(t_i) of the curve at exact rational parameters, and every arc P([t_i, t_i+1]) lies within eps of the
segment between its vertices (so the Hausdorff distance is at most eps). Each piece is accepted by a
height bound of Zhang & Wang (2003) — distance to the chord line — plus a convex-hull test that the arc
projects into the segment (or a bound on how far it overshoots), all in exact / Arb ball arithmetic.

methods (--method):
  greedy    each next vertex as far along as the criterion allows (default)
  adaptive  midpoint subdivision until the criterion passes (the classic scheme the paper improves)
  uniform   an a priori count of equal parameter steps (Wang's formula for polynomial curves,
            Zheng-Sederberg for rational quadratics, this project's count for rational curves of
            degree >= 3), each piece then certified; a failed count is reported and repaired

criteria (--criterion): lane_riesenfeld (2), wang_xu (5), eq7 (7, equal weights), eq12 .. eq18 (the
paper's Theorems 2-4, by degree), zhang_wang (best of (12)-(18)), general_n, optimal (max of (11)),
best (smallest of all; default), true (the certified distance itself: the fewest vertices on the curve).

eps: a positive decimal or rational, read exactly: 0.001, 1e-6, 1/3.

examples:
  certify flatten examples/cubic.json --eps 1e-3
  certify flatten examples/cubic.json --eps 1e-3 --method adaptive --criterion zhang_wang
  certify flatten examples/cubic.json --eps 1/1000 --json
  certify flatten examples/cubic.json --eps 1e-2 --svg out.svg --plot out.png

--json prints {"eps": "p/q", "method": ..., "criterion": ..., "segments": k, "params": ["p/q", ...],
"points": [["p/q", "p/q"], ...], "error": ["lo", "hi"], "stats": {...}}: exact rationals as "p/q"
strings (integers as "n"); error is an outward interval of the largest deviation with hi <= eps.
--svg writes the polyline as an SVG path (exact decimals where a coordinate terminates, else 17
significant digits). --plot draws the curve, the polyline and the worst piece (needs matplotlib:
pip install matplotlib).

{inputs}

exit codes: 0 ok; 2 bad input (one line on stderr)."""
HELP = HELP.replace("{inputs}", INPUT_HELP)


def add_parser(sub) -> None:
    from ..flattening import CRITERIA, METHODS

    p = sub.add_parser(
        "flatten",
        help="a certified polyline within eps of a curve (exact vertices on the curve)",
        description=HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("input", metavar="CURVE.json", help="the curve (.json, .svg, a font with --text, FILE#ID, or - for stdin)")
    add_input_options(p)
    p.add_argument("--eps", required=True, metavar="E", help="the tolerance, > 0 (decimal or p/q, exact)")
    p.add_argument("--method", default="greedy", choices=METHODS, metavar="M",
                   help=f"{', '.join(METHODS)} (default greedy)")
    p.add_argument("--criterion", default="best", metavar="C", help=f"{', '.join(CRITERIA)} (default best)")
    p.add_argument("--json", action="store_true", help="print machine-readable JSON (exact rationals as \"p/q\")")
    p.add_argument("--svg", metavar="OUT.svg", help="write the polyline as an SVG path")
    p.add_argument("--plot", metavar="OUT.png", help="draw the curve, the polyline and the worst piece")
    p.set_defaults(run=run)


def _eps(text: str):
    from ..flattening import check_eps

    try:
        return check_eps(text)
    except InvalidCurveError as exc:
        raise InvalidCurveError(f"--eps: {exc}") from None


def run(args) -> int:
    from ..flattening import flatten

    curve = read_one(args.input, args)[0]
    eps = _eps(args.eps)
    if (args.svg or args.plot) and curve.dimension != 2:
        raise InvalidCurveError("--svg and --plot draw planar curves only; this curve is 3-D")
    if args.plot:
        pyplot("--plot")  # before the work: MissingDependency when matplotlib is not installed
    if args.json:
        flat = flatten(curve, eps, method=args.method, criterion=args.criterion)
    else:
        from rich.console import Console

        with Console(stderr=True).status(f"flattening {args.input} ({args.method}, {args.criterion}) ..."):
            flat = flatten(curve, eps, method=args.method, criterion=args.criterion)
    if args.svg:
        from ..flattening.output import svg

        with open(args.svg, "w") as fh:
            fh.write(svg(flat))
    if args.plot:
        from ..flattening.output import plot

        plot(curve, flat, args.plot)
    if args.json:
        print(json.dumps(flat.to_dict(), indent=2))
    else:
        _table(flat, args)
    return 0


def _table(flat, args) -> None:
    from rich.console import Console
    from rich.table import Table

    from ..kernel.decimals import decimal_string, decimal_up_within
    from ..kernel.numbers import fmpq_to_fraction

    d = flat.to_dict()
    st = flat.stats
    console = Console()
    table = Table(title=f"certified flattening of {args.input}")
    for col in ("eps", "method", "criterion", "segments", "error (certified)", "time"):
        table.add_column(col, justify="right" if col in ("segments", "time") else "left")
    lo = decimal_string(fmpq_to_fraction(flat.error_bounds[0]), 6, up=False)
    hi = decimal_up_within(flat.error_bounds[1], flat.eps, 6)
    table.add_row(d["eps"], flat.method, flat.criterion, str(flat.segments), f"[{lo}, {hi}]",
                  f"{st['seconds'] * 1e3:.1f} ms")
    console.print(table)
    extra = []
    if "apriori_count" in st:
        extra.append(f"a priori count {st['apriori_count']} ({st['apriori_formula']}), "
                     f"failures {st['apriori_failures']}")
    by = ", ".join(f"{k} {v}" for k, v in sorted(st["certified_by"].items(), key=lambda kv: -kv[1]))
    extra.append(f"pieces certified by: {by}" if by else "")
    extra.append(f"{flat.segments / max(st['seconds'], 1e-9):.0f} segments/s, "
                 f"{st['seconds'] / max(flat.segments, 1) * 1e6:.0f} us per segment")
    for line in extra:
        if line:
            console.print(line)
    if args.svg:
        console.print(f"SVG written to {args.svg}")
    if args.plot:
        console.print(f"plot written to {args.plot}")

