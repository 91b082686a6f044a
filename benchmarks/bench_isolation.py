"""Cost of process isolation in ``certify verify``: every claim parsed and checked in a killable worker
(``isolate=True``, the default) against the same claims checked in one process (``isolate=False``).

Each measurement is a fresh Python process (imports included); its CPU time is the user + system time of it
and every descendant (workers and the forkserver are reaped before it exits), so the numbers hold on a
shared machine; wall time is printed too.  Modes run interleaved, ``--repeat`` rounds, medians quoted.

* the built-in ledger (151 claims): in-process (1 core), isolated ``--jobs 1``, isolated ``--jobs 2``;
* ``N/4`` and ``N`` tiny claims (``--trivial N``, one Z3 call each), in-process and isolated ``--jobs 1``:
  the per-claim overhead of isolation (round trips, pickling, the parse in the worker) is the slope of the
  difference between N/4 and N claims, the fixed cost (forkserver, first worker) what remains.

Usage: ``python benchmarks/bench_isolation.py [--repeat K] [--trivial N]``; writes
``benchmarks/results/isolation.json``.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "isolation.json"

CHILD = r"""
import sys, time
from certify.ledger.language.loader import load_claims
from certify.ledger.options import Options
from certify.ledger.run.worker import run_claims, shutdown
mode, jobs, files = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
claims = load_claims(files or None, parse=(mode == "inprocess"))
results = run_claims(claims, Options(), jobs=jobs, isolate=(mode != "inprocess"))
shutdown()
bad = [r.id for r in results if r.expected is not None and r.verdict != r.expected]
print(len(results), len(bad))
"""


def measure(mode: str, jobs: int, files: list[str]) -> dict:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", CHILD, mode, str(jobs), *files], capture_output=True, text=True,
                          cwd=ROOT)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise SystemExit(f"{mode} failed: {proc.stderr.strip()[-2000:]}")
    n, bad = map(int, proc.stdout.split())
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall": wall, "cpu": cpu, "claims": n, "mismatches": bad}


def trivial_file(n: int, directory: Path) -> str:
    directory.mkdir(parents=True, exist_ok=True)
    f = directory / "trivial.toml"
    f.write_text("".join(
        f'[[claim]]\nid = "c{k}"\nwhere = "bench"\nstatement = "s"\nformula = "t*(1 - t) <= {k + 1}/4"\n'
        f'domain = ["t >= 0", "t <= 1"]\nmethods = ["z3"]\nexpected = "proved"\n\n' for k in range(n)))
    return str(f)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--trivial", type=int, default=200)
    args = ap.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="bench_isolation_"))
    n, small = args.trivial, max(1, args.trivial // 4)
    big_file, small_file = [trivial_file(n, tmp / "big")], [trivial_file(small, tmp / "small")]
    cases = [("ledger", "inprocess", 1, []), ("ledger", "isolated", 1, []), ("ledger", "isolated", 2, []),
             (f"trivial{small}", "inprocess", 1, small_file), (f"trivial{small}", "isolated", 1, small_file),
             (f"trivial{n}", "inprocess", 1, big_file), (f"trivial{n}", "isolated", 1, big_file)]
    runs: dict[tuple, list[dict]] = {c[:3]: [] for c in cases}
    for _ in range(max(1, args.repeat)):
        for corpus, mode, jobs, files in cases:  # interleaved: load changes hit every mode alike
            runs[(corpus, mode, jobs)].append(measure(mode, jobs, files))
    med = {k: {"wall": statistics.median(r["wall"] for r in v), "cpu": statistics.median(r["cpu"] for r in v),
               "claims": v[0]["claims"], "mismatches": max(r["mismatches"] for r in v)} for k, v in runs.items()}
    console = Console()
    t = Table(title=f"process isolation: median of {args.repeat} interleaved runs (fresh process each, imports included)")
    for col in ("corpus", "mode", "jobs", "claims", "wall s", "CPU s", "mismatches"):
        t.add_column(col, justify="left" if col in ("corpus", "mode") else "right")
    for (corpus, mode, jobs), m in med.items():
        t.add_row(corpus, mode, str(jobs), str(m["claims"]), f"{m['wall']:.2f}", f"{m['cpu']:.2f}", str(m["mismatches"]))
    console.print(t)
    def extra(corpus, key):
        return med[(corpus, "isolated", 1)][key] - med[(corpus, "inprocess", 1)][key]

    per_claim_cpu = (extra(f"trivial{n}", "cpu") - extra(f"trivial{small}", "cpu")) / (n - small)
    per_claim_wall = (extra(f"trivial{n}", "wall") - extra(f"trivial{small}", "wall")) / (n - small)
    fixed_cpu = extra(f"trivial{small}", "cpu") - small * per_claim_cpu
    ledger_extra = extra("ledger", "cpu")
    console.print(f"isolation overhead: {per_claim_cpu * 1000:.2f} ms CPU / {per_claim_wall * 1000:.2f} ms wall per "
                  f"claim, {fixed_cpu:.2f} s CPU fixed (forkserver, workers); whole ledger: {ledger_extra:+.2f} s CPU "
                  f"with --jobs 1; ledger wall: in-process {med[('ledger', 'inprocess', 1)]['wall']:.2f} s, "
                  f"--jobs 1 {med[('ledger', 'isolated', 1)]['wall']:.2f} s, "
                  f"--jobs 2 {med[('ledger', 'isolated', 2)]['wall']:.2f} s", highlight=False)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps({
        "median": [{"corpus": c, "mode": mo, "jobs": j, **{k: round(v, 3) if isinstance(v, float) else v
                                                          for k, v in m.items()}} for (c, mo, j), m in med.items()],
        "runs": [{"corpus": c, "mode": mo, "jobs": j, "wall": [round(r["wall"], 3) for r in v],
                  "cpu": [round(r["cpu"], 3) for r in v]} for (c, mo, j), v in runs.items()],
        "per_claim_overhead_ms": {"cpu": round(per_claim_cpu * 1000, 3), "wall": round(per_claim_wall * 1000, 3)},
        "fixed_overhead_cpu_s": round(fixed_cpu, 3),
        "ledger_cpu_overhead_jobs1_s": round(ledger_extra, 3),
        "trivial_claims": [small, n],
        "repeat": args.repeat,
        "load_average_at_end": os.getloadavg(),
        "machine": {"python": platform.python_version(), "cpus": os.cpu_count(), "platform": platform.platform()},
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }, indent=1) + "\n")
    console.print(f"saved {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
