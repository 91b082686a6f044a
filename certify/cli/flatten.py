"""`certify flatten FILE --eps E`: a certified polyline within eps of a curve, or of every curve of a drawing
(one polyline per subpath)."""
from __future__ import annotations

import argparse
import sys

from ..errors import InvalidCurveError
from ..kernel.optional import pyplot
from .inputs import INPUT_HELP, add_input_options
from .output import Output, context, progress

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

whole drawings: a file of several curves (an SVG, a font with --text, a JSON {"curves": [...]}) is
flattened curve by curve and joined into one polyline per subpath (an SVG subpath, a glyph contour);
a subpath that ends where it starts is closed, as SVG fill reads it. FILE#ID or --curve ID takes one.

limits: before starting, the number of segments is estimated (from the curvature; the a priori count
for --method uniform) and a run beyond --max-segments (default 1000000; 0: no limit) is refused with
the estimate; the run also stops if the count passes it. Long runs show progress on stderr (a bar on
a terminal, a plain line every few seconds otherwise); Ctrl-C stops within a second (exit 130).

orientation: SVG input keeps its y axis down (--svg writes it unflipped, so it overlays the source;
--plot draws y down); fonts and JSON curves keep y up (--svg flips them with scale(1 -1)).

examples:
  certify flatten examples/cubic.json --eps 1e-3
  certify flatten examples/cubic.json --eps 1e-3 --method adaptive --criterion zhang_wang
  certify flatten examples/cubic.json --eps 1/1000 --json
  certify flatten examples/cubic.json --eps 1e-2 --svg out.svg --plot out.png
  certify flatten drawing.svg --eps 0.01 --svg flat.svg
  certify flatten DejaVuSans.ttf --text g --eps 1 --json

--json prints {"eps": "p/q", "method": ..., "criterion": ..., "segments": k, "params": ["p/q", ...],
"points": [["p/q", "p/q"], ...], "error": ["lo", "hi"], "stats": {...}}: exact rationals as "p/q"
strings (integers as "n"); error is an outward interval of the largest deviation with hi <= eps.
For several curves: {"eps", "method", "criterion", "source", "curves": N, "segments": k,
"polylines": [{"path", "subpath", "element", "name", "curves": [ids], "closed", "segments",
"points": [["p/q", "p/q"], ...]}, ...], "error": ["lo", "hi"], "stats": {...}}.
--svg writes the polyline as an SVG path (exact decimals where a coordinate terminates, else 17
significant digits). --plot draws the curve, the polyline and the worst piece (needs matplotlib:
pip install matplotlib).

{inputs}

