"""Arrangements: every certified intersection among a set of planar rational Bezier curves.

:func:`arrange` finds all crossings and touchings between distinct curves, every self-intersection of each
curve (loops; a cusp as a cluster), the joins of consecutive contour segments, and coincident stretches,
each certified like :func:`certify.intersect` (whose boxes it returns, mapped to the whole curves).

Design (one job per module):

* ``broad`` — certified boxes (the control-point box contains a curve with positive weights), rounded
  outward, and the pairs of boxes that meet (sort and sweep; shapely's STRtree as the measured alternative).
  Only those pairs reach the narrow phase.
* ``monotone`` — the certified injectivity test: the Bernstein coefficients of the hodograph direction lie
  in an open half-plane.
* ``selfx`` — one curve: cut into injective pieces at exact rational parameters, the pieces intersected
  pairwise, the trivial shared ends of consecutive pieces dropped only by proof.
* ``pairs`` — two curves, with the joins of consecutive contour segments proved.
* ``pieces`` — pieces, the intersect call on a pair of pieces, mapping back, ownership of the cuts.
* ``tasks`` — the narrow phase as picklable batches for any ``concurrent.futures.Executor``.
* ``result`` — :class:`Arrangement`, :class:`CurveIntersection`, :class:`CurveOverlap` (all pickle).
"""
from __future__ import annotations

import math
import time
from collections.abc import Iterable

from ..errors import InvalidCurveError
from .broad import brute_pairs, control_box, strtree_pairs, sweep_pairs
from .pairs import END_START, START_END
from .result import Arrangement, CurveIntersection, CurveOverlap, sort_key
from .tasks import make_batches

__all__ = ["arrange", "Arrangement", "CurveIntersection", "CurveOverlap", "BROAD_PHASES"]

BROAD_PHASES = {"sweep": sweep_pairs, "strtree": strtree_pairs, "all": brute_pairs}


def _check_curves(curves) -> list:
    from ..intersection.validate import planar_curve

    if isinstance(curves, (str, bytes)) or not isinstance(curves, Iterable):
        raise InvalidCurveError(f"curves must be a list of curves, got {type(curves).__name__}")
    return [planar_curve(c, f"#{i}") for i, c in enumerate(curves)]


def _contour(item) -> tuple[list, bool]:
    if isinstance(item, dict):
        idx, closed = item.get("curves"), item.get("closed", False)
    elif isinstance(item, (tuple, list)) and len(item) == 2 and isinstance(item[1], bool):
        idx, closed = item
    else:
        idx, closed = item, False
    if isinstance(idx, (str, bytes)) or not isinstance(idx, Iterable):
        raise InvalidCurveError(f"a contour must list curve numbers, got {item!r}")
    return list(idx), bool(closed)


def _join_pairs(contours) -> list[tuple[int, int]]:
    """Consecutive (i, j) pairs of the contours (each a list of curve numbers in order, with a closed flag:
    a pair (indices, closed), a dict {"curves": [...], "closed": bool}, or a plain list meaning open)."""
    out = []
    for item in contours or ():
        idx, closed = _contour(item)
        out += list(zip(idx, idx[1:]))
        if closed and idx:
            out.append((idx[-1], idx[0]))
    return out


def find_joins(curves: list, contours=None, joins=None) -> tuple[dict, int]:
    """The joins: for each (i, j) — curve i followed by curve j in a contour (from ``contours``, see
    :func:`_join_pairs`, and from ``joins``, explicit (i, j) pairs) — whose end and start points are
    *exactly* equal, the pair (min, max) gets END_START (a(1) = b(0)) or START_END (a(0) = b(1)); a
    one-segment closed contour gets the key (i, i) -> {"closed"}. Returns (joins, number of consecutive
    pairs whose points are not exactly equal)."""
    out: dict = {}
    inexact = 0
    n = len(curves)
    steps = _join_pairs(contours)
    for pair in joins or ():
        if isinstance(pair, (str, bytes)) or not isinstance(pair, Iterable) or len(tuple(pair)) != 2:
            raise InvalidCurveError(f"a join must be a pair (i, j) of curve numbers, got {pair!r}")
        steps.append(tuple(pair))
    for i, j in steps:
        for k in (i, j):
            if isinstance(k, bool) or not isinstance(k, int) or not 0 <= k < n:
                raise InvalidCurveError(f"join ({i!r}, {j!r}): {k!r} is not a curve number (0..{n - 1})")
        if curves[i].points[-1] != curves[j].points[0]:
            inexact += 1
            continue
        if i == j:
            out[(i, i)] = {"closed"}
        elif i < j:
            out.setdefault((i, j), set()).add(END_START)
        else:
            out.setdefault((j, i), set()).add(START_END)
    return out, inexact


