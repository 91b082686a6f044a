"""Benchmark of the verifier on claims from outside this project (``benchmarks/outside_claims/*.toml``):
inequalities from the literature (AM-GM, Cauchy-Schwarz, Schur, Nesbitt, Motzkin, Bernstein-basis facts,
Wang's flatness bound, ...) with their known truth, and false mutants of them (constants changed by 1 % and
0.01 %, flipped, a condition dropped, strict at the equality case, false only at an irrational point or on
a tiny region).  ``expected`` in those files is the truth: ``proved`` = true, ``refuted`` = false.

Runs every claim through the engine (worker processes, the claims' own time limits), prints the confusion
table (truth x verdict) and the time per claim (median, 90th percentile, max; CPU seconds of the worker and
wall seconds), lists every wrong verdict (a true claim refuted or a false claim proved: the target is none)
and every open one, and writes ``benchmarks/results/claims.json``.

Usage: ``python benchmarks/bench_claims.py [--jobs N] [--timeout S] [FILE ...]``
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time
from collections import Counter
from pathlib import Path

from rich.console import Console
from rich.table import Table

ROOT = Path(__file__).resolve().parents[1]
CLAIMS_DIR = ROOT / "benchmarks" / "outside_claims"
OUT = ROOT / "benchmarks" / "results" / "claims.json"
VERDICT_COLUMNS = ("proved", "refuted", "open")

#: Known shortcomings of the engine on this corpus (id -> why), printed next to a wrong or open verdict.  The
#: defects of issue 7 this corpus exposed (classes 2 and 8: def.sqrt_sq, def.exists_cancel, def.or_sqrt,
#: irr.*) are fixed; any wrong verdict now is new.
KNOWN: dict[str, str] = {}


def outside_files() -> list[Path]:
    return sorted(CLAIMS_DIR.glob("*.toml"))


def truth_of(expected: str) -> str:
    return {"proved": "true", "refuted": "false"}[expected]


def wrong(truth: str, verdict: str) -> bool:
    """A wrong verdict: a true claim refuted (or erratum / conditional), or a false claim proved."""
    return (truth == "true" and verdict in ("refuted", "erratum", "conditional")) or (truth == "false" and verdict == "proved")


def run(files: list[Path], jobs: int, timeout: float | None):
    from certify.ledger.language.loader import load_claims
    from certify.ledger.options import Options
    from certify.ledger.run.worker import run_claims

    claims = load_claims([str(f) for f in files], parse=False)
    t0 = time.perf_counter()
    results = run_claims(claims, Options(timeout=timeout), jobs=jobs)
    return claims, results, time.perf_counter() - t0


def quantiles(xs: list[float]) -> dict:
    xs = sorted(xs)
    if not xs:
        return {"median": None, "p90": None, "max": None}
    p90 = xs[min(len(xs) - 1, int(round(0.9 * (len(xs) - 1))))]
    return {"median": statistics.median(xs), "p90": p90, "max": xs[-1]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="*", help="claims files (default: benchmarks/outside_claims/*.toml)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=None, help="override every claim's limit (CPU seconds)")
    args = ap.parse_args(argv)
    files = [Path(f) for f in args.files] or outside_files()
    claims, results, wall = run(files, args.jobs, args.timeout)
    from certify.ledger.output.report import why_open

    rows = []
    for c, r in zip(claims, results):
        truth = truth_of(c.expected)
        rows.append({"id": r.id, "file": c.source, "truth": truth, "verdict": r.verdict, "decided_by": r.decided_by,
                     "open_because": why_open(r) if r.verdict == "open" else "", "wrong": wrong(truth, r.verdict),
                     "seconds": round(r.seconds, 4), "cpu_seconds": r.evidence.get("cpu_seconds"),
                     "statement": c.statement})
    confusion = {t: Counter() for t in ("true", "false")}
    for row in rows:
        col = row["verdict"] if row["verdict"] in VERDICT_COLUMNS else "refuted"  # erratum/conditional: refuted
        confusion[row["truth"]][col] += 1
    console = Console()
    table = Table(title=f"outside claims: truth x verdict ({len(rows)} claims from {len(files)} files)")
    table.add_column("truth")
    for v in VERDICT_COLUMNS:
        table.add_column(v, justify="right")
    table.add_column("total", justify="right")
    for t in ("true", "false"):
        cells = []
        for v in VERDICT_COLUMNS:
            n = confusion[t][v]
            bad = (t == "true" and v == "refuted") or (t == "false" and v == "proved")
            cells.append(f"[bold red]{n}[/]" if bad and n else str(n))
        table.add_row(t, *cells, str(sum(confusion[t].values())))
    console.print(table)
    cpu = [row["cpu_seconds"] for row in rows if row["cpu_seconds"] is not None]
    walls = [row["seconds"] for row in rows]
    tq, wq = quantiles(cpu), quantiles(walls)
    tt = Table(title="time per claim (s)")
    for col in ("", "median", "p90", "max"):
        tt.add_column(col, justify="right" if col else "left")
    if cpu:
        tt.add_row("CPU (worker)", *(f"{tq[k]:.3f}" for k in ("median", "p90", "max")))
    tt.add_row("wall", *(f"{wq[k]:.3f}" for k in ("median", "p90", "max")))
    console.print(tt)
    bad = [row for row in rows if row["wrong"]]
    opens = [row for row in rows if row["verdict"] == "open"]
    console.print(f"wrong verdicts: {len(bad)}" + ("" if not bad else ":"), style="bold red" if bad else "bold green")
    for row in bad:
        console.print(f"  {row['id']} ({row['file']}): truth {row['truth']}, verdict {row['verdict']} "
                      f"by {row['decided_by']} -- {KNOWN.get(row['id'], 'NEW: not a known defect')}", highlight=False)
    console.print(f"open: {len(opens)}" + (":" if opens else ""))
    for row in opens:
        console.print(f"  {row['id']} ({row['truth']}): {row['open_because']} -- {KNOWN.get(row['id'], 'new')}",
                      highlight=False)
    console.print(f"wall time of the run: {wall:.1f} s with --jobs {args.jobs}", highlight=False)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps({
        "claims": len(rows),
        "files": [f.name for f in files],
        "confusion": {t: {v: confusion[t][v] for v in VERDICT_COLUMNS} for t in ("true", "false")},
        "wrong_verdicts": [{**{k: row[k] for k in ("id", "truth", "verdict", "decided_by")},
                            "known_defect": KNOWN.get(row["id"])} for row in bad],
        "open": [{**{k: row[k] for k in ("id", "truth", "open_because")}, "known_defect": KNOWN.get(row["id"])}
                 for row in opens],
        "seconds_per_claim": {"cpu": {k: None if v is None else round(v, 4) for k, v in tq.items()},
                              "wall": {k: None if v is None else round(v, 4) for k, v in wq.items()}},
        "wall_seconds": round(wall, 3),
        "jobs": args.jobs,
        "timeout_override": args.timeout,
        "results": rows,
        "load_average_at_end": os.getloadavg(),
        "machine": {"python": platform.python_version(), "cpus": os.cpu_count(), "platform": platform.platform()},
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }, indent=1) + "\n")
    console.print(f"saved {OUT.relative_to(ROOT)}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
