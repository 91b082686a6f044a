"""The answer of :func:`certify.intersect`: certified intersection boxes, exact overlaps, statistics."""
from __future__ import annotations

from dataclasses import dataclass, field
from math import inf, nextafter

from flint import arb, ctx

from ..kernel.balls import from_state, holding_precision, stable, state

UNIQUE = "unique"
CLUSTER = "cluster"


def float_hull(t: arb, s: arb) -> tuple[float, float, float, float]:
    """Floats (t_lo, t_hi, s_lo, s_hi) around the ball box t x s and around the box it becomes when
    pickled (:func:`stable`: a radius larger by at most 2^-29 of itself)."""
    tlo, thi = nextafter(float(t.lower()), -inf), nextafter(float(t.upper()), inf)
    slo, shi = nextafter(float(s.lower()), -inf), nextafter(float(s.upper()), inf)
    gt, gs = (thi - tlo) * 2.0 ** -27, (shi - slo) * 2.0 ** -27
    return nextafter(tlo - gt, -inf), nextafter(thi + gt, inf), nextafter(slo - gs, -inf), nextafter(shi + gs, inf)


def boxes_meet(x, y) -> bool:
    """The boxes of two Intersections meet, as they are or as rebuilt from a pickle."""
    return bool(stable(x.t).overlaps(stable(y.t)) and stable(x.s).overlaps(stable(y.s)))


def _ball_interval(x: arb, digits: int | None = 20) -> list[str]:
    """[lo, hi] decimal strings rounded outward (:func:`certify.kernel.decimals.interval`)."""
    from ..kernel.decimals import interval

    return interval(x, digits)


def _text(x: arb, digits: int = 20) -> str:
    """A readable, rigorous text of a ball (:func:`certify.kernel.decimals.ball_repr`: at most ``digits`` digits,
    fewer when the ball is wider; the printed interval contains the ball), at a precision that holds the
    ball exactly."""
    from ..kernel.decimals import ball_repr

    with ctx.workprec(holding_precision(x)):
        return ball_repr(x, digits)


def _range(ends, digits: int | None = 20) -> list[str]:
    """[lo, hi] of a parameter range from its (tight) endpoint balls, rounded outward."""
    return [_ball_interval(ends[0], digits)[0], _ball_interval(ends[1], digits)[1]]


def _intersection(t, s, point, status, extra=None):
    return Intersection(t=from_state(t), s=from_state(s), point=tuple(from_state(p) for p in point),
                        status=status, exact=extra)


def _overlap(t, s, t_range, s_range, extra=None, rev=None):
    return Overlap(t=from_state(t), s=from_state(s), t_range=tuple(from_state(v) for v in t_range),
                   s_range=tuple(from_state(v) for v in s_range), exact=extra, reversed=rev)


@dataclass(frozen=True)
class Intersection:
    """A box in parameter space and an enclosure of the common point.

    ``t``, ``s``: arb balls enclosing the parameters on the first and the second curve; ``point``: two arb
    balls enclosing the intersection point(s). ``status``:

    * ``"unique"``: a Krawczyk test proved that the box ``t`` x ``s`` holds exactly one solution of
      a(t) = b(s) (a transversal intersection);
    * ``"cluster"``: the box may hold one or more intersections (tangency, near-tangency, high multiplicity,
      an unresolved region when ``max_depth`` stopped the work); nothing is proved about their number, only
      that no intersection of the region lies outside the returned boxes.
    """

    t: arb
    s: arb
    point: tuple
    status: str
    exact: dict | None = field(default=None, compare=False)  # method="exact": the algebraic numbers

    @property
    def is_unique(self) -> bool:
        return self.status == UNIQUE

    def to_dict(self, digits: int | None = 20) -> dict:
        """The ``--json`` object: {"t": I, "s": I, "point": [I, I], "status": ...}, I = ["lo", "hi"]
        rounded outward to ``digits`` significant digits (None: exactly); with ``method="exact"`` also
        "t_exact", "s_exact" (see :mod:`.exact`). Rounding widens the box: the answer's own
        :meth:`IntersectionResult.to_dict` picks digits that keep the boxes apart."""
        out = {"t": _ball_interval(self.t, digits), "s": _ball_interval(self.s, digits),
               "point": [_ball_interval(c) for c in self.point], "status": self.status}
        ex = self.exact
        if ex:
            out.update(ex)
        return out

    def __repr__(self) -> str:
        extra = f", exact={self.exact!r}" if self.exact else ""
        return (f"Intersection(t={_text(self.t)}, s={_text(self.s)}, point=({_text(self.point[0], 15)}, "
                f"{_text(self.point[1], 15)}), status={self.status!r}{extra})")

    def __reduce__(self):
        return _intersection, (state(self.t), state(self.s), tuple(state(p) for p in self.point),
                               self.status, self.exact)