def _from_drawing(curves, joins, labels):
    """A reader's Drawing (``certify.io``: records with .curve, .path, .segment and ``joins()``) gives
    the curves, their joins and their labels."""
    if hasattr(curves, "joins") and hasattr(curves, "items") and hasattr(curves, "curves"):
        drawing = curves
        joins = list(joins or ()) + list(drawing.joins())
        if labels is None:
            labels = [(it.path, it.segment) for it in drawing.items]
        return list(drawing.curves), joins, labels, getattr(drawing, "error", 0)
    return curves, joins, labels, 0


def _batch_size(n_tasks: int, executor) -> int:
    """About 64 batches (so two to a few dozen workers stay busy), at most 64 tasks each."""
    return max(1, min(64, math.ceil(n_tasks / 64)))


def arrange(curves, *, tol: float = 2.0 ** -40, executor=None, contours=None, joins=None, labels=None,
            progress=None, broad_phase: str = "sweep") -> Arrangement:
    """Every intersection among ``curves`` (planar rational Bezier curves), certified complete.

    * Distinct curves i < j: every common point a_i(t) = a_j(s) lies in a returned box or overlap (t on i,
      s on j). Only pairs whose certified boxes meet are intersected (``stats["candidate_pairs"]`` against
      ``stats["all_pairs"]``).
    * One curve: every a_i(t) = a_i(s) with t < s (a loop's double point, a closed curve's ends); a cusp,
      where nothing is proved, as a ``cluster`` with t = s = an interval of width <= tol around it.
    * ``curves``: a list of curves, or a :class:`certify.io.Drawing` (what ``read_svg``, ``read_glyphs``,
      ``certify.io.read`` return), whose joins and (path, segment) labels are then used.
    * ``contours`` / ``joins``: segments that follow each other in a path or glyph contour — lists of curve
      numbers with a closed flag, or explicit pairs (i, j): curve i ends where curve j starts (see
      :func:`find_joins`). A shared end point that is exactly equal is reported once, with ``join=True``
      (t = 1 on one curve, s = 0 on the other), and proved to be the only intersection of the two near it
      when that is true (status unique).
    * ``tol``: as for :func:`certify.intersect` (parameter width of the smallest boxes).
    * ``executor``: any ``concurrent.futures.Executor`` (``ProcessPoolExecutor``, a Dask cluster's
      ``client.get_executor()``): the narrow phase runs there as batches of picklable tasks; the answer is the
      same, bit for bit, as the sequential one.
    * ``labels``: per curve its (path, segment) in the source document (default (i, 0)).
    * ``progress``: called as progress(done, total) as tasks finish.
    * ``broad_phase``: "sweep" (default), "strtree" (needs shapely) or "all" (every pair; for checking).

    Raises :class:`certify.InvalidCurveError` on bad curves, contours or tol.
    """
    from ..intersection.validate import check_tol

    t_wall = time.perf_counter()
    curves, joins, labels, input_error = _from_drawing(curves, joins, labels)
    curves = _check_curves(curves)
    tol = check_tol(tol)
    if broad_phase not in BROAD_PHASES:
        raise InvalidCurveError(f"unknown broad phase {broad_phase!r}; known: {', '.join(BROAD_PHASES)}")
    n = len(curves)
    if labels is None:
        labels = [(i, 0) for i in range(n)]
    elif len(labels) != n:
        raise InvalidCurveError(f"{len(labels)} labels for {n} curves")
    joins, inexact = find_joins(curves, contours, joins)

    t_broad = time.perf_counter()
    boxes = [control_box(c) for c in curves]
    candidates = BROAD_PHASES[broad_phase](boxes)
    broad_seconds = time.perf_counter() - t_broad

    # curve by curve: its self task, then its pairs with later curves (batches then share curves)
    by_first: dict = {}
    for i, j in candidates:
        by_first.setdefault(i, []).append(j)
    tasks = []
    for i in range(n):
        if curves[i].degree >= 2:
            tasks.append(("self", i, "closed" in joins.get((i, i), ())))
        tasks += [("pair", i, j, tuple(sorted(joins.get((i, j), ())))) for j in by_first.get(i, ())]
    if executor is None:
        batches = [(tol, None, tasks)]
        results = _run_here(tol, curves, tasks, progress)
    else:
        batches = make_batches(tol, curves, tasks, _batch_size(len(tasks), executor))
        results = _run(batches, executor, progress, len(tasks))

    records, overlaps, complete = [], [], True
    counters = {"intersect_calls": 0, "pieces": 0, "joins_proved": 0, "hulls_disjoint": 0}
    cpu = 0.0
    for recs, ovs, ok, cnt in results:
        records += [CurveIntersection.from_state(r) for r in recs]
        overlaps += [CurveOverlap.from_state(o) for o in ovs]
        complete &= ok
        for key in ("intersect_calls", "pieces", "joins_proved", "hulls_disjoint"):
            counters[key] += cnt.get(key, 0)
        cpu += cnt.get("cpu_seconds", 0.0)
    records.sort(key=sort_key)
    overlaps.sort(key=lambda o: (o.a, o.b, float(o.t_lo.mid()), float(o.s_lo.mid())))
    n_joins = sum(len(v) for v in joins.values())
    stats = {
        "curves": n,
        "all_pairs": n * (n - 1) // 2,
        "candidate_pairs": len(candidates),
        "broad_phase": broad_phase,
        "broad_seconds": broad_seconds,
        "self_tasks": sum(1 for t in tasks if t[0] == "self"),
        "pieces": counters["pieces"],
        "intersect_calls": counters["intersect_calls"],
        "hulls_disjoint": counters["hulls_disjoint"],
        "joins": n_joins,
        "joins_proved": counters["joins_proved"],
        "joins_not_exact": inexact,
        "unique": sum(1 for x in records if x.status == "unique"),
        "clusters": sum(1 for x in records if x.status == "cluster"),
        "overlaps": len(overlaps),
        "widest_cluster": max((2 * float(max(x.t.rad(), x.s.rad())) for x in records if x.status == "cluster"),
                              default=0.0),
        "tol": tol,
        "batches": len(batches) if executor is not None else 0,
        "executor": "sequential" if executor is None else type(executor).__name__,
        "task_cpu_seconds": cpu,
        "seconds": time.perf_counter() - t_wall,
    }
    if input_error:  # the reader approximated irrational data: the boxes are for the curves it returned
        stats["input_error"] = str(input_error)
    return Arrangement(curves=curves, intersections=records, overlaps=overlaps, complete=complete, stats=stats,
                       labels=[tuple(x) for x in labels])


def _run_here(tol: float, curves: list, tasks: list, progress) -> list:
    """The tasks in this process, one Hodograph cache for all of them."""
    from .tasks import run_task

    cache: dict = {}
    table = dict(enumerate(curves))
    out = []
    step = max(1, len(tasks) // 100)
    for k, task in enumerate(tasks, 1):
        out.append(run_task(tol, table, task, cache))
        if progress and (k % step == 0 or k == len(tasks)):
            progress(k, len(tasks))
    return out


def _run(batches: list, executor, progress, total: int) -> list:
    from concurrent.futures import as_completed

    from .tasks import run_batch

    out: list = []
    done = 0

    futures = {executor.submit(run_batch, b): k for k, b in enumerate(batches)}
    by_index: dict = {}
    for fut in as_completed(futures):
        k = futures[fut]
        by_index[k] = fut.result()
        done += len(batches[k][2])
        if progress:
            progress(done, total)
    for k in range(len(batches)):
        out += by_index[k]
    return out
