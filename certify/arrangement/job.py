"""One :func:`certify.arrange` job: candidate pairs streamed from the broad phase, the float screens
(:mod:`.screen`) applied to each chunk at once, what is left run as tasks (:mod:`.tasks`) here or on an
executor, with a limit on the records found and a progress callback.

Memory is O(curves + chunk + records): the candidate pairs are never all held at once (the sweep is
streamed, :func:`.broad.sweep_chunks`), and at most :data:`IN_FLIGHT` batches wait on an executor.
A job stopped by its limit is marked incomplete with its reason; everything it returns is certified.
"""
from __future__ import annotations

import time

import numpy as np

from . import selfx
from .broad import SMALL, control_box, sweep_chunks, sweep_small
from .floatpairs import FloatPairs
from .screen import CurveArrays, SmallScreens, apart, hulls_meet, joins_h1, monotone, no_loop
from .tasks import join_records, make_batches, run_batch, run_task

CHUNK = 1 << 18  # x-overlapping pairs examined per chunk of the sweep
SELF_CHUNK = 4096  # self-intersection tasks per chunk
SCREEN = 8192  # candidate pairs screened at once (temporaries of a few MB)
IN_FLIGHT = 64  # batches submitted to an executor and not yet collected
BATCH = 64  # at most this many tasks per batch
FAST = True  # the fast paths: plain-Python sweep of small jobs, C screens (same answers; False: numpy throughout)
FLOAT_BATCH = True  # pairs decided by the batched float search (.floatpairs; same answers; False: per pair)


