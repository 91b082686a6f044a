"""The float vertices of a flattening (``to_numpy()``): the C kernel's double-double fast path beside its
exact path (Horner in Python integers and Python's int / int, as before the fast path), in the same process.

For each curve of bench_flatten's corpus and the peers' cubics, eps = 1e-2 ... 1e-6 of the size: the
parameters of ``flatten(curve, eps)``, then the kernel's ``vertices`` in mode 0 (fast path, the exact path
for what it leaves) and mode 1 (the exact path for every vertex), taking turns; CPU time per call (the median
of repeated calls, process_time), and how many vertices the fast path left to the exact path (mode 2). Both
modes must give the same bits (checked). Results in benchmarks/results/flatten_vertices.json.

    python benchmarks/bench_vertices.py [--quick]
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

import bench_flatten as BF  # noqa: E402

from certify import flatten  # noqa: E402
from certify.flattening.prepared import curve_data  # noqa: E402
from certify.kernel.backend import flatten_kernel as K  # noqa: E402

MIN_SECONDS = 0.004


def _time(call) -> float:
    n, start = 0, time.process_time()
    while True:
        call()
        n += 1
        elapsed = time.process_time() - start
        if elapsed >= MIN_SECONDS:
            return elapsed / n


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=str(HERE / "results" / "flatten_vertices.json"))
    args = ap.parse_args(argv)
    if K is None:
        print("the C flattening kernel is not built")
        return 1
    items = BF.corpus(args.quick) + BF.peer_cubics(args.quick)
    eps_list = BF.EPS_REL[:3] if args.quick else BF.EPS_REL
    rows, turn = [], 0
    for family, label, curve, size in items:
        d = curve_data(curve)
        for rel in eps_list:
            f = flatten(curve, rel * size)
            ts = [float(t) for t in f.params_numpy()]
            fast = np.frombuffer(K.vertices(d.power_orig, ts, d.n, 0))
            exact = np.frombuffer(K.vertices(d.power_orig, ts, d.n, 1))
            assert np.array_equal(fast.view(np.uint64), exact.view(np.uint64)), label
            assert np.array_equal(fast.reshape(len(ts), -1).view(np.uint64), f.to_numpy().view(np.uint64))
            left = int(np.isnan(np.frombuffer(K.vertices(d.power_orig, ts, d.n, 2)).reshape(len(ts), -1)).any(1).sum())
            sec = {}
            for mode in ((0, 1) if turn % 2 == 0 else (1, 0)):
                sec[mode] = _time(lambda: K.vertices(d.power_orig, ts, d.n, mode))
            turn += 1
            rows.append({"family": family, "curve": label, "degree": curve.degree, "eps_rel": str(rel),
                         "vertices": len(ts), "exact_path_vertices": left, "fast_seconds": sec[0],
                         "exact_seconds": sec[1]})
    summary = {}
    for fam in sorted({r["family"] for r in rows}) + ["all"]:
        rs = [r for r in rows if fam in ("all", r["family"])]
        v = sum(r["vertices"] for r in rs)
        summary[fam] = {
            "runs": len(rs), "vertices": v, "exact_path_vertices": sum(r["exact_path_vertices"] for r in rs),
            "us_per_vertex_fast": sum(r["fast_seconds"] for r in rs) / v * 1e6,
            "us_per_vertex_exact": sum(r["exact_seconds"] for r in rs) / v * 1e6,
            "median_call_ratio_exact_over_fast": statistics.median(r["exact_seconds"] / r["fast_seconds"] for r in rs),
        }
    for fam, s in summary.items():
        print(f"{fam:11s} runs {s['runs']:4d} vertices {s['vertices']:7d} left to the exact path "
              f"{s['exact_path_vertices']:5d}  us per vertex: fast path {s['us_per_vertex_fast']:.3f}, exact path "
              f"{s['us_per_vertex_exact']:.3f} (median call ratio {s['median_call_ratio_exact_over_fast']:.2f})")
    text = json.dumps({"summary": summary}, indent=1)[:-2]
    text += ',\n "runs": [\n' + ",\n".join("  " + json.dumps(r) for r in rows) + "\n ]\n}\n"
    Path(args.out).write_text(text)
    print("wrote", args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
