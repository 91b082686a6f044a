"""Benchmark of certified flattening (not a test): segments and time of every method x criterion, beside
the a priori counts (Wang's formula, Zheng-Sederberg, this project's count) and beside the greedy
flattening with the true deviation (the floor for vertices on the curve).

Corpus (seeded, exact rational data):

* ``rational``   — random planar rational curves of degree 2-6, control points in [0, 1]^2, weights
  log-uniform in 1e-2 ... 1e2;
* ``polynomial`` — random planar polynomial curves of degree 2-6;
* ``arc``        — circular arcs as exact rational quadratics (weights (1, cos(theta/2), 1) with a rational
  cosine: theta = 32, 45, 74, 106, 135 degrees; and the quarter circle with weights (1, 1, 2));
* ``glyph``      — the quadratic segments of glyph outlines of DejaVu Sans (shipped with matplotlib),
  read with certify.io.read_glyphs.

eps = 1e-2 ... 1e-6 of the curve's size (the glyph's size for glyph segments). Runs, interleaved per
(curve, eps): greedy/best (the default, through the float filter), greedy/best on the Arb path (the
filter's kernel hidden: the implementation before the filter), greedy/true (the floor), and the a priori count (uniform is run
only where the count is at most --uniform-cap; the count is reported either way). Then, at eps = 1e-4,
the matrix of methods x criteria. Time is CPU time of this thread (time.thread_time), the whole
``flatten`` call (search, certification, error ball).

Prints rich tables and writes benchmarks/results/flatten.json.

    python benchmarks/bench_flatten.py            # full
    python benchmarks/bench_flatten.py --quick    # fewer curves, eps 1e-2 ... 1e-4
"""
from __future__ import annotations

import argparse
import json
import math
import platform
import random
import statistics
import sys
import time
from fractions import Fraction
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

from flint import fmpq  # noqa: E402

from certify import RationalBezier, flatten  # noqa: E402
from certify.flattening import apriori  # noqa: E402
from certify.flattening import floatfilter as FF  # noqa: E402

SEED = 2026
EPS_REL = [Fraction(1, 10 ** k) for k in range(2, 7)]
GLYPHS = "agS&@"
MATRIX_CRITERIA = ["lane_riesenfeld", "wang_xu", "eq7", "zhang_wang", "general_n", "optimal", "best", "true"]
METHODS = ["greedy", "adaptive", "uniform"]


# -- corpus ---------------------------------------------------------------------------------------------
def _rational(rng: random.Random, lo: float, hi: float) -> Fraction:
    return Fraction(rng.randint(int(lo * 1024), int(hi * 1024)), 1024)


def random_curves(rng: random.Random, degrees, per_degree: int, rational: bool) -> list:
    out = []
    for n in degrees:
        for _ in range(per_degree):
            pts = [[_rational(rng, 0, 1), _rational(rng, 0, 1)] for _ in range(n + 1)]
            ws = None
            if rational:
                ws = [Fraction(10 ** rng.uniform(-2, 2)).limit_denominator(1000) for _ in range(n + 1)]
            out.append(RationalBezier(pts, ws))
    return out


def arcs() -> list:
    """Circular arcs of the unit circle as rational quadratics: P0 = (1, 0), P1 = (1, tan(theta/2)),
    P2 = (cos theta, sin theta), weights (1, cos(theta/2), 1), for rational cos(theta/2)."""
    out = []
    for c in (Fraction(24, 25), Fraction(12, 13), Fraction(4, 5), Fraction(3, 5), Fraction(5, 13)):
        s = Fraction(math.isqrt((c.denominator ** 2 - c.numerator ** 2)), c.denominator)  # sin(theta/2)
        assert s * s + c * c == 1
        cos_t, sin_t = 2 * c * c - 1, 2 * s * c
        out.append(RationalBezier([[1, 0], [1, s / c], [cos_t, sin_t]], [1, c, 1]))
    out.append(RationalBezier([[1, 0], [1, 1], [0, 1]], [1, 1, 2]))  # the quarter circle, exactly
    return out


def glyph_segments(chars: str) -> list:
    """(glyph, [quadratic RationalBezier ...], size) for glyphs of DejaVu Sans (shipped with matplotlib),
    read with certify.io.read_glyphs (the outline segments of degree 2; the straight ones are left out)."""
    try:
        import matplotlib

        from certify.io import read_glyphs
    except ImportError:
        return []
    font = str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf")
    out = []
    for ch in chars:
        quads = [it.curve for it in read_glyphs(font, ch) if it.curve.degree == 2]
        xs = [Fraction(int(c[0].p), int(c[0].q)) for q in quads for c in q.points]
        ys = [Fraction(int(c[1].p), int(c[1].q)) for q in quads for c in q.points]
        size = max(max(xs) - min(xs), max(ys) - min(ys))
        out.append((ch, quads, size))
    return out


