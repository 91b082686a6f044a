"""Benchmark of certify's height bounds (not a test).

* speed: microseconds per call of each bound (``certify.bound(curve, name)``), of ``all_bounds`` and of
  ``max_height``, for n = 2, 3, 4 (timeit, median of repeats, over a fixed sample of curves);
* tightness: bound / true max height (median, 90th percentile, worst) of every bound on a seeded corpus
  of 10,000 curves per degree (the tests' generator: exact rational data, weights log-uniform in
  1e-6 ... 1e6, 2-D and 3-D, near-degenerate chords, control points nearly on the chord, same-side
  planar, m = 7/3; curves with max height 0 are skipped).

Prints a rich table and writes benchmarks/results/bounds.json.

    python benchmarks/bench_bounds.py            # full: 10,000 curves per degree
    python benchmarks/bench_bounds.py --quick    # 500 curves per degree, fewer repeats
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time
import timeit
from multiprocessing import Pool
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))
sys.path.insert(0, str(HERE.parent))

import reference as R  # noqa: E402  (the tests' seeded curve generator)

from certify import RationalBezier, all_bounds, bound, max_height  # noqa: E402
from certify.bounds import BOUNDS  # noqa: E402

ORDER = ["lane_riesenfeld", "wang_xu", "eq7", "eq12", "eq13", "eq14", "eq15", "eq16", "eq17", "eq18",
         "general_n", "optimal", "zhang_wang", "best"]
SEED = 2026
TIGHT_PREC = 64


def _sample(n: int, count: int):
    """Curves for timing: from the corpus, with a nonzero height."""
    out = []
    for pts, ws, fam in R.corpus(SEED + 1, n, 4 * count):
        if fam != "on_chord":
            out.append(RationalBezier(pts, ws))
        if len(out) == count:
            break
    return out


def time_calls(n: int, count: int, repeat: int, prec: int = 128) -> dict:
    curves = _sample(n, count)
    out = {}

    def per_call(fn, cs, number):
        runs = timeit.repeat(lambda: [fn(c) for c in cs], number=number, repeat=repeat)
        return statistics.median(runs) / (number * len(cs)) * 1e6

    names = [k for k in ORDER if k in set(all_bounds(curves[0], prec)) | {"eq15", "eq16", "eq7"}]
    for name in names:
        cs = [c for c in curves if name in _applies(c, prec)]
        if name == "eq7":
            cs = [RationalBezier(c.points) for c in curves]
        if not cs:
            continue
        number = 1 if name in ("optimal", "best", "zhang_wang") else 5
        out[name] = per_call(lambda c, name=name: bound(c, name, prec), cs, number)
    # the formula alone, on precomputed curve data (w_i*, d_i, m): what a subdivision loop pays per test
    from flint import ctx

    from certify.bounds import applicable, curve_data

    with ctx.workprec(prec + 16):
        datas = [curve_data(c) for c in curves] + [curve_data(RationalBezier(c.points)) for c in curves]
        for name in names:
            if name in ("optimal", "zhang_wang", "best"):
                continue
            ds = [d for d in datas if name in applicable(d)]
            if ds:
                out[f"{name} (formula only)"] = per_call(BOUNDS[name], ds, 20)
        out["curve_data"] = per_call(curve_data, curves, 5)
    out["all_bounds"] = per_call(lambda c: all_bounds(c, prec), curves, 1)
    out["max_height"] = per_call(lambda c: max_height(c, prec), curves, 2)
    return out


_APPLIES: dict = {}


def _applies(curve, prec):
    key = id(curve)
    if key not in _APPLIES:
        _APPLIES[key] = set(all_bounds(curve, prec))
    return _APPLIES[key]


def _ratios(item):
    pts, ws, fam = item
    curve = RationalBezier(pts, ws)
    h = max_height(curve, TIGHT_PREC).value
    if h == 0:
        return None
    hm = float(h.mid())
    return {k: float(v.mid()) / hm for k, v in all_bounds(curve, TIGHT_PREC).items()}


def moderate_corpus(seed: int, n: int, count: int):
    """The same families with weights log-uniform in [1/10, 10] (the range of typical design data)."""
    import random

    rng = random.Random(seed * 1000 + n + 7)
    out = []
    for _ in range(count):
        pts, ws, fam = R.random_curve(rng, n)
        if fam not in ("polynomial", "m_boundary"):
            ws = [R.log_uniform_rational(rng, 0.1, 10) for _ in ws]
        out.append((pts, ws, fam))
    return out


def tightness(n: int, count: int, workers: int, moderate: bool = False) -> dict:
    corpus = moderate_corpus(SEED, n, count) if moderate else R.corpus(SEED, n, count)
    with Pool(workers) as pool:
        rows = [r for r in pool.map(_ratios, corpus, chunksize=50) if r is not None]
    out = {}
    for name in ORDER:
        vals = sorted(r[name] for r in rows if name in r)
        if not vals:
            continue
        out[name] = {
            "curves": len(vals),
            "median": statistics.median(vals),
            "p90": vals[min(len(vals) - 1, int(0.9 * len(vals)))],
            "worst": vals[-1],
            "min": vals[0],
        }
    out["_curves_with_positive_height"] = len(rows)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="500 curves per degree and fewer timing repeats")
    ap.add_argument("--curves", type=int, default=None, help="curves per degree for tightness (default 10000)")
    ap.add_argument("--workers", type=int, default=max(1, min(2, os.cpu_count() or 1)))
    ap.add_argument("--out", default=str(HERE / "results" / "bounds.json"))
    args = ap.parse_args(argv)
    count = args.curves or (500 if args.quick else 10000)
    tcount, repeat = (8, 3) if args.quick else (30, 5)

    from rich.console import Console
    from rich.table import Table

    console = Console(width=140)
    started = time.time()
    result = {
        "meta": {
            "curves_per_degree": count,
            "seed": SEED,
            "timing_curves_per_degree": tcount,
            "timing_repeats": repeat,
            "timing_prec_bits": 128,
            "tightness_prec_bits": TIGHT_PREC,
            "python": platform.python_version(),
            "machine": platform.machine(),
            "quick": args.quick,
        },
        "us_per_call": {},
        "tightness": {},
        "tightness_moderate_weights": {},
    }
    for n in (2, 3, 4):
        console.print(f"degree {n}: timing ...")
        result["us_per_call"][str(n)] = time_calls(n, tcount, repeat)
        console.print(f"degree {n}: tightness on {count} curves ...")
        result["tightness"][str(n)] = tightness(n, count, args.workers)
        console.print(f"degree {n}: tightness on {count} curves with weights in [1/10, 10] ...")
        result["tightness_moderate_weights"][str(n)] = tightness(n, count, args.workers, moderate=True)
    result["meta"]["seconds"] = round(time.time() - started, 1)

    speed = Table(title="microseconds per call (128 bits; median of repeats): bound(curve, name) includes curve_data")
    speed.add_column("call")
    for n in (2, 3, 4):
        speed.add_column(f"n = {n}", justify="right")
    extra = [f"{k} (formula only)" for k in ORDER] + ["curve_data", "all_bounds", "max_height"]
    for name in ORDER + extra:
        cells = [result["us_per_call"][str(n)].get(name) for n in (2, 3, 4)]
        if any(c is not None for c in cells):
            speed.add_row(name, *[f"{c:.1f}" if c is not None else "-" for c in cells])
    console.print(speed)
    for key, label in (("tightness", "weights log-uniform in 1e-6 .. 1e6"), ("tightness_moderate_weights", "weights in 1/10 .. 10")):
        tight = Table(title=f"bound / true max height, {label}: median / p90 / worst ({count} curves per degree)")
        tight.add_column("bound")
        for n in (2, 3, 4):
            tight.add_column(f"n = {n}", justify="right")
        for name in ORDER:
            cells = [result[key][str(n)].get(name) for n in (2, 3, 4)]
            if any(cells):
                tight.add_row(name, *[f"{t['median']:.4g} / {t['p90']:.4g} / {t['worst']:.4g}" if t else "-" for t in cells])
        console.print(tight)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2, sort_keys=False) + "\n")
    console.print(f"written {out} ({result['meta']['seconds']} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
