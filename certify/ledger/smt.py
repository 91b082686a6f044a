"""SMT-LIB2 export of the Z3 queries and their independent re-check with cvc5 (QF_NRA, cylindrical
algebraic coverings ``nl-cov``)."""
from __future__ import annotations

import re
import time
from pathlib import Path

from .results import ClaimResult

_SAFE = re.compile(r"[^A-Za-z0-9_.\-]")


def _file_id(cid: str) -> str:
    return _SAFE.sub("_", cid)


def export(results: list[ClaimResult], directory) -> list[Path]:
    """Write ``DIR/<claim-id>.<method>.smt2`` (the negated claim; unsat = proved) and
    ``DIR/<claim-id>.<method>.hyp.smt2`` (hypotheses only; must be sat) for every Z3 query run."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    written = []

    def emit(cid, methods):
        for m in methods:
            for label, text in m.smt2.items():
                suffix = "" if label == "neg" else f".{label}"
                path = d / f"{_file_id(cid)}.{m.name}{suffix}.smt2"
                body = text if "(check-sat)" in text else text + "\n(check-sat)\n"
                path.write_text(f"(set-logic QF_NRA)\n; claim {cid}, method {m.name}, query {label}; "
                                f"z3 answered {m.details.get('negation' if label == 'neg' else 'hypotheses', m.details.get('query', '?'))}\n"
                                + body, encoding="utf-8")
                m.details.setdefault("smt2", {})[label] = str(path)
                written.append(path)

    for r in results:
        emit(r.id, r.methods)
        for sub in (r.correction, r.condition):
            if sub is not None:
                emit(sub.id, sub.methods)
    return written


def cvc5_check(text: str, timeout: float = 10.0) -> str:
    """Run an SMT-LIB2 query with cvc5; returns ``sat``/``unsat``/``unknown`` (or ``error: ...``)."""
    import cvc5

    tm = cvc5.TermManager()
    slv = cvc5.Solver(tm)
    slv.setOption("tlimit-per", str(int(timeout * 1000)))
    slv.setOption("nl-cov", "true")
    sm = cvc5.SymbolManager(tm)
    parser = cvc5.InputParser(slv, sm)
    text = text.replace("(set-logic QF_NRA)", "", 1)
    slv.setLogic("QF_NRA")
    parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, text, "query")
    answer = "unknown"
    try:
        while True:
            cmd = parser.nextCommand()
            if cmd.isNull():
                break
            out = cmd.invoke(slv, sm)
            if str(cmd).startswith("(check-sat"):
                answer = out.strip() or "unknown"
    except Exception as exc:  # parse error or unsupported construct
        return f"error: {exc}"
    return answer


def recheck(results: list[ClaimResult], timeout: float = 10.0) -> list[dict]:
    """Re-run every Z3 query with cvc5; list agreements, disagreements and cvc5 unknowns."""
    report = []

    def one(cid, methods):
        for m in methods:
            for label, text in m.smt2.items():
                z3_answer = m.details.get("negation" if label == "neg" else "hypotheses", m.details.get("query"))
                if z3_answer is None:
                    continue
                t0 = time.monotonic()
                ans = cvc5_check(text, timeout)
                if ans == "unknown" or ans.startswith("error") or z3_answer == "unknown":
                    status = "cvc5-unknown" if ans == "unknown" else ("cvc5-error" if ans.startswith("error")
                                                                       else "z3-unknown")
                else:
                    status = "agree" if ans == z3_answer else "DISAGREE"
                item = {"claim": cid, "method": m.name, "query": label, "z3": z3_answer, "cvc5": ans,
                        "status": status, "seconds": round(time.monotonic() - t0, 3)}
                m.details.setdefault("cvc5", {})[label] = ans
                report.append(item)

    for r in results:
        one(r.id, r.methods)
        for sub in (r.correction, r.condition):
            if sub is not None:
                one(sub.id, sub.methods)
    return report
