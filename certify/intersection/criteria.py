"""Flatness criteria: a rigorous upper bound of the height of a piece (a curve given by Arb balls).

The height of a piece is the largest distance of the piece from its chord line P0Pn. Each criterion is
one of the bounds of :mod:`certify.bounds`, evaluated with Arb on the ball data (d_i, w_i*) of the piece,
so the result bounds the height of every curve whose data lie in the balls — in particular of the exact
piece. Names:

* ``lane_riesenfeld`` — eq (2), d = max d_i (what the convex hull alone gives);
* ``wang_xu`` — eq (5), Theorem A;
* ``zhang_wang`` — the smallest of the paper's own bounds (12)-(18) for the piece's degree. The paper has
  none for n = 1 (a line, height 0) or n >= 5: there it falls back to ``wang_xu`` (reported in the stats);
* ``general_n`` — this project's (2^(n-1)-1)/(1+(2^(n-1)-1)m) max w_i* d_i, any n >= 2;
* ``optimal`` — this project's max of the right side of (11), by Arb branch-and-bound (tightest, slowest);
* ``best`` — the smallest of the closed forms (eq (2), (5), (7), (12)-(18), general_n) for the piece.
  ``optimal`` is left out of ``best`` because its branch-and-bound costs ~100x a closed form per piece.
"""
from __future__ import annotations

from flint import arb, fmpq

from .. import bounds as B
from ..bounds import CurveData
from ..kernel.balls import pow_ball

CRITERIA = ("lane_riesenfeld", "wang_xu", "zhang_wang", "general_n", "optimal", "best")
SEVEN_THIRDS = arb(7) / 3
_OPTIMAL_PREC = 40


def effective_criterion(name: str, n: int) -> str:
    """The criterion actually used on a degree-n curve (``zhang_wang`` falls back to ``wang_xu``)."""
    if name == "zhang_wang" and not 2 <= n <= 4:
        return "wang_xu"
    return name


def ball_curve_data(n: int, d: list, weights: list | None) -> CurveData:
    """CurveData of a piece: ``d`` the distance balls d_0..d_n, ``weights`` the weight balls (None for a
    polynomial piece, all weights 1)."""
    if weights is None:
        one = arb(1)
        return CurveData(n=n, w=[one] * (n + 1), d=d, weights=(fmpq(1),) * (n + 1), polynomial=True,
                         m_cmp=-1 if n >= 2 else None)
    w0, wn = weights[0], weights[-1]
    rho = (w0 / wn).root(n)
    w = [arb(1)] + [weights[i] / w0 * pow_ball(rho, i) for i in range(1, n)] + [arb(1)]
    m_cmp = None
    if n >= 2:
        m = w[1]
        for x in w[2:-1]:
            m = m.min(x)
        m_cmp = -1 if m < SEVEN_THIRDS else (1 if m > SEVEN_THIRDS else None)  # None: undecided
    return CurveData(n=n, w=w, d=d, weights=tuple(weights), polynomial=False, m_cmp=m_cmp)


def _smallest(values):
    """The ball with the smallest upper endpoint (each is a valid bound, so the smallest is one)."""
    best = None
    for v in values:
        if v.is_finite() and (best is None or v.upper() < best.upper()):
            best = v
    return best


def _wang_xu(c: CurveData) -> arb:
    if c.n < 2:
        return arb(0)
    if c.polynomial:
        return B.wang_xu(c)
    w = c.weights
    inner = w[1]
    for x in w[2:-1]:
        inner = inner.max(x)
    k = w[0].max(w[-1]) * inner / (w[0] * w[-1]) * (2 ** (c.n - 1) - 1)
    return k / (1 + k) * c.dmax()


def _zhang_wang(c: CurveData) -> list:
    if c.n == 2:
        return [B.eq12(c)]
    if c.n == 3:
        out = [B.eq13(c), B.eq14(c)]
        if c.m_cmp is not None and c.m_cmp <= 0:
            out.append(B.eq15(c))
        if c.m_cmp is not None and c.m_cmp >= 0:
            out.append(B.eq16(c))
        return out
    if c.n == 4:
        return [B.eq17(c), B.eq18(c)]
    return [_wang_xu(c)]


def _polynomial_smallest(c: CurveData, name: str) -> arb | None:
    """For a polynomial piece (all w_i* = 1, m = 1) the closed forms are constants times max d_i, except
    (15), a constant times the root mean square of (d_1, d_2). Comparing the constants: n = 2: (12) = (5)
    = (7) = general_n = d_1/2; n = 3: (15) <= (13) = (14) = (7) = (5) = general_n = 3/4 max d_i (and m = 1
    <= 7/3, so (15) applies); n = 4: (17) = (7) = (5) = general_n = 7/8 max d_i < (18) (sqrt 70/(1+sqrt 70)
    = 0.893...); n >= 5: (7) = (5) = general_n. Eq (2) is max d_i. So one formula gives the smallest."""
    if name not in ("best", "zhang_wang") or not c.polynomial:
        return None
    if c.n == 2:
        return B.eq12(c)
    if c.n == 3:
        return B.eq15(c)
    if c.n == 4:
        return B.eq17(c)
    return B.eq7(c) if name == "best" else None


def height_bound(c: CurveData, name: str) -> arb:
    """A ball whose upper endpoint bounds the height of the piece, by criterion ``name``."""
    if c.n == 1:
        return arb(0)  # a segment is its chord
    quick = _polynomial_smallest(c, name)
    if quick is not None:
        return quick
    if name == "lane_riesenfeld":
        return B.lane_riesenfeld(c)
    if name == "wang_xu":
        return _wang_xu(c)
    if name == "zhang_wang":
        return _smallest(_zhang_wang(c))
    if name == "general_n":
        return B.general_n(c)
    if name == "optimal":
        if c.dmax().upper() <= 0:
            return arb(0)
        return B.optimal(c, prec=_OPTIMAL_PREC)
    if name == "best":
        cands = [B.lane_riesenfeld(c), _wang_xu(c), B.general_n(c)]
        if c.polynomial:
            cands.append(B.eq7(c))
        if 2 <= c.n <= 4:
            cands += _zhang_wang(c)
        return _smallest(cands)
    raise ValueError(name)
