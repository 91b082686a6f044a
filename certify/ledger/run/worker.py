"""Isolated claim checking: every claim is parsed and checked in a worker process that is killed when the
claim passes its time limit, so nothing a claim does (a huge power, a deep nest, a solver that does not
return) can hold up the run.

The limit counts CPU seconds of the worker (read from ``/proc``; where there is none, wall seconds), so a
busy machine slows claims down without changing verdicts; a claim is also stopped after
:func:`wall_limit` seconds of wall time whatever it does.

Workers are long-lived (one per job, forked from a clean *forkserver* that has imported the engine once)
and replaced only when one is killed.  A run has two phases: every claim is first parsed in a worker
(bad input stops the run before any check, with the first error), then checked in dependency order,
preferably by the worker that parsed it (its parse cache holds the formulas).  While a claim runs, the
worker reports each method as it starts and finishes, so a claim stopped at its limit keeps what its
finished methods showed (a proof or a certified counterexample stands; otherwise ``open``, reason
``timeout``).

Workers ignore SIGINT and die with their parent (Linux ``PR_SET_PDEATHSIG``, and they do not keep the
forkserver alive), so an interrupted or killed run leaves no process behind; :class:`RunInterrupted`
carries the results so far.
"""
from __future__ import annotations

import multiprocessing
import os
import signal
import time
from dataclasses import dataclass, field
from multiprocessing.connection import wait

from ...errors import InvalidClaimError
from ..language.claims import Claim
from ..language.loader import dependencies, dependency_order
from ..options import WALL_FACTOR, Budget, LemmaInfo, Options, claim_limit
from ..results import ClaimResult
from .verdict import partial

#: seconds after a claim's limit before its worker is killed (a solver told to stop at the limit answers)
GRACE = 0.25
_TICK = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") and "SC_CLK_TCK" in os.sysconf_names else 100


def wall_limit(limit: float) -> float:
    """Wall seconds after which a claim is stopped even if its worker does not use CPU (e.g. it swaps)."""
    return WALL_FACTOR * limit + 10