@dataclass(frozen=True)
class Overlap:
    """A stretch where the curves coincide, matched point by point.

    What a record guarantees: with [t_lo, t_hi] = ``t_range`` and [s_lo, s_hi] = ``s_range`` (the true
    ends, each inside its tight ball), there is a strictly monotone continuous map phi of [t_lo, t_hi] onto
    [s_lo, s_hi] with a(t) = b(phi(t)) for every t: increasing (phi(t_lo) = s_lo) unless ``reversed``
    (then phi(t_lo) = s_hi). So a([t_lo, t_hi]) and b([s_lo, s_hi]) are the same point set and the ends
    correspond. The record is one branch of the parameter correspondence, maximal between points where
    one parametrisation turns back against the other (phi would change direction), branches cross or the
    correspondence leaves [0, 1]^2: a curve that doubles back over a stretch the other traces once gives
    one record per pass. With ``complete``, every solution (t, s) of a(t) = b(s) lies in an intersection
    box or in the rectangle t_range x s_range of some record (a solution inside a record's rectangle has
    no box of its own: its point is on the stretch).

    ``t`` and ``s`` are arb balls enclosing the ranges (their endpoints are algebraic numbers found exactly).
    An Arb radius has a 30-bit mantissa, so a ball can overshoot a range like [1/5, 1] by ~1e-10;
    ``t_range`` and ``s_range`` give the endpoints as tight balls (lo, hi). ``reversed`` is None when the
    direction is not known (a record built without it)."""

    t: arb
    s: arb
    t_range: tuple = ()
    s_range: tuple = ()
    exact: dict | None = field(default=None, compare=False)  # method="exact": the exact ends
    reversed: bool | None = None

    def t_interval(self) -> tuple:
        """(lower, upper) endpoint balls of the t-range (tight)."""
        return self.t_range or (self.t, self.t)

    def s_interval(self) -> tuple:
        return self.s_range or (self.s, self.s)

    def to_dict(self, digits: int | None = 20) -> dict:
        """The ``--json`` object: {"t": I, "s": I} from the tight endpoint balls (rounded outward), and
        "reversed" when the direction is known."""
        out = {"t": _range(self.t_interval(), digits), "s": _range(self.s_interval(), digits)}
        if self.reversed is not None:
            out["reversed"] = bool(self.reversed)
        ex = self.exact
        if ex:
            out.update(ex)
        return out

    def __repr__(self) -> str:
        (tl, th), (sl, sh) = self.t_interval(), self.s_interval()
        extra = f", exact={self.exact!r}" if self.exact else ""
        return f"Overlap(t=[{_text(tl)}, {_text(th)}], s=[{_text(sl)}, {_text(sh)}]{extra})"

    def __reduce__(self):
        return _overlap, (state(self.t), state(self.s), tuple(state(v) for v in self.t_range),
                          tuple(state(v) for v in self.s_range), self.exact, self.reversed)


def print_digits(intersections, overlaps, complete: bool) -> list:
    """Digits for printing each intersection box, then each overlap, without making disjoint ones meet
    (:func:`certify.kernel.decimals.separating_digits`); ``unique`` boxes exactly when not ``complete``."""
    from ..kernel.decimals import separating_digits

    items = [("box", ((x.t, x.t), (x.s, x.s))) for x in intersections]
    items += [("range", (o.t_interval(), o.s_interval())) for o in overlaps]
    exact = set() if complete else {k for k, x in enumerate(intersections) if x.status == UNIQUE}
    return separating_digits(items, exact=exact)


@dataclass
class IntersectionResult:
    """``intersections``: certified boxes; ``overlaps``: coincident stretches; ``complete``: every common
    point of the two curves lies in the union of the boxes and the overlaps; ``stats``: work done."""

    intersections: list = field(default_factory=list)
    overlaps: list = field(default_factory=list)
    complete: bool = True
    stats: dict = field(default_factory=dict)

    @property
    def unique(self) -> list:
        return [x for x in self.intersections if x.status == UNIQUE]

    @property
    def clusters(self) -> list:
        return [x for x in self.intersections if x.status == CLUSTER]

    def __len__(self) -> int:
        return len(self.intersections)

    def __repr__(self) -> str:
        return (f"IntersectionResult(intersections={self.intersections!r}, overlaps={self.overlaps!r}, "
                f"complete={self.complete}, stats=<{len(self.stats)} entries>)")

    def to_dict(self) -> dict:
        """The object ``certify intersect --json`` prints (every interval a rigorous ["lo", "hi"]).

        Intervals have 20 significant digits, more where rounding would make two boxes (or a box and an
        overlap) meet that do not: then a printed ``unique`` box still holds exactly its one solution
        (every other solution lies in another box or an overlap, each apart from it). When the answer
        is not complete that argument fails, and ``unique`` boxes are printed exactly."""
        dig = print_digits(self.intersections, self.overlaps, self.complete)
        n = len(self.intersections)
        return {
            "intersections": [x.to_dict(d) for x, d in zip(self.intersections, dig)],
            "overlaps": [o.to_dict(d) for o, d in zip(self.overlaps, dig[n:])],
            "complete": bool(self.complete),
            "stats": self.stats,
        }
