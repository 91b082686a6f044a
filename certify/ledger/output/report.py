"""Reports of a verification run: JSON entries, the rich table and summary, and the Markdown ledger/errata."""
from __future__ import annotations

import json
from collections import Counter

from ..language.claims import VERDICTS
from ..results import ClaimResult
from ..run.verdict import stop_reason


def point_text(p: dict | None) -> str:
    """A counterexample / witness as compact JSON (values may be strings or nested dicts, e.g. algebraic
    numbers ``{"root_of": ..., "interval": [...]}``)."""
    if not p:
        return "-"
    return json.dumps(p, separators=(", ", ": "), default=str)


def why_open(r: ClaimResult) -> str:
    """Why a claim is ``open``: the reason it stopped (``timeout during z3``, ``not run``, ...) or
    ``undecided``; empty for decided claims."""
    if r.verdict != "open":
        return ""
    reason = stop_reason(r)
    if reason is None:
        return "inconsistent" if any(e.startswith("inconsistent") for e in r.errors) else "undecided"
    during = r.evidence["stopped"].get("during")
    return f"{reason} during {during}" if reason == "timeout" and during else reason


def failure_text(r: ClaimResult) -> str:
    """One line for a claim whose verdict is not the expected one: verdict, expected, counterexample."""
    exp = r.expected or "(none: refuted/open fail)"
    line = f"{r.id}: verdict {r.verdict}, expected {exp}"
    if r.verdict == "open":
        line += f" ({why_open(r)})"
    cex = r.counterexample or (r.claim.counterexample if r.claim is not None else None)
    if cex and r.verdict in ("refuted", "erratum", "conditional"):
        line += f"; counterexample {point_text(cex)}"
    return line


def _not_run(r: ClaimResult) -> bool:
    return r.verdict == "open" and stop_reason(r) in ("not run", "interrupted")


def failing(r: ClaimResult) -> bool:
    """Whether ``r`` makes the run fail: verdict != expected, or no ``expected`` and refuted / open (a claim
    an interrupt kept from finishing is listed as not run instead)."""
    if _not_run(r):
        return False
    return (r.expected is not None and r.verdict != r.expected) or (r.expected is None and r.verdict in ("refuted", "open"))


def _sub_json(sub, res: ClaimResult | None) -> dict | None:
    if sub is None:
        return None
    out = {"formula": sub.formula, "domain": sub.domain}
    if res is not None:
        out.update(verdict=res.verdict, decided_by=res.decided_by, methods=[m.to_json() for m in res.methods])
        if res.counterexample:
            out["counterexample"] = res.counterexample
    return out


def entry(r: ClaimResult) -> dict:
    """The JSON entry of one claim (SCHEMA.md, "Output")."""
    c = r.claim
    out = {
        "id": r.id,
        "where": c.where,
        "statement": c.statement,
        "kind": c.kind,
        "formula": c.formula,
        "domain": c.domain,
        "verdict": r.verdict,
        "expected": r.expected,
        "match": r.matches,
        "decided_by": r.decided_by,
        "seconds": round(r.seconds, 4),
        "methods": [m.to_json() for m in r.methods],
        "evidence": r.evidence,
        "source": c.source,
    }
    reason = stop_reason(r)
    if reason is not None:  # the checks stopped early; ``reason`` says why an open claim is open
        if r.verdict == "open":
            out["reason"] = reason
        out["stopped"] = r.evidence["stopped"]
    if r.counterexample:
        out["counterexample"] = r.counterexample
    elif c.counterexample:
        out["counterexample"] = c.counterexample
    if c.correction is not None:
        out["correction"] = _sub_json(c.correction, r.correction)
    if c.condition is not None:
        out["condition"] = _sub_json(c.condition, r.condition)
    if c.witness:
        out["witness"] = c.witness
    if c.uses:
        out["uses"] = c.uses
    if c.note:
        out["note"] = c.note
    if r.errors:
        out["errors"] = r.errors
    return out


def summary(results: list[ClaimResult], seconds: float, user_file: bool = False) -> dict:
    """Counts per verdict, mismatches (verdict != expected), total time and the exit code."""
    counts = Counter(r.verdict for r in results)
    ran = [r for r in results if not _not_run(r)]
    mismatches = [r.id for r in ran if r.expected is not None and r.verdict != r.expected]
    bad_unexpected = [r.id for r in ran if r.expected is None and r.verdict in ("refuted", "open")]
    ok = not mismatches and not bad_unexpected
    out = {
        "total": len(results),
        "counts": {v: counts.get(v, 0) for v in VERDICTS},
        "mismatches": mismatches,
        "failing_without_expected": bad_unexpected,
        "errors": [r.id for r in results if r.errors],
        "seconds": round(seconds, 3),
        "ok": ok,
    }
    stopped = {}
    for r in results:
        reason = stop_reason(r)
        if reason is not None:
            stopped.setdefault(reason, []).append(r.id)
    if "timeout" in stopped:
        out["timeouts"] = stopped["timeout"]
    if "worker died" in stopped or "error" in stopped:
        out["crashed"] = stopped.get("worker died", []) + stopped.get("error", [])
    not_run = [r.id for r in results if _not_run(r)]
    if not_run:
        out["not_run"] = not_run
        out["ok"] = False
    return out


