"""Benchmark of constructing a curve (`RationalBezier(points, weights)`: validation and exact conversion).

Per-process CPU time (``time.process_time``), median and p90 over rounds of 2 000 constructions each, for
cubics (and degree-12 curves) given as lists of floats, lists of ints, lists of Fractions, numpy arrays, and
with weights. Writes a rich table and benchmarks/results/curve.json.
Run: python benchmarks/bench_curve.py [--quick] [--out FILE]
"""
from __future__ import annotations

import argparse
import json
import random
import statistics
import time
from fractions import Fraction
from pathlib import Path

import numpy as np

from certify.curve import RationalBezier

ROOT = Path(__file__).resolve().parent.parent


def cases(rng):
    def pts(n):
        return [[rng.uniform(-10, 10), rng.uniform(-10, 10)] for _ in range(n + 1)]

    cubic = pts(3)
    return {
        "cubic, float lists": (cubic, None),
        "cubic, int lists": ([[int(x * 100), int(y * 100)] for x, y in cubic], None),
        "cubic, Fractions": ([[Fraction(int(x * 100), 7), Fraction(int(y * 100), 7)] for x, y in cubic], None),
        "cubic, numpy (4, 2)": (np.array(cubic), None),
        "cubic + weights": (cubic, [1.0, 0.5, 2.0, 1.0]),
        "degree 12, float lists": (pts(12), None),
    }


def per_call(points, weights, calls: int) -> float:
    t0 = time.process_time()
    for _ in range(calls):
        RationalBezier(points, weights)
    return (time.process_time() - t0) / calls


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "curve.json"))
    args = ap.parse_args(argv)
    rounds, calls = (5, 500) if args.quick else (15, 2000)
    cs = cases(random.Random(5))
    samples = {k: [] for k in cs}
    for _ in range(rounds):  # interleaved: one round of every case, then the next round
        for k, (p, w) in cs.items():
            samples[k].append(per_call(p, w, calls))
    out = {}
    for k, xs in samples.items():
        xs.sort()
        out[k] = {"median_us": statistics.median(xs) * 1e6, "p90_us": xs[min(len(xs) - 1, int(0.9 * len(xs)))] * 1e6}
    result = {"generated": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "rounds": rounds,
              "calls_per_round": calls, "timing": "process CPU time per construction", "cases": out}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
    from rich.console import Console
    from rich.table import Table

    t = Table(title="RationalBezier construction, CPU µs per curve")
    for col in ("case", "median µs", "p90 µs"):
        t.add_column(col)
    for k, v in out.items():
        t.add_row(k, f"{v['median_us']:.1f}", f"{v['p90_us']:.1f}")
    Console(width=120).print(t)


if __name__ == "__main__":
    main()