def size_of(curve) -> Fraction:
    """The diagonal-free size used for eps: the larger side of the control points' bounding box."""
    xs = [Fraction(int(p[0].p), int(p[0].q)) for p in curve.points]
    ys = [Fraction(int(p[1].p), int(p[1].q)) for p in curve.points]
    return max(max(xs) - min(xs), max(ys) - min(ys)) or Fraction(1)


def corpus(quick: bool) -> list:
    """[(family, label, curve, size)]."""
    rng = random.Random(SEED)
    per = 1 if quick else 3
    out = []
    for i, c in enumerate(random_curves(rng, range(2, 7), per, True)):
        out.append(("rational", f"r{c.degree}.{i}", c, size_of(c)))
    for i, c in enumerate(random_curves(rng, range(2, 7), 1 if quick else 2, False)):
        out.append(("polynomial", f"p{c.degree}.{i}", c, size_of(c)))
    for i, c in enumerate(arcs()[: 3 if quick else None]):
        out.append(("arc", f"arc{i}", c, size_of(c)))
    for ch, quads, size in glyph_segments(GLYPHS[:2] if quick else GLYPHS):
        for i, q in enumerate(quads):
            out.append(("glyph", f"{ch}.{i}", q, size))
    return out


# -- runs -----------------------------------------------------------------------------------------------
def run_one(curve, eps, method, criterion) -> dict:
    """One flatten() call; criterion "best_arb": the default with the float filter's kernel hidden (the Arb
    path of every piece, as before the filter), measured in the same run."""
    kernel = FF._kernel
    if criterion == "best_arb":
        FF._kernel = None
    try:
        t0 = time.thread_time()
        f = flatten(curve, eps, method=method, criterion="best" if criterion == "best_arb" else criterion)
        dt = time.thread_time() - t0
    finally:
        FF._kernel = kernel
    lo, hi = f.error_bounds
    return {"segments": f.segments, "seconds": round(dt, 6), "error": [float(f"{float(lo):.7g}"), float(f"{float(hi):.7g}")],
            "seconds_error": round(f.stats["seconds_error"], 6), "tests": f.stats["certified_tests"],
            "estimates": f.stats["estimates"], "float_filter": f.stats["certified_by"].get(FF.BY, 0)}


def ladder(items, eps_list, cap: int, progress) -> list:
    rows = []
    for family, label, curve, size in items:
        for k, rel in enumerate(eps_list):
            eps = fmpq(rel.numerator * size.numerator, rel.denominator * size.denominator)
            cnt = apriori.count(curve, eps)
            row = {"family": family, "curve": label, "degree": curve.degree, "eps_rel": str(rel),
                   "eps": str(eps), "apriori": {"formula": cnt.formula, "count": cnt.k}}
            jobs = [("greedy", "best"), ("greedy", "best_arb"), ("greedy", "true")] + (
                [("uniform", "best")] if cnt.k <= cap else [])
            shift = k % len(jobs)  # interleave: rotate the order from one eps to the next
            for method, crit in jobs[shift:] + jobs[:shift]:
                row[f"{method}/{crit}"] = run_one(curve, eps, method, crit)
            rows.append(row)
            progress()
    return rows


def matrix(items, rel: Fraction, progress) -> list:
    rows = []
    for family, label, curve, size in items:
        eps = fmpq(rel.numerator * size.numerator, rel.denominator * size.denominator)
        row = {"family": family, "curve": label, "degree": curve.degree}
        for crit in MATRIX_CRITERIA:
            if crit == "eq7" and not curve.is_polynomial:
                continue
            if crit == "zhang_wang" and not 2 <= curve.degree <= 4:
                continue
            for method in METHODS:
                if method == "uniform" and apriori.count(curve, eps).k > 20000:
                    continue
                row[f"{method}/{crit}"] = run_one(curve, eps, method, crit)
        rows.append(row)
        progress()
    return rows