exit codes: 0 ok; 2 bad input or a limit (one line on stderr); 130 interrupted."""
HELP = HELP.replace("{inputs}", INPUT_HELP)
MAX_SEGMENTS = 1_000_000


def add_parser(sub) -> None:
    from . import SUBCOMMANDS
    from ..flattening import CRITERIA, METHODS

    p = sub.add_parser(
        "flatten",
        help=SUBCOMMANDS["flatten"],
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
    p.add_argument("--max-segments", type=int, default=MAX_SEGMENTS, metavar="N",
                   help=f"refuse a polyline of more than N segments (estimated before starting; default "
                        f"{MAX_SEGMENTS}; 0 = no limit)")
    p.set_defaults(run=run)


def _eps(text: str):
    from ..flattening import check_eps

    try:
        return check_eps(text)
    except InvalidCurveError as exc:
        raise InvalidCurveError(f"--eps: {exc}") from None


def run(args) -> int:
    from ..flattening import flatten
    from ..io.dispatch import kind_of
    from .inputs import read_input, split_selector

    name, selected = split_selector(args.input)
    if name == "-":  # read here, to know whether it is SVG (y down)
        import io

        data = sys.stdin.buffer.read()
        y_down = bool(data.strip()) and data.lstrip(b"\xef\xbb\xbf \t\r\n")[:1] == b"<"
        drawing = read_input(name, args, stdin=io.BytesIO(data))
    else:
        drawing = read_input(name, args)
        y_down = kind_of(name) == "svg"
    cid = selected if selected is not None else args.curve
    _eps(args.eps)  # checked here; the library gets eps as typed, to quote it in its messages
    if args.max_segments < 0:
        raise InvalidCurveError(f"--max-segments must be >= 0 (0: no limit), got {args.max_segments}")
    limit = args.max_segments or None
    if cid is not None and not 0 <= cid < len(drawing):
        raise InvalidCurveError(f"--curve {cid}: {drawing.source} holds curves 0..{len(drawing) - 1}")
    curves = [drawing[cid].curve] if cid is not None else drawing.curves
    if (args.svg or args.plot) and any(c.dimension != 2 for c in curves):
        raise InvalidCurveError("--svg and --plot draw planar curves only; this curve is 3-D")
    if args.plot:
        pyplot("--plot")  # before the work: MissingDependency when matplotlib is not installed
    if cid is not None or len(drawing) == 1:
        curve = curves[0]
        with context(args.input), _Progress(args.input) as prog:
            flat = _limited(lambda: flatten(curve, args.eps, method=args.method, criterion=args.criterion,
                                            max_segments=limit, progress=prog))
        flat.materialize()
        _write_one(curve, flat, args, y_down)
        return 0
    from ..flattening import flatten_many

    with context(args.input), _Progress(args.input) as prog:
        result = _limited(lambda: flatten_many(drawing, args.eps, method=args.method, criterion=args.criterion,
                                               max_segments=limit, progress=prog))
    _write_many(result, args, y_down)
    return 0


def _limited(job):
    from ..flattening import SegmentLimit

    try:
        return job()
    except SegmentLimit as exc:
        raise SegmentLimit(f"{exc} (--max-segments N, 0 for no limit)", exc.estimate, exc.limit) from None


class _Progress:
    """The shared progress display (:func:`certify.cli.output.progress`) fed with the fraction done (0..1)."""

    STEPS = 100

    def __init__(self, label: str):
        self._cm = progress("flatten", f"{label}, percent done", total=self.STEPS)

    def __enter__(self):
        self._update = self._cm.__enter__()
        return self

    def __call__(self, fraction: float) -> None:
        self._update(int(fraction * self.STEPS))

    def __exit__(self, *exc):
        return self._cm.__exit__(*exc)


def _write_one(curve, flat, args, y_down: bool) -> None:
    if args.svg:
        from ..flattening.output import svg

        with open(args.svg, "w") as fh:
            fh.write(svg(flat, y_down=y_down))
    if args.plot:
        from ..flattening.output import plot

        plot(curve, flat, args.plot, y_down=y_down)
    if args.json:
        Output().json(flat.to_dict())
    else:
        _table(flat, args)


def _write_many(result, args, y_down: bool) -> None:
    if args.svg:
        from ..flattening.output import svg_paths

        note = (f"{len(result.polylines)} polylines, {result.segments} segments, within eps = {result.eps} of "
                f"the {len(result.flattenings)} curves of {result.source}")
        with open(args.svg, "w") as fh:
            fh.write(svg_paths([(p.points, p.closed) for p in result.polylines], note, y_down=y_down))
    if args.plot:
        from ..flattening.output import plot_many

        plot_many(result, args.plot, y_down=y_down)
    if args.json:
        Output().json(result.to_dict())
    else:
        _table_many(result, args)


def _table_many(result, args) -> None:
    from ..flattening.result import rational_string
    from ..kernel.decimals import decimal_string, decimal_up_within
    from ..kernel.numbers import fmpq_to_fraction

    out = Output()
    columns = [(c, "right" if c in ("curves", "segments", "time") else "left")
               for c in ("eps", "method", "criterion", "curves", "polylines (closed)", "segments",
                         "error (certified)", "time")]
    lo, hi = result.error_bounds
    seconds = result.stats["seconds"] + sum(f.stats.get("seconds_error", 0.0) for f in result.flattenings)
    row = [rational_string(result.eps), result.method, result.criterion, str(len(result.flattenings)),
           f"{len(result.polylines)} ({result.stats['closed']})", str(result.segments),
           f"[{decimal_string(fmpq_to_fraction(lo), 6, up=False)}, {decimal_up_within(hi, result.eps, 6)}]",
           f"{seconds * 1e3:.1f} ms"]
    out.table(f"certified flattening of {args.input}", columns, [row], empty="no curves")
    _written(out, args)


def _written(out, args) -> None:
    if args.svg:
        out.line(f"SVG written to {args.svg}")
    if args.plot:
        out.line(f"plot written to {args.plot}")


def _table(flat, args) -> None:
    from ..kernel.decimals import decimal_string, decimal_up_within
    from ..kernel.numbers import fmpq_to_fraction

    d = flat.to_dict()
    st = flat.stats
    out = Output()
    columns = [(c, "right" if c in ("segments", "time") else "left")
               for c in ("eps", "method", "criterion", "segments", "error (certified)", "time")]
    lo = decimal_string(fmpq_to_fraction(flat.error_bounds[0]), 6, up=False)
    hi = decimal_up_within(flat.error_bounds[1], flat.eps, 6)
    row = [d["eps"], flat.method, flat.criterion, str(flat.segments), f"[{lo}, {hi}]",
           f"{(st['seconds'] + st.get('seconds_error', 0.0)) * 1e3:.1f} ms"]
    out.table(f"certified flattening of {args.input}", columns, [row], empty="no segments")
    if "apriori_count" in st:
        out.line(f"a priori count {st['apriori_count']} ({st['apriori_formula']}), "
                 f"failures {st['apriori_failures']}")
    by = ", ".join(f"{k} {v}" for k, v in sorted(st["certified_by"].items(), key=lambda kv: -kv[1]))
    if by:
        out.line(f"pieces certified by: {by}")
    total = st["seconds"] + st.get("seconds_error", 0.0)
    out.line(f"{flat.segments / max(total, 1e-9):.0f} segments/s, "
             f"{total / max(flat.segments, 1) * 1e6:.0f} us per segment")
    _written(out, args)
