"""Benchmark of ``certify verify``: wall time of the whole default ledger (``--jobs 2``), the ten slowest
claims, per-method totals.  Prints a rich table and writes ``benchmarks/results/verify.json``.

Usage: ``python benchmarks/bench_verify.py [--jobs N] [--repeat K] [extra certify-verify args...]``
Target: the whole ledger in < 30 s on a 2-core machine.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path

from rich.console import Console
from rich.table import Table

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "verify.json"
TARGET_SECONDS = 30.0


def run_once(jobs: int, extra: list[str]) -> tuple[float, dict, int]:
    """One ``certify verify --json`` run in a fresh process (includes start-up/import time)."""
    cmd = [sys.executable, "-m", "certify.cli", "verify", "--json", "--jobs", str(jobs), *extra]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    wall = time.perf_counter() - t0
    if proc.returncode == 2 or not proc.stdout.strip():
        raise SystemExit(f"certify verify failed (exit {proc.returncode}): {proc.stderr.strip()}")
    return wall, json.loads(proc.stdout), proc.returncode


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=1, help="runs; the best wall time is reported")
    ap.add_argument("extra", nargs="*", help="extra arguments for certify verify (e.g. a claims file)")
    args = ap.parse_args(argv)
    runs = [run_once(args.jobs, args.extra) for _ in range(max(1, args.repeat))]
    walls = [w for w, _, _ in runs]
    wall, data, code = min(runs, key=lambda r: r[0])
    claims = data["claims"]
    slow = sorted(claims, key=lambda e: -e["seconds"])[:10]
    per_method = defaultdict(lambda: [0, 0.0])
    for e in claims:
        for m in e["methods"]:
            if m["result"] != "skipped":
                per_method[m["name"]][0] += 1
                per_method[m["name"]][1] += m["seconds"]
    console = Console()
    t = Table(title=f"certify verify: ten slowest of {len(claims)} claims (--jobs {args.jobs})")
    for col in ("id", "verdict", "decided by", "seconds"):
        t.add_column(col, justify="right" if col == "seconds" else "left")
    for e in slow:
        t.add_row(e["id"], e["verdict"], e["decided_by"] or "-", f"{e['seconds']:.2f}")
    console.print(t)
    tm = Table(title="time per method (summed over claims, CPU-side)")
    for col in ("method", "runs", "seconds"):
        tm.add_column(col)
    for name, (n, s) in sorted(per_method.items(), key=lambda kv: -kv[1][1]):
        tm.add_row(name, str(n), f"{s:.2f}")
    console.print(tm)
    summ = data["summary"]
    console.print(f"wall time {wall:.2f} s (runs: {', '.join(f'{w:.2f}' for w in walls)}); engine time "
                  f"{summ['seconds']:.2f} s; target < {TARGET_SECONDS:.0f} s: "
                  f"{'OK' if wall < TARGET_SECONDS else 'MISSED'}; verdicts {summ['counts']}; "
                  f"mismatches {summ['mismatches']}; exit {code}", highlight=False)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps({
        "wall_seconds": round(wall, 3),
        "wall_seconds_runs": [round(w, 3) for w in walls],
        "engine_seconds": summ["seconds"],
        "jobs": args.jobs,
        "claims": len(claims),
        "target_seconds": TARGET_SECONDS,
        "within_target": wall < TARGET_SECONDS,
        "counts": summ["counts"],
        "mismatches": summ["mismatches"],
        "exit_code": code,
        "slowest": [{"id": e["id"], "seconds": e["seconds"], "verdict": e["verdict"],
                     "decided_by": e["decided_by"]} for e in slow],
        "per_method": {k: {"runs": n, "seconds": round(s, 3)} for k, (n, s) in per_method.items()},
        "machine": {"python": platform.python_version(), "cpus": os.cpu_count(), "platform": platform.platform()},
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }, indent=1) + "\n")
    console.print(f"saved {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
