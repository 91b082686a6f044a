"""Benchmark of certify.arrange (not a test).

1. Broad phase alone on N random boxes: sort-and-sweep (the default) against shapely's STRtree, the pairs
   each returns (identical, checked) and the time (CPU time per thread, median of repeats).
2. arrange on 1 000 and 10 000 random small curves (degree 1-3, 30% rational, scattered in a large square:
   few crossings): broad-phase candidates against all pairs, intersect calls, records found, and seconds —
   sequential (CPU time of this thread, and wall), --jobs 2 (a ProcessPoolExecutor, wall) and a Dask
   LocalCluster with two worker processes (wall; cluster start-up reported apart). Every parallel answer is
   checked equal to the sequential one (the --json intervals, exactly).
3. A font: the glyphs of a pangram in DejaVu Sans (shipped with matplotlib), laid side by side with their
   advance widths, as one arrangement with their contours (joins); same three runs.

The machine has 2 cores shared with other engineers: parallel wall times are an upper bound of what two
idle cores give; CPU time of the sequential run is the stable number.
Writes a rich table and benchmarks/results/arrange.json.  Run: python benchmarks/bench_arrange.py [--quick]
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import random
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from fractions import Fraction
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from certify import RationalBezier, arrange  # noqa: E402
from certify.arrangement.broad import strtree_pairs, sweep_pairs  # noqa: E402

PANGRAM = "Sphinx of black quartz, judge my vow! 0123456789 &@%"


def scattered(n: int, seed: int, size: float = 1.0) -> list:
    """n small curves (extent ~2*size) in a square of side 3*sqrt(n)*size: about one box in a few meets
    another; coordinates are 3-decimal numbers (exact), 30% of the curves of degree >= 2 rational."""
    rnd = random.Random(seed)
    side = 3 * n ** 0.5 * size
    out = []
    for _ in range(n):
        deg = rnd.choice((1, 2, 3))
        cx, cy = rnd.uniform(0, side), rnd.uniform(0, side)
        while True:
            pts = [[Fraction(f"{cx + rnd.uniform(-size, size):.3f}"), Fraction(f"{cy + rnd.uniform(-size, size):.3f}")]
                   for _ in range(deg + 1)]
            if len({tuple(p) for p in pts}) > 1:
                break
        ws = None
        if deg >= 2 and rnd.random() < 0.3:
            ws = [1] + [Fraction(rnd.randint(1, 8), 4) for _ in range(deg - 1)] + [1]
        out.append(RationalBezier(pts, ws))
    return out


def font_text():
    """(curves, contours) of the pangram in DejaVu Sans: certify.io.read_glyphs when installed (it returns a
    Drawing with the joins; contours None), else the fontTools pen of glyphs.py."""
    import matplotlib
    from fontTools.ttLib import TTFont

    import certify.io

    path = Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf"
    if hasattr(certify.io, "read_glyphs"):
        return certify.io.read_glyphs(str(path), PANGRAM), None
    from glyphs import glyph_curves

    font = TTFont(str(path))
    cmap, hmtx = font.getBestCmap(), font["hmtx"]
    curves, contours, x = [], [], 0
    for ch in PANGRAM:
        name = cmap[ord(ch)]
        cs, ct = glyph_curves(font, name)
        base = len(curves)
        curves += [RationalBezier([[p[0] + x, p[1]] for p in c.points], c.weights) for c in cs]
        contours += [([base + i for i in idx], closed) for idx, closed in ct]
        x += hmtx[name][0]
    return curves, contours


def broad_phase_bench(sizes, reps: int = 5) -> list:
    rows = []
    for n in sizes:
        rnd = random.Random(n)
        side = 3 * n ** 0.5
        boxes = []
        for _ in range(n):
            x, y = rnd.uniform(0, side), rnd.uniform(0, side)
            boxes.append((x, y, x + rnd.uniform(0, 2), y + rnd.uniform(0, 2)))
        row = {"boxes": n, "all_pairs": n * (n - 1) // 2}
        ref = None
        for name, fn in (("sweep", sweep_pairs), ("strtree", strtree_pairs)):
            times = []
            for _ in range(reps):
                t0 = time.thread_time()
                got = fn(boxes)
                times.append(time.thread_time() - t0)
            if ref is None:
                ref = got
            assert got == ref, f"{name} disagrees with sweep at n={n}"
            row[f"{name}_ms"] = statistics.median(times) * 1e3
        row["pairs"] = len(ref)
        rows.append(row)
    return rows


def _same(a, b) -> bool:
    da, db = a.to_dict(), b.to_dict()
    return all(da[k] == db[k] for k in ("curves", "intersections", "overlaps", "complete"))


def run_set(name: str, curves, contours=None, cluster=None) -> dict:
    t_wall, t_cpu = time.perf_counter(), time.thread_time()
    seq = arrange(curves, contours=contours)
    cpu, wall = time.thread_time() - t_cpu, time.perf_counter() - t_wall
    st = seq.stats
    row = {
        "set": name, "curves": len(curves), "all_pairs": st["all_pairs"], "candidate_pairs": st["candidate_pairs"],
        "intersect_calls": st["intersect_calls"], "pieces": st["pieces"],
        "crossings": len(seq.crossings), "self_intersections": len(seq.self_intersections),
        "joins": len(seq.joins), "joins_proved": st["joins_proved"], "clusters": st["clusters"],
        "complete": seq.complete, "broad_ms": st["broad_seconds"] * 1e3,
        "seq_cpu_s": cpu, "seq_wall_s": wall,
    }
    with ProcessPoolExecutor(2) as ex:
        t0 = time.perf_counter()
        par = arrange(curves, contours=contours, executor=ex)
        row["jobs2_wall_s"] = time.perf_counter() - t0
    row["jobs2_task_cpu_s"] = par.stats["task_cpu_seconds"]
    row["jobs2_same"] = _same(seq, par)
    row["seq_task_cpu_s"] = st["task_cpu_seconds"]
    if cluster is not None:
        t0 = time.perf_counter()
        dk = arrange(curves, contours=contours, executor=cluster.get_executor())
        row["dask_wall_s"] = time.perf_counter() - t0
        row["dask_task_cpu_s"] = dk.stats["task_cpu_seconds"]
        row["dask_same"] = _same(seq, dk)
    return row


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="1 000 curves only, fewer repeats")
    ap.add_argument("--no-dask", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "arrange.json"))
    args = ap.parse_args(argv)

    result = {"machine": {"python": platform.python_version(), "cpus": os.cpu_count(),
                          "note": "2 cores shared with other engineers: parallel wall times are upper bounds"}}
    result["broad_phase"] = broad_phase_bench([1000, 10000] if args.quick else [1000, 10000, 100000],
                                              reps=3 if args.quick else 5)
    sets = [("random 1k", scattered(1000, seed=1), None)]
    if not args.quick:
        sets.append(("random 10k", scattered(10000, seed=2), None))
    curves, contours = font_text()
    sets.append(("font text", curves, contours))
    result["font_text"] = f"DejaVu Sans, {PANGRAM!r} laid out with advance widths, contours as joins"

    client = cluster = None
    startup = None
    if not args.no_dask:
        from distributed import Client, LocalCluster

        t0 = time.perf_counter()
        cluster = LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None)
        client = Client(cluster)
        startup = time.perf_counter() - t0
    result["dask_startup_s"] = startup
    rows = []
    try:
        for name, cs, ct in sets:
            print(f"running {name} ({len(cs)} curves)...", file=sys.stderr)
            rows.append(run_set(name, cs, ct, client))
    finally:
        if client is not None:
            client.close()
            cluster.close()
    result["arrange"] = rows
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
    show(result)


def show(result):
    from rich.console import Console
    from rich.table import Table

    con = Console()
    t = Table(title="broad phase: pairs of meeting boxes (CPU ms, median)")
    for col in ("boxes", "all pairs", "meeting pairs", "sweep ms", "STRtree ms"):
        t.add_column(col, justify="right")
    for r in result["broad_phase"]:
        t.add_row(f"{r['boxes']:,}", f"{r['all_pairs']:,}", f"{r['pairs']:,}", f"{r['sweep_ms']:.1f}",
                  f"{r['strtree_ms']:.1f}")
    con.print(t)
    t = Table(title="certify.arrange: work")
    for col in ("set", "curves", "all pairs", "candidates", "intersect calls", "found", "joins (proved)"):
        t.add_column(col, justify="right" if col != "set" else "left")
    for r in result["arrange"]:
        t.add_row(r["set"], f"{r['curves']:,}", f"{r['all_pairs']:,}", f"{r['candidate_pairs']:,}",
                  f"{r['intersect_calls']:,}", f"{r['crossings']} ({r['self_intersections']} self)",
                  f"{r['joins']} ({r['joins_proved']})")
    con.print(t)
    t = Table(title="certify.arrange: seconds (2 cores shared with other engineers: wall times of the "
                    "parallel runs are upper bounds)")
    for col in ("set", "seq CPU", "seq wall", "jobs 2 wall", "jobs 2 task CPU", "Dask 2 wall", "Dask task CPU",
                "same answer"):
        t.add_column(col, justify="right" if col != "set" else "left")
    for r in result["arrange"]:
        same = "yes" if r["jobs2_same"] and r.get("dask_same", True) else "NO"
        t.add_row(r["set"], f"{r['seq_cpu_s']:.2f}", f"{r['seq_wall_s']:.2f}", f"{r['jobs2_wall_s']:.2f}",
                  f"{r['jobs2_task_cpu_s']:.2f}", f"{r['dask_wall_s']:.2f}" if "dask_wall_s" in r else "-",
                  f"{r['dask_task_cpu_s']:.2f}" if "dask_task_cpu_s" in r else "-", same)
    con.print(t)
    if result.get("dask_startup_s") is not None:
        con.print(f"Dask LocalCluster start-up (not included above): {result['dask_startup_s']:.1f} s")


if __name__ == "__main__":
    main()