# -- summaries ------------------------------------------------------------------------------------------
def summarise(rows: list) -> dict:
    fams = sorted({r["family"] for r in rows})
    out = {}
    for fam in fams + ["all"]:
        rs = [r for r in rows if fam == "all" or r["family"] == fam]
        best = sum(r["greedy/best"]["segments"] for r in rs)
        true = sum(r["greedy/true"]["segments"] for r in rs)
        pri = sum(r["apriori"]["count"] for r in rs)
        secs = sum(r["greedy/best"]["seconds"] for r in rs)
        per_curve = [r["greedy/best"]["segments"] / r["greedy/true"]["segments"] for r in rs]
        us = [r["greedy/best"]["seconds"] / r["greedy/best"]["segments"] * 1e6 for r in rs]
        us_arb = [r["greedy/best_arb"]["seconds"] / r["greedy/best_arb"]["segments"] * 1e6 for r in rs]
        arb_segs = sum(r["greedy/best_arb"]["segments"] for r in rs)
        speedup = [r["greedy/best_arb"]["seconds"] / r["greedy/best"]["seconds"] for r in rs]
        out[fam] = {
            "runs": len(rs),
            "segments_best": best, "segments_true": true, "segments_apriori": pri,
            "best_over_true": best / true, "best_over_true_worst_run": max(per_curve),
            "apriori_over_best": pri / best,
            "us_per_segment": secs / best * 1e6,
            "us_per_segment_median": statistics.median(us),
            "us_per_segment_p90": sorted(us)[int(0.9 * (len(us) - 1))],
            "us_per_segment_true": sum(r["greedy/true"]["seconds"] for r in rs) / true * 1e6,
            "segments_best_arb": arb_segs, "best_over_best_arb": best / arb_segs,
            "us_per_segment_arb": sum(r["greedy/best_arb"]["seconds"] for r in rs) / arb_segs * 1e6,
            "us_per_segment_arb_median": statistics.median(us_arb),
            "us_per_segment_arb_p90": sorted(us_arb)[int(0.9 * (len(us_arb) - 1))],
            "speedup_median": statistics.median(speedup),
            "float_filter_share": sum(r["greedy/best"]["float_filter"] for r in rs) / best,
        }
    by_eps = {}
    for rel in sorted({r["eps_rel"] for r in rows}, key=Fraction, reverse=True):
        rs = [r for r in rows if r["eps_rel"] == rel]
        by_eps[rel] = {"segments_best": sum(r["greedy/best"]["segments"] for r in rs),
                       "segments_true": sum(r["greedy/true"]["segments"] for r in rs),
                       "segments_apriori": sum(r["apriori"]["count"] for r in rs),
                       "us_per_segment": sum(r["greedy/best"]["seconds"] for r in rs)
                       / sum(r["greedy/best"]["segments"] for r in rs) * 1e6}
    return {"by_family": out, "by_eps": by_eps}


def summarise_matrix(rows: list) -> dict:
    out = {}
    keys = sorted({k for r in rows for k in r if "/" in k})
    for fam in sorted({r["family"] for r in rows}) + ["all"]:
        rs = [r for r in rows if fam == "all" or r["family"] == fam]
        cell = {}
        for key in keys:
            have = [r for r in rs if key in r and "greedy/true" in r]
            if not have:
                continue
            segs = sum(r[key]["segments"] for r in have)
            cell[key] = {"segments": segs, "over_true_greedy": segs / sum(r["greedy/true"]["segments"] for r in have),
                         "us_per_segment": sum(r[key]["seconds"] for r in have) / segs * 1e6, "curves": len(have)}
        out[fam] = cell
    return out