class Job:
    def __init__(self, curves, joins: dict, tol: float, *, screen: bool, limit, progress, small: bool | None = None):
        self.curves, self.joins, self.tol = curves, joins, tol
        self.small = FAST if small is None else small
        self.limit, self.progress = limit, progress
        self.arrays = CurveArrays(curves) if screen else None
        # with a limit the tasks stop one by one; the batch would record a whole chunk's crossings at once
        self.floats = FloatPairs(curves, tol, self.arrays) if screen and FLOAT_BATCH and limit is None else None
        self.records: list = []
        self.overlaps: list = []
        self.complete = True
        self.reason: str | None = None
        self.counters = {"intersect_calls": 0, "pieces": 0, "joins_proved": 0, "hulls_disjoint": 0,
                         "closed_form": 0, "cpu_seconds": 0.0}
        self.screened = {"apart": 0, "injective": 0, "no_loop": 0, "joins": 0, "hulls_meet": 0, "float_apart": 0,
                         "float_crossings": 0}
        self.found = 0  # records other than joins
        self.done = self.total = 0
        self.batches = 0
        self.broad_seconds = 0.0
        self.self_tasks = 0
        self._next_report = 0
        self._points: dict = {}
        n = len(curves)
        keys = [i * n + j for (i, j) in joins if i != j]
        self._join_keys = np.array(sorted(keys), dtype=np.int64)
        self._join_set = set(keys)
        self._small_screens = None

    def _small(self):
        """The C screens (:class:`.screen.SmallScreens`: for a glyph numpy's per-call cost dominates, and on a
        large job the C loop is faster too), else None (the array screens)."""
        if self._small_screens is None:
            use = self.small and self.arrays is not None and SmallScreens.available()
            self._small_screens = SmallScreens(self.arrays) if use else False
        return self._small_screens or None

    # -- the broad phase ---------------------------------------------------------------------------
    def boxes(self) -> list:
        """The certified control box of every curve (:func:`.broad.control_box`; for curves whose
        coordinates the floats hold exactly, the min / max of the arrays, the same floats)."""
        ca = self.arrays
        if ca is None:
            return [control_box(c) for c in self.curves]
        with np.errstate(invalid="ignore"):
            arr = np.column_stack([ca.xm.min(axis=1), ca.ym.min(axis=1), ca.xm.max(axis=1), ca.ym.max(axis=1)])
        out = arr.tolist()
        for i in np.flatnonzero(~ca.exact).tolist():
            out[i] = control_box(self.curves[i])
        return out

    def candidates(self, boxes, broad_phase: str):
        """(an iterable of chunks (a, b) of candidate pairs, their number)."""
        from . import BROAD_PHASES

        if broad_phase != "sweep":
            pairs = BROAD_PHASES[broad_phase](boxes)
            if not pairs:
                return [], 0
            arr = np.array(pairs, dtype=np.int64).reshape(-1, 2)
            return [(arr[:, 0], arr[:, 1])], len(arr)
        if self.small and len(boxes) <= SMALL and not any(v != v for b in boxes for v in b):
            pairs = sweep_small(boxes)
            if not pairs:
                return [], 0
            a, b = zip(*pairs)
            return [(np.array(a, dtype=np.int64), np.array(b, dtype=np.int64))], len(pairs)
        arr = np.asarray(boxes, dtype=float).reshape(-1, 4)
        first = list(_take(sweep_chunks(arr, CHUNK), 4))
        if len(first) < 4:  # small jobs: held at once
            return first, sum(len(a) for a, _ in first)
        count = sum(len(a) for a, _ in sweep_chunks(arr, CHUNK))  # a counting pass, for progress and stats
        return sweep_chunks(arr, CHUNK), count

    # -- the narrow phase --------------------------------------------------------------------------
    def _self_tasks(self):
        curves, joins = self.curves, self.joins
        idx = np.array([i for i, c in enumerate(curves) if c.degree >= 2], dtype=np.int64)
        self.self_tasks = len(idx)
        closed = np.array([(int(i), int(i)) in joins for i in idx], dtype=bool)
        skip = np.zeros(len(idx), dtype=bool)
        if self.arrays is not None and len(idx):
            small = self._small()
            got = np.array(small.monotone(idx.tolist()), dtype=bool) if small else monotone(self.arrays, idx)
            skip = got & ~closed
            self.screened["injective"] += int(skip.sum())
            if selfx.CLOSED_FORM and len(self.curves) > SMALL:  # (a few curves: the exact closed form is cheaper)
                rest = np.flatnonzero(~skip & ~closed)
                free = np.zeros(len(idx), dtype=bool)
                free[rest] = no_loop(self.arrays, idx[rest])
                n_free = int(free.sum())
                self.screened["no_loop"] += n_free
                self.counters["closed_form"] += n_free  # what the exact closed form would have settled
                skip |= free
        n_skip = int(skip.sum())
        self.counters["pieces"] += n_skip  # the exact path keeps each as one piece
        self.done += n_skip
        rest = [("self", int(i), bool(c)) for i, c in zip(idx[~skip], closed[~skip])]
        for k in range(0, len(rest), SELF_CHUNK):
            yield rest[k:k + SELF_CHUNK]

    def _pair_tasks(self, a: np.ndarray, b: np.ndarray) -> list:
        n = len(self.curves)
        if self.small and len(a) <= SMALL * 4:
            keys = self._join_set
            is_join = np.array([i * n + j in keys for i, j in zip(a.tolist(), b.tolist())], dtype=bool)
        elif len(self._join_keys):
            is_join = np.isin(a * n + b, self._join_keys)
        else:
            is_join = np.zeros(len(a), dtype=bool)
        pa, pb = a[~is_join], b[~is_join]
        small = self._small()
        if self.arrays is not None and len(pa):
            sep = np.array(small.apart(pa.tolist(), pb.tolist()), dtype=bool) if small else apart(self.arrays, pa, pb)
            k = int(sep.sum())
            self.screened["apart"] += k
            self.counters["hulls_disjoint"] += k
            self.done += k
            pa, pb = pa[~sep], pb[~sep]
            if self.floats is not None and len(pa):
                rest, recs, n_apart, n_cross = self.floats.settle(pa, pb)
                self.records += recs
                self.found += len(recs)
                self.screened["float_apart"] += n_apart
                self.screened["float_crossings"] += n_cross
                self.done += n_apart + n_cross
                pa, pb = pa[rest], pb[rest]
            meet = hulls_meet(self.arrays, pa, pb)
            self.screened["hulls_meet"] += int(meet.sum())
            tasks = [("pair", i, j, (), m) for i, j, m in zip(pa.tolist(), pb.tolist(), meet.tolist())]
        else:
            tasks = [("pair", i, j, ()) for i, j in zip(pa.tolist(), pb.tolist())]
        ja, jb = a[is_join], b[is_join]
        if len(ja):
            ja, jb = ja.tolist(), jb.tolist()
            if self.arrays is None:
                proved = [False] * len(ja)
            else:
                proved = small.joins_h1(ja, jb) if small else joins_h1(self.arrays, np.array(ja), np.array(jb)).tolist()
            records, curves, joins, points = self.records, self.curves, self.joins, self._points
            ends = self.arrays.end_states() if self.arrays is not None else None
            n_proved = n_kinds = 0
            for i, j, ok in zip(ja, jb, proved):
                kinds = tuple(sorted(joins[(i, j)]))
                if ok:
                    records += join_records(i, j, kinds, curves[i], points, ends[i] if ends else None)
                    n_kinds += len(kinds)
                    n_proved += 1
                else:
                    tasks.append(("pair", i, j, kinds))
            self.counters["joins_proved"] += n_kinds
            self.screened["joins"] += n_proved
            self.done += n_proved
        return tasks

    def _task_lists(self, chunks):
        yield from self._self_tasks()
        for a, b in chunks:
            a, b = np.asarray(a, dtype=np.int64), np.asarray(b, dtype=np.int64)
            for k in range(0, len(a), SCREEN):  # the screens' temporaries stay small
                t0 = time.perf_counter()
                tasks = self._pair_tasks(a[k:k + SCREEN], b[k:k + SCREEN])
                self.broad_seconds += time.perf_counter() - t0
                self._report()
                yield tasks

    def _add(self, result) -> None:
        recs, ovs, ok, cnt = result
        self.records += recs
        self.overlaps += ovs
        self.complete &= ok
        self.found += sum(1 for r in recs if not r[7])
        for key in ("intersect_calls", "pieces", "joins_proved", "hulls_disjoint", "closed_form"):
            self.counters[key] += cnt.get(key, 0)
        self.counters["cpu_seconds"] += cnt.get("cpu_seconds", 0.0)

    def _full(self) -> bool:
        return self.limit is not None and self.found >= self.limit

    def _stop(self) -> None:
        self.complete = False
        self.reason = (f"stopped at max_crossings = {self.limit}: {self.found} intersection(s) found, "
                       f"{self.total - self.done} of {self.total} tasks not run")

    def _report(self, force: bool = False) -> None:
        if self.progress and (force or self.done >= self._next_report):
            self.progress(self.done, self.total)
            self._next_report = self.done + max(1, self.total // 200)

    def run(self, chunks, n_candidates: int, executor=None) -> None:
        self.total = sum(1 for c in self.curves if c.degree >= 2) + n_candidates
        lists = self._task_lists(chunks)
        if executor is None:
            self._run_here(lists)
        else:
            self._run_on(lists, executor)
        if self.reason is None and self._full() and self.done < self.total:
            self._stop()
        self._report(force=True)

    def _run_here(self, lists) -> None:
        table = dict(enumerate(self.curves))
        cache: dict = {}
        for tasks in lists:
            for task in tasks:
                if self._full():
                    self._stop()
                    return
                self._add(run_task(self.tol, table, task, cache))
                self.done += 1
                self._report()

    def _run_on(self, lists, executor) -> None:
        from concurrent.futures import FIRST_COMPLETED, wait

        pending: dict = {}

        def collect(block: bool) -> None:
            if not pending:
                return
            done, _ = wait(list(pending), return_when=FIRST_COMPLETED, timeout=None if block else 0)
            for fut in done:
                size = pending.pop(fut)
                for res in fut.result():
                    self._add(res)
                self.done += size
                self._report()

        try:
            for tasks in lists:
                size = max(1, min(BATCH, -(-len(tasks) // 16)))
                for batch in make_batches(self.tol, self.curves, tasks, size):
                    while len(pending) >= IN_FLIGHT:
                        collect(True)
                    if self._full():
                        self._stop()
                        return
                    pending[executor.submit(run_batch, batch)] = len(batch[2])
                    self.batches += 1
                collect(False)
            while pending:
                collect(True)
        finally:
            for fut in pending:
                fut.cancel()


def _take(it, k: int):
    for _ in range(k):
        try:
            yield next(it)
        except StopIteration:
            return

