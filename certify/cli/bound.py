"""`certify bound CURVE`: every applicable height bound, the true maximum height, and tightness."""
from __future__ import annotations

import argparse
from fractions import Fraction

from flint import ctx

from ..bounds import PAPER_BOUNDS, PROJECT_BOUNDS, all_bounds, curve_data
from ..bounds.registry import labels
from ..height import max_height
from ..errors import CertifyError
from ..kernel.decimals import decimal_string, interval
from .inputs import INPUT_HELP, add_input_options, read_input, split_selector
from .output import Output, context, progress
from .signals import interruptible

EQUATIONS = labels()  # name -> the paper column, from the registry of bounds

JSON_KEYS = list(EQUATIONS)  # the contract of --json: these keys, present exactly when they apply

HELP = """\
Print every height bound of Zhang & Wang (2003) that applies to the curve, each as a certified
interval, next to the true maximum height max_t h(t) (distance of P(t) from the chord line P0Pn)
and the ratio bound / true height (1 = sharp).

CURVE.json: {"points": [[x, y], ...], "weights": [w0, ...]} (weights optional; 2-D or 3-D;
numbers as JSON numbers or exact strings such as "3/7", "0.125", "0x1.8p-3").
A file of several curves (an SVG drawing, a font's glyphs, {"curves": [...]}) gives one summary row per
curve (--json: {"source", "curves": [{"id", "path", "segment", "degree", ..., "max_height", "bounds"}]});
pick one curve for the full report with FILE#ID or --curve ID.

{inputs}

examples:
  certify bound examples/cubic.json
  certify bound examples/cubic.json --json --prec 256
  certify bound drawing.svg                 # every segment of every path
  certify bound drawing.svg#3               # the full report for curve 3
  certify bound DejaVuSans.ttf --text g     # the segments of a glyph
  echo '{"points": [[0, 0], [1, 2], [2, 0]]}' | certify bound -

limits: the true maximum height needs every real root of a polynomial of degree about 3n; above degree
--max-degree (default {maxdeg}) the curve is refused with that limit named (degree 100 takes seconds,
200 minutes), --max-degree N lifts it. --prec is at most {maxprec} bits. A long computation shows its
progress on stderr and stops at Ctrl-C (exit 130).

output: a table on a terminal; otherwise (a file, a pipe) plain columns that never cut a number.

exit codes: 0 ok; 2 bad input (one line on stderr); 130 interrupted."""
DEFAULT_MAX_DEGREE = 100
MAX_PREC = 8192
IN_PROCESS_DEGREE = 24  # above it the roots take more than ~0.1 s in one C call: a child process keeps Ctrl-C prompt

HELP = (HELP.replace("{inputs}", INPUT_HELP).replace("{maxdeg}", str(DEFAULT_MAX_DEGREE))
        .replace("{maxprec}", str(MAX_PREC)))


