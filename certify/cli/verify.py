"""``certify verify``: check the claims ledger of Zhang & Wang (2003), or your own claims."""
from __future__ import annotations

import argparse
import json
import os
import signal
import sys
import time

from .output import silence_stdout

DESCRIPTION = """\
Check claims mechanically and print a verdict per claim.

A claim is a formula with a domain, e.g. the bound (12) of the paper:

  [[claim]]
  id = "eq12"
  where = "Theorem 2, (12)"
  statement = "h2(t) <= w1 d1 / (1 + w1)"
  formula = "h2 <= w1*d1/(1 + w1)"
  domain = ["t >= 0", "t <= 1", "w1 > 0", "d1 >= 0",
            "Eq(h2, 2*w1*d1*t*(1-t)/((1-t)**2 + 2*w1*t*(1-t) + t**2))"]
  expected = "proved"

Formulas are exact SymPy (1/2 stays a rational; sqrt, root, Min, Max, Abs, Eq, And, Or).  Each claim is
checked by its `methods` (z3, sympy, bnb, witness, lemmas; default z3 then bnb) plus a counterexample search;
the verdict is proved / refuted (certified counterexample) / erratum / conditional / open.
The file format is documented in proofs/SCHEMA.md.

Every claim is parsed and checked in a worker process with one time limit for all of it (its `timeout`
field, default 10, or --timeout), counted in CPU seconds of the worker so that a busy machine does not
change verdicts (and at most 10x that, + 10 s, in wall time): at the limit the worker is killed and the
claim is open, reason timeout (a method that already proved or refuted it still counts).  Ctrl-C /
SIGTERM stop the run cleanly: the results so far are printed, the rest marked "not run" (exit 130 / 143).

A .py claims file is Python code: certify runs it with your rights, as `python FILE` would.  Use .toml
for claims from elsewhere; load only .py files you would run.
"""