def rich_table(results: list[ClaimResult]):
    """A rich Table: id, verdict, expected, method that decided, seconds."""
    from rich.table import Table

    colour = {"proved": "green", "refuted": "red", "erratum": "yellow", "conditional": "cyan", "open": "magenta"}
    table = Table(title="certify verify", show_lines=False)
    table.add_column("id", style="bold")
    table.add_column("verdict")
    table.add_column("expected")
    table.add_column("decided by")
    table.add_column("s", justify="right")
    for r in results:
        v = f"[{colour.get(r.verdict, 'white')}]{r.verdict}[/]"
        e = r.expected or "-"
        if failing(r):
            e = f"[bold red]{e} (!)[/]"
        table.add_row(r.id, v, e, r.decided_by or why_open(r) or "-", f"{r.seconds:.2f}")
    return table


def plain_table(results: list[ClaimResult]) -> str:
    """The table of :func:`rich_table` as plain text, for a stdout that is not a terminal: columns padded to
    their widest cell, nothing cut or wrapped (full ids, full method names)."""
    rows = [("id", "verdict", "expected", "decided by", "s")]
    for r in results:
        e = (r.expected or "-") + (" (!)" if failing(r) else "")
        rows.append((r.id, r.verdict, e, r.decided_by or why_open(r) or "-", f"{r.seconds:.2f}"))
    widths = [max(len(row[k]) for row in rows) for k in range(5)]
    lines = []
    for row in rows:
        cells = [row[k].ljust(widths[k]) for k in range(4)] + [row[4].rjust(widths[4])]
        lines.append("  ".join(cells))
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def quiet_text(s: dict, results: list[ClaimResult]) -> str:
    """``--quiet``: one summary line, plus one line per failing claim (verdict, expected, counterexample)."""
    counts = ", ".join(f"{k} {v}" for k, v in s["counts"].items() if v)
    state = "OK" if s["ok"] else "FAIL"
    line = f"certify verify: {state}: {s['total']} claims: {counts}; {s['seconds']:.1f} s"
    if s.get("interrupted"):
        line += f"; interrupted by {s['interrupted']}, {len(s.get('not_run', []))} not run"
    return "\n".join([line] + [failure_text(r) for r in results if failing(r)])


def summary_text(s: dict) -> str:
    """One-paragraph summary for the terminal."""
    counts = ", ".join(f"{k} {v}" for k, v in s["counts"].items() if v)
    lines = [f"{s['total']} claims: {counts}; {s['seconds']:.1f} s"]
    if s["mismatches"]:
        lines.append(f"verdict != expected: {', '.join(s['mismatches'])}")
    if s["failing_without_expected"]:
        lines.append(f"refuted/open without 'expected': {', '.join(s['failing_without_expected'])}")
    if s["errors"]:
        lines.append(f"method errors in: {', '.join(s['errors'])}")
    if s.get("timeouts"):
        lines.append(f"stopped at their time limit: {', '.join(s['timeouts'])}")
    if s.get("interrupted"):
        lines.append(f"interrupted by {s['interrupted']}: {len(s.get('not_run', []))} claims not run or not finished")
    lines.append("OK: every verdict as expected" if s["ok"] else "FAIL")
    return "\n".join(lines)


def _md(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _point(p: dict | None) -> str:
    if not p:
        return "-"
    return ", ".join(f"{k} = {v if isinstance(v, str) else json.dumps(v, default=str)}" for k, v in p.items())


def markdown(results: list[ClaimResult], s: dict) -> str:
    """Markdown ledger table and an "Errata" section (every claim not proved)."""
    out = ["| id | where | verdict | expected | decided by | s |", "|---|---|---|---|---|---|"]
    for r in results:
        out.append(f"| `{_md(r.id)}` | {_md(r.claim.where)} | **{r.verdict}** | {r.expected or '-'} | "
                   f"{_md(r.decided_by or '-')} | {r.seconds:.2f} |")
    counts = ", ".join(f"{v} {k}" for k, v in s["counts"].items() if v)
    out += ["", f"{s['total']} claims: {counts}. Total {s['seconds']:.1f} s.", "", "## Errata", ""]
    bad = [r for r in results if r.verdict != "proved"]
    if not bad:
        out.append("None: every claim is proved.")
    for r in bad:
        c = r.claim
        out.append(f"### `{r.id}` — {r.verdict}")
        out.append("")
        out.append(f"* **where:** {_md(c.where)}")
        out.append(f"* **statement:** {_md(c.statement)}")
        out.append(f"* **formula:** `{_md(c.formula)}` on `{_md(', '.join(c.domain))}`")
        out.append(f"* **counterexample:** {_md(_point(r.counterexample or c.counterexample))}")
        if c.correction is not None:
            cv = r.correction.verdict if r.correction else "not checked"
            out.append(f"* **correction** ({cv}): `{_md(c.correction.formula)}` on "
                       f"`{_md(', '.join(c.correction.domain))}`")
        if c.condition is not None:
            cv = r.condition.verdict if r.condition else "not checked"
            out.append(f"* **condition** ({cv}): `{_md(c.condition.formula)}` on "
                       f"`{_md(', '.join(c.condition.domain))}`")
        if c.note:
            out.append(f"* **note:** {_md(c.note)}")
        out.append("")
    return "\n".join(out)
