"""Every height bound of the paper, as Arb balls enclosing the bound's exact value.

Notation (paper, section 1): w_i* are the standard-form weights (10), d_i the distances (2) of the
control points to the chord line, d = max_{1<=i<=n-1} d_i (6), m = min_{1<=i<=n-1} w_i*.
Each ``bound_*`` function returns a ball containing the exact value of the right-hand side of the cited
equation for the given curve. ``general_n`` and ``optimal`` are this project's own (see
``proofs/claims/beyond.toml`` for their proofs).
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from flint import arb, arb_poly, ctx, fmpq, fmpq_poly
from math import comb

from .curve import RationalBezier, as_curve
from .errors import CurveTypeError, InvalidCurveError
from .height import check_prec
from .kernel.balls import pow_ball, sqrt_nonnegative
from .kernel.maximize import maximize

SEVEN_THIRDS = fmpq(7, 3)


@dataclass(frozen=True)
class CurveData:
    """The quantities the bounds are made of, as balls (exact where the data allow)."""

    n: int
    w: list  # standard weights w_0* .. w_n*
    d: list  # distances d_0 .. d_n
    weights: tuple  # original weights (exact)
    polynomial: bool
    m_cmp: int | None  # exact sign of m - 7/3 (None for n < 2)

    @property
    def inner_w(self):
        return self.w[1:-1]

    @property
    def inner_d(self):
        return self.d[1:-1]

    def m(self) -> arb:
        return _min(self.inner_w)

    def dmax(self) -> arb:
        return _max(self.inner_d) if self.n >= 2 else arb(0)

    def wd(self):
        return [w * d for w, d in zip(self.inner_w, self.inner_d)]


def curve_data(curve: RationalBezier) -> CurveData:
    """Collect w_i*, d_i at the working precision; raises InvalidCurveError when P0 == Pn."""
    curve = as_curve(curve)
    d = curve.distances()
    return CurveData(
        n=curve.degree,
        w=curve.standard_weights(),
        d=d,
        weights=curve.weights,
        polynomial=curve.is_polynomial,
        m_cmp=curve.compare_m(SEVEN_THIRDS) if curve.degree >= 2 else None,
    )


def _max(xs):
    out = xs[0]
    for x in xs[1:]:
        out = out.max(x)
    return out


def _min(xs):
    out = xs[0]
    for x in xs[1:]:
        out = out.min(x)
    return out


def _need(c: CurveData, degree: int | None = None, at_least: int | None = None, name: str = ""):
    if degree is not None and c.n != degree:
        raise InvalidCurveError(f"{name} applies to degree {degree} curves only, this curve has degree {c.n}")
    if at_least is not None and c.n < at_least:
        raise InvalidCurveError(f"{name} needs degree >= {at_least}, this curve has degree {c.n}")


# -- the bounds, on curve data ----------------------------------------------------------------------
def lane_riesenfeld(c: CurveData) -> arb:
    """Eq (2) (Lane-Riesenfeld): h_n(t) <= d = max_i d_i (convex hull property)."""
    return c.dmax()


def wang_xu(c: CurveData) -> arb:
    """Eq (5) (Wang-Xu, Theorem A): h_n <= {1 - [1 + max(w_0,w_n) max_inner w_i / (w_0 w_n) (2^(n-1)-1)]^-1} d.

    The factor is computed exactly from the original weights."""
    w = c.weights
    if c.n < 2:
        return arb(0)
    k = max(w[0], w[-1]) * max(w[1:-1]) / (w[0] * w[-1]) * (2 ** (c.n - 1) - 1)
    return arb(k / (1 + k)) * c.dmax()


def eq7(c: CurveData) -> arb:
    """Eq (7) (corollary, polynomial curves, equal weights): h_n(t) <= d (2^n - 2) / 2^n."""
    if not c.polynomial:
        raise InvalidCurveError("eq (7) applies to polynomial curves (all weights equal) only")
    return arb(fmpq(2 ** c.n - 2, 2 ** c.n)) * c.dmax()


def eq12(c: CurveData) -> arb:
    """Eq (12) (Theorem 2, n = 2): max h_2 = w1* d1 / (1 + w1*) = w1 d1 / (w1 + sqrt(w0 w2)) exactly."""
    _need(c, 2, name="eq (12)")
    w = c.weights
    return arb(w[1]) * c.d[1] / (arb(w[1]) + arb(w[0] * w[2]).sqrt())


def eq13(c: CurveData) -> arb:
    """Eq (13) (Theorem 3a, n = 3): h_3 <= 3 / (1 + 3m) max(w1* d1, w2* d2)."""
    _need(c, 3, name="eq (13)")
    return 3 / (1 + 3 * c.m()) * _max(c.wd())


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
    """Eq (16) (Theorem 3c(2), n = 3, m >= 7/3):
    h_3 <= 6 / (6m + sqrt(12m-3) - 3) sqrt((sqrt(12m-3) - 1) / (sqrt(12m-3) + 3)) sqrt((w1* d1)^2 + (w2* d2)^2)."""
    _need(c, 3, name="eq (16)")
    m = c.m()
    s = (12 * m - 3).sqrt()
    a, b = c.wd()
    return 6 / (6 * m + s - 3) * ((s - 1) / (s + 3)).sqrt() * sqrt_nonnegative(pow_ball(a, 2) + pow_ball(b, 2))


def eq17(c: CurveData) -> arb:
    """Eq (17) (Theorem 4, n = 4): h_4 <= 7 / (1 + 7m) max(w1* d1, w2* d2, w3* d3)."""
    _need(c, 4, name="eq (17)")
    return 7 / (1 + 7 * c.m()) * _max(c.wd())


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
    return k / (1 + k * c.m()) * _max(c.wd())


def optimal(c: CurveData, prec: int = 128) -> arb:
    """This project's own: max over t in [0, 1] of the right side of (11),
    R(t) = sum_{i=1}^{n-1} B_i(t) w_i* d_i / sum_{i=0}^{n} B_i(t) w_i*, enclosed by Arb branch-and-bound.
    Every bound of the paper is derived from (11), so this is the tightest bound the data (d_i, w_i*) allow.
    Its validity is (11) itself: ledger ``eq11`` (n = 3, in space), ``beyond.eq11.n2``/``n4``/``n5`` (planar)
    and Theorem 1 (``T1``, space to plane)."""
    if c.n < 2:
        return arb(0)
    # On boxes, R is enclosed by the rational convex hull of its control values on the box, not by
    # N(t) / D(t) in the monomial basis: that form cancels catastrophically when the w_i* are large (e.g.
    # 1e6), its enclosures became [+/- inf], and the bound came back infinite.
    n = c.n
    a = [arb(0)] + c.wd() + [arb(0)]
    num, den = _bernstein(n, a), _bernstein(n, c.w)
    dnum, dden = num.derivative(), den.derivative()

    def f(t):
        if t.rad() == 0:  # a point: the Bernstein basis has no cancellation (all terms >= 0)
            return _bernstein_ball(n, a, t) / _bernstein_ball(n, c.w, t)
        return _rational_hull(n, c.w, a, t)

    da = [n * (a[i + 1] - a[i]) for i in range(n)]
    dw = [n * (c.w[i + 1] - c.w[i]) for i in range(n)]
    wmin = _min(c.w).lower()  # D(t) = sum B_i(t) w_i* >= min w_i* on [0, 1], as sum B_i = 1

    def df(t):
        q = den(t)
        out = (dnum(t) * q - num(t) * dden(t)) / (q * q)
        if out.is_finite():
            return out
        # the Bernstein basis, finite where the monomial one cancels; on wide boxes, where the ball of D
        # reaches 0, |R'| <= (|N'| |D| + |N| |D'|) / (min w_i*)^2
        q, dn, nn, dq = (_bernstein_ball(n, c.w, t), _bernstein_ball(n - 1, da, t), _bernstein_ball(n, a, t),
                         _bernstein_ball(n - 1, dw, t))
        if q > 0:
            return (dn * q - nn * dq) / (q * q)
        return arb(0, ((abs(dn) * abs(q) + abs(nn) * abs(dq)) / (wmin * wmin)).upper())

    return maximize(f, df, prec=prec).value


def _rational_hull(n: int, w, a, t: arb) -> arb:
    """A ball containing {sum a_i B_i(x) / sum w_i B_i(x) : x in t, 0 <= x <= 1}: the control values of the
    rational function restricted to [t.lower(), t.upper()] (de Casteljau) enclose it, as its weights
    stay positive (the rational convex hull property). Tight on small boxes, unlike N(t) / D(t)."""
    lo, hi = t.lower().max(arb(0)), t.upper().min(arb(1))
    hom = [(wi, ai) for wi, ai in zip(w, a)]
    if hi < 1:  # keep [0, hi]
        hom = _split(hom, hi)[0]
        lo = lo / hi if hi > 0 else arb(0)
    if lo > 0:  # keep [lo, 1] of that
        hom = _split(hom, lo)[1]
    if not all(h[0] > 0 for h in hom):
        return _bernstein_ball(n, a, t) / _bernstein_ball(n, w, t)
    vals = [h[1] / h[0] for h in hom]
    out = vals[0]
    for v in vals[1:]:
        out = out.union(v)
    return out


def _split(hom, t):
    rows = [list(hom)]
    s = 1 - t
    while len(rows[-1]) > 1:
        prev = rows[-1]
        rows.append([(s * p[0] + t * r[0], s * p[1] + t * r[1]) for p, r in zip(prev, prev[1:])])
    return [r[0] for r in rows], [r[-1] for r in reversed(rows)]


def _bernstein_ball(n: int, coeffs, t: arb) -> arb:
    """sum_i coeffs[i] B_i^n(t) on a ball t, term by term in the Bernstein basis."""
    s = 1 - t
    return sum((comb(n, i) * t**i * s ** (n - i) * a for i, a in enumerate(coeffs)), arb(0))


def _bernstein(n: int, coeffs) -> arb_poly:
    out = arb_poly([])
    for i, a in enumerate(coeffs):
        basis = fmpq_poly([comb(n, i)]) * fmpq_poly([0, 1]) ** i * fmpq_poly([1, -1]) ** (n - i)
        out += arb_poly(basis) * a
    return out


# -- the table of bounds ------------------------------------------------------------------------------
BOUNDS: dict[str, Callable[[CurveData], arb]] = {
    "lane_riesenfeld": lane_riesenfeld,
    "wang_xu": wang_xu,
    "eq7": eq7,
    "eq12": eq12,
    "eq13": eq13,
    "eq14": eq14,
    "eq15": eq15,
    "eq16": eq16,
    "eq17": eq17,
    "eq18": eq18,
    "general_n": general_n,
    "optimal": optimal,
}

PAPER_BOUNDS = ("eq12", "eq13", "eq14", "eq15", "eq16", "eq17", "eq18")  # the paper's own, (12)-(18)
PROJECT_BOUNDS = ("general_n", "optimal")  # beyond the paper


def applicable(c: CurveData) -> list[str]:
    """Names of the bounds that apply to a curve: by degree; eq7 only for equal weights; eq15 when
    m <= 7/3 and eq16 when m >= 7/3, decided exactly (both at m = 7/3)."""
    names = ["lane_riesenfeld", "wang_xu"]
    if c.polynomial:
        names.append("eq7")
    if c.n == 2:
        names.append("eq12")
    elif c.n == 3:
        names += ["eq13", "eq14"]
        if c.m_cmp <= 0:
            names.append("eq15")
        if c.m_cmp >= 0:
            names.append("eq16")
    elif c.n == 4:
        names += ["eq17", "eq18"]
    if c.n >= 2:
        names.append("general_n")
    names.append("optimal")
    return names


def _smallest(values: dict[str, arb], names) -> arb | None:
    chosen = [values[k] for k in names if k in values]
    return _min(chosen) if chosen else None


def all_bounds(curve: RationalBezier, prec: int = 128) -> dict[str, arb]:
    """Every applicable bound (keys as in :data:`BOUNDS`) plus ``zhang_wang`` (the smallest of the paper's
    (12)-(18)) and ``best`` (the smallest of all). Each value encloses the exact bound."""
    curve, prec = as_curve(curve), check_prec(prec)
    with ctx.workprec(prec + 16):
        return _all_bounds(curve_data(curve), prec)


def _all_bounds(c: CurveData, prec: int) -> dict[str, arb]:
    out = {}
    for name in applicable(c):
        fn = BOUNDS[name]
        out[name] = fn(c, prec) if name == "optimal" else fn(c)
    zw = _smallest(out, PAPER_BOUNDS)
    if zw is not None:
        out["zhang_wang"] = zw
    out["best"] = _smallest(out, list(BOUNDS))
    return out


def bound(curve: RationalBezier, name: str, prec: int = 128) -> arb:
    """One bound by name (a key of :data:`BOUNDS`, or ``zhang_wang`` / ``best``); InvalidCurveError if it
    does not apply to this curve."""
    curve, prec = as_curve(curve), check_prec(prec)
    if not isinstance(name, str):
        raise CurveTypeError(f"the bound's name must be a string, got {type(name).__name__} {name!r}")
    with ctx.workprec(prec + 16):
        c = curve_data(curve)
        if name == "zhang_wang":  # the paper's (12)-(18) only: no need for the costly optimal
            chosen = [BOUNDS[k](c) for k in applicable(c) if k in PAPER_BOUNDS]
            if not chosen:
                raise InvalidCurveError(f"zhang_wang ((12)-(18)) does not apply to a degree {c.n} curve")
            return _min(chosen)
        if name == "best":
            return _all_bounds(c, prec)["best"]
        if name not in BOUNDS:
            raise InvalidCurveError(f"unknown bound {name!r}; known: {', '.join(list(BOUNDS) + ['zhang_wang', 'best'])}")
        if name not in applicable(c):
            raise InvalidCurveError(f"bound {name} does not apply to this curve (degree {c.n})")
        fn = BOUNDS[name]
        return fn(c, prec) if name == "optimal" else fn(c)


# -- one function per bound, on a curve ---------------------------------------------------------------
def _on_curve(name: str):
    def fn(curve: RationalBezier, prec: int = 128) -> arb:
        return bound(curve, name, prec)

    fn.__name__ = fn.__qualname__ = f"bound_{name}"
    source = BOUNDS.get(name)
    fn.__doc__ = (source.__doc__ if source else f"The {name} bound.") + (
        "\n\nOn a curve: returns a ball enclosing the bound's exact value at ``prec`` bits; raises "
        "InvalidCurveError when the bound does not apply to the curve."
    )
    return fn


bound_lane_riesenfeld = _on_curve("lane_riesenfeld")
bound_wang_xu = _on_curve("wang_xu")
bound_eq7 = _on_curve("eq7")
bound_eq12 = _on_curve("eq12")
bound_eq13 = _on_curve("eq13")
bound_eq14 = _on_curve("eq14")
bound_eq15 = _on_curve("eq15")
bound_eq16 = _on_curve("eq16")
bound_eq17 = _on_curve("eq17")
bound_eq18 = _on_curve("eq18")
bound_general_n = _on_curve("general_n")
bound_optimal = _on_curve("optimal")
bound_zhang_wang = _on_curve("zhang_wang")
bound_best = _on_curve("best")
