"""`certify bound CURVE`: every applicable height bound, the true maximum height, and tightness."""
from __future__ import annotations

import argparse
import json
from fractions import Fraction

from flint import ctx

from ..bounds import PAPER_BOUNDS, PROJECT_BOUNDS, all_bounds, curve_data
from ..bounds.registry import labels
from ..height import max_height
from ..errors import CertifyError
from ..kernel.decimals import interval
from .inputs import INPUT_HELP, add_input_options, read_input, split_selector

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

exit codes: 0 ok; 2 bad input (one line on stderr)."""
HELP = HELP.replace("{inputs}", INPUT_HELP)


def add_parser(sub) -> None:
    p = sub.add_parser(
        "bound",
        help="every height bound of the paper for one curve, certified",
        description=HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("input", metavar="CURVE", help="the curve file (.json, .svg, a font with --text, or - for stdin)")
    p.add_argument("--json", action="store_true", help="print machine-readable JSON (intervals as [\"lo\", \"hi\"])")
    p.add_argument("--prec", type=int, default=128, metavar="BITS", help="working precision in bits (default 128)")
    add_input_options(p)
    p.set_defaults(run=run)


def _quantities(curve, prec: int):
    """(max height, every bound, curve data): what both the table and the JSON report show."""
    if prec < 16:
        raise ValueError("--prec must be at least 16 bits")
    with ctx.workprec(prec + 16):
        return max_height(curve, prec), all_bounds(curve, prec), curve_data(curve)


def report(curve, prec: int = 128) -> dict:
    """The `certify bound --json` object for a curve."""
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
    return out


def run(args) -> int:
    if args.prec < 16:
        raise ValueError("--prec must be at least 16 bits")
    name, selected = split_selector(args.input)
    drawing = read_input(name, args)
    cid = selected if selected is not None else args.curve
    if cid is not None and not 0 <= cid < len(drawing):
        raise CertifyError(f"curve {cid}: {drawing.source} holds curves 0..{len(drawing) - 1}")
    if cid is None and len(drawing) > 1:
        return _many(drawing, args)
    curve = drawing[cid or 0].curve
    if args.json:
        print(json.dumps(report(curve, args.prec), indent=2))
        return 0
    _table(curve, args.prec)
    return 0


def _row(item, prec: int) -> dict:
    """The summary of one curve of a drawing: the report, or the reason it has none (P0 == Pn)."""
    head = {"path": item.path, "segment": item.segment, "subpath": item.subpath, "degree": item.degree,
            "exact": item.exact, "error": str(item.error)}
    try:
        return head | report(item.curve, prec)
    except CertifyError as exc:
        return head | {"message": str(exc)}


def _many(drawing, args) -> int:
    rows = [{"id": i} | _row(item, args.prec) for i, item in enumerate(drawing)]
    if args.json:
        print(json.dumps({"source": drawing.source, "curves": rows}, indent=2))
        return 0
    from rich.console import Console
    from rich.table import Table

    table = Table(title=f"{drawing.source}: {len(drawing)} curves (h(t) <= bound for all t; values rounded up)")
    for col in ("id", "path", "seg", "deg", "max height", "paper (12)-(18)", "best", "best / max"):
        table.add_column(col, justify="right")
    for r in rows:
        if "message" in r:
            table.add_row(str(r["id"]), str(r["path"]), str(r["segment"]), str(r["degree"]),
                          f"[yellow]{r['message'][:60]}[/yellow]", "", "", "")
            continue
        b = r["bounds"]
        hi = r["max_height"][1]
        ratio = "-" if float(hi) == 0 else f"{float(b['best'][1]) / float(hi):.4f}"
        paper = [b[k][1] for k in PAPER_BOUNDS if k in b]
        paper = min(paper, key=Fraction) if paper else None
        table.add_row(str(r["id"]), str(r["path"]), str(r["segment"]), str(r["degree"]), _short_hi(hi),
                      _short_hi(paper) if paper else "-", _short_hi(b["best"][1]), ratio)
    console = Console()
    console.print(table)
    console.print("FILE#ID (or --curve ID) gives the full report of one curve; --json every quantity as an interval.")
    return 0


def _short_hi(text: str) -> str:
    from ..kernel.decimals import decimal_string

    return decimal_string(Fraction(text), 8, up=True)


def _table(curve, prec: int) -> None:
    from rich.console import Console
    from rich.table import Table

    height, bounds, data = _quantities(curve, prec)
    with ctx.workprec(prec + 16):
        console = Console()
        kind = "polynomial" if curve.is_polynomial else "rational"
        console.print(f"[bold]{kind} Bezier curve[/bold], degree {curve.degree}, dimension {curve.dimension}")
        if curve.degree >= 2:
            console.print(f"m = min w_i* = {_short(data.m())}   standard weights w* = "
                          + ", ".join(_short(w) for w in data.w))
        console.print("distances d_i = " + ", ".join(_short(d) for d in data.d))
        console.print(f"true max height = [bold]{_short(height.value)}[/bold] at t = {_short(height.argmax)}")
        table = Table(title="height bounds: h(t) <= value for all t in [0, 1]")
        table.add_column("bound")
        table.add_column("paper")
        table.add_column("value (certified, rounded up)", justify="right")
        table.add_column("bound / max height", justify="right")
        for key in JSON_KEYS:
            if key not in bounds:
                continue
            hi = interval(bounds[key], 12)[1]
            ratio = bounds[key] / height.value if height.value > 0 else None
            name = key + (" *" if key in PROJECT_BOUNDS else "")
            table.add_row(name, EQUATIONS[key], hi, f"{float(ratio.mid()):.6f}" if ratio is not None else "-")
        console.print(table)
        console.print("* beyond the paper: this project's own bounds; the ledger (proofs/claims/beyond.toml) proves "
                      "general_n for n = 2..5 and (11), on which optimal rests, for n = 2..5.")
        console.print("Ratios are midpoints; `--json` gives every quantity as a rigorous \\[lo, hi] interval.")


def _short(x) -> str:
    if x is None:
        return "-"
    lo, hi = interval(x, 8)
    return lo if lo == hi else f"[{lo}, {hi}]"
