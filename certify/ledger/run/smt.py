"""SMT-LIB2 export of the Z3 queries and their independent re-check with cvc5 (QF_NRA, cylindrical
algebraic coverings ``nl-cov``)."""
from __future__ import annotations

import re
import time
from pathlib import Path

from ..results import ClaimResult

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
                                f"z3 answered {z3_answer(m, label) or '?'}\n"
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
    """Run an SMT-LIB2 query with cvc5 in a child process killed once it has used ``timeout`` CPU seconds
    (or WALL_FACTOR x that in wall time; cvc5's own limits are not always honoured inside its nonlinear
    procedures, and count wall time).  Returns ``sat``, ``unsat``, ``unknown`` (also on timeout) or
    ``error: ...``."""
    import multiprocessing as mp

    from ..options import WALL_FACTOR
    from .worker import cpu_seconds

    ctx = mp.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_cvc5_child, args=(text, timeout * WALL_FACTOR, child), daemon=True)
    proc.start()
    child.close()
    answer = "unknown"
    t0 = time.monotonic()
    while True:
        if parent.poll(0.05):
            try:
                answer = parent.recv()
            except EOFError:
                answer = "error: cvc5 process died"
            break
        cpu = cpu_seconds(proc.pid)
        wall = time.monotonic() - t0
        if (cpu is not None and cpu >= timeout) or wall >= timeout * WALL_FACTOR + 1.0 or not proc.is_alive():
            break
    if proc.is_alive():
        proc.kill()
    proc.join(1.0)
    parent.close()
    return answer


def z3_answer(m, label: str) -> str | None:
    """Z3's answer to query ``label`` of method result ``m`` (``neg``, ``hyp``, or an attempt such as
    ``abstract``)."""
    key = {"neg": "negation", "hyp": "hypotheses"}.get(label, f"negation_{label}")
    return m.details.get(key, m.details.get("query"))


def _cvc5_child(text: str, timeout: float, conn) -> None:
    try:
        conn.send(_cvc5_run(text, timeout))
    except BaseException as exc:  # report, never raise in the child
        conn.send(f"error: {exc}")
    finally:
        conn.close()


def _cvc5_run(text: str, timeout: float) -> str:
    import cvc5

    tm = cvc5.TermManager()
    slv = cvc5.Solver(tm)
    slv.setOption("tlimit", str(int(timeout * 1000)))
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


def recheck(results: list[ClaimResult], timeout: float = 10.0, jobs: int = 1) -> list[dict]:
    """Re-run every Z3 query with cvc5 (``jobs`` at a time); list agreements, disagreements, cvc5 unknowns."""
    from concurrent.futures import ThreadPoolExecutor

    import cvc5  # noqa: F401  (imported before any fork, so children never take the import lock)

    tasks = []

    def collect(cid, methods):
        for m in methods:
            for label, text in m.smt2.items():
                answer = z3_answer(m, label)
                if answer is not None:
                    tasks.append((cid, m, label, text, answer))

    for r in results:
        collect(r.id, r.methods)
        for sub in (r.correction, r.condition):
            if sub is not None:
                collect(sub.id, sub.methods)

    def one(task):
        cid, m, label, text, z3_said = task
        t0 = time.monotonic()
        ans = cvc5_check(text, timeout)
        if ans.startswith("unknown") or ans.startswith("error") or z3_said not in ("sat", "unsat"):
            status = ("cvc5-unknown" if ans.startswith("unknown") else
                      "cvc5-error" if ans.startswith("error") else "z3-unknown")
        else:
            status = "agree" if ans == z3_said else "DISAGREE"
        return {"claim": cid, "method": m.name, "query": label, "z3": z3_said, "cvc5": ans,
                "status": status, "seconds": round(time.monotonic() - t0, 3)}

    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        report = list(pool.map(one, tasks))
    for (cid, m, label, _, _), item in zip(tasks, report):
        m.details.setdefault("cvc5", {})[label] = item["cvc5"]
    return report
