"""`certify intersect A.json B.json`: certified intersections of two planar rational Bezier curves."""
from __future__ import annotations

import argparse

from ..kernel.decimals import interval
from .inputs import add_input_options, parse_tol, read_one
from .output import Output, ball_text, context

HELP = """\
Find every intersection of two planar rational Bezier curves, with certificates.

Each intersection is a box of parameters (t on curve A, s on curve B) and an enclosure of the point:
  unique   an interval Newton (Krawczyk) test PROVED that the box holds exactly one intersection,
           a transversal crossing (the box is usually ~1e-30 wide);
  cluster  the box (at most tol wide, often far smaller) may hold one or more intersections: a
           tangency, a near-tangency, a high-multiplicity contact, or a region left when --max-depth
           stopped the work (then wider, and stats.truncated is true). Nothing is claimed about how
           many, only that none lies outside the returned boxes.
Overlaps are stretches where the curves coincide, found exactly (common factor of the equations), each
matched point by point (s runs with t, or against it when "reversed"); a curve that doubles back gives
one overlap per pass.
"complete: true" means every common point lies in a returned box or overlap: pieces of the curves are
discarded only when their rigorous enclosures (convex hull of the control points cut by the fat strip
of a height bound of Zhang & Wang 2003, chosen by --criterion) are disjoint, or when exact algebra
(Krawczyk boxes, overlap ranges, resultants) proves that they hold no further intersection.

Curve files: {"points": [[x, y], ...], "weights": [...]} (weights optional), or the `bezier` package's
{"control_points": [[x0, x1, ...], [y0, y1, ...]]}; numbers as JSON numbers or exact strings such as
"3/7", "0.125", "0x1.8p-3".

How: a float64 subdivision with rigorous rounding-error bounds prunes the pieces and proposes boxes;
each box is proved by a Krawczyk test in float64 ball arithmetic (every rounding error bounded), in Arb
where that fails or a tighter box is needed; exact algebra (endpoints, overlaps, resultants) only where
something is left. --exact instead solves the equations by exact algebra alone (resultants, exact root
isolation): slower, and every t and s comes also as an algebraic number.

examples:
  certify intersect a.json b.json
  certify intersect a.json b.json --json --criterion zhang_wang
  certify intersect a.json b.json --plot out.png --tol 1e-9
  certify intersect a.json b.json --exact --json

--json prints {"intersections": [{"t": I, "s": I, "point": [I, I], "status": "unique"|"cluster"}],
"overlaps": [{"t": I, "s": I, "reversed": bool}], "complete": true|false, "stats": {...}} with every I = ["lo", "hi"]
decimal strings rounded outward (rigorous bounds). With --exact every intersection also has
"t_exact" and "s_exact": {"root_of": "<minimal polynomial in x>", "interval": ["lo", "hi"]} (exact
rationals between which that polynomial has exactly one root; a rational number also has "rational":
"p/q") and "transversal": true|false; every overlap has "t_exact", "s_exact": exact ends ["lo", "hi"]
(rational strings; "exact_ends": false when an end is irrational, then they are outward bounds within
2^-150) and "reversed". The keys "t", "s", "point" keep their meaning in both modes.

output: a table on a terminal; otherwise (a file, a pipe) plain columns that never cut a number; "no
intersections" when there is none; a point enclosure that is not finite shows as "unbounded" (the box of
t and s still holds the intersection).

exit codes: 0 ok; 2 bad input (one line on stderr, naming the file); 130 interrupted (Ctrl-C)."""


