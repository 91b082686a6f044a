"""The answer of :func:`certify.intersect`: certified intersection boxes, exact overlaps, statistics."""
from __future__ import annotations

from dataclasses import dataclass, field

from flint import arb

UNIQUE = "unique"
CLUSTER = "cluster"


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

    @property
    def is_unique(self) -> bool:
        return self.status == UNIQUE


@dataclass(frozen=True)
class Overlap:
    """Parameter ranges where the curves coincide: a(t-range) and b(s-range) are the same point set.

    ``t`` and ``s`` are arb balls enclosing the ranges (their endpoints are algebraic numbers found exactly).
    An Arb radius has a 30-bit mantissa, so a ball can overshoot a range like [1/5, 1] by ~1e-10;
    ``t_range`` and ``s_range`` give the endpoints as tight balls (lo, hi)."""

    t: arb
    s: arb
    t_range: tuple = ()
    s_range: tuple = ()

    def t_interval(self) -> tuple:
        """(lower, upper) endpoint balls of the t-range (tight)."""
        return self.t_range or (self.t, self.t)

    def s_interval(self) -> tuple:
        return self.s_range or (self.s, self.s)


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
