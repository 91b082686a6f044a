""":func:`flatten_many`: every curve of a drawing or a font flattened at one eps, joined into one polyline per
subpath (an SVG subpath, a glyph contour), as SVG fill reads them.

Each curve is flattened by :func:`certify.flatten` (the same pieces, the same certificate: every arc within
eps of its segment). Consecutive curves of one subpath share an endpoint exactly (the last control point of
one is the first of the next, checked exactly), so their polylines share that vertex and are joined there.
A subpath whose last point is its first point is *closed* — whether or not the source said ``z``, as SVG
fill closes every subpath — and its polyline ends on its first vertex. The joined polyline is within eps of
the subpath (the Hausdorff distance of a union is at most the largest of the parts).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

from ..curve import RationalBezier
from ..errors import CurveTypeError
from ..io.drawing import Drawing, PathCurve, single
from .core import check_eps, eps_text, flatten_curve
from .methods import SegmentLimit
from .result import Flattening, ball, rational_string
from ..kernel.decimals import decimal_string, decimal_up_within
from ..kernel.numbers import fmpq_to_fraction


@dataclass(eq=False)
class Polyline:
    """The polyline of one subpath: ``curves`` the ids (positions in the drawing) of its curves in order,
    ``closed`` (its last vertex is its first), ``path``, ``subpath``, ``element``, ``name`` from the
    drawing, ``flattenings`` those of its curves."""

    curves: tuple
    closed: bool
    path: int
    subpath: int
    element: int
    name: str
    flattenings: tuple = field(repr=False)

    @property
    def segments(self) -> int:
        return sum(f.segments for f in self.flattenings)

    @property
    def points(self) -> tuple:
        """The exact vertices (tuples of fmpq), a shared endpoint once."""
        out = list(self.flattenings[0].points)
        for f in self.flattenings[1:]:
            out.extend(f.points[1:])
        return tuple(out)

    def to_numpy(self):
        """The vertices as a float array (each coordinate the float nearest to the exact one), a shared
        endpoint once."""
        import numpy as np

        parts = [self.flattenings[0].to_numpy()] + [f.to_numpy()[1:] for f in self.flattenings[1:]]
        return np.concatenate(parts, axis=0)

    def to_dict(self) -> dict:
        return {"path": self.path, "subpath": self.subpath, "element": self.element, "name": self.name,
                "curves": list(self.curves), "closed": self.closed, "segments": self.segments,
                "points": [[rational_string(x) for x in p] for p in self.points]}


class FlattenedDrawing:
    """The answer of :func:`flatten_many`: ``polylines`` (one per subpath, :class:`Polyline`),
    ``flattenings`` (one :class:`Flattening` per curve, in drawing order), ``eps``, ``method``,
    ``criterion``, ``source``; ``segments`` in all; ``error_bounds`` = (lo, hi) with lo <= the largest
    deviation of any arc from its segment <= hi <= eps (certified); ``stats``."""

    def __init__(self, polylines, flattenings, eps, method, criterion, source, stats):
        self.polylines, self.flattenings = list(polylines), list(flattenings)
        self.eps, self.method, self.criterion, self.source, self.stats = eps, method, criterion, source, stats

    @property
    def segments(self) -> int:
        return sum(f.segments for f in self.flattenings)

    @property
    def error_bounds(self) -> tuple:
        bounds = [f.error_bounds for f in self.flattenings]
        return max(b[0] for b in bounds), max(b[1] for b in bounds)

    @property
    def error(self):
        return ball(*self.error_bounds)

    def to_numpy(self) -> list:
        """One float array of vertices per polyline."""
        return [p.to_numpy() for p in self.polylines]

    def to_dict(self) -> dict:
        """The ``certify flatten --json`` object of a drawing: exact rationals as "p/q" strings, ``error`` an
        outward interval ["lo", "hi"] with hi <= eps."""
        lo, hi = self.error_bounds
        return {"eps": rational_string(self.eps), "method": self.method, "criterion": self.criterion,
                "source": self.source, "curves": len(self.flattenings), "segments": self.segments,
                "polylines": [p.to_dict() for p in self.polylines],
                "error": [decimal_string(fmpq_to_fraction(lo), 20, up=False), decimal_up_within(hi, self.eps)],
                "stats": dict(self.stats)}

    def __len__(self) -> int:
        return len(self.polylines)

    def __repr__(self) -> str:
        closed = sum(p.closed for p in self.polylines)
        return (f"<FlattenedDrawing {self.source!r}: {len(self.flattenings)} curves, {len(self.polylines)} "
                f"polylines ({closed} closed), {self.segments} segments within eps = {rational_string(self.eps)}>")


def _drawing(curves) -> Drawing:
    if isinstance(curves, Drawing):
        return curves
    if isinstance(curves, RationalBezier):
        raise CurveTypeError("flatten_many takes a Drawing or a list of curves; for one curve use certify.flatten")
    items = list(curves)
    if all(isinstance(c, PathCurve) for c in items):
        return Drawing(items)
    if all(isinstance(c, RationalBezier) for c in items):
        return single(items)
    bad = next(c for c in items if not isinstance(c, (PathCurve, RationalBezier)))
    raise CurveTypeError(f"flatten_many: expected RationalBezier or PathCurve items, got {type(bad).__name__}")


def groups(drawing: Drawing) -> list[tuple[list[int], bool]]:
    """(curve ids, closed) per polyline: runs of consecutive curves of one subpath that share endpoints
    exactly; a run that is its whole subpath and ends where it starts is closed."""
    out = []
    by_sub: dict = {}
    for i, it in enumerate(drawing):
        by_sub.setdefault((it.element, it.path, it.subpath), []).append(i)
    for ids in by_sub.values():
        runs = [[ids[0]]]
        for i in ids[1:]:
            if drawing[runs[-1][-1]].curve.points[-1] == drawing[i].curve.points[0]:
                runs[-1].append(i)
            else:
                runs.append([i])
        whole = len(runs) == 1
        for run in runs:
            closed = whole and drawing[run[-1]].curve.points[-1] == drawing[run[0]].curve.points[0]
            out.append((run, closed))
    out.sort(key=lambda r: r[0][0])
    return out


def flatten_many(curves, eps, *, method: str = "greedy", criterion: str = "best", max_segments: int | None = None,
                 progress=None) -> FlattenedDrawing:
    """Flatten every curve of ``curves`` — a :class:`certify.io.Drawing` (what :func:`certify.io.read`
    returns for an SVG, a font text, a JSON file), a list of its :class:`~certify.io.PathCurve` records, or a
    list of :class:`certify.RationalBezier` (each then its own path) — within ``eps``, certified, and join
    them into one polyline per subpath (see the module docstring).

    ``method``, ``criterion``: as for :func:`certify.flatten` (one criterion for every curve: a criterion that
    cannot apply to one of them raises InvalidCurveError). ``max_segments``: a limit on the segments of the
    whole drawing (:class:`SegmentLimit`, raised before starting when the estimate exceeds it, or when the
    count does). ``progress``: a callable, called with the fraction of the curves done (0..1).

    Returns a :class:`FlattenedDrawing`; ``flattenings[i]`` equals ``certify.flatten(curve i, eps, ...)``.
    """
    drawing = _drawing(curves)
    text = eps_text(eps) if isinstance(eps, (str, float)) else None
    q = check_eps(eps)
    text = text or eps_text(q, q)
    start = time.thread_time()
    items = list(drawing)
    if max_segments is not None:
        _check_total(items, q, method, max_segments, text)
    flats: list[Flattening] = []
    used = 0
    total = len(items)
    for i, it in enumerate(items):
        step = None if progress is None else (lambda t, i=i: progress((i + t) / total))
        left = None if max_segments is None else max_segments - used
        try:
            f = flatten_curve(it.curve, q, method, criterion, max_segments=left, progress=step,
                              precheck=False, label=text)
        except SegmentLimit as exc:
            raise SegmentLimit(f"more than {max_segments:,} segments at eps = {text} (curve {i} of {total}); "
                               "raise the limit or eps", exc.estimate + used, max_segments) from None
        used += f.segments
        flats.append(f)
        if progress is not None:
            progress((i + 1) / total)
    polylines = [Polyline(tuple(ids), closed, items[ids[0]].path, items[ids[0]].subpath, items[ids[0]].element,
                          items[ids[0]].name, tuple(flats[j] for j in ids)) for ids, closed in groups(drawing)]
    stats = {"curves": total, "polylines": len(polylines), "closed": sum(p.closed for p in polylines),
             "seconds": time.thread_time() - start}
    return FlattenedDrawing(polylines, flats, q, method, criterion, drawing.source, stats)


def _check_total(items, eps, method: str, limit: int, text: str) -> None:
    from .budget import estimate
    from .prepared import prepare

    total = 0
    for it in items:
        prep = prepare(it.curve, eps)
        if it.curve.degree > 1 and prep.size > 0 and float(prep.eps) < 2.0 ** -60 * prep.size:
            return  # flatten_curve says why, with this curve
        total += estimate(prep, method, samples=32)
        if total > limit:
            raise SegmentLimit(f"eps = {text} needs about {total:,} segments or more (estimate), more than the "
                               f"limit of {limit:,}; raise the limit or eps", total, limit)
