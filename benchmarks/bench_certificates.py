"""Benchmark of the certificates (issue 16).

1. The shipped certificates of the paper ledger (``proofs/certificates/``): size and exact check time per
   claim (CPU seconds of ``certify.check``), and for the whole directory; also the wall time of
   ``python -S -m certify.check proofs/certificates --ledger proofs/claims`` (standard library only).
2. The SOS route on the outside claims (``benchmarks/outside_claims/*.toml``): every true claim checked by
   the ``sos`` method alone, and the claims of ``sos.toml`` also by the other routes alone (``z3``,
   ``sympy``, ``bnb``), each with the same CPU limit: how many true claims only the SOS route proves, and the
   time per claim; every false claim by the ``sos`` method alone (it must prove none).
3. The SDP solvers on a few of the route's problems: Clarabel, SCS, CVXOPT through cvxpy (time, status,
   whether the exact rounding succeeds).

Writes ``benchmarks/results/certificates.json`` and prints the tables.

Usage: ``python benchmarks/bench_certificates.py [--jobs N] [--timeout S] [--sweep-timeout S] [--solver-seconds S]
[--skip-shipped] [--skip-outside] [--skip-solvers]`` (a partial run keeps the other parts of the JSON)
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
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ROOT / "proofs" / "certificates"
OUT = ROOT / "benchmarks" / "results" / "certificates.json"
OUTSIDE = ROOT / "benchmarks" / "outside_claims"


def quantiles(xs):
    xs = sorted(xs)
    if not xs:
        return {"median": None, "p90": None, "max": None, "total": 0}
    return {"median": statistics.median(xs), "p90": xs[min(len(xs) - 1, int(round(0.9 * (len(xs) - 1))))],
            "max": xs[-1], "total": sum(xs)}


def shipped_certificates() -> dict:
    """Size and check time of every shipped certificate, lemmas first (as ``certify check`` does)."""
    from certify import check as C

    ledger = C.load_ledger(str(ROOT / "proofs" / "claims"))
    certs = {p.stem: json.loads(p.read_text()) for p in sorted(SHIPPED.glob("*.json")) if p.stem != "index"}
    order, seen = [], set()

    def visit(cid):
        if cid in seen or cid not in certs:
            return
        seen.add(cid)
        c = certs[cid]
        for sec in (c, c.get("correction"), c.get("condition")):
            for u in (sec or {}).get("uses", []):
                visit(u)
        order.append(cid)

    for cid in certs:
        visit(cid)
    texts, rows = {}, []
    for cid in order:
        t0 = time.process_time()
        status = "checked"
        try:
            t = C.check_certificate(certs[cid], texts, ledger)
            if certs[cid]["verdict"] == "proved" and t["kind"] != "exists":
                texts[cid] = t
        except C.Reject as exc:
            status = f"rejected: {exc}"
        rows.append({"id": cid, "verdict": certs[cid]["verdict"], "bytes": (SHIPPED / f"{cid}.json").stat().st_size,
                     "check_cpu_s": round(time.process_time() - t0, 4), "status": status,
                     "kinds": sorted(kinds(certs[cid]))})
    t0, ru0 = time.monotonic(), resource.getrusage(resource.RUSAGE_CHILDREN)
    r = subprocess.run([sys.executable, "-S", "-m", "certify.check", str(SHIPPED), "--ledger",
                        str(ROOT / "proofs" / "claims")], cwd=ROOT, capture_output=True, text=True,
                       env={"PYTHONPATH": str(ROOT)})
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = ru.ru_utime + ru.ru_stime - ru0.ru_utime - ru0.ru_stime
    cli = {"wall_s": round(time.monotonic() - t0, 2), "cpu_s": round(cpu, 2), "exit": r.returncode, "summary": r.stdout.strip().splitlines()[-1:]}
    return {"rows": rows, "cli": cli}


def coverage(rows) -> dict:
    """Per ledger file and verdict: claims whose shipped certificate the checker accepts / all such claims;
    and for each claim without one, the reason the writer recorded (``index.json``)."""
    import tomllib

    ok = {r["id"] for r in rows if r["status"] == "checked"}
    try:
        index = json.loads((SHIPPED / "index.json").read_text())["claims"]
    except (OSError, ValueError, KeyError):
        index = {}
    table, missing = {}, {}
    for f in sorted((ROOT / "proofs" / "claims").glob("*.toml")):
        for e in tomllib.loads(f.read_text()).get("claim", []):
            v = e.get("expected")
            if v == "open":
                continue
            cell = table.setdefault(f.name, {}).setdefault(v, [0, 0])
            cell[1] += 1
            if e["id"] in ok:
                cell[0] += 1
            else:
                missing[e["id"]] = {"file": f.name, "verdict": v,
                                    "reason": index.get(e["id"], {}).get("reason", "not in this run")}
    return {"table": table, "missing": missing}


def kinds(cert) -> set:
    """The certificate kinds a file uses (steps and point kinds)."""
    out = set()
    for key in ("witness", "counterexample"):
        if key in cert:
            out.add(key)
    stack = [cert.get("proof"), (cert.get("correction") or {}).get("proof"), (cert.get("condition") or {}).get("proof")]
    while stack:
        x = stack.pop()
        if isinstance(x, dict):
            for k in ("psatz", "bernstein", "cut", "split", "cases", "lemma"):
                if k in x:
                    out.add(k)
            if "psatz" in x and any("gram" in t or "sq" in t for t in x["psatz"]):
                out.add("sos")
            stack.extend(v for v in x.values() if isinstance(v, (dict, list)))
        elif isinstance(x, list):
            stack.extend(x)
    return out


def run_route(claims, methods, timeout, jobs):
    """Verdicts of ``claims`` checked by ``methods`` alone (no sampling), each with ``timeout`` CPU s."""
    from dataclasses import replace

    from certify.ledger.options import Options
    from certify.ledger.run.worker import run_claims

    mod = [replace(c, methods=list(methods), timeout=timeout, correction=None, condition=None, uses=[])
           for c in claims]
    t0 = time.monotonic()
    res = run_claims(mod, Options(samples=0), jobs=jobs)
    return res, time.monotonic() - t0


def outside(timeout: float, jobs: int, sweep: float) -> dict:
    """The sos route alone on every true outside claim (``sweep`` CPU s each); the sos.toml family also by
    z3, sympy and bnb alone, and its false claims by sos alone (``timeout`` CPU s each)."""
    from certify.ledger.language.loader import load_claims

    files = sorted(OUTSIDE.glob("*.toml"))
    claims = load_claims([str(f) for f in files], parse=False)
    true = [c for c in claims if c.expected == "proved" and c.kind != "exists"]
    false = [c for c in claims if c.expected == "refuted" and c.kind != "exists" and c.source == "sos.toml"]
    family = [c for c in true if c.source == "sos.toml"]
    out = {"timeout_cpu_s": timeout, "sweep_timeout_cpu_s": sweep, "rows": []}
    rest = [c for c in true if c.source != "sos.toml"] if sweep > 0 else []  # --sweep-timeout 0: the family only
    true = family + rest
    fam_sos, wall = run_route(family, ["sos"], timeout, jobs)
    rest_sos, wall2 = run_route(rest, ["sos"], sweep, jobs)
    by_id = {c.id: r for c, r in zip(family + rest, fam_sos + rest_sos)}
    sos, wall = [by_id[c.id] for c in true], wall + wall2
    out["sos_wall_s"] = round(wall, 1)
    other = {}
    for m in ("z3", "sympy", "bnb"):
        res, _ = run_route(family, [m], timeout, jobs)
        for c, r in zip(family, res):
            other.setdefault(c.id, {})[m] = r.verdict
    bad, _ = run_route(false, ["sos"], timeout, jobs)
    for c, r in zip(true, sos):
        row = {"id": c.id, "file": c.source, "sos": r.verdict, "cpu_s": r.evidence.get("cpu_seconds")}
        if c.id in other:
            row["other_routes"] = other[c.id]
        out["rows"].append(row)
    out["false_proved_by_sos"] = [c.id for c, r in zip(false, bad) if r.verdict == "proved"]
    out["false_checked"] = len(false)
    out["sos_proved"] = sum(r["sos"] == "proved" for r in out["rows"])
    out["only_sos"] = [r["id"] for r in out["rows"] if r["sos"] == "proved" and "other_routes" in r
                       and all(v != "proved" for v in r["other_routes"].values())]
    return out


SOLVER_PROBLEMS = {
    "AM-GM, 5 variables, degree 5": ("x0**5 + x1**5 + x2**5 + x3**5 + x4**5 >= 5*x0*x1*x2*x3*x4",
                                     ["x0 >= 0", "x1 >= 0", "x2 >= 0", "x3 >= 0", "x4 >= 0"]),
    "Shapiro n = 4": ("x0/(x1 + x2) + x1/(x2 + x3) + x2/(x3 + x0) + x3/(x0 + x1) >= 2",
                      ["x0 > 0", "x1 > 0", "x2 > 0", "x3 > 0"]),
    "Nesbitt, 4 variables": ("x0/(x1 + x2 + x3) + x1/(x0 + x2 + x3) + x2/(x0 + x1 + x3) + x3/(x0 + x1 + x2) >= 4/3",
                             ["x0 > 0", "x1 > 0", "x2 > 0", "x3 > 0"]),
    "T3.p14.obvious (paper)": ("t**3 + (1-t)**3 >= 1/4 + 0*t", ["0 <= t", "t <= 1"]),
}


def solvers(seconds: float) -> dict:
    """The whole certificate search with each SDP solver (the LP/Bernstein steps are the same)."""
    from certify import check as C
    from certify.ledger.methods.certificates import prove_text, sdp

    out = {}
    for name, (formula, domain) in SOLVER_PROBLEMS.items():
        out[name] = {}
        for solver in ("CLARABEL", "SCS", "CVXOPT"):
            sdp.SOLVER = solver
            t0 = time.process_time()
            try:
                proof, _, why = prove_text({"formula": formula, "domain": domain}, {}, seconds)
            except Exception as exc:  # a solver crash is that solver's result
                proof, why = None, f"{type(exc).__name__}: {exc}"
            ok = False
            if proof is not None:
                cert = {"format": C.FORMAT, "version": C.VERSION, "verdict": "proved", "proof": proof,
                        "claim": {"id": "bench", "formula": formula, "domain": domain}}
                try:
                    C.check_certificate(cert, {})
                    ok = True
                except C.Reject as exc:
                    why = str(exc)
            out[name][solver] = {"certified": ok, "cpu_s": round(time.process_time() - t0, 2),
                                 **({} if ok else {"why": why[:100]})}
        sdp.SOLVER = "CLARABEL"
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60.0, help="CPU seconds per claim and route")
    ap.add_argument("--sweep-timeout", type=float, default=10.0,
                    help="CPU seconds per claim of the sos route on the outside claims outside sos.toml")
    ap.add_argument("--solver-seconds", type=float, default=60.0, help="CPU seconds per SDP solver and problem")
    ap.add_argument("--skip-shipped", action="store_true")
    ap.add_argument("--skip-outside", action="store_true")
    ap.add_argument("--skip-solvers", action="store_true")
    args = ap.parse_args(argv)
    result = {"date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
              "machine": {"python": platform.python_version(), "cpus": os.cpu_count(), "platform": platform.platform()}}
    if not args.skip_shipped:
        ship = shipped_certificates()
        rows = ship["rows"]
        sizes, times = [r["bytes"] for r in rows], [r["check_cpu_s"] for r in rows]
        result["shipped"] = {"count": len(rows), "checked": sum(r["status"] == "checked" for r in rows),
                             "bytes": quantiles(sizes), "check_cpu_s": quantiles(times), "cli": ship["cli"], "rows": rows}
        print(f"shipped certificates: {len(rows)}, {result['shipped']['checked']} checked; size median "
              f"{statistics.median(sizes) if sizes else 0:.0f} B, max {max(sizes) if sizes else 0} B, total "
              f"{sum(sizes) / 1e6:.2f} MB; check CPU median {statistics.median(times) if times else 0:.3f} s, max "
              f"{max(times) if times else 0:.2f} s, total {sum(times):.1f} s; `python -S -m certify.check`: "
              f"{ship['cli']['cpu_s']} s CPU ({ship['cli']['wall_s']} s wall), exit {ship['cli']['exit']}")
        cov = result["shipped"]["coverage"] = coverage(rows)
        for f, d in cov["table"].items():
            print(f"  {f}: " + ", ".join(f"{v} {a}/{b}" for v, (a, b) in sorted(d.items())))
        for r in sorted(rows, key=lambda r: -r["check_cpu_s"])[:5]:
            print(f"  slowest: {r['id']} {r['check_cpu_s']} s, {r['bytes']} B, {', '.join(r['kinds'])}")
    if not args.skip_solvers:
        result["solvers"] = solvers(args.solver_seconds)
        for name, d in result["solvers"].items():
            print(f"  {name}: " + ", ".join(f"{s} {v['cpu_s']} s {'ok' if v['certified'] else 'no'}" for s, v in d.items()))
    if not args.skip_outside:
        result["outside"] = outside(args.timeout, args.jobs, args.sweep_timeout)
        o = result["outside"]
        cpu = [r["cpu_s"] for r in o["rows"] if r["sos"] == "proved" and r["cpu_s"] is not None]
        o["cpu_s_proved"] = quantiles(cpu)
        print(f"outside claims: the sos route proves {o['sos_proved']} of {len(o['rows'])} true claims "
              f"(CPU median {statistics.median(cpu) if cpu else 0:.2f} s, max {max(cpu) if cpu else 0:.1f} s); "
              f"only the sos route: {len(o['only_sos'])} ({', '.join(o['only_sos'])}); false claims proved by "
              f"sos: {len(o['false_proved_by_sos'])} of {o['false_checked']}")
        for r in o["rows"]:
            if "other_routes" in r:
                print(f"  {r['id']}: sos {r['sos']} ({r['cpu_s']} s), " +
                      ", ".join(f"{k} {v}" for k, v in r["other_routes"].items()))
    OUT.parent.mkdir(parents=True, exist_ok=True)
    try:  # a partial run (--skip-...) keeps the other parts of the last one
        old = json.loads(OUT.read_text())
    except (OSError, ValueError):
        old = {}
    OUT.write_text(json.dumps(old | result, indent=1) + "\n")
    print(f"saved {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
