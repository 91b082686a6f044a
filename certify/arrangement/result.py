"""The answer of :func:`certify.arrange`: every intersection among a set of curves.

Arb balls do not pickle, so every ball is carried as its exact state ``(mid mantissa, mid exponent, radius
mantissa, radius exponent)`` (integers: ball = [m 2^e +- r 2^f], exactly) — in the tasks sent to workers,
in their answers and when an :class:`Arrangement` is pickled. A ball rebuilt from its state is the same
ball, bit for bit, so a parallel run gives exactly the sequential answer.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from flint import arb, ctx, fmpq

from ..kernel.balls import BallState, dyadic, exact, float_up as ball_float_up, from_state as ball, state as ball_state
from ..kernel.decimals import interval
from ..kernel.fp import nearest

UNIQUE = "unique"
CLUSTER = "cluster"

def _lo(state: BallState) -> fmpq:
    m, e, r, f = state
    return dyadic(m, e) - dyadic(r, f)


def _mid(state: BallState) -> fmpq:
    m, e, _, _ = state
    return dyadic(m, e)


@dataclass(frozen=True)
class CurveIntersection:
    """A certified box of one intersection record: curve ``a`` at parameter ``t``, curve ``b`` at ``s``
    (a <= b; for a self-intersection a == b and t lies before s), ``point`` two balls enclosing the common
    point(s).

    ``status``: ``"unique"`` — the box holds exactly one solution of a(t) = b(s) (a Krawczyk test, an
    exact join proof); ``"cluster"`` — it may hold one or more (tangency, near-tangency, a cusp of one
    curve: then t and s are the same small interval around it), none lying outside it. ``join``: the box is
    the shared end point of consecutive segments of one contour (t = 1 on one, s = 0 on the other, or the
    closing join): the end points are exactly equal; when unique, the join is proved to be the only
    intersection of the two curves near it."""

    a: int
    b: int
    t: arb
    s: arb
    point: tuple
    status: str
    join: bool = False

    @property
    def is_unique(self) -> bool:
        return self.status == UNIQUE

    def state(self) -> tuple:
        return (self.a, self.b, ball_state(self.t), ball_state(self.s), ball_state(self.point[0]),
                ball_state(self.point[1]), self.status, self.join)

    @classmethod
    def from_state(cls, st: tuple, balls: dict | None = None) -> "CurveIntersection":
        """The record of a state; ``balls`` (optional) shares the (immutable) balls of equal states."""
        a, b, t, s, x, y, status, join = st
        if balls is None:
            return cls(a, b, ball(t), ball(s), (ball(x), ball(y)), status, join)
        get = balls.get
        bt, bs, bx, by = get(t), get(s), get(x), get(y)
        if bt is None:
            bt = balls[t] = ball(t)
        if bs is None:
            bs = balls[s] = ball(s)
        if bx is None:
            bx = balls[x] = ball(x)
        if by is None:
            by = balls[y] = ball(y)
        out = object.__new__(cls)  # the fields as __init__ sets them, without its frozen setattr per field
        out.__dict__.update(a=a, b=b, t=bt, s=bs, point=(bx, by), status=status, join=join)
        return out

    def __reduce__(self):
        return (CurveIntersection.from_state, (self.state(),))

    def __repr__(self) -> str:
        return (f"CurveIntersection(a={self.a}, b={self.b}, t={_show(self.t)}, s={_show(self.s)}, "
                f"point=({_show(self.point[0])}, {_show(self.point[1])}), status={self.status!r}, join={self.join})")

    def to_dict(self, digits: int | None = 20) -> dict:
        """{"a", "b", "t", "s", "point", "status", "join"}, intervals rounded outward to ``digits``
        significant digits (None: exactly; :meth:`Arrangement.to_dict` picks digits that keep the boxes
        of one pair of curves apart)."""
        return {"a": self.a, "b": self.b, "t": interval(self.t, digits), "s": interval(self.s, digits),
                "point": [interval(self.point[0]), interval(self.point[1])], "status": self.status,
                "join": bool(self.join), "mid": self.mid()}

    def mid(self) -> dict:
        """Float midpoints {"t", "s", "point": [x, y]} of the balls (nearest floats, for plotting and
        numerics; the intervals are the certified answer)."""
        return {"t": _float_mid(self.t), "s": _float_mid(self.s),
                "point": [_float_mid(self.point[0]), _float_mid(self.point[1])]}


@dataclass(frozen=True)
class CurveOverlap:
    """Curves ``a`` and ``b`` coincide on a stretch: a(t) for t in [t_lo, t_hi] and b(s) for s in
    [s_lo, s_hi] are the same point set, matched by a strictly monotone map of the t-range onto the
    s-range (one branch, as :class:`certify.intersect.Overlap`; found exactly). Each end is a tight ball."""

    a: int
    b: int
    t_lo: arb
    t_hi: arb
    s_lo: arb
    s_hi: arb

    def state(self) -> tuple:
        return (self.a, self.b) + tuple(ball_state(x) for x in (self.t_lo, self.t_hi, self.s_lo, self.s_hi))

    @classmethod
    def from_state(cls, st: tuple) -> "CurveOverlap":
        a, b, *ends = st
        return cls(a, b, *(ball(x) for x in ends))

    def __reduce__(self):
        return (CurveOverlap.from_state, (self.state(),))

    def __repr__(self) -> str:
        with ctx.workprec(256):
            t = f"[{interval(self.t_lo, 12)[0]}, {interval(self.t_hi, 12)[1]}]"
            s = f"[{interval(self.s_lo, 12)[0]}, {interval(self.s_hi, 12)[1]}]"
        return f"CurveOverlap(a={self.a}, b={self.b}, t={t}, s={s})"

    def to_dict(self, digits: int | None = 20) -> dict:
        return {"a": self.a, "b": self.b, "t": [interval(self.t_lo, digits)[0], interval(self.t_hi, digits)[1]],
                "s": [interval(self.s_lo, digits)[0], interval(self.s_hi, digits)[1]]}


def _float_mid(x: arb) -> float:
    """The float nearest to the ball's midpoint (inf beyond the float range; JSON then says so)."""
    m = exact(x.mid())
    try:
        return nearest(m)
    except OverflowError:
        return float("inf") if m > 0 else float("-inf")