def print_tables(summary: dict, msum: dict, targets: dict) -> None:
    from rich.console import Console
    from rich.table import Table

    con = Console()
    t = Table(title="greedy/best (default) vs greedy/true (floor) vs a priori counts, eps = 1e-2 ... 1e-6 of size")
    for col in ("family", "runs", "best / true", "worst run", "a priori / best", "us/seg best (median, p90)",
                "Arb path (median, p90)", "speedup (median)", "float-filtered", "best / Arb path", "us/seg true"):
        t.add_column(col, justify="left" if col == "family" else "right")
    for fam, s in summary["by_family"].items():
        t.add_row(fam, str(s["runs"]), f"{s['best_over_true']:.4f}", f"{s['best_over_true_worst_run']:.3f}",
                  f"{s['apriori_over_best']:.2f}x",
                  f"{s['us_per_segment']:.0f} ({s['us_per_segment_median']:.0f}, {s['us_per_segment_p90']:.0f})",
                  f"{s['us_per_segment_arb']:.0f} ({s['us_per_segment_arb_median']:.0f}, "
                  f"{s['us_per_segment_arb_p90']:.0f})", f"{s['speedup_median']:.1f}x",
                  f"{100 * s['float_filter_share']:.1f} %", f"{s['best_over_best_arb']:.4f}",
                  f"{s['us_per_segment_true']:.0f}")
    con.print(t)
    t = Table(title="by eps (all families)")
    for col in ("eps / size", "segments best", "segments true", "a priori", "us/seg"):
        t.add_column(col, justify="right")
    for rel, s in summary["by_eps"].items():
        t.add_row(rel, str(s["segments_best"]), str(s["segments_true"]), str(s["segments_apriori"]),
                  f"{s['us_per_segment']:.0f}")
    con.print(t)
    keys = sorted({k for fam in msum.values() for k in fam}, key=lambda k: (METHODS.index(k.split("/")[0]),
                                                                             MATRIX_CRITERIA.index(k.split("/")[1])))
    fams = list(msum)
    t = Table(title="methods x criteria at eps = 1e-4 of size: segments / segments of greedy-true")
    t.add_column("method")
    t.add_column("criterion")
    for fam in fams:
        t.add_column(fam, justify="right")
    t.add_column("us/seg (all)", justify="right")
    for key in keys:
        method, crit = key.split("/")
        t.add_row(method, crit, *[f"{msum[f][key]['over_true_greedy']:.3f}" if key in msum[f] else "-" for f in fams],
                  f"{msum['all'][key]['us_per_segment']:.0f}" if key in msum["all"] else "-")
    con.print(t)
    for name, (ok, text) in targets.items():
        con.print(f"[{'green' if ok else 'red'}]{'met' if ok else 'MISSED'}[/]  {name}: {text}")


def evaluate_targets(summary: dict) -> dict:
    fam = summary["by_family"]
    allf = fam["all"]
    rational = [f for f in ("rational", "arc") if f in fam]
    ratio = min(fam[f]["apriori_over_best"] for f in rational) if rational else float("nan")
    return {
        "default within 5 % of the true-error greedy": (allf["best_over_true"] <= 1.05,
                                                        f"{allf['best_over_true']:.4f} (worst family "
                                                        f"{max(f['best_over_true'] for f in fam.values()):.4f})"),
        ">= 1.5x fewer segments than the a priori formulas on rational curves": (
            ratio >= 1.5, ", ".join(f"{f} {fam[f]['apriori_over_best']:.2f}x" for f in rational)),
        "<= 50 us per segment": (allf["us_per_segment"] <= 50, f"{allf['us_per_segment']:.0f} us (median "
                                                               f"{allf['us_per_segment_median']:.0f})"),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer curves, eps 1e-2 ... 1e-4")
    ap.add_argument("--uniform-cap", type=int, default=5000, help="run uniform only up to this a priori count")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "flatten.json"))
    args = ap.parse_args(argv)
    from rich.progress import Progress

    items = corpus(args.quick)
    eps_list = EPS_REL[:3] if args.quick else EPS_REL
    # the matrix: every non-glyph curve and a sample of glyph segments
    mitems = [it for it in items if it[0] != "glyph"] + [it for it in items if it[0] == "glyph"][::8]
    with Progress() as progress:
        task = progress.add_task("flattening", total=len(items) * len(eps_list) + len(mitems))
        step = lambda: progress.advance(task)  # noqa: E731
        rows = ladder(items, eps_list, args.uniform_cap, step)
        mrows = matrix(mitems, Fraction(1, 10 ** 4), step)
    summary = summarise(rows)
    msum = summarise_matrix(mrows)
    targets = evaluate_targets(summary)
    print_tables(summary, msum, targets)
    result = {
        "machine": {"python": platform.python_version(), "platform": platform.platform(),
                    "processor": platform.processor()},
        "note": "CPU time of this thread (time.thread_time) per flatten() call, including the error ball",
        "summary": summary, "matrix_summary": msum,
        "targets": {k: {"met": ok, "value": text} for k, (ok, text) in targets.items()},
        "runs": rows, "matrix": mrows,
    }
    # summaries readable, one line per run
    text = json.dumps({k: v for k, v in result.items() if k not in ("runs", "matrix")}, indent=1)[:-2]
    for key in ("runs", "matrix"):
        text += f',\n "{key}": [\n' + ",\n".join("  " + json.dumps(r) for r in result[key]) + "\n ]"
    Path(args.out).write_text(text + "\n}\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
