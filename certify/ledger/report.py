"""Reports of a verification run: JSON entries, the rich table and summary, and the Markdown ledger/errata."""
from __future__ import annotations

from collections import Counter

from .claims import VERDICTS
from .results import ClaimResult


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
    mismatches = [r.id for r in results if r.expected is not None and r.verdict != r.expected]
    bad_unexpected = [r.id for r in results if r.expected is None and r.verdict in ("refuted", "open")]
    ok = not mismatches and not bad_unexpected
    return {
        "total": len(results),
        "counts": {v: counts.get(v, 0) for v in VERDICTS},
        "mismatches": mismatches,
        "failing_without_expected": bad_unexpected,
        "errors": [r.id for r in results if r.errors],
        "seconds": round(seconds, 3),
        "ok": ok,
    }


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
        if not r.matches:
            e = f"[bold red]{e} (!)[/]"
        table.add_row(r.id, v, e, r.decided_by or "-", f"{r.seconds:.2f}")
    return table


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
    lines.append("OK: every verdict as expected" if s["ok"] else "FAIL")
    return "\n".join(lines)


def _md(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _point(p: dict | None) -> str:
    if not p:
        return "-"
    return ", ".join(f"{k} = {v}" for k, v in p.items())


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