def cpu_seconds(pid: int) -> float | None:
    """User + system CPU seconds of process ``pid`` (Linux ``/proc``), ``None`` if unavailable."""
    try:
        with open(f"/proc/{pid}/stat", "rb") as fh:
            fields = fh.read().rsplit(b")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / _TICK
    except (OSError, ValueError, IndexError):
        return None


class Interrupted(KeyboardInterrupt):
    """SIGINT / SIGTERM turned into an exception (``certify verify`` installs the handlers)."""

    def __init__(self, signum: int = signal.SIGINT):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


class RunInterrupted(Exception):
    """A run stopped by an interrupt: ``results`` holds every claim in input order — finished ones with their
    verdicts, the rest ``open`` with reason ``interrupted`` (was running) or ``not run``."""

    def __init__(self, results: list[ClaimResult], signum: int):
        super().__init__(f"interrupted by {signal.Signals(signum).name}")
        self.results = results
        self.signum = signum


# --- the worker side -------------------------------------------------------------------------------------

def _detach_from_parent() -> None:
    """Ignore SIGINT (the parent stops us), die when the parent dies, do not keep the forkserver alive."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    try:  # the forkserver exits when no client holds this pipe: only the main process should
        from multiprocessing import forkserver

        fs = forkserver._forkserver
        if fs._forkserver_alive_fd is not None:
            os.close(fs._forkserver_alive_fd)
            fs._forkserver_alive_fd = None
    except (AttributeError, OSError):
        pass
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    if os.getppid() == 1:  # the parent is already gone
        os._exit(1)


def serve(conn) -> None:
    """Worker loop: ``("validate", claim)`` -> ``("valid",)``; ``("verify", claim, lemmas, opts, deadline)`` ->
    ``("event", role, kind, payload)``... then ``("done", ClaimResult)`` (``limit`` in CPU seconds of this
    process); either may answer
    ``("invalid", message)`` (bad input) or ``("crash", message)`` (an engine error); ``None`` ends."""
    _detach_from_parent()
    from . import engine
    from ..language.loader import validate_claim

    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        if msg is None:
            return
        try:
            if msg[0] == "validate":
                validate_claim(msg[1])
                reply = ("valid",)
            else:
                _, claim, lemmas, opts, limit = msg
                budget = Budget(limit)
                r = engine.verify_claim(claim, lemmas, opts, budget,
                                        lambda role, kind, obj: conn.send(("event", role, kind, obj)))
                r.evidence["cpu_seconds"] = round(budget.used(), 4)
                _strip_claims(r)
                reply = ("done", r)
        except InvalidClaimError as exc:
            reply = ("invalid", str(exc))
        except RecursionError:
            reply = ("crash", "RecursionError: expression too deep")
        except Exception as exc:  # an engine bug or resource error: reported for this claim only
            reply = ("crash", f"{type(exc).__name__}: {exc}")
        try:
            conn.send(reply)
        except (EOFError, OSError):
            return
        except Exception as exc:  # e.g. a result that cannot be pickled
            conn.send(("crash", f"cannot send the result: {type(exc).__name__}: {exc}"))


def _strip_claims(r: ClaimResult) -> None:
    """The parent has the claims: do not send them back."""
    r.claim = None
    for sub in (r.correction, r.condition):
        if sub is not None:
            sub.claim = None


def _attach_claims(r: ClaimResult, c: Claim) -> None:
    r.claim = c
    if r.correction is not None:
        r.correction.claim = c.correction
    if r.condition is not None:
        r.condition.claim = c.condition


# --- the parent side -------------------------------------------------------------------------------------

def _context():
    try:
        ctx = multiprocessing.get_context("forkserver")
        ctx.set_forkserver_preload(["certify.ledger.run.engine"])
    except ValueError:  # no forkserver on this platform
        ctx = multiprocessing.get_context("spawn")
    return ctx


@dataclass
class _Job:
    kind: str  # "validate" | "verify"
    claim: Claim
    limit: float  # CPU seconds (wall seconds where the worker's CPU time cannot be read)
    started: float = field(default_factory=time.monotonic)
    cpu0: float | None = None  # the worker's CPU seconds when the job was sent
    events: list = field(default_factory=list)  # (role, MethodResult) of finished methods
    running: tuple[str, str] | None = None  # (role, method) being run

    def over(self, cpu: float | None, now: float) -> bool:
        """Past the limit (and the grace) in CPU time, or past the wall-time backstop."""
        if now - self.started >= wall_limit(self.limit):
            return True
        if self.cpu0 is None or cpu is None:
            return now - self.started >= self.limit + GRACE
        return cpu - self.cpu0 >= self.limit + GRACE

    def earliest(self, cpu: float | None, now: float) -> float:
        """Wall seconds until the job could be over (CPU time grows at most as fast as wall time)."""
        wall_left = wall_limit(self.limit) - (now - self.started)
        if self.cpu0 is None or cpu is None:
            return min(wall_left, self.limit + GRACE - (now - self.started))
        return min(wall_left, self.limit + GRACE - (cpu - self.cpu0))


class _Worker:
    def __init__(self, ctx, number: int):
        self.conn, child = ctx.Pipe(duplex=True)
        self.proc = ctx.Process(target=serve, args=(child,), name=f"certify-verify-{number}", daemon=True)
        self.proc.start()
        child.close()
        self.job: _Job | None = None
        self.parsed: set[str] = set()  # ids of claims whose formulas are in this worker's parse cache

    def send(self, job: _Job, message: tuple) -> bool:
        """Start ``job``; ``False`` if the worker is gone (it is then to be dropped and the job retried)."""
        job.cpu0 = cpu_seconds(self.proc.pid)
        job.started = time.monotonic()
        try:
            self.conn.send(message)
        except (BrokenPipeError, ConnectionResetError, EOFError):
            return False
        self.job = job
        return True

    def cpu(self) -> float | None:
        return cpu_seconds(self.proc.pid)

    def kill(self) -> None:
        if self.proc.is_alive():
            self.proc.kill()
        self.proc.join(5)
        self.conn.close()


class _Pool:
    """Long-lived workers; a killed or dead worker is replaced on demand."""

    def __init__(self, size: int):
        self.ctx = _context()
        self.size = size
        self.count = 0
        self.workers: list[_Worker] = []

    def idle(self) -> list[_Worker]:
        while len(self.workers) < self.size:
            self.count += 1
            self.workers.append(_Worker(self.ctx, self.count))
        return [w for w in self.workers if w.job is None]

    def busy(self) -> list[_Worker]:
        return [w for w in self.workers if w.job is not None]

    def drop(self, w: _Worker) -> None:
        w.kill()
        self.workers.remove(w)

    def wait(self) -> list[tuple[_Job, tuple, _Worker]]:
        """Block until a job finishes (a reply, a death or its deadline); return ``(job, outcome, worker)``."""
        busy = self.busy()
        if not busy:
            return []
        handles = {}
        for w in busy:
            handles[w.conn] = w
            handles[w.proc.sentinel] = w
        now = time.monotonic()
        until = min(w.job.earliest(w.cpu(), now) for w in busy)
        ready = wait(list(handles), timeout=max(0.02, until))
        out = []
        for w in dict.fromkeys(handles[h] for h in ready):
            outcome = self._read(w)
            if outcome is not None:
                out.append((w.job, outcome, w))
        now = time.monotonic()
        for w in busy:
            if w.job is not None and all(w is not o[2] for o in out):
                cpu = w.cpu()
                if w.job.over(cpu, now):
                    used = None if cpu is None or w.job.cpu0 is None else round(cpu - w.job.cpu0, 3)
                    out.append((w.job, ("timeout", used), w))
        for job, outcome, w in out:
            if outcome[0] in ("timeout", "died"):
                self.drop(w)
            else:
                w.job = None
        return out

    def _read(self, w: _Worker) -> tuple | None:
        """Drain the worker's messages; the final outcome of its job, or ``None`` if it is still running."""
        job = w.job
        try:
            while w.conn.poll():
                msg = w.conn.recv()
                if msg[0] == "event":
                    _, role, kind, obj = msg
                    if kind == "start":
                        job.running = (role, obj)
                    else:
                        job.events.append((role, obj))
                        job.running = None
                else:
                    return msg
        except (EOFError, OSError):
            pass
        if not w.proc.is_alive():
            w.proc.join(1)
            code = w.proc.exitcode
            how = f"killed by {signal.Signals(-code).name}" if code is not None and code < 0 else f"exit {code}"
            return ("died", how)
        return None

    def close(self) -> None:
        for w in self.workers:
            if w.job is None:
                try:
                    w.conn.send(None)
                except (OSError, ValueError):
                    pass
        deadline = time.monotonic() + 2.0
        for w in self.workers:
            if w.job is None:
                w.proc.join(max(0.0, deadline - time.monotonic()))
            w.kill()
        self.workers = []


def _outcome_result(job: _Job, outcome: tuple) -> ClaimResult:
    """The result of a verify job that did not answer ``done``."""
    seconds = time.monotonic() - job.started
    kind = outcome[0]
    if kind == "timeout":
        during = f"{job.running[1]}" if job.running else ("parsing" if job.kind == "validate" else "engine")
        return partial(job.claim, job.events, job.running, seconds, "timeout", limit=job.limit, during=during,
                       cpu_seconds=outcome[1])
    if kind == "died":
        return partial(job.claim, job.events, job.running, seconds, "worker died", exit=outcome[1])
    r = partial(job.claim, job.events, job.running, seconds, "error", error=outcome[1])
    r.errors.append(f"engine: {outcome[1]}")
    return r


def _lemma_info(c: Claim, done: dict, by_id: dict) -> dict[str, LemmaInfo]:
    return {u: LemmaInfo(done[u].verdict, by_id[u]) for u in dependencies(c) if u in done}


def _in_process(claims: list[Claim], opts: Options, progress) -> list[ClaimResult]:
    from .engine import verify_claim

    by_id = {c.id: c for c in claims}
    done: dict[str, ClaimResult] = {}
    for c in dependency_order(claims):
        done[c.id] = verify_claim(c, _lemma_info(c, done, by_id), opts)
        if progress:
            progress(done[c.id])
    return [done[c.id] for c in claims]


def run_claims(claims: list[Claim], opts: Options, jobs: int = 1, progress=None,
               isolate: bool = True, on_parsed=None) -> list[ClaimResult]:
    """Parse and check ``claims`` in ``jobs`` worker processes (see the module docstring); results in input
    order.  ``progress(result)`` is called as each claim finishes, ``on_parsed(n, seconds)`` after the parsing
    phase.  Bad input raises :class:`InvalidClaimError`; an interrupt raises :class:`RunInterrupted`."""
    if not claims:
        return []
    if not isolate:
        return _in_process(claims, opts, progress)
    ordered = dependency_order(claims)
    by_id = {c.id: c for c in claims}
    done: dict[str, ClaimResult] = {}
    pool = _Pool(max(1, min(jobs, len(claims))))
    try:
        try:
            t0 = time.monotonic()
            _validate_all(pool, ordered, opts, done, progress)
            if on_parsed:
                on_parsed(len(ordered), time.monotonic() - t0)
            _verify_all(pool, ordered, opts, done, by_id, progress)
        except KeyboardInterrupt as exc:
            signum = getattr(exc, "signum", signal.SIGINT)
            running = {w.job.claim.id: w.job for w in pool.busy() if w.job.kind == "verify"}
            for w in list(pool.workers):
                pool.drop(w)
            out = []
            for c in claims:
                if c.id in done:
                    out.append(done[c.id])
                elif c.id in running:
                    j = running[c.id]
                    out.append(partial(c, j.events, j.running, time.monotonic() - j.started, "interrupted"))
                else:
                    out.append(partial(c, [], None, 0.0, "not run"))
            raise RunInterrupted(out, signum) from None
    finally:
        pool.close()
    return [done[c.id] for c in claims]


def _validate_all(pool: _Pool, ordered: list[Claim], opts: Options, done: dict, progress) -> None:
    """Phase 1: parse every claim in a worker; the first bad claim (in file order among those reported)
    raises.  A claim whose parsing passes its limit is final: ``open``, reason ``timeout``."""
    queue = list(ordered)
    invalid: list[tuple[int, str]] = []
    index = {c.id: k for k, c in enumerate(ordered)}
    while (queue and not invalid) or pool.busy():
        if not invalid:
            for w in pool.idle():
                if not queue:
                    break
                c = queue.pop(0)
                if not w.send(_Job("validate", c, claim_limit(c, opts)), ("validate", c)):
                    pool.drop(w)
                    queue.insert(0, c)
        for job, outcome, w in pool.wait():
            if outcome[0] == "valid":
                w.parsed.add(job.claim.id)
            elif outcome[0] == "invalid":
                invalid.append((index[job.claim.id], outcome[1]))
            else:
                r = _outcome_result(job, outcome)
                done[job.claim.id] = r
                if progress:
                    progress(r)
    if invalid:
        raise InvalidClaimError(min(invalid)[1])


def _verify_all(pool: _Pool, ordered: list[Claim], opts: Options, done: dict, by_id: dict, progress) -> None:
    """Phase 2: check the claims in dependency order, each as soon as the claims it uses are decided."""
    pending = [c for c in ordered if c.id not in done]
    while pending or pool.busy():
        ready = [c for c in pending if all(u in done or u not in by_id for u in dependencies(c))]
        for w in pool.idle():
            if not ready:
                break
            c = next((x for x in ready if x.id in w.parsed), ready[0])
            job = _Job("verify", c, claim_limit(c, opts))
            if not w.send(job, ("verify", c, _lemma_info(c, done, by_id), opts, job.limit)):
                pool.drop(w)
                continue
            ready.remove(c)
            pending.remove(c)
        if not pool.busy():
            break
        for job, outcome, w in pool.wait():
            if outcome[0] == "done":
                r = outcome[1]
                _attach_claims(r, job.claim)
            elif outcome[0] == "invalid":
                raise InvalidClaimError(outcome[1])
            else:
                r = _outcome_result(job, outcome)
            done[job.claim.id] = r
            if progress:
                progress(r)


def shutdown() -> None:
    """Stop the forkserver now (it would exit with this process anyway); call at the end of a command."""
    try:
        from multiprocessing import forkserver

        forkserver._forkserver._stop()
    except (AttributeError, OSError, ChildProcessError):
        pass


def verify_all(claims: list[Claim], opts: Options | None = None, jobs: int = 1, progress=None,
               isolate: bool = True) -> list[ClaimResult]:
    """Check ``claims`` in dependency order; results keep the input order.

    ``isolate`` (default): in ``jobs`` worker processes, each claim killed at its time limit (verdict
    ``open``, reason ``timeout``); ``isolate=False``: in this process, one claim after the other."""
    return run_claims(claims, opts or Options(), jobs=jobs, progress=progress, isolate=isolate)
