"""The answer of :func:`certify.flatten`: exact vertices, a certified error ball, statistics."""
from __future__ import annotations

from dataclasses import dataclass, field

from flint import arb, ctx, fmpq

from ..kernel.balls import exact
from ..kernel.decimals import decimal_string, decimal_up_within
from ..kernel.numbers import fmpq_to_fraction


def rational_string(q) -> str:
    """An exact rational as "p/q" ("n" for an integer)."""
    q = fmpq(q)
    return str(q.p) if q.q == 1 else f"{q.p}/{q.q}"


def ball(lo: fmpq, hi: fmpq) -> arb:
    """An Arb ball containing [lo, hi] whose upper end is exactly hi (for hi with at most 53 significant
    bits, also when read at 53 bits), so that an upper end <= eps stays <= eps."""
    bits = max(ctx.prec, 64) + 3 * (int(hi.p).bit_length() + int(hi.q).bit_length() + int(lo.q).bit_length())
    with ctx.workprec(bits):
        if lo == hi:
            return arb(hi)
        radius = arb(0, (hi - lo) / 2)  # a centred ball; Arb rounds its radius up to 30 bits (and one ulp)
        r = exact(radius.rad())
        return radius + arb(hi - r)  # shifting an exact centre keeps that radius: mid + rad = hi exactly


@dataclass(frozen=True, eq=False)
class Flattening:
    """A polyline within ``eps`` of a curve, certified.

    * ``params``: exact rationals 0 = t_0 < ... < t_k = 1 (fmpq);
    * ``points``: the exact curve points P(t_i) (tuples of fmpq), the vertices of the polyline;
    * ``error``: an Arb ball containing max_i max_{t in [t_i, t_i+1]} dist(P(t), [P(t_i), P(t_i+1)]), the
      Hausdorff distance of the curve from the polyline when the pieces do not interact; its upper end is
      <= eps (certified). Stored as exact endpoints ``error_bounds`` so that the object pickles;
    * ``eps``, ``method``, ``criterion``: what was asked;
    * ``stats``: the work done (tests, estimates, certificate boxes, seconds, ...).
    """

    params: tuple
    points: tuple
    error_bounds: tuple  # (lo, hi) exact dyadic rationals
    eps: fmpq
    method: str
    criterion: str
    stats: dict = field(default_factory=dict)

    @property
    def segments(self) -> int:
        return len(self.params) - 1

    @property
    def error(self) -> arb:
        lo, hi = self.error_bounds
        return ball(lo, hi)

    @property
    def dimension(self) -> int:
        return len(self.points[0])

    def to_numpy(self):
        """The vertices as a float array of shape (segments + 1, dimension) (rounded to nearest)."""
        import numpy as np

        return np.array([[float(fmpq_to_fraction(x)) for x in p] for p in self.points], dtype=float)

    def params_numpy(self):
        import numpy as np

        return np.array([float(fmpq_to_fraction(t)) for t in self.params], dtype=float)

    def to_dict(self) -> dict:
        """The JSON-ready form (the ``certify flatten --json`` object): exact rationals as "p/q" strings,
        ``error`` as an outward interval ["lo", "hi"] (decimal strings) with hi <= eps."""
        lo, hi = self.error_bounds
        err = [decimal_string(fmpq_to_fraction(lo), 20, up=False), decimal_up_within(hi, self.eps)]
        return {
            "eps": rational_string(self.eps),
            "method": self.method,
            "criterion": self.criterion,
            "segments": self.segments,
            "params": [rational_string(t) for t in self.params],
            "points": [[rational_string(x) for x in p] for p in self.points],
            "error": err,
            "stats": dict(self.stats),
        }

    def __repr__(self) -> str:
        lo = decimal_string(fmpq_to_fraction(self.error_bounds[0]), 4, up=False)
        hi = decimal_up_within(self.error_bounds[1], self.eps, 4)
        return (f"Flattening({self.segments} segments, error in [{lo}, {hi}] <= eps = {rational_string(self.eps)}, "
                f"method={self.method!r}, criterion={self.criterion!r})")

    def __len__(self) -> int:
        return self.segments
