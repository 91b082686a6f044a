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
* ``loop`` — a polynomial cubic's self-intersections in closed form (no loop, or its one double point),
  exactly; what it does not settle goes to ``selfx``'s general path.
* ``selfx`` — one curve: cut into injective pieces at exact rational parameters, the pieces intersected
  pairwise, the trivial shared ends of consecutive pieces dropped only by proof.
* ``pairs`` — two curves, with the joins of consecutive contour segments proved.
* ``pieces`` — pieces, the intersect call on a pair of pieces, mapping back, ownership of the cuts.
* ``screen`` — the curves of a job as float arrays and the vectorised float screens (hulls apart, hulls
  meeting, injective segments, joins proved with h = 1), each a proof of what the exact step would find.
* ``floatpairs`` — the batched narrow phase: the candidate pairs of polynomial quadratics and cubics decided by
  one C call (:mod:`certify.intersection.batch`: apart, crossings proved in floats, undecided), with exactly
  the per-pair path's records; only undecided pairs become tasks.
* ``job`` — one arrange job: candidate pairs streamed in chunks, screened, the rest run as tasks here or
  on an executor, the ``max_crossings`` limit and the progress.
* ``tasks`` — the narrow phase as picklable batches for any ``concurrent.futures.Executor``.
* ``result`` — :class:`Arrangement`, :class:`CurveIntersection`, :class:`CurveOverlap` (all pickle).
"""
from __future__ import annotations

import time
from collections.abc import Iterable

from ..curve import RationalBezier
from ..errors import InvalidCurveError
from .broad import brute_pairs, strtree_pairs, sweep_pairs
from .pairs import END_START, START_END
from .result import Arrangement, CurveIntersection, CurveOverlap

__all__ = ["arrange", "Arrangement", "CurveIntersection", "CurveOverlap", "BROAD_PHASES"]

BROAD_PHASES = {"sweep": sweep_pairs, "strtree": strtree_pairs, "all": brute_pairs}


def _check_curves(curves) -> list:
    from ..intersection.validate import planar_curve

    if isinstance(curves, (str, bytes)) or not isinstance(curves, Iterable):
        raise InvalidCurveError(f"curves must be a list of curves, got {type(curves).__name__}")
    out = list(curves)
    for i, c in enumerate(out):
        if type(c) is RationalBezier:  # the common case, checked as planar_curve does
            pts = c.points
            p0 = pts[0]
            if len(p0) == 2 and pts.count(p0) != len(pts):
                continue
        out[i] = planar_curve(c, f"#{i}")
    return out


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


def find_joins(curves: list, contours=None, joins=None, checked=()) -> tuple[dict, int]:
    """The joins: for each (i, j) — curve i followed by curve j in a contour (from ``contours``, see
    :func:`_join_pairs`, and from ``joins``, explicit (i, j) pairs) — whose end and start points are
    *exactly* equal, the pair (min, max) gets END_START (a(1) = b(0)) or START_END (a(0) = b(1)); a
    one-segment closed contour gets the key (i, i) -> {"closed"}. Returns (joins, number of consecutive
    pairs whose points are not exactly equal). ``checked``: pairs (i, j) of curve numbers already checked to
    be such joins of these very curve objects (a Drawing's :meth:`joins`), taken as they are."""
    out: dict = {}
    inexact = 0
    n = len(curves)
    for i, j in checked:
        _add_join(out, i, j)
    steps = _join_pairs(contours)
    for pair in joins or ():
        if isinstance(pair, (str, bytes)) or not isinstance(pair, Iterable) or len(tuple(pair)) != 2:
            raise InvalidCurveError(f"a join must be a pair (i, j) of curve numbers, got {pair!r}")
        steps.append(tuple(pair))
    for i, j in steps:
        if type(i) is not int or type(j) is not int or not (0 <= i < n and 0 <= j < n):
            for k in (i, j):
                if isinstance(k, bool) or not isinstance(k, int) or not 0 <= k < n:
                    raise InvalidCurveError(f"join ({i!r}, {j!r}): {k!r} is not a curve number (0..{n - 1})")
        if curves[i].points[-1] != curves[j].points[0]:
            inexact += 1
            continue
        _add_join(out, i, j)
    return out, inexact


def _add_join(out: dict, i: int, j: int) -> None:
    """Record that curve i ends where curve j starts (exactly): under (min, max), its kind."""
    if i == j:
        out[(i, i)] = {"closed"}
    elif i < j:
        out.setdefault((i, j), set()).add(END_START)
    else:
        out.setdefault((j, i), set()).add(START_END)


def _from_drawing(curves, joins, labels):
    """A reader's Drawing (``certify.io``: records with .curve, .path, .segment and ``joins()``) gives
    the curves, their labels and its joins, which :meth:`certify.io.Drawing.joins` checked (returned apart
    from the caller's ``joins``, which :func:`find_joins` checks)."""
    if hasattr(curves, "joins") and hasattr(curves, "items") and hasattr(curves, "curves"):
        drawing = curves
        if labels is None:
            labels = [(it.path, it.segment) for it in drawing.items]
        return list(drawing.curves), joins, labels, getattr(drawing, "error", 0), list(drawing.joins())
    return curves, joins, labels, 0, []


def _sorted(states: list) -> list:
    """Record states in the order of :func:`.result.state_key`; the exact key only within runs of one
    pair of curves (most pairs have one record)."""
    states.sort(key=lambda st: (st[0], st[1]))
    out, k = [], 0
    while k < len(states):
        m = k + 1
        while m < len(states) and states[m][0] == states[k][0] and states[m][1] == states[k][1]:
            m += 1
        out += states[k:m] if m == k + 1 else _sorted_run(states[k:m])
        k = m
    return out


def _sorted_run(run: list) -> list:
    """The records of one pair of curves sorted by :func:`.result.state_key` (mid t, mid s, lower t, lower s):
    the same order, keyed by exact integers on the run's smallest binary exponent instead of rationals."""
    low = min(min(st[k][1], st[k][3]) for st in run for k in (2, 3))

    def key(st):
        (tm, te, tr, tf), (sm, se, sr, sf) = st[2], st[3]
        t, s = tm << (te - low), sm << (se - low)
        return t, s, t - (tr << (tf - low)), s - (sr << (sf - low))

    return sorted(run, key=key)


def _check_limit(max_crossings):
    if max_crossings is None:
        return None
    if isinstance(max_crossings, bool) or not isinstance(max_crossings, int) or max_crossings < 0:
        raise InvalidCurveError(f"max_crossings must be None or an integer >= 0, got {max_crossings!r}")
    return max_crossings


def arrange(curves, *, tol: float = 2.0 ** -40, executor=None, contours=None, joins=None, labels=None,
            progress=None, broad_phase: str = "sweep", max_crossings: int | None = None,
            screen: bool = True) -> Arrangement:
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
    * ``progress``: called as progress(done, total) as the work goes on (total: the self-intersection tasks
      plus the candidate pairs).
    * ``broad_phase``: "sweep" (default; streamed in chunks, memory O(curves + chunk)), "strtree" (needs
      shapely) or "all" (every pair; for checking).
    * ``max_crossings``: stop once this many intersection records other than joins are found; the result
      then has ``complete=False`` and ``reason`` (also ``stats["stopped"]``) says why; what was found is
      returned, each record certified as always. None (default): no limit.
    * ``screen``: settle the common cases by the float screens of :mod:`.screen` (hulls proved apart,
      injective segments, joins proved with h = 1), vectorised; False runs every pair through the exact
      per-pair path (the same answer, slower; for checking).

    Raises :class:`certify.InvalidCurveError` on bad curves, contours, tol or max_crossings.
    """
    from ..intersection.validate import check_tol
    from .job import Job

    t_wall = time.perf_counter()
    given, joins, labels, input_error, checked = _from_drawing(curves, joins, labels)
    curves = _check_curves(given)
    if checked and not all(a is b for a, b in zip(curves, given)):  # checked on other objects: check again
        joins, checked = list(joins or ()) + checked, []
    tol = check_tol(tol)
    limit = _check_limit(max_crossings)
    if broad_phase not in BROAD_PHASES:
        raise InvalidCurveError(f"unknown broad phase {broad_phase!r}; known: {', '.join(BROAD_PHASES)}")
    n = len(curves)
    if labels is None:
        labels = [(i, 0) for i in range(n)]
    elif len(labels) != n:
        raise InvalidCurveError(f"{len(labels)} labels for {n} curves")
    joins, inexact = find_joins(curves, contours, joins, checked)

    job = Job(curves, joins, tol, screen=screen, limit=limit, progress=progress)
    t_broad = time.perf_counter()
    boxes = job.boxes()
    chunks, n_candidates = job.candidates(boxes, broad_phase)
    broad_seconds = time.perf_counter() - t_broad
    job.run(chunks, n_candidates, executor)

    job.records = _sorted(job.records)
    shared: dict = {}  # joins share their t, s balls and their points' balls
    records = [CurveIntersection.from_state(r, shared) for r in job.records]
    overlaps = [CurveOverlap.from_state(o) for o in job.overlaps]
    overlaps.sort(key=lambda o: (o.a, o.b, float(o.t_lo.mid()), float(o.s_lo.mid())))
    counters = job.counters
    n_joins = sum(len(v) for v in joins.values())
    stats = {
        "curves": n,
        "all_pairs": n * (n - 1) // 2,
        "candidate_pairs": n_candidates,
        "broad_phase": broad_phase,
        "broad_seconds": broad_seconds + job.broad_seconds,
        "self_tasks": job.self_tasks,
        "self_closed_form": counters["closed_form"],
        "pieces": counters["pieces"],
        "intersect_calls": counters["intersect_calls"],
        "hulls_disjoint": counters["hulls_disjoint"],
        "screened": dict(job.screened),
        "joins": n_joins,
        "joins_proved": counters["joins_proved"],
        "joins_not_exact": inexact,
        "unique": sum(1 for x in records if x.status == "unique"),
        "clusters": sum(1 for x in records if x.status == "cluster"),
        "overlaps": len(overlaps),
        "widest_cluster": max((2 * float(max(x.t.rad(), x.s.rad())) for x in records if x.status == "cluster"),
                              default=0.0),
        "tol": tol,
        "batches": job.batches if executor is not None else 0,
        "executor": "sequential" if executor is None else type(executor).__name__,
        "task_cpu_seconds": counters["cpu_seconds"],
        "seconds": time.perf_counter() - t_wall,
    }
    if job.reason is not None:
        stats["stopped"] = job.reason
    if input_error:  # the reader approximated irrational data: the boxes are for the curves it returned
        stats["input_error"] = str(input_error)
    return Arrangement(curves=curves, intersections=records, overlaps=overlaps, complete=job.complete,
                       stats=stats, labels=[tuple(x) for x in labels], reason=job.reason)