def _rad_up(x: arb) -> float:
    """A float >= the ball's radius."""
    return ball_float_up(x.rad())


def _show(x: arb) -> str:
    """A ball as a short readable interval: the number when it is exact or tighter than 12 digits show."""
    with ctx.workprec(256):
        lo, hi = interval(x, 12)
    return lo if lo == hi else f"[{lo}, {hi}]"


def state_key(st: tuple):
    """The order of records (a, b, t, s) from a record's state."""
    return (st[0], st[1], _mid(st[2]), _mid(st[3]), _lo(st[2]), _lo(st[3]))


def sort_key(x: CurveIntersection):
    return state_key(x.state())


@dataclass
class Arrangement:
    """Every intersection among ``curves`` (planar rational Bezier curves, numbered 0, 1, ...).

    ``intersections``: :class:`CurveIntersection` records (crossings, touchings, self-intersections,
    joins), sorted by (a, b, t, s); ``overlaps``: :class:`CurveOverlap` stretches; ``complete``: every
    common point of two curves, and every self-intersection of a curve (a(t) = a(s), t != s), lies in a
    returned box or overlap; ``labels``: per curve its ``path`` and ``segment`` (document order);
    ``stats``: work done (broad-phase candidates against all pairs, intersect calls, seconds, ...);
    ``reason``: why the search stopped early (``max_crossings`` reached; then ``complete`` is False), else
    None."""

    curves: list
    intersections: list = field(default_factory=list)
    overlaps: list = field(default_factory=list)
    complete: bool = True
    stats: dict = field(default_factory=dict)
    labels: list = field(default_factory=list)
    reason: str | None = None

    @property
    def crossings(self) -> list:
        """The intersections that are not joins."""
        return [x for x in self.intersections if not x.join]

    @property
    def joins(self) -> list:
        return [x for x in self.intersections if x.join]

    @property
    def self_intersections(self) -> list:
        return [x for x in self.intersections if x.a == x.b and not x.join]

    def __len__(self) -> int:
        return len(self.intersections)

    def print_digits(self) -> tuple[list, list]:
        """Digits per record and per overlap for printing rounded outward without making two records
        (or a record and an overlap) of one pair of curves meet when they do not
        (:func:`certify.kernel.decimals.separating_digits`); ``unique`` records exactly when not complete."""
        from ..kernel.decimals import separating_digits

        groups: dict = {}
        for k, x in enumerate(self.intersections):
            groups.setdefault((x.a, x.b), []).append(("x", k, ("box", ((x.t, x.t), (x.s, x.s)))))
        for k, o in enumerate(self.overlaps):
            groups.setdefault((o.a, o.b), []).append(("o", k, ("range", ((o.t_lo, o.t_hi), (o.s_lo, o.s_hi)))))
        di, do = [20] * len(self.intersections), [20] * len(self.overlaps)
        for members in groups.values():
            if len(members) < 2 and self.complete:
                continue
            exact = set() if self.complete else {
                n for n, (what, k, _item) in enumerate(members) if what == "x" and self.intersections[k].is_unique}
            dig = separating_digits([item for _w, _k, item in members], exact=exact)
            for (what, k, _item), d in zip(members, dig):
                (di if what == "x" else do)[k] = d
        return di, do

    def curve_records(self) -> list[dict]:
        out = []
        for i, c in enumerate(self.curves):
            path, segment = self.labels[i] if i < len(self.labels) else (i, 0)
            out.append({"id": i, "path": path, "segment": segment, "degree": c.degree})
        return out

    def to_dict(self) -> dict:
        """The ``certify arrange --json`` object: {"curves", "intersections", "overlaps", "complete",
        "stats"} (and "reason" when the search stopped early), every interval ["lo", "hi"] decimal strings
        rounded outward; each intersection also has "mid", float midpoints beside its intervals."""
        di, do = self.print_digits()
        out = {
            "curves": self.curve_records(),
            "intersections": [x.to_dict(d) for x, d in zip(self.intersections, di)],
            "overlaps": [o.to_dict(d) for o, d in zip(self.overlaps, do)],
            "complete": bool(self.complete),
            "stats": dict(self.stats),
        }
        if self.reason is not None:
            out["reason"] = self.reason
        return out

    def to_numpy(self) -> dict:
        """The intersections as float64 numpy arrays (midpoints of the certified balls, nearest floats):
        {"a", "b" (int64), "t", "s", "x", "y", "t_rad", "s_rad" (float64: an upper bound of each ball's
        radius), "unique", "join" (bool)}, one entry per record, in the order of ``intersections``."""
        import numpy as np

        xs = self.intersections
        mids = [x.mid() for x in xs]
        return {
            "a": np.array([x.a for x in xs], dtype=np.int64),
            "b": np.array([x.b for x in xs], dtype=np.int64),
            "t": np.array([m["t"] for m in mids], dtype=np.float64),
            "s": np.array([m["s"] for m in mids], dtype=np.float64),
            "x": np.array([m["point"][0] for m in mids], dtype=np.float64),
            "y": np.array([m["point"][1] for m in mids], dtype=np.float64),
            "t_rad": np.array([_rad_up(x.t) for x in xs], dtype=np.float64),
            "s_rad": np.array([_rad_up(x.s) for x in xs], dtype=np.float64),
            "unique": np.array([x.status == UNIQUE for x in xs], dtype=bool),
            "join": np.array([bool(x.join) for x in xs], dtype=bool),
        }
