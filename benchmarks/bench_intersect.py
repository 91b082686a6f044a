"""Benchmark of the certified intersector beside the `bezier` package (not a test).

One run, per-thread CPU time (``time.thread_time``), interleaved pair by pair: for every pair our
``intersect`` (tol 2^-40, criterion "best"), then bezier's default path (Fortran via Cython), then its
pure-Python path (see peer_bezier.py). Each is timed as the median of several calls; ours is timed *cold*:
every call gets fresh copies of the two curves, so the per-curve caches do not help it (bezier keeps
nothing between calls either). Corpora:

* the 53 fixtures of the `bezier` package;
* seeded random polynomial pairs of degree 1, 2, 3, 5 and 8 (both curves of that degree);
* seeded random *rational* pairs of degree 1-5 (weights 1e-3 ... 1e3; bezier has no rational curves);
* many crossings: the Chebyshev graph y = T8(x) against its transpose (polynomial, degree 8);
* seeded random rational pairs of degree 12, 16 and 20 (ours only).

"Warm" is ours again on the same curve objects (the per-curve float data and exact polynomials cached), as
when many pairs share curves (certify.arrange); the targets are judged on the cold time.

Per corpus: median and p90 of our time, of bezier's, and of the per-pair ratio ours / bezier-Fortran; the
worst pair; pairs right (ours: checked against the exact oracle, :mod:`certify.oracle`, where it
is affordable; bezier: its (t, s) pairs match the oracle's within 1e-8). The profile summary is the share
of our CPU time by phase (``stats["cpu"]``): the float filter, Krawczyk proofs in Arb, exact algebra
(endpoints, overlaps, elimination), the Arb subdivision, and the rest (validation, result assembly).
Then subdivisions per flatness criterion.

Writes a rich table to the terminal and JSON to benchmarks/results/intersect.json.
Run: python benchmarks/bench_intersect.py [--quick]
"""
from __future__ import annotations

import argparse
import json
import platform
import random
import statistics
import sys
import time
from fractions import Fraction
from math import comb
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT / "benchmarks"))

from flint import fmpq, fmpq_poly  # noqa: E402

from certify.curve import RationalBezier  # noqa: E402
from certify.intersection import intersect  # noqa: E402
from certify.intersection import floatsearch  # noqa: E402
from certify.oracle import intersect as oracle_intersect  # noqa: E402

import peer_bezier  # noqa: E402
from intersect_helpers import check_result, load_peer, random_curve, random_pairs, truth_from_oracle  # noqa: E402

TOL = 2.0 ** -40
CRITERIA = ("lane_riesenfeld", "wang_xu", "zhang_wang", "general_n", "optimal", "best")
PHASES = ("float", "krawczyk", "exact", "arb_search")


def fresh(c: RationalBezier) -> RationalBezier:
    return RationalBezier(c.points, c.weights)


def cpu_median(fn, reps: int) -> float:
    """Median per-thread CPU seconds of ``reps`` calls of fn (each call timed on its own)."""
    out = []
    for _ in range(reps):
        t0 = time.thread_time_ns()
        fn()
        out.append((time.thread_time_ns() - t0) * 1e-9)
    return statistics.median(out)


def cpu_batch(fn, min_ns: int = 2_000_000, max_calls: int = 2000) -> float:
    """Per-thread CPU seconds per call, timing batches long enough for the clock (fast peer calls)."""
    calls, total = 0, 0
    while total < min_ns and calls < max_calls:
        t0 = time.thread_time_ns()
        fn()
        total += time.thread_time_ns() - t0
        calls += 1
    return total * 1e-9 / calls


def ours(a, b, reps: int = 5):
    """(result, cold cpu seconds per call, the profiled call's seconds, warm cpu seconds per call): cold =
    mean over ``reps`` calls on fresh curve objects timed in one window (the per-thread clock costs ~25 us
    a reading here, too much to read around each call), warm = the same on one pair of objects."""
    copies = [(fresh(a), fresh(b)) for _ in range(reps + 1)]
    t0 = time.perf_counter()
    res = intersect(*copies[0])
    first = time.perf_counter() - t0
    t0 = time.thread_time_ns()
    for x, y in copies[1:]:
        intersect(x, y)
    dt = (time.thread_time_ns() - t0) * 1e-9 / reps
    t0 = time.thread_time_ns()
    for _ in range(reps):
        intersect(*copies[0])  # the same curve objects: per-curve data cached
    warm = (time.thread_time_ns() - t0) * 1e-9 / reps
    return res, dt, first, warm


