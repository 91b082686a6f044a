"""The formulas of the height bounds, each a function of one :class:`~certify.bounds.data.CurveData`.

Each returns a ball containing the exact value of the right-hand side of the cited equation for the data
(for ball data: for every curve whose data lie in the balls). Where a formula reads the original weights
it uses them exactly when they are known (``exact_weights``), as balls otherwise. Which bound applies to
which data is the registry's business (:mod:`.registry`); a formula given data it does not apply to raises
InvalidCurveError where its degree is wrong.
"""
from __future__ import annotations

from flint import arb, arb_poly, fmpq

from ..errors import InvalidCurveError
from ..kernel.balls import ball_max, ball_min, pow_ball, sqrt_nonnegative
from ..kernel.bernstein import basis, basis_terms, split_lists
from ..kernel.maximize import maximize
from .data import CurveData


def _need(c: CurveData, degree: int | None = None, at_least: int | None = None, name: str = ""):
    if degree is not None and c.n != degree:
        raise InvalidCurveError(f"{name} applies to degree {degree} curves only, this curve has degree {c.n}")
    if at_least is not None and c.n < at_least:
        raise InvalidCurveError(f"{name} needs degree >= {at_least}, this curve has degree {c.n}")


def lane_riesenfeld(c: CurveData) -> arb:
    """Eq (2) (Lane-Riesenfeld): h_n(t) <= d = max_i d_i (convex hull property)."""
    return c.dmax()


def wang_xu(c: CurveData) -> arb:
    """Eq (5) (Wang-Xu, Theorem A): h_n <= {1 - [1 + max(w_0,w_n) max_inner w_i / (w_0 w_n) (2^(n-1)-1)]^-1} d.

    The factor is computed exactly from the original weights when they are known, on their balls
    otherwise."""
    if c.n < 2:
        return arb(0)
    w = c.exact_weights
    if w is not None:
        k = max(w[0], w[-1]) * max(w[1:-1]) / (w[0] * w[-1]) * (2 ** (c.n - 1) - 1)
        return arb(k / (1 + k)) * c.dmax()
    w = c.weights
    k = ball_max([w[0], w[-1]]) * ball_max(w[1:-1]) / (w[0] * w[-1]) * (2 ** (c.n - 1) - 1)
    return k / (1 + k) * c.dmax()


def eq7(c: CurveData) -> arb:
    """Eq (7) (corollary, polynomial curves, equal weights): h_n(t) <= d (2^n - 2) / 2^n."""
    if not c.polynomial:
        raise InvalidCurveError("eq (7) applies to polynomial curves (all weights equal) only")
    return arb(fmpq(2 ** c.n - 2, 2 ** c.n)) * c.dmax()


def eq12(c: CurveData) -> arb:
    """Eq (12) (Theorem 2, n = 2): max h_2 = w1* d1 / (1 + w1*) = w1 d1 / (w1 + sqrt(w0 w2)) exactly."""
    _need(c, 2, name="eq (12)")
    e = c.exact_weights
    w0w2 = arb(e[0] * e[2]) if e is not None else c.weights[0] * c.weights[2]
    w1 = c.weights[1]
    return w1 * c.d[1] / (w1 + w0w2.sqrt())


def eq13(c: CurveData) -> arb:
    """Eq (13) (Theorem 3a, n = 3): h_3 <= 3 / (1 + 3m) max(w1* d1, w2* d2)."""
    _need(c, 3, name="eq (13)")
    return 3 / (1 + 3 * c.m()) * ball_max(c.wd())


def eq14(c: CurveData) -> arb:
    """Eq (14) (Theorem 3b, n = 3): h_3 <= 3 sqrt(S) / (sqrt 2 + 3 sqrt(S)) max(d1, d2), S = w1*^2 + w2*^2."""
    _need(c, 3, name="eq (14)")
    r = sqrt_nonnegative(pow_ball(c.w[1], 2) + pow_ball(c.w[2], 2))
    return 3 * r / (arb(2).sqrt() + 3 * r) * c.dmax()


def eq15(c: CurveData) -> arb:
    """Eq (15) (Theorem 3c(1), n = 3, 0 < m <= 7/3): h_3 <= 3 / (1 + 3m) sqrt(((w1* d1)^2 + (w2* d2)^2) / 2)."""
    _need(c, 3, name="eq (15)")
    a, b = c.wd()
    return 3 / (1 + 3 * c.m()) * sqrt_nonnegative((pow_ball(a, 2) + pow_ball(b, 2)) / 2)


def eq16(c: CurveData) -> arb:
    """Eq (16) (Theorem 3c(2), n = 3, m >= 7/3; ledger ``split.16_all``: every m > 1/3):
    h_3 <= 6 / (6m + sqrt(12m-3) - 3) sqrt((sqrt(12m-3) - 1) / (sqrt(12m-3) + 3)) sqrt((w1* d1)^2 + (w2* d2)^2)."""
    _need(c, 3, name="eq (16)")
    m = c.m()
    s = (12 * m - 3).sqrt()
    a, b = c.wd()
    return 6 / (6 * m + s - 3) * ((s - 1) / (s + 3)).sqrt() * sqrt_nonnegative(pow_ball(a, 2) + pow_ball(b, 2))


def eq17(c: CurveData) -> arb:
    """Eq (17) (Theorem 4, n = 4): h_4 <= 7 / (1 + 7m) max(w1* d1, w2* d2, w3* d3)."""
    _need(c, 4, name="eq (17)")
    return 7 / (1 + 7 * c.m()) * ball_max(c.wd())


