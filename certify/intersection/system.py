"""The intersection equations F(t, s) = 0 of two rational curves a = (Xa, Ya)/Wa and b = (Xb, Yb)/Wb,
in homogeneous form (no division, valid on the polynomial extension of both curves beyond [0, 1]):

    F1 = Xa(t) Wb(s) - Xb(s) Wa(t),    F2 = Ya(t) Wb(s) - Yb(s) Wa(t).

Wherever Wa(t), Wb(s) > 0, F = 0 exactly when a(t) = b(s). Polynomial curves have W = 1 (F = a(t) - b(s)).
Arb versions enclose F and its Jacobian over boxes; float versions serve Newton seeding only.
"""
from __future__ import annotations

import math

from flint import arb, arb_poly, ctx, fmpq_poly

from ..kernel.bernstein import basis, evaluate_power, to_fmpq_poly
from .percurve import per_curve


def _float(c) -> float:
    try:
        return float(c)
    except OverflowError:  # beyond 1.8e308: a seed from it is useless, never wrong (floats decide nothing)
        return math.copysign(math.inf, c)


def _float_coeffs(p: fmpq_poly) -> list[float]:
    return [_float(c) for c in p.coeffs()] or [0.0]


_NARROW = 2.0 ** -20  # balls narrower than this are evaluated by Horner directly (overestimation ~ radius)
_ARB_BASIS: dict = {}


def _arb_basis(n: int) -> list:
    """The Bernstein basis (:func:`certify.kernel.bernstein.basis`) as arb_poly at the current precision
    (exact: integer coefficients), cached per precision."""
    key = (n, ctx.prec)
    got = _ARB_BASIS.get(key)
    if got is None:
        got = _ARB_BASIS[key] = [arb_poly(B) for B in basis(n)]
    return got


class CurvePolys:
    """The polynomials X, Y, W of one curve (homogeneous form; W = 1 for a polynomial curve): exact in
    Q[t] (``exact``, computed on first use: the exact analyses need them), as Arb polynomials per
    precision (``arbs``: built from the Bernstein coefficients in Arb, whose balls contain the exact
    monomial coefficients) and as floats (``fl``, seeds only)."""

    def __init__(self, curve):
        self.polynomial = poly = curve.is_polynomial
        self.degree = n = curve.degree
        pts, ws = curve.points, curve.weights
        if poly:  # equal weights: divide them out
            self.bern = ([p[0] for p in pts], [p[1] for p in pts], None)
        else:
            self.bern = ([wi * p[0] for p, wi in zip(pts, ws)], [wi * p[1] for p, wi in zip(pts, ws)], list(ws))
        self._exact = None
        self._fl = None
        self._arbs: dict = {}
        self.n = n

    @property
    def exact(self):
        if self._exact is None:
            bx, by, bw = self.bern
            x, y = to_fmpq_poly(bx), to_fmpq_poly(by)
            w = fmpq_poly([1]) if bw is None else to_fmpq_poly(bw)
            self._exact = ((x, y, w), (x.derivative(), y.derivative(), w.derivative()))
        return self._exact[0]

    @property
    def dexact(self):
        self.exact
        return self._exact[1]

    @property
    def fl(self):
        if self._fl is None:
            self._fl = ([_float_coeffs(p) for p in self.exact], [_float_coeffs(p) for p in self.dexact])
        return self._fl[0]

    @property
    def dfl(self):
        self.fl
        return self._fl[1]

    def arbs(self):
        """(polys, derivative polys) as arb_poly at the current precision (kept per precision)."""
        got = self._arbs.get(ctx.prec)
        if got is None:
            basis = _arb_basis(self.n)
            polys = []
            for b in self.bern:
                if b is None:
                    polys.append(arb_poly([1]))
                    continue
                acc = arb_poly([])
                for bi, B in zip(b, basis):
                    if bi != 0:
                        acc += B * arb(bi)
                polys.append(acc)
            got = (polys, [p.derivative() for p in polys])
            self._arbs[ctx.prec] = got
        return got

    def _centered(self, t: arb):
        """The polynomials re-expanded at the midpoint m of the ball t (exact composition with m + x, in
        Arb), to be evaluated at x in [-r, r]: ranges over a box without the huge overestimation of
        Horner's rule on monomial coefficients of high degree or extreme weights."""
        m = t.mid()
        shift = arb_poly([m, 1])
        (x, y, w), _ = self.arbs()
        polys = [x(shift), y(shift)] + ([] if self.polynomial else [w(shift)])
        return polys, arb(0, t.rad())

    def weight(self, t: arb) -> arb:
        if self.polynomial:
            return arb(1)
        w = self.arbs()[0][2]
        if t.rad() == 0:
            return w(t)
        polys, x = self._centered(t)
        return polys[2](x)

    def point(self, t: arb) -> tuple[arb, arb]:
        """An enclosure of the curve's point at the ball t (X(t) / W(t), Y(t) / W(t))."""
        (x, y, w), _ = self.arbs()
        if self.polynomial:
            return x(t), y(t)
        wt = w(t)
        return x(t) / wt, y(t) / wt

    def values(self, t: arb, centered: bool = False):
        """Enclosures of X, Y, W and their derivatives over the ball t (centered form for a wide ball, or
        for any ball that is not a point when ``centered``: Horner's rule on monomial coefficients overestimates
        a value that cancels, such as a derivative near two close zeros, by about |coefficients| times the
        radius)."""
        if (not t.rad() > 0) if centered else (self.degree <= 2 or not t.rad() > _NARROW):  # Horner is tight enough
            (x, y, w), (dx, dy, dw) = self.arbs()
            if self.polynomial:
                return x(t), y(t), arb(1), dx(t), dy(t), arb(0)
            return x(t), y(t), w(t), dx(t), dy(t), dw(t)
        polys, u = self._centered(t)
        vals = [p(u) for p in polys] + [p.derivative()(u) for p in polys]
        if self.polynomial:
            return vals[0], vals[1], arb(1), vals[2], vals[3], arb(0)
        return vals[0], vals[1], vals[2], vals[3], vals[4], vals[5]

    def fvalues(self, t: float):
        x, y, w = (evaluate_power(c, t) for c in self.fl)
        dx, dy, dw = (evaluate_power(c, t) for c in self.dfl)
        return x, y, w, dx, dy, dw


