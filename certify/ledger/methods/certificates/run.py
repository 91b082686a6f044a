"""Writing the certificates of a run (``certify verify --certificates DIR``): each decided claim in its own
process with a time limit, claims after the lemmas they use (a lemma is offered only once its own
certificate is written)."""
from __future__ import annotations

import json
import multiprocessing
import os
import resource
import signal
import time
from multiprocessing.connection import wait

from .... import check as C
from . import build, write


def _task(conn, raw, verdict, cex, witness, lemma_raws, seconds, directory):
    cpu = int(2 * seconds) + 10  # the search stops itself after `seconds` CPU s; this is the backstop
    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 5))
    try:
        cert, why = build(raw, verdict, cex, witness, lemma_raws, seconds)
        if cert is not None:
            path = write(cert, directory)
            conn.send(("ok", path, os.path.getsize(path)))
        else:
            conn.send(("no", why, 0))
    except Exception as exc:  # a search failure is this claim's, never the run's
        conn.send(("no", f"{type(exc).__name__}: {exc}", 0))
    conn.close()


def _death(code) -> str:
    if code == -signal.SIGXCPU:
        return "CPU limit of the search process"
    return f"the search process died ({'signal ' + str(-code) if code and code < 0 else f'exit {code}'})"


def _witness(result):
    for m in result.methods:
        if m.status == "proved" and "witness" in m.details:
            return m.details["witness"]
    return None


def write_all(claims, results, directory: str, jobs: int = 1, seconds: float = 60.0, progress=None) -> dict:
    """Certificates of every decided claim into ``directory``: ``{id: (status, detail, bytes)}`` with status
    ``"ok"`` (detail: the file), ``"kept"`` or ``"no"`` (detail: why).  When the search finds none for a claim, a
    file already there that states this very claim (its ``sha256`` is the claim's entry hash: found earlier,
    with more time) is kept (``"kept"``, detail: the file) and serves as its certificate and as a lemma —
    ``certify check`` still decides it; a stale file (of another text of the claim) is removed."""
    os.makedirs(directory, exist_ok=True)
    by_id = {c.id: c for c in claims}
    todo = [(c, r) for c, r in zip(claims, results) if r.verdict in ("proved", "refuted", "erratum", "conditional")]
    deps = {c.id: set(c.uses) | {u for s in (c.correction, c.condition) if s for u in s.uses} for c, _ in todo}
    done: dict = {}
    running: dict = {}
    ctx = multiprocessing.get_context("fork")
    limit = 20 * seconds + 120  # wall seconds, only against a hang: limits count CPU seconds (a shared machine)
    pending = list(todo)
    while pending or running:
        ready = [(c, r) for c, r in pending if all(u in done or u not in by_id for u in deps[c.id])]
        while ready and len(running) < max(1, jobs):
            c, r = ready.pop(0)
            pending.remove((c, r))
            lemmas = {u: by_id[u].raw for u in deps[c.id] if done.get(u, ("no",))[0] in ("ok", "kept")}
            parent, child = ctx.Pipe(duplex=False)
            p = ctx.Process(target=_task, args=(child, c.raw, r.verdict, r.counterexample, _witness(r), lemmas,
                                                seconds, directory), daemon=True)
            p.start()
            child.close()
            running[c.id] = (p, parent, time.monotonic())
        if not running:
            break
        wait([v[1] for v in running.values()] + [v[0].sentinel for v in running.values()], timeout=1.0)
        for cid, (p, conn, t0) in list(running.items()):
            out = None
            if conn.poll():
                try:
                    out = conn.recv()
                except (EOFError, OSError):  # the pipe closed without a result: the process ended
                    p.join(5)
                    out = ("no", _death(p.exitcode), 0)
            elif not p.is_alive():
                out = ("no", _death(p.exitcode), 0)
            elif time.monotonic() - t0 > limit:
                p.kill()
                out = ("no", f"time limit ({limit:.0f} s wall)", 0)
            if out is not None:
                p.join(1)
                conn.close()
                del running[cid]
                if out[0] != "ok":
                    old = os.path.join(directory, cid + ".json")
                    if _states(old, by_id[cid].raw):
                        out = ("kept", old, os.path.getsize(old))
                    elif os.path.exists(old):
                        os.remove(old)
                done[cid] = out
                if progress:
                    progress(cid, out)
    write_index(directory, claims, results, done)
    return done


def _states(path: str, raw: dict) -> bool:
    """The certificate file at ``path`` states the claim ``raw`` as the ledger has it now."""
    try:
        with open(path, encoding="utf-8") as fh:
            return json.load(fh)["claim"]["sha256"] == C.entry_hash(raw)
    except (OSError, ValueError, KeyError, TypeError):
        return False


def write_index(directory, claims, results, done) -> None:
    """``DIR/index.json``: every claim of the run, with its certificate's size or why it has none."""
    path = os.path.join(directory, "index.json")
    try:
        with open(path, encoding="utf-8") as fh:
            old = json.load(fh).get("claims", {})
    except (OSError, ValueError):
        old = {}
    for c, r in zip(claims, results):
        if c.id in done:
            st, detail, size = done[c.id]
            old[c.id] = ({"status": "certified", "verdict": r.verdict, "bytes": size} if st in ("ok", "kept") else
                         {"status": "not certified", "verdict": r.verdict, "reason": detail})
        elif r.verdict not in ("proved", "refuted", "erratum", "conditional"):
            old[c.id] = {"status": "not certified", "verdict": r.verdict, "reason": f"verdict {r.verdict}"}
    with open(path, "w", encoding="utf-8") as fh:
        json.dump({"format": "certify-certificate-index", "claims": dict(sorted(old.items()))}, fh, indent=1)
        fh.write("\n")