def truth_pairs(o):
    """Float (t, s) truth for the peer check: isolated points plus overlap endpoints."""
    out = [(p.t_float, p.s_float) for p in o.isolated]
    for v in o.overlaps:
        s_lo, s_hi = (v.s_hi, v.s_lo) if v.reversed else (v.s_lo, v.s_hi)
        for t, s in ((v.t_lo, s_lo), (v.t_hi, s_hi)):
            pt = (float(Fraction(int(t.p), int(t.q))), float(Fraction(int(s.p), int(s.q))))
            if not any(abs(pt[0] - x) < 1e-12 and abs(pt[1] - y) < 1e-12 for x, y in out):
                out.append(pt)
    return out


def peer_time(name, a, b):
    fn = peer_bezier.method(name)
    n1, n2 = peer_bezier.nodes(a), peer_bezier.nodes(b)
    try:
        st, _ = fn(n1, n2)
    except Exception as exc:  # noqa: BLE001 - the peer's failures are data
        return None, f"{type(exc).__name__}: {str(exc)[:60]}", cpu_median(lambda: _swallow(fn, n1, n2), 3)
    pairs = [(float(st[0, k]), float(st[1, k])) for k in range(st.shape[1])]
    return pairs, None, cpu_batch(lambda: fn(n1, n2))


def _swallow(fn, *args):
    try:
        fn(*args)
    except Exception:  # noqa: BLE001
        pass


def chebyshev_pair():
    """y = T8(x) and x = T8(y) on [-1, 1]^2, as degree-8 polynomial Bezier curves (exact)."""
    T = [fmpq_poly([1]), fmpq_poly([0, 1])]
    for _ in range(7):
        T.append(2 * fmpq_poly([0, 1]) * T[-1] - T[-2])
    u = fmpq_poly([-1, 2])  # x = 2t - 1
    t8 = T[8]
    acc = fmpq_poly([])
    for c in reversed(t8.coeffs()):
        acc = acc * u + c
    n = 8

    def bern(p):
        a = [p[i] for i in range(n + 1)]
        return [sum((fmpq(comb(i, j), comb(n, j)) * a[j] for j in range(i + 1)), fmpq(0)) for i in range(n + 1)]

    xs, ys = bern(u), bern(acc)
    return RationalBezier(list(zip(xs, ys))), RationalBezier(list(zip(ys, xs)))


def random_poly_pairs(degree: int, n: int, seed: int):
    rng = random.Random(seed)
    return [(random_curve(rng, degree, rational=False), random_curve(rng, degree, rational=False)) for _ in range(n)]


def random_rational_pairs(degree: int, n: int, seed: int):
    rng = random.Random(seed)
    return [(random_curve(rng, degree), random_curve(rng, degree)) for _ in range(n)]


def pct(xs, q):
    xs = sorted(xs)
    if not xs:
        return None
    k = min(len(xs) - 1, max(0, int(round(q * (len(xs) - 1)))))
    return xs[k]


def run_corpus(name, pairs, check: bool, peers: bool):
    rows = []
    for k, (a, b) in enumerate(pairs):
        o = oracle_intersect(a, b) if check else None
        res, dt, first, warm = ours(a, b)
        row = {"pair": k, "degrees": [a.degree, b.degree], "ours_s": dt, "ours_warm_s": warm,
               "profiled_call_s": first, "unique": res.stats.get("unique"),
               "clusters": res.stats.get("clusters"), "overlaps": len(res.overlaps), "cpu": res.stats.get("cpu", {}),
               "complete": res.complete, "truncated": res.stats.get("truncated")}
        if check:
            fails = check_result(res, truth_from_oracle(o), TOL, name=f"{name} {k}")
            row["right"] = not fails
            if fails:
                row["failures"] = fails[:3]
        if peers and peer_bezier.AVAILABLE and a.is_polynomial and b.is_polynomial:
            tp = truth_pairs(o) if o is not None else None
            for m in ("fortran", "python"):
                got, err, pdt = peer_time(m, a, b)
                row[f"bezier_{m}_s"] = pdt
                row[f"bezier_{m}_error"] = err
                if tp is not None:
                    row[f"bezier_{m}_right"] = err is None and peer_bezier.matches(got, tp)
        rows.append(row)
    return summarise(name, rows)