def add_parser(sub) -> None:
    from . import SUBCOMMANDS
    from ..intersection import CRITERIA

    p = sub.add_parser(
        "intersect",
        help=SUBCOMMANDS["intersect"],
        description=HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("a", metavar="A.json", help="the first curve (parameter t)")
    p.add_argument("b", metavar="B.json", help="the second curve (parameter s)")
    p.add_argument("--json", action="store_true", help="print machine-readable JSON (intervals as [\"lo\", \"hi\"])")
    p.add_argument("--plot", metavar="OUT.png", help="draw both curves, the certified boxes and overlaps")
    p.add_argument("--criterion", default="best", metavar="NAME",
                   help=f"flatness criterion (height bound): {', '.join(CRITERIA)} (default best)")
    p.add_argument("--tol", default=str(2.0 ** -40), metavar="X",
                   help="parameter width of the smallest boxes, in (0, 1) (default 2^-40)")
    p.add_argument("--max-depth", type=int, default=None, metavar="N",
                   help="cap on the subdivision depth (default: until pieces are narrower than tol/4)")
    p.add_argument("--exact", action="store_true",
                   help="exact algebra instead of subdivision: algebraic t and s (minimal polynomial + "
                        "isolating interval) in --json as t_exact / s_exact")
    add_input_options(p, several=True)  # .svg, fonts (--text), FILE#ID, - for stdin: see certify.cli.inputs
    p.set_defaults(run=run)


def to_json(result) -> dict:
    """The --json object of an IntersectionResult (:meth:`IntersectionResult.to_dict`)."""
    return result.to_dict()


def _range(ends) -> list[str]:
    """[lo, hi] of a parameter range from its (tight) endpoint balls, rounded outward."""
    return [interval(ends[0])[0], interval(ends[1])[1]]


def run(args) -> int:
    from ..intersection import intersect

    tol = parse_tol(args.tol)
    a = read_one(args.a, args)[0]
    b = read_one(args.b, args)[0]
    if args.plot:
        from ..kernel.optional import pyplot

        pyplot("--plot")  # before the work: MissingDependency when matplotlib is not installed
    with context(f"{args.a} and {args.b}"):
        result = intersect(a, b, tol=tol, criterion=args.criterion, max_depth=args.max_depth,
                           method="exact" if args.exact else "subdivision")
        if args.plot:
            from ..intersection.plot import plot

            plot(a, b, result, args.plot, names=(args.a, args.b), y_down=_y_down(args))
        doc = to_json(result) if args.json else None
    out = Output()
    if args.json:
        out.json(doc)
    else:
        _table(result, args, out)
    return 0


def _y_down(args) -> bool:
    """Whether the curves come from SVG (y pointing down, as the drawing is seen)."""
    from .inputs import split_selector
    from ..io.dispatch import kind_of

    kinds = set()
    for name in (args.a, args.b):
        base = split_selector(name)[0]
        try:
            kinds.add(kind_of(None if base == "-" else base))
        except Exception:
            kinds.add("json")
    return kinds == {"svg"}


def _table(result, args, out) -> None:
    rows = []
    for i, x in enumerate(result.intersections, 1):
        style = "green" if x.status == "unique" else "red"
        rows.append([str(i), (x.status, style), _short(x.t), _short(x.s), _short(x.point[0]), _short(x.point[1])])
    out.table(f"intersections of {args.a} (t) and {args.b} (s)",
              [("#", "right")] + [(c, "left") for c in ("status", "t", "s", "x", "y")], rows,
              empty="no intersections" + (" other than the overlaps below" if result.overlaps else ""))
    for o in result.overlaps:
        (tl, th), (sl, sh) = _range(o.t_interval()), _range(o.s_interval())
        how = ", s against t" if o.reversed else ""
        out.line(("overlap", "magenta"), f": t in [{tl}, {th}], s in [{sl}, {sh}] (same point set{how})")
    st = result.stats
    complete = ("complete: ", ("true" if result.complete else "false", "bold"))
    if st.get("method") == "exact":
        for i, x in enumerate(result.intersections, 1):
            te, se = x.exact.get("t_exact"), x.exact.get("s_exact")
            out.line(f"#{i}: t = {_algebraic(te)}" + (f", s = {_algebraic(se)}" if se else ""))
        out.line(*complete, f"   exact algebra   {st['seconds'] * 1e3:.1f} ms")
        return
    pairs = st.get("float_pairs", 0) + st["pairs_examined"]
    pruned = st.get("float_pruned_box", 0) + st.get("float_pruned_strip", 0) + st["pairs_pruned"]
    subs = st.get("float_subdivisions", 0) + st["subdivisions"]
    out.line(*complete,
             f"   criterion {st['criterion']}   subdivisions {subs}   pairs {pairs} (pruned {pruned})   "
             f"Krawczyk proved {st['krawczyk_proved']} (float {st.get('float_proved', 0)}, Arb calls "
             f"{st['krawczyk_calls']})   {st['seconds'] * 1e3:.1f} ms",
             ("   truncated", "yellow") if st.get("truncated") else "")
    if args.plot:
        out.line(f"plot written to {args.plot}")


def _algebraic(e: dict, longest: int = 240) -> str:
    """``root of POLY in [lo, hi]``; a polynomial too long for a table line is summarised (--json has it)."""
    poly = e["root_of"]
    if len(poly) > longest:
        poly = f"a polynomial of {len(poly)} characters (in --json)"
    lo, hi = e["interval"]
    if len(lo) + len(hi) > 2 * longest:
        return f"root of {poly} in an interval of {len(lo) + len(hi)} characters (in --json)"
    return f"root of {poly} in [{lo}, {hi}]"


def _short(x) -> str:
    """Midpoint ± radius, short (the --json output gives rigorous [lo, hi] strings)."""
    return ball_text(x, 12)