def add_parser(sub) -> None:
    from . import SUBCOMMANDS

    p = sub.add_parser(
        "bound",
        help=SUBCOMMANDS["bound"],
        description=HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("input", metavar="CURVE", help="the curve file (.json, .svg, a font with --text, or - for stdin)")
    p.add_argument("--json", action="store_true", help="print machine-readable JSON (intervals as [\"lo\", \"hi\"])")
    p.add_argument("--prec", type=int, default=128, metavar="BITS",
                   help=f"working precision in bits, 16..{MAX_PREC} (default 128)")
    p.add_argument("--max-degree", type=int, default=DEFAULT_MAX_DEGREE, metavar="N",
                   help=f"refuse curves of degree above N (default {DEFAULT_MAX_DEGREE}; the time grows as about n^3)")
    add_input_options(p)
    p.set_defaults(run=run)


def _check_prec(prec: int) -> None:
    if not 16 <= prec <= MAX_PREC:
        raise ValueError(f"--prec must be between 16 and {MAX_PREC} bits, got {prec}")


def _check_degree(curve, max_degree: int) -> None:
    if curve.degree > max_degree:
        raise CertifyError(
            f"degree {curve.degree} is above the limit --max-degree {max_degree}: the true maximum height needs "
            f"the real roots of a polynomial of degree about {3 * curve.degree} (minutes at degree 200); "
            f"give --max-degree {curve.degree} to run it anyway")


def _quantities(curve, prec: int):
    """(max height, every bound, curve data): what both the table and the JSON report show."""
    _check_prec(prec)
    with ctx.workprec(prec + 16):
        return max_height(curve, prec), all_bounds(curve, prec), curve_data(curve)


def report(curve, prec: int = 128) -> dict:
    """The `certify bound --json` object for a curve."""
    return _computed(curve, prec, False)[0]


def _computed(curve, prec: int, view: bool) -> tuple[dict, dict | None]:
    """(the --json report, the table's text or None): plain data, so that a child process can send it."""
    height, bounds, data = _quantities(curve, prec)
    with ctx.workprec(prec + 16):
        out = {
            "degree": curve.degree,
            "dimension": curve.dimension,
            "m": interval(data.m()) if curve.degree >= 2 else None,
            "standard_weights": [interval(w) for w in data.w],
            "distances": [interval(d) for d in data.d],
            "max_height": interval(height.value),
            "bounds": {k: interval(bounds[k]) for k in JSON_KEYS if k in bounds},
        }
        return out, (_view(curve, height, bounds, data) if view else None)


def _compute(curve, prec: int, view: bool, max_degree: int, tick=None):
    """:func:`_computed` after the degree check; in a child process when the curve is big (Ctrl-C)."""
    _check_degree(curve, max_degree)
    if curve.degree <= IN_PROCESS_DEGREE:
        return _computed(curve, prec, view)
    return interruptible(_computed, curve, prec, view, tick=tick)


def run(args) -> int:
    _check_prec(args.prec)
    name, selected = split_selector(args.input)
    drawing = read_input(name, args)
    cid = selected if selected is not None else args.curve
    if cid is not None and not 0 <= cid < len(drawing):
        raise CertifyError(f"curve {cid}: {drawing.source} holds curves 0..{len(drawing) - 1}")
    out = Output()
    if cid is None and len(drawing) > 1:
        return _many(drawing, args, out)
    curve = drawing[cid or 0].curve
    where = drawing.source + (f"#{cid}" if cid is not None else "")
    with context(where), progress("bound", f"{where}: the true maximum height, degree {curve.degree}",
                                       enabled=not args.json) as tick:
        doc, view = _compute(curve, args.prec, not args.json, args.max_degree, tick)
    if args.json:
        out.json(doc)
    else:
        _table(view, out)
    return 0


def _row(item, prec: int, max_degree: int) -> dict:
    """The summary of one curve of a drawing: the report, or the reason it has none (P0 == Pn, too high
    a degree)."""
    head = {"path": item.path, "segment": item.segment, "subpath": item.subpath, "degree": item.degree,
            "exact": item.exact, "error": str(item.error)}
    try:
        return head | _compute(item.curve, prec, False, max_degree)[0]
    except CertifyError as exc:
        return head | {"message": str(exc)}


def _many(drawing, args, out) -> int:
    rows = []
    with progress("bound", f"{drawing.source}: curves", len(drawing), enabled=not args.json) as update:
        for i, item in enumerate(drawing):
            with context(f"{drawing.source}#{i}"):
                rows.append({"id": i} | _row(item, args.prec, args.max_degree))
            update(i + 1)
    if args.json:
        out.json({"source": drawing.source, "curves": rows})
        return 0
    table = []
    for r in rows:
        head = [str(r["id"]), str(r["path"]), str(r["segment"]), str(r["degree"])]
        if "message" in r:
            table.append(head + [(r["message"], "yellow"), "", "", ""])
            continue
        b = r["bounds"]
        hi = Fraction(r["max_height"][1])
        ratio = "-" if hi == 0 else decimal_string(Fraction(b["best"][1]) / hi, 5, up=True)
        paper = [b[k][1] for k in PAPER_BOUNDS if k in b]
        paper = min(paper, key=Fraction) if paper else None
        table.append(head + [_short_hi(r["max_height"][1]), _short_hi(paper) if paper else "-",
                             _short_hi(b["best"][1]), ratio])
    cols = [(c, "right") for c in ("id", "path", "seg", "deg", "max height", "paper (12)-(18)", "best")]
    out.table(f"{drawing.source}: {len(drawing)} curves (h(t) <= bound for all t; values rounded up)",
              cols + [("best / max", "right")], table, empty="no curves")
    out.line("FILE#ID (or --curve ID) gives the full report of one curve; --json every quantity as an interval.")
    return 0


def _short_hi(text: str) -> str:
    return decimal_string(Fraction(text), 8, up=True)


def _view(curve, height, bounds, data) -> dict:
    """The text of the one-curve report (plain strings)."""
    rows = []
    for key in JSON_KEYS:
        if key not in bounds:
            continue
        hi = interval(bounds[key], 12)[1]
        ratio = bounds[key] / height.value if height.value > 0 else None
        ratio = f"{float(ratio.mid()):.6f}" if ratio is not None and ratio.is_finite() else "-"
        rows.append([key + (" *" if key in PROJECT_BOUNDS else ""), EQUATIONS[key], hi, ratio])
    return {
        "kind": "polynomial" if curve.is_polynomial else "rational",
        "degree": curve.degree, "dimension": curve.dimension,
        "m": _short(data.m()) if curve.degree >= 2 else None,
        "w": ", ".join(_short(w) for w in data.w),
        "d": ", ".join(_short(d) for d in data.d),
        "height": _short(height.value), "argmax": _short(height.argmax),
        "rows": rows,
    }


def _table(v: dict, out) -> None:
    out.line((f"{v['kind']} Bezier curve", "bold"), f", degree {v['degree']}, dimension {v['dimension']}")
    if v["m"] is not None:
        out.line(f"m = min w_i* = {v['m']}   standard weights w* = {v['w']}")
    out.line(f"distances d_i = {v['d']}")
    out.line("true max height = ", (v["height"], "bold"), f" at t = {v['argmax']}")
    out.table("height bounds: h(t) <= value for all t in [0, 1]",
              [("bound", "left"), ("paper", "left"), ("value (certified, rounded up)", "right"),
               ("bound / max height", "right")], v["rows"], empty="no bound applies")
    out.line("* beyond the paper: this project's own bounds; the ledger (proofs/claims/beyond.toml) proves "
             "general_n for n = 2..5 and (11), on which optimal rests, for n = 2..5.")
    out.line("Ratios are midpoints; `--json` gives every quantity as a rigorous [lo, hi] interval.")


def _short(x) -> str:
    if x is None:
        return "-"
    lo, hi = interval(x, 8)
    return lo if lo == hi else f"[{lo}, {hi}]"
