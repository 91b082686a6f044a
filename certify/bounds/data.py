"""The quantities every height bound is made of, in one form for whole curves and for pieces.

Notation (paper, section 1): w_i the weights, w_i* the standard-form weights (10), d_i the distances (2)
of the control points to the chord line, d = max_{1<=i<=n-1} d_i (6), m = min_{1<=i<=n-1} w_i*.

A :class:`CurveData` holds them as Arb balls. For a whole curve (:func:`curve_data`) the data are exact and
converted to balls once; the exact weights and the exact m^n are kept, so every condition on m is decided
exactly. For a piece of a curve under subdivision (:func:`piece_data`, the intersector's and the
flattener's pieces) the data are balls: every bound then holds for every curve whose data lie in the balls,
and a condition on m is a three-valued test — True when it holds for every m in the data's range, False when
it holds for none, None when the balls do not tell.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from flint import arb, fmpq

from ..curve import RationalBezier, as_curve
from ..kernel.balls import ball_max, ball_min, endpoints, pow_ball

SEVEN_THIRDS = fmpq(7, 3)  # the case split of Theorem 3 (c): (15) for m <= 7/3, (16) for m >= 7/3
ONE_THIRD = fmpq(1, 3)  # (16) holds for every m > 1/3 (ledger ``split.16_all``)


@dataclass(eq=False, slots=True)
class CurveData:
    """The data (w_i*, d_i, w_i) of a curve or of a piece, as balls; see the module docstring.

    ``n`` the degree; ``w`` the standard weights w_0* .. w_n* (w_0* = w_n* = 1); ``d`` the distances
    d_0 .. d_n (d_0 = d_n = 0); ``weights`` the original weights w_0 .. w_n; ``exact_weights`` the same as
    exact rationals when they are known (whole curves; polynomial pieces, whose weights are all 1), else
    None; ``polynomial``: all weights equal (eq (1)); ``m_power``: m^n exactly, when the data are exact.
    Not to be changed once made: the quantities derived from it are kept."""

    n: int
    w: list
    d: list
    weights: tuple
    exact_weights: tuple | None
    polynomial: bool
    m_power: fmpq | None = None
    # computed when first asked: m, d, the w_i* d_i, and m_signs(q) of ball data as (q, signs) pairs
    _m: arb | None = field(default=None, init=False, repr=False)
    _dmax: arb | None = field(default=None, init=False, repr=False)
    _wd: list | None = field(default=None, init=False, repr=False)
    _m_signs: list = field(default_factory=list, init=False, repr=False)

    @property
    def inner_w(self):
        return self.w[1:-1]

    @property
    def inner_d(self):
        return self.d[1:-1]

    @property
    def exact(self) -> bool:
        """True for a whole curve's exact data (m compared exactly)."""
        return self.m_power is not None

    def m(self) -> arb:
        """A ball containing m = min_{1<=i<=n-1} w_i* (degree >= 2)."""
        if self._m is None:
            self._m = ball_min(self.inner_w)
        return self._m

    def dmax(self) -> arb:
        """A ball containing d = max_{1<=i<=n-1} d_i (0 for a segment)."""
        if self._dmax is None:
            self._dmax = ball_max(self.inner_d) if self.n >= 2 else arb(0)
        return self._dmax

    def wd(self) -> list:
        """The products w_i* d_i, i = 1 .. n-1."""
        if self._wd is None:
            self._wd = [w * d for w, d in zip(self.inner_w, self.inner_d)]
        return list(self._wd)

    # -- conditions on m, decided exactly --------------------------------------------------------------
    def m_signs(self, q: fmpq) -> tuple[int, int]:
        """(sign(m_lo - q), sign(m_hi - q)) for the range [m_lo, m_hi] of m over the data (degree >= 2):
        m_lo = m_hi = m for exact data (compared through m^n and q^n, both exact); on ball data the least of
        the balls' lower and of their upper ends, each compared with q exactly (a ball certainly on one
        side of Arb's ball of q is decided without its ends)."""
        if self.m_power is not None:
            qn = q ** self.n
            s = (self.m_power > qn) - (self.m_power < qn)
            return s, s
        for key, signs in self._m_signs:
            if key is q or key == q:
                return signs
        qb = arb(q)
        lo = hi = 1
        for x in self.inner_w:
            if x < qb:
                a = b = -1
            elif x > qb:
                a = b = 1
            else:
                xl, xh = endpoints(x)
                a, b = (xl > q) - (xl < q), (xh > q) - (xh < q)
            lo, hi = min(lo, a), min(hi, b)
        self._m_signs.append((q, (lo, hi)))
        return lo, hi

    def m_at_most(self, q: fmpq) -> bool | None:
        """m <= q: True for every m of the data, False for none, None undecided."""
        lo, hi = self.m_signs(q)
        return True if hi <= 0 else (False if lo > 0 else None)

    def m_at_least(self, q: fmpq) -> bool | None:
        """m >= q, three-valued as :meth:`m_at_most`."""
        lo, hi = self.m_signs(q)
        return True if lo >= 0 else (False if hi < 0 else None)

    def m_above(self, q: fmpq) -> bool | None:
        """m > q, three-valued as :meth:`m_at_most`."""
        lo, hi = self.m_signs(q)
        return True if lo > 0 else (False if hi <= 0 else None)


def curve_data(curve: RationalBezier) -> CurveData:
    """The exact data of a whole curve, as balls at the working precision (m^n kept exactly); raises
    InvalidCurveError when P0 == Pn."""
    curve = as_curve(curve)
    n, ws = curve.degree, curve.weights
    d = curve.distances()
    m_power = min(curve.standard_weights_powers()[1:-1]) if n >= 2 else None
    return CurveData(n=n, w=curve.standard_weights(), d=d, weights=tuple(arb(x) for x in ws), exact_weights=ws,
                     polynomial=curve.is_polynomial, m_power=m_power)


_ONE = fmpq(1)


def piece_data(n: int, d: list, weights: list | None) -> CurveData:
    """The data of a piece: ``d`` the distance balls d_0 .. d_n, ``weights`` the weight balls w_0 .. w_n
    (None for a polynomial piece: all weights exactly 1). The standard weights are w_i* = (w_i / w_0)
    rho^i, rho = (w_0 / w_n)^(1/n), eq (10)."""
    if weights is None:
        one = arb(1)
        ones = [one] * (n + 1)
        return CurveData(n=n, w=ones, d=d, weights=tuple(ones), exact_weights=(_ONE,) * (n + 1), polynomial=True)
    w0, wn = weights[0], weights[-1]
    rho = (w0 / wn).root(n)
    w = [arb(1)] + [weights[i] / w0 * pow_ball(rho, i) for i in range(1, n)] + [arb(1)]
    return CurveData(n=n, w=w, d=d, weights=tuple(weights), exact_weights=None, polynomial=False)