def eq18(c: CurveData) -> arb:
    """Eq (18) (Theorem 4, n = 4): h_4 <= sqrt(Q) / (1 + sqrt(Q)) max(d1, d2, d3), Q = 14 w1*^2 + 21 w2*^2 + 14 w3*^2."""
    _need(c, 4, name="eq (18)")
    w = c.w
    r = sqrt_nonnegative(14 * pow_ball(w[1], 2) + 21 * pow_ball(w[2], 2) + 14 * pow_ball(w[3], 2))
    return r / (1 + r) * c.dmax()


def general_n(c: CurveData) -> arb:
    """This project's own: the pattern of (12), (13), (17) for every n >= 2:
    h_n <= (2^(n-1) - 1) / (1 + (2^(n-1) - 1) m) max_i w_i* d_i.

    Ledger: ``beyond.general_n.n2`` ... ``beyond.general_n.n5`` (proved through the degree-free step
    ``beyond.general_n.abstract`` and, per degree, t^n + (1-t)^n >= 2^(1-n) and two termwise comparisons)."""
    _need(c, at_least=2, name="general_n")
    k = 2 ** (c.n - 1) - 1
    return k / (1 + k * c.m()) * ball_max(c.wd())


def optimal(c: CurveData, prec: int = 128) -> arb:
    """This project's own: max over t in [0, 1] of the right side of (11),
    R(t) = sum_{i=1}^{n-1} B_i(t) w_i* d_i / sum_{i=0}^{n} B_i(t) w_i*, enclosed by Arb branch-and-bound.
    Every bound of the paper is derived from (11), so this is the tightest bound the data (d_i, w_i*) allow.
    Its validity is (11) itself: ledger ``eq11`` (n = 3, in space), ``beyond.eq11.n2``/``n4``/``n5`` (planar)
    and Theorem 1 (``T1``, space to plane)."""
    if c.n < 2:
        return arb(0)
    # On boxes, R is enclosed by the rational convex hull of its control values on the box, not by
    # N(t) / D(t) in the monomial basis: that form cancels when the w_i* are large (e.g. 1e6), and its
    # enclosures are then [+/- inf].
    n = c.n
    a = [arb(0)] + c.wd() + [arb(0)]
    num, den = _arb_poly(n, a), _arb_poly(n, c.w)
    dnum, dden = num.derivative(), den.derivative()

    def f(t):
        if t.rad() == 0:  # a point: the Bernstein basis has no cancellation (all terms >= 0)
            return _terms(n, a, t) / _terms(n, c.w, t)
        return _rational_hull(n, c.w, a, t)

    da = [n * (a[i + 1] - a[i]) for i in range(n)]
    dw = [n * (c.w[i + 1] - c.w[i]) for i in range(n)]
    wmin = ball_min(c.w).lower()  # D(t) = sum B_i(t) w_i* >= min w_i* on [0, 1], as sum B_i = 1

    def df(t):
        q = den(t)
        out = (dnum(t) * q - num(t) * dden(t)) / (q * q)
        if out.is_finite():
            return out
        # the Bernstein basis, finite where the monomial one cancels; on wide boxes, where the ball of D
        # reaches 0, |R'| <= (|N'| |D| + |N| |D'|) / (min w_i*)^2
        q, dn, nn, dq = _terms(n, c.w, t), _terms(n - 1, da, t), _terms(n, a, t), _terms(n - 1, dw, t)
        if q > 0:
            return (dn * q - nn * dq) / (q * q)
        return arb(0, ((abs(dn) * abs(q) + abs(nn) * abs(dq)) / (wmin * wmin)).upper())

    return maximize(f, df, prec=prec).value


def _rational_hull(n: int, w, a, t: arb) -> arb:
    """A ball containing {sum a_i B_i(x) / sum w_i B_i(x) : x in t, 0 <= x <= 1}: the control values of the
    rational function restricted to [t.lower(), t.upper()] (de Casteljau) enclose it, as its weights
    stay positive (the rational convex hull property). Tight on small boxes, unlike N(t) / D(t)."""
    lo, hi = t.lower().max(arb(0)), t.upper().min(arb(1))
    lists = [list(w), list(a)]
    if hi < 1:  # keep [0, hi]
        lists = split_lists(lists, hi)[0]
        lo = lo / hi if hi > 0 else arb(0)
    if lo > 0:  # keep [lo, 1] of that
        lists = split_lists(lists, lo)[1]
    ws, vs = lists
    if not all(x > 0 for x in ws):
        return _terms(n, a, t) / _terms(n, w, t)
    out = vs[0] / ws[0]
    for v, x in zip(vs[1:], ws[1:]):
        out = out.union(v / x)
    return out


def _terms(n: int, coeffs, t: arb) -> arb:
    """sum_i coeffs[i] B_i^n(t) on a ball t, term by term in the Bernstein basis."""
    return sum((b * x for b, x in zip(basis_terms(n, t), coeffs)), arb(0))


def _arb_poly(n: int, coeffs) -> arb_poly:
    """sum_i coeffs[i] B_i^n(t) as an arb_poly in the monomial basis (for the derivative's enclosure)."""
    out = arb_poly([])
    for b, x in zip(basis(n), coeffs):
        out += arb_poly(b) * x
    return out