def summarise(name, rows):
    t = [r["ours_s"] for r in rows]
    w = [r["ours_warm_s"] for r in rows]
    out = {"pairs": len(rows), "ours": {"median_ms": statistics.median(t) * 1e3, "p90_ms": pct(t, 0.9) * 1e3,
                                         "max_ms": max(t) * 1e3, "warm_median_ms": statistics.median(w) * 1e3,
                                         "warm_p90_ms": pct(w, 0.9) * 1e3}}
    worst = max(rows, key=lambda r: r["ours_s"])
    out["worst"] = {"pair": worst["pair"], "degrees": worst["degrees"], "ms": worst["ours_s"] * 1e3}
    if "right" in rows[0]:
        out["ours"]["right"] = sum(r["right"] for r in rows)
        out["ours"]["failures"] = [r["failures"] for r in rows if not r["right"]]
    out["ours"]["complete"] = sum(r["complete"] for r in rows)
    out["ours"]["truncated"] = sum(bool(r["truncated"]) for r in rows)
    for m in ("fortran", "python"):
        key = f"bezier_{m}_s"
        if key in rows[0]:
            pt = [r[key] for r in rows]
            d = {"median_ms": statistics.median(pt) * 1e3, "p90_ms": pct(pt, 0.9) * 1e3,
                 "raises": sum(1 for r in rows if r[f"bezier_{m}_error"])}
            if f"bezier_{m}_right" in rows[0]:
                d["right"] = sum(bool(r[f"bezier_{m}_right"]) for r in rows)
            ratios = [r["ours_s"] / r[key] for r in rows if r[key] > 0]
            d["ratio_ours_over_it_median"] = statistics.median(ratios)
            d["ratio_ours_over_it_p90"] = pct(ratios, 0.9)
            ratios = [r["ours_warm_s"] / r[key] for r in rows if r[key] > 0]
            d["ratio_warm_over_it_median"] = statistics.median(ratios)
            d["ratio_warm_over_it_p90"] = pct(ratios, 0.9)
            out[f"bezier_{m}"] = d
    tot = {p: sum(r["cpu"].get(p, 0.0) for r in rows) for p in PHASES}
    whole = sum(r["profiled_call_s"] for r in rows)  # the shares are of the (cold) call that was profiled
    out["profile_share"] = {p: tot[p] / whole for p in PHASES}
    out["profile_share"]["other"] = max(0.0, 1 - sum(out["profile_share"].values()))
    out["rows"] = rows
    return out


def criteria_comparison(pairs):
    out = {}
    for crit in CRITERIA:
        subs, secs = 0, 0.0
        for a, b in pairs:
            t0 = time.thread_time()
            r = intersect(fresh(a), fresh(b), tol=TOL, criterion=crit)
            secs += time.thread_time() - t0
            subs += r.stats.get("float_subdivisions", 0) + r.stats.get("subdivisions", 0)
        out[crit] = {"subdivisions": subs, "seconds": secs, "pairs": len(pairs)}
    return out