#: CurvePolys of a curve, cached (LRU keyed by the object; many pairs share a curve).
curve_polys = per_curve(CurvePolys)


class System:
    """F and its Jacobian for the pair of curves (a, b)."""

    def __init__(self, a, b):
        self.a, self.b = curve_polys(a), curve_polys(b)
        self.centered = False  # centered forms on every box (see CurvePolys.values)

    def F(self, t: arb, s: arb) -> tuple[arb, arb]:
        xa, ya, wa, _, _, _ = self.a.values(t, self.centered)
        xb, yb, wb, _, _, _ = self.b.values(s, self.centered)
        return xa * wb - xb * wa, ya * wb - yb * wa

    def J(self, t: arb, s: arb) -> tuple[arb, arb, arb, arb]:
        """(dF1/dt, dF1/ds, dF2/dt, dF2/ds) enclosed over the box t x s."""
        xa, ya, wa, dxa, dya, dwa = self.a.values(t, self.centered)
        xb, yb, wb, dxb, dyb, dwb = self.b.values(s, self.centered)
        return (dxa * wb - xb * dwa, xa * dwb - dxb * wa,
                dya * wb - yb * dwa, ya * dwb - dyb * wa)

    def fFJ(self, t: float, s: float):
        """Float F and Jacobian at a point (for Newton seeding; not rigorous)."""
        xa, ya, wa, dxa, dya, dwa = self.a.fvalues(t)
        xb, yb, wb, dxb, dyb, dwb = self.b.fvalues(s)
        f = (xa * wb - xb * wa, ya * wb - yb * wa)
        j = (dxa * wb - xb * dwa, xa * dwb - dxb * wa, dya * wb - yb * dwa, ya * dwb - dyb * wa)
        return f, j

    def weights_positive(self, t: arb, s: arb) -> bool:
        """Both weights certainly > 0 over the box (so F = 0 there means a(t) = b(s))."""
        return bool(self.a.weight(t) > 0 and self.b.weight(s) > 0)