EPILOG = """\
examples:
  certify verify                                  # the built-in ledger (proofs/claims/*.toml)
  certify verify --only eq12 eq13 --json          # two claims, JSON on stdout
  certify verify proofs/examples/user_claims.toml # your own claims (TOML, or .py with CLAIMS = [...])
  certify verify --jobs 2 --export-smt2 smt --recheck
  certify verify my_claims.toml --quiet --junit report.xml   # as a CI step

output:
  on a terminal a table and a progress bar; otherwise (CI logs, pipes) a plain table that never cuts ids
  or numbers, and one progress line per claim on stderr.  --quiet prints a summary line (plus one line
  per failing claim); --junit FILE also writes a JUnit XML report.  A closed pipe (| head) is not an error.

exit codes:
  0  every verdict equals the claim's `expected` (in your own files `expected` may be omitted: such a
     claim passes unless its verdict is refuted or open); with --recheck also no cvc5/Z3 disagreement
  1  some verdict differs from `expected` (or, without `expected`, is refuted or open), or cvc5 disagrees
  2  bad input (malformed claim file, unknown id, ...): one line on stderr, no traceback
  130 / 143  interrupted by SIGINT / SIGTERM (the results so far are printed)
"""


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``verify``."""
    from . import SUBCOMMANDS

    p = subparsers.add_parser("verify", help=SUBCOMMANDS["verify"],
                              description=DESCRIPTION, epilog=EPILOG,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("files", nargs="*", metavar="FILE",
                   help="claims files (.toml, or .py — which is run as code); default: built-in ledger")
    p.add_argument("--json", action="store_true", help='print {"claims": [...], "summary": {...}} on stdout')
    p.add_argument("--only", nargs="+", metavar="ID", help="check only these claims (plus the claims they use)")
    p.add_argument("--jobs", type=int, default=1, metavar="N", help="check claims in N worker processes (default 1)")
    p.add_argument("--export-smt2", metavar="DIR", help="write each Z3 query as DIR/<claim-id>.<method>.smt2")
    p.add_argument("--recheck", action="store_true", help="re-run every Z3 query with cvc5 and report disagreements")
    p.add_argument("--markdown", action="store_true", help="print a Markdown ledger table and an Errata section")
    p.add_argument("--all-methods", action="store_true", help="run every method even after a claim is decided")
    p.add_argument("--timeout", type=float, metavar="S",
                   help="time limit of every claim in CPU seconds: parsing, all methods and sampling together "
                        "(default: each claim's `timeout`, 10); a claim past it is killed: open, reason timeout")
    p.add_argument("--samples", type=int, default=200, metavar="K",
                   help="random counterexample search: K exact sample points per claim (0: off)")
    p.add_argument("--quiet", "-q", action="store_true",
                   help="print only a summary line (and one line per failing claim); no progress")
    p.add_argument("--junit", metavar="FILE", help="also write a JUnit XML report (one testcase per claim)")
    p.add_argument("--certificates", metavar="DIR",
                   help="write a certificate file DIR/<id>.json for every decided claim that the certificate "
                        "search can certify (re-check them with `certify check DIR`; proofs/CERTIFICATES.md)")
    p.add_argument("--certificate-seconds", type=float, default=60.0, metavar="S",
                   help="CPU seconds of the certificate search per claim (default 60)")
    p.set_defaults(run=run)
    return p


def _raise_interrupt(signum, frame):
    from ..ledger.run.worker import Interrupted

    raise Interrupted(signum)


class _Signals:
    """SIGINT / SIGTERM raise :class:`Interrupted` while checking (restored on exit)."""

    def __enter__(self):
        self.old = {}
        for sig in (signal.SIGINT, signal.SIGTERM):
            try:
                self.old[sig] = signal.signal(sig, _raise_interrupt)
            except ValueError:  # not the main thread
                pass
        return self

    def __exit__(self, *exc):
        for sig, old in self.old.items():
            signal.signal(sig, old)
        return False


class _PlainProgress:
    """One line per finished claim on stderr (for logs); silent once stderr is closed."""

    def __init__(self, total: int):
        self.total, self.n, self.dead = total, 0, False

    def _say(self, text: str) -> None:
        if self.dead:
            return
        try:
            print(f"certify verify: {text}", file=sys.stderr, flush=True)
        except (BrokenPipeError, OSError, ValueError):
            self.dead = True

    def parsed(self, n: int, seconds: float) -> None:
        self._say(f"parsed {n} claims ({seconds:.1f} s)")

    def __call__(self, r) -> None:
        from ..ledger.output.report import why_open

        self.n += 1
        self._say(f"[{self.n}/{self.total}] {r.id} {r.verdict} ({r.decided_by or why_open(r)}, {r.seconds:.2f} s)")


def run(args) -> int:
    """Run ``certify verify``; returns the exit code."""
    from ..ledger.run.worker import Interrupted

    with _Signals():
        try:
            return _run(args)
        except Interrupted as exc:  # while loading, before any claim ran
            print(f"certify verify: interrupted by {signal.Signals(exc.signum).name}", file=sys.stderr)
            return 128 + exc.signum


def _run(args) -> int:
    from ..errors import CertifyError
    from ..ledger.output import report
    from ..ledger.language.loader import load_claims, with_dependencies
    from ..ledger.options import Options
    from ..ledger.run.worker import RunInterrupted, run_claims

    if args.jobs < 1:
        raise CertifyError("--jobs must be >= 1")
    if args.timeout is not None and not args.timeout > 0:
        raise CertifyError("--timeout must be > 0")
    if args.recheck:
        import importlib.util

        if importlib.util.find_spec("cvc5") is None:
            from ..kernel.optional import missing

            raise missing("--recheck (the cvc5 solver)", "recheck")
    if args.junit:
        parent = os.path.dirname(os.path.abspath(args.junit))
        if not os.path.isdir(parent):
            raise CertifyError(f"--junit: directory {parent} does not exist")
    claims = load_claims(args.files or None, parse=False)  # formulas are parsed in the workers, with a limit
    if not claims:
        raise CertifyError("no claims found")
    if args.only:
        claims = with_dependencies(claims, args.only)
    opts = Options(all_methods=args.all_methods, samples=max(0, args.samples), timeout=args.timeout)
    t0 = time.monotonic()
    interrupted = None
    try:
        if not args.quiet and not args.json and sys.stderr.isatty():
            from rich.console import Console
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

            with Progress(TextColumn("verify"), BarColumn(), MofNCompleteColumn(), TextColumn("{task.description}"),
                          TimeElapsedColumn(), console=Console(stderr=True), transient=True) as prog:
                task = prog.add_task("parsing", total=len(claims))
                results = run_claims(claims, opts, args.jobs,
                                     progress=lambda r: prog.update(task, advance=1, description=r.id),
                                     on_parsed=lambda n, s: prog.update(task, description="checking"))
        else:
            progress = None if (args.quiet or args.json) else _PlainProgress(len(claims))
            results = run_claims(claims, opts, args.jobs, progress=progress,
                                 on_parsed=progress.parsed if progress else None)
    except RunInterrupted as exc:
        results, interrupted = exc.results, exc.signum
    seconds = time.monotonic() - t0
    rechecks = None
    if interrupted is None:
        if args.export_smt2:
            smt_module().export(results, args.export_smt2)
        if args.recheck:
            try:
                rechecks = smt_module().recheck(results, timeout=args.timeout or 10.0, jobs=args.jobs)
            except KeyboardInterrupt as exc:
                interrupted = getattr(exc, "signum", signal.SIGINT)
    certs = None
    if interrupted is None and args.certificates:
        certs = _certificates(args, claims, results)
    summ = report.summary(results, seconds)
    if certs is not None:
        summ["certificates"] = certs
    if interrupted is not None:
        summ["interrupted"] = signal.Signals(interrupted).name
        summ["ok"] = False
    if rechecks is not None:
        summ["recheck"] = {
            "queries": len(rechecks),
            "agree": sum(1 for r in rechecks if r["status"] == "agree"),
            "disagree": [r for r in rechecks if r["status"] == "DISAGREE"],
            "cvc5_unknown": [f"{r['claim']}.{r['method']}.{r['query']}" for r in rechecks
                             if r["status"] in ("cvc5-unknown", "cvc5-error")],
        }
        if summ["recheck"]["disagree"]:
            summ["ok"] = False
    if args.junit:
        from ..ledger.output.junit import write_junit

        write_junit(results, seconds, args.junit)
    code = (128 + interrupted) if interrupted is not None else (0 if summ["ok"] else 1)
    try:
        _print(args, results, summ)
        sys.stdout.flush()
    except BrokenPipeError:  # `certify verify | head`: the reader has what it wanted
        silence_stdout()
    return code


def _certificates(args, claims, results) -> dict:
    """Write the certificates of the run; a summary for ``--json`` (and a line on stderr)."""
    from ..errors import MissingDependency

    try:
        from ..ledger.methods.certificates import write_all
    except ImportError as exc:
        raise MissingDependency(f"--certificates needs the certificate search ({exc.name} is missing): "
                                f"pip install -e \".[sos]\"") from None

    say = (lambda cid, out: None) if (args.quiet or args.json) else \
        (lambda cid, out: print(f"certify verify: certificate {cid}: " + {
            "ok": "written", "kept": "kept (none found now; the file there states this claim)"}.get(
                out[0], f"none ({out[1]})"), file=sys.stderr))
    done = write_all(claims, results, args.certificates, jobs=args.jobs, seconds=args.certificate_seconds,
                     progress=say)
    written = sorted(k for k, v in done.items() if v[0] == "ok")
    kept = sorted(k for k, v in done.items() if v[0] == "kept")
    missing = {k: v[1] for k, v in sorted(done.items()) if v[0] not in ("ok", "kept")}
    if not args.json:
        print(f"certify verify: {len(written)} certificates written to {args.certificates}"
              + (f", {len(kept)} kept" if kept else "") + f", {len(missing)} decided claims without one",
              file=sys.stderr)
    return {"directory": args.certificates, "written": written, "kept": kept, "missing": missing}


def smt_module():
    from ..ledger.run import smt

    return smt


def _print(args, results, summ) -> None:
    from ..ledger.output import report

    if args.json:
        print(json.dumps({"claims": [report.entry(r) for r in results], "summary": summ}, indent=1, default=str))
        return
    if args.markdown:
        print(report.markdown(results, summ))
        return
    if args.quiet:
        print(report.quiet_text(summ, results))
        return
    failing = [report.failure_text(r) for r in results if report.failing(r)]
    lines = [report.summary_text(summ)]
    rc = summ.get("recheck")
    if rc is not None:
        lines.append(f"cvc5 recheck: {rc['queries']} queries, {rc['agree']} agree, {len(rc['disagree'])} disagree, "
                     f"{len(rc['cvc5_unknown'])} cvc5 unknown/error")
        lines += [f"  DISAGREE {d['claim']} {d['method']} {d['query']}: z3 {d['z3']}, cvc5 {d['cvc5']}"
                  for d in rc["disagree"]]
    if sys.stdout.isatty():
        from rich.console import Console

        console = Console()
        console.print(report.rich_table(results))
        for line in failing:
            console.print(f"[bold red]FAIL[/] {line}", highlight=False, soft_wrap=True)
        for line in lines:
            console.print(line, highlight=False, soft_wrap=True)
    else:
        print(report.plain_table(results))
        for line in failing:
            print(f"FAIL {line}")
        print("\n".join(lines))