def sigint_latency():
    """Seconds from SIGINT to KeyboardInterrupt while a degree-20 pair runs in a loop (main thread)."""
    import signal
    import threading

    rng = random.Random(7)
    a, b = random_curve(rng, 20), random_curve(rng, 20)
    sent = {}

    def fire():
        sent["t"] = time.perf_counter()
        signal.raise_signal(signal.SIGINT) if threading.current_thread() is threading.main_thread() else \
            __import__("os").kill(__import__("os").getpid(), signal.SIGINT)

    timer = threading.Timer(0.3, fire)
    timer.start()
    try:
        while True:
            intersect(fresh(a), fresh(b), tol=2.0 ** -80)
    except KeyboardInterrupt:
        return time.perf_counter() - sent["t"]
    finally:
        timer.cancel()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small corpora (smoke run)")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "intersect.json"))
    args = ap.parse_args(argv)
    n_rand = 8 if args.quick else 40
    n_high = 2 if args.quick else 10
    if not peer_bezier.AVAILABLE:
        print("the `bezier` package is not installed (pip install -e '.[bench]'): peer columns skipped",
              file=sys.stderr)
    curves, cases = load_peer()
    corpora = {"fixtures (53)": ([(curves[c["curve1"]], curves[c["curve2"]]) for c in cases], True, True)}
    for n in (1, 2, 3, 5, 8):
        corpora[f"polynomial degree {n}"] = (random_poly_pairs(n, n_rand, 4242 + n), True, True)
    corpora["rational degree 1-5"] = (random_pairs(n_rand, seed=777), True, False)
    corpora["Chebyshev T8 vs transpose"] = ([chebyshev_pair()], True, True)
    for n in (12, 16, 20):
        corpora[f"rational degree {n}"] = (random_rational_pairs(n, n_high, 1000 + n), False, False)

    intersect(*corpora["fixtures (53)"][0][0])  # warm up (imports, first-call costs)
    t_start = time.perf_counter()
    results = {}
    for name, (pairs, check, peers) in corpora.items():
        results[name] = run_corpus(name, pairs, check, peers)
        print(f"{name}: median {results[name]['ours']['median_ms']:.3f} ms", file=sys.stderr, flush=True)
    crit = criteria_comparison(corpora["fixtures (53)"][0] + corpora["rational degree 1-5"][0])
    latency = sigint_latency()
    result = {
        "generated": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "machine": {"python": platform.python_version(), "platform": platform.platform(),
                    "processor": platform.processor() or platform.machine(),
                    "load_average": list(__import__("os").getloadavg())},
        "float_backend": floatsearch.BACKEND, "bezier_version": peer_bezier.VERSION,
        "bezier_speedup_loaded": peer_bezier.HAS_SPEEDUP, "tol": TOL,
        "timing": "per-thread CPU time; ours: mean of 5 cold calls (fresh curve objects), warm: mean of 5 "
                  "calls on the same objects; bezier: mean over a >= 2 ms batch of calls; interleaved pair by pair",
        "corpora": results, "criteria_subdivisions": crit, "sigint_latency_s": latency,
        "seconds": time.perf_counter() - t_start,
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=1, default=str) + "\n")
    report(result)
    print(f"\nwritten {args.out}")


def _f(x, fmt="{:.3f}"):
    return "-" if x is None else fmt.format(x)


def report(result):
    from rich.console import Console
    from rich.table import Table

    con = Console(width=190)
    t = Table(title=f"intersection, per-thread CPU ms per pair (tol 2^-40, float backend {result['float_backend']})")
    for col in ("corpus", "pairs", "ours median / p90", "ours warm median", "bezier Fortran median / p90",
                "ours÷Fortran median / p90", "warm÷Fortran median", "bezier Python median", "ours right",
                "Fortran right", "worst pair (ms)"):
        t.add_column(col, justify="left" if col == "corpus" else "right")
    for name, r in result["corpora"].items():
        f, p = r.get("bezier_fortran", {}), r.get("bezier_python", {})
        t.add_row(name, str(r["pairs"]), f"{r['ours']['median_ms']:.3f} / {r['ours']['p90_ms']:.3f}",
                  f"{r['ours']['warm_median_ms']:.3f}", f"{_f(f.get('median_ms'))} / {_f(f.get('p90_ms'))}",
                  f"{_f(f.get('ratio_ours_over_it_median'), '{:.0f}')} / {_f(f.get('ratio_ours_over_it_p90'), '{:.0f}')}",
                  _f(f.get("ratio_warm_over_it_median"), "{:.0f}"),
                  _f(p.get("median_ms")), str(r["ours"].get("right", "-")), str(f.get("right", "-")),
                  f"{r['worst']['ms']:.1f} (deg {r['worst']['degrees'][0]},{r['worst']['degrees'][1]})")
    con.print(t)
    t = Table(title="profile: share of our CPU time by phase")
    for col in ("corpus",) + PHASES + ("other",):
        t.add_column(col, justify="left" if col == "corpus" else "right")
    for name, r in result["corpora"].items():
        sh = r["profile_share"]
        t.add_row(name, *(f"{100 * sh[p]:.0f} %" for p in PHASES + ("other",)))
    con.print(t)
    t = Table(title="subdivisions (float + Arb) per criterion, fixtures + rational corpus")
    for col in ("criterion", "subdivisions", "seconds"):
        t.add_column(col)
    for k, v in result["criteria_subdivisions"].items():
        t.add_row(k, str(v["subdivisions"]), f"{v['seconds']:.2f}")
    con.print(t)
    con.print(f"SIGINT during a degree-20 pair: KeyboardInterrupt after {result['sigint_latency_s'] * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
