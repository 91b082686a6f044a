"""What the readers return: curves with their provenance (which path, subpath and segment they come from).

A :class:`Drawing` is a sequence of :class:`PathCurve` records in document order (path, then segment). The
numbering is the contract of ``certify arrange --json`` (``{"curves": [{"id": i, "path": p, "segment": j,
"degree": n}], ...}``): ``id`` is the position in the drawing, ``path`` the index of the source path (an SVG
shape element, a glyph contour, a NURBS curve, a curve of a JSON file), ``segment`` the index of the segment
within that path, counted across its subpaths. Consecutive segments of one subpath share an endpoint, and so
do the last and the first of a closed subpath: :meth:`Drawing.joins` lists these pairs, so that a shared
endpoint can be told apart from a crossing.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from flint import fmpq

from ..curve import RationalBezier


@dataclass(frozen=True)
class PathCurve:
    """One curve of a drawing and where it comes from.

    ``path``: index of the source path in document order; ``subpath``: index of the subpath within it (an SVG
    ``M`` starts a new one; a glyph contour is one path with one subpath); ``segment``: index of the segment
    within the path (across subpaths); ``closed``: the subpath is closed (``Z``, a polygon, a glyph contour);
    ``error``: an upper bound on the Hausdorff distance between ``curve`` and the geometry the source
    describes — 0 when the curve is exact, which it is unless the source holds irrational data (an arc or a
    rotation whose cosine is irrational, see :mod:`certify.io.svg`); ``element``: index of the source element
    (SVG element, glyph of a text, ...), ``name``: its label (SVG ``id``, glyph name, ...); ``span``: for a
    piece of a NURBS curve, its knot interval (u_k, u_{k+1}) (the piece's t in [0, 1] is u = u_k + t (u_{k+1} - u_k)).
    """

    curve: RationalBezier
    path: int
    segment: int
    subpath: int = 0
    closed: bool = False
    error: fmpq = field(default_factory=lambda: fmpq(0))
    element: int = 0
    name: str = ""
    span: tuple = ()

    @classmethod
    def _of(cls, curve, path, segment, subpath, closed, error, element, name, span=()) -> "PathCurve":
        """The same object as ``PathCurve(...)`` with every field given, without the frozen dataclass's
        setattr per field (readers make one per segment)."""
        out = object.__new__(cls)
        out.__dict__.update(curve=curve, path=path, segment=segment, subpath=subpath, closed=closed, error=error,
                            element=element, name=name, span=span)
        return out

    @property
    def degree(self) -> int:
        return self.curve.degree

    @property
    def exact(self) -> bool:
        return self.error == 0


class Drawing(Sequence):
    """An ordered collection of :class:`PathCurve` records (``drawing[i]`` is curve ``id = i``).

    ``source``: what was read (a file name); ``dropped``: segments of the source that carry no curve, as
    (path, segment, reason) — a zero-length segment, or an SVG arc whose endpoints coincide (which SVG
    draws as nothing)."""

    def __init__(self, items, source: str = "", dropped=()):
        self.items: tuple[PathCurve, ...] = tuple(items)
        self.source = source
        self.dropped: tuple = tuple(dropped)

    def __getitem__(self, i):
        return self.items[i]

    def __len__(self) -> int:
        return len(self.items)

    def __repr__(self) -> str:
        paths = len({it.path for it in self.items})
        approx = sum(1 for it in self.items if not it.exact)
        extra = f", {approx} approximate (error <= {float(self.error):.2g})" if approx else ""
        return f"<Drawing {self.source!r}: {len(self)} curves in {paths} paths{extra}>"

    @property
    def curves(self) -> list[RationalBezier]:
        return [it.curve for it in self.items]

    @property
    def error(self) -> fmpq:
        """The largest ``error`` of the curves (0 when every curve is exact)."""
        return max((it.error for it in self.items), default=fmpq(0))

    @property
    def exact(self) -> bool:
        return self.error == 0

    def joins(self) -> list[tuple[int, int]]:
        """Pairs (i, j) of curve ids where the end of curve i is the start of curve j because they are
        consecutive in one subpath (including the closing pair of a closed subpath). Checked exactly:
        a pair is listed only when the two endpoints are equal."""
        out = []
        groups: dict = {}
        for i, it in enumerate(self.items):
            groups.setdefault((it.element, it.path, it.subpath), []).append(i)
        for ids in groups.values():
            pairs = list(zip(ids, ids[1:]))
            if len(ids) > 1 and self.items[ids[0]].closed:
                pairs.append((ids[-1], ids[0]))
            elif len(ids) == 1 and self.items[ids[0]].closed:
                pairs.append((ids[0], ids[0]))
            for i, j in pairs:
                if self.items[i].curve.points[-1] == self.items[j].curve.points[0]:
                    out.append((i, j))
        return out

    def to_dict(self) -> dict:
        """``{"curves": [{"id", "path", "segment", "degree", "subpath", "closed", "exact", "error"}], "source"}``."""
        return {
            "source": self.source,
            "curves": [
                {"id": i, "path": it.path, "segment": it.segment, "degree": it.degree, "subpath": it.subpath,
                 "closed": it.closed, "exact": it.exact, "error": str(it.error)}
                for i, it in enumerate(self.items)
            ],
        }


def single(curves, source: str = "") -> Drawing:
    """A drawing of independent curves: curve k is path k, segment 0 (the numbering of a JSON file)."""
    return Drawing([PathCurve(c, path=k, segment=0, element=k) for k, c in enumerate(curves)], source)
