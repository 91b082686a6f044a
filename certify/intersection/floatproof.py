"""The Krawczyk test in float64 ball arithmetic: a rigorous proof of a claim box without Arb.

:mod:`certify.kernel._cintersect` runs this very algorithm in C, operation for operation (so both backends
prove the same boxes with the same floats); this module is the pure-Python version and the statement of the argument.

**Balls.** A ball (m, r) of floats stands for [m - r, m + r]; :func:`certify.kernel.fp.badd`, ``bsub``,
``bmul`` enclose the exact sum, difference and product of any points of two balls, with every radius passed
through ``up`` (the error model and its lemma: :mod:`certify.kernel.fp`; ledger claims ``intersect.fp.*``).
An overflow gives inf or NaN; every decision below is a strict comparison that is false for NaN, so it then
fails safely.

**Polynomials.** A curve's scaled homogeneous Bernstein coefficients (:mod:`.floats`) are floats within e
of the exact ones, so each is the ball (c_i, e). De Casteljau in ball arithmetic at a float t (the ball
(t, 0), and 1 - t as the ball 1 - (t, 0)) encloses the exact intermediate values, hence p(t) and, from
the last two levels, p'(t) = n (b_1 - b_0). The second derivative over a ball T is enclosed by the same
scheme on the balls of n (n - 1) (c_{i+2} - 2 c_{i+1} + c_i) at the ball T. By the mean value theorem,
p'(T) lies in p'(m) + p''(T) [-r, r] and p(T) in p(m) + p'(T) [-r, r] (T = [m - r, m + r]): first-order
tight enclosures whatever the degree.

**Krawczyk** (Krawczyk 1969; Moore 1977; Neumaier, *Interval Methods for Systems of Equations*, Thm 5.1.7).
For F(t, s) = (Xa Wb - Xb Wa, Ya Wb - Yb Wa) (:mod:`.system`) on the box X = T x S with midpoint m, any
float matrix Y, F(m) and the Jacobian J(X) enclosed as above: if
K = m - Y F(m) + (I - Y J(X)) (X - m) lies in the interior of X, F has exactly one zero in X (for the exact
coefficients, which lie in the balls), and every zero of F in X lies in K. The box is accepted only when
both weights are certainly positive on it (W.m > W.r), so that F = 0 there means a(t) = b(s). Interior:
up(|fl(K.m - m)| + K.r) < r in each coordinate. Intervals from balls are rounded outward with
``nextafter``, one ulp beyond a single rounded operation.

:func:`prove` proves a claim box, then tightens the enclosure of its zero: by one proved step on a box of
radius 2^-40 around the float seed (inside the enclosure, so it holds that same zero), then by
X <- K(X) intersected with X while it shrinks (no proof needed: every zero of X stays in it), with both curves
moved by one float vector near the zero (:meth:`BallCurve.moved`): F is the same function, but its balls are
rounded at the size of the coordinates about that point, so the enclosure shrinks to what the coefficients'
errors allow rather than what coordinates of size |a(t)| allow.
"""
from __future__ import annotations

from ..kernel.fp import ONE, ZERO, badd, ball_hi, ball_lo, ball_of, bmul, bsub, up

JUMP = 2.0 ** -40  # radius of the box around the seed tried after the claim box is proved
TIGHTEN = 4  # at most this many K(X) intersected with X steps


def _finite(*xs) -> bool:
    for x in xs:
        if not (x[0] - x[0] == 0.0 and x[1] - x[1] == 0.0):
            return False
    return True


class BallPoly:
    """One coordinate polynomial of a curve: coefficient balls (c_i, e), and the balls of its second
    derivative's Bernstein coefficients n (n - 1) (c_{i+2} - 2 c_{i+1} + c_i)."""

    __slots__ = ("n", "c", "dd")

    def __init__(self, coeffs: list, e: float | None = None):
        """From float coefficients within ``e`` of the exact ones, or (``e`` None) from coefficient balls."""
        n = len(coeffs) - 1
        self.n = n
        self.c = c = coeffs if e is None else [(v, e) for v in coeffs]
        k = (float(n * (n - 1)), 0.0)
        self.dd = [bmul(k, bsub(bsub(c[i + 2], c[i + 1]), bsub(c[i + 1], c[i]))) for i in range(n - 1)]

    def at(self, m: float, r: float):
        """(p(m), p'(m), p(T), p'(T)) for the ball T = (m, r)."""
        n = self.n
        T = (m, 0.0)
        R = bsub(ONE, T)
        row = self.c
        d = ZERO
        while len(row) > 1:
            if len(row) == 2:
                d = bmul((float(n), 0.0), bsub(row[1], row[0]))
            row = [badd(bmul(R, row[i]), bmul(T, row[i + 1])) for i in range(len(row) - 1)]
        v = row[0]
        if n >= 2:
            Tb = (m, r)
            Rb = bsub(ONE, Tb)
            row = self.dd
            while len(row) > 1:
                row = [badd(bmul(Rb, row[i]), bmul(Tb, row[i + 1])) for i in range(len(row) - 1)]
            p2 = row[0]
        else:
            p2 = ZERO
        rad = (0.0, r)
        D = badd(d, bmul(p2, rad))
        V = badd(v, bmul(D, rad))
        return v, d, V, D


class BallCurve:
    """A curve's X, Y, W as :class:`BallPoly` (W None for a polynomial curve: W = 1 exactly)."""

    __slots__ = ("polys",)

    def __init__(self, X: list, Y: list, W: list | None, exy: float, ew: float):
        self.polys = (BallPoly(X, exy), BallPoly(Y, exy), None if W is None else BallPoly(W, ew))

    def moved(self, cx: float, cy: float) -> "BallCurve":
        """The curve moved by (-cx, -cy): the balls of X_i - cx W_i and Y_i - cy W_i hold the exact
        coefficients of the moved curve (W unchanged). Two curves moved by the same vector have the same F."""
        px, py, pw = self.polys
        out = BallCurve.__new__(BallCurve)
        if pw is None:
            sx, sy = [bsub(b, (cx, 0.0)) for b in px.c], [bsub(b, (cy, 0.0)) for b in py.c]
        else:
            sx = [bsub(b, bmul((cx, 0.0), w)) for b, w in zip(px.c, pw.c)]
            sy = [bsub(b, bmul((cy, 0.0), w)) for b, w in zip(py.c, pw.c)]
        out.polys = (BallPoly(sx), BallPoly(sy), pw)
        return out

    def at(self, m: float, r: float):
        """((x, y, w) at m, (x', y', w') at m, (X, Y, W) over T, (X', Y', W') over T)."""
        px, py, pw = self.polys
        x = px.at(m, r)
        y = py.at(m, r)
        w = (ONE, ZERO, ONE, ZERO) if pw is None else pw.at(m, r)
        return (x[0], y[0], w[0]), (x[1], y[1], w[1]), (x[2], y[2], w[2]), (x[3], y[3], w[3])


def kstep(A: BallCurve, B: BallCurve, mt: float, rt: float, ms: float, rs: float, Y):
    """One Krawczyk step on the box (mt +- rt) x (ms +- rs) with the float preconditioner Y:
    (proved, K_t, K_s) with K as balls; proved also requires both weights certainly positive."""
    (xa, ya, wa), _, (Xa, Ya, Wa), (DXa, DYa, DWa) = A.at(mt, rt)
    (xb, yb, wb), _, (Xb, Yb, Wb), (DXb, DYb, DWb) = B.at(ms, rs)
    f0 = bsub(bmul(xa, wb), bmul(xb, wa))
    f1 = bsub(bmul(ya, wb), bmul(yb, wa))
    j00 = bsub(bmul(DXa, Wb), bmul(Xb, DWa))
    j01 = bsub(bmul(Xa, DWb), bmul(DXb, Wa))
    j10 = bsub(bmul(DYa, Wb), bmul(Yb, DWa))
    j11 = bsub(bmul(Ya, DWb), bmul(DYb, Wa))
    y00, y01, y10, y11 = ((v, 0.0) for v in Y)
    g0 = badd(bmul(y00, f0), bmul(y01, f1))
    g1 = badd(bmul(y10, f0), bmul(y11, f1))
    m00 = bsub(ONE, badd(bmul(y00, j00), bmul(y01, j10)))
    n01 = badd(bmul(y00, j01), bmul(y01, j11))
    n10 = badd(bmul(y10, j00), bmul(y11, j10))
    m11 = bsub(ONE, badd(bmul(y10, j01), bmul(y11, j11)))
    Rt, Rs = (0.0, rt), (0.0, rs)
    kt = bsub(badd(bsub((mt, 0.0), g0), bmul(m00, Rt)), bmul(n01, Rs))
    ks = badd(bsub(bsub((ms, 0.0), g1), bmul(n10, Rt)), bmul(m11, Rs))
    wpos = Wa[0] > Wa[1] and Wb[0] > Wb[1]
    inside = up(abs(kt[0] - mt) + kt[1]) < rt and up(abs(ks[0] - ms) + ks[1]) < rs
    return bool(wpos and inside), kt, ks


def _meet(lo: float, hi: float, k) -> tuple[float, float]:
    klo, khi = ball_lo(k), ball_hi(k)
    return (klo if klo > lo else lo), (khi if khi < hi else hi)


def _near(A: BallCurve, B: BallCurve, t: float):
    """Both curves moved by the float point c of a at t, near their zero: the balls of F are then rounded at
    the size of the curves' coordinates about c rather than about the origin (F itself is unchanged)."""
    (x, y, w), _, _, _ = A.at(t, 0.0)
    cx, cy = x[0] / w[0], y[0] / w[0]
    if not (cx - cx == 0.0 and cy - cy == 0.0):
        return A, B
    return A.moved(cx, cy), B.moved(cx, cy)


def inverse(J) -> tuple | None:
    """A float approximation of J^-1 (the preconditioner), or None when J is near-singular (same test
    as :func:`.krawczyk._inverse`)."""
    a, b, c, d = J
    det = a * d - b * c
    scale = (abs(a) + abs(c)) * (abs(b) + abs(d))
    if not (abs(det) > 1e-14 * scale) or scale == 0 or det != det:
        return None
    return d / det, -b / det, -c / det, a / det


def prove(A: BallCurve, B: BallCurve, jacobian, claim):
    """Prove the claim (t, s, t_lo, t_hi, s_lo, s_hi) (a box around the float seed (t, s)); the
    preconditioner is the float inverse of ``jacobian`` (the float Jacobian at the seed). None when the test fails; else 16 floats: (t_lo, t_hi, s_lo, s_hi), an outward box of
    the unique zero of F in the claim box, then six balls (mid, rad): X, Y, W of a over that t-range and of
    b over that s-range (scaled as in :mod:`.floats`)."""
    t, s, tlo, thi, slo, shi = claim
    Y = inverse(jacobian)
    if Y is None:
        return None
    a1, a2 = t - tlo, thi - t
    rt = up(a1 if a1 > a2 else a2)
    a1, a2 = s - slo, shi - s
    rs = up(a1 if a1 > a2 else a2)
    ok, kt, ks = kstep(A, B, t, rt, s, rs, Y)
    if not ok:
        return None
    elo, ehi = _meet(ball_lo((t, rt)), ball_hi((t, rt)), kt)
    flo, fhi = _meet(ball_lo((s, rs)), ball_hi((s, rs)), ks)
    # the jump: a tiny proved box around the seed, inside the enclosure, holds the same (only) zero
    if ehi - elo > 2 * JUMP or fhi - flo > 2 * JUMP:
        jt, js = (t, JUMP), (s, JUMP)
        if elo < ball_lo(jt) and ball_hi(jt) < ehi and flo < ball_lo(js) and ball_hi(js) < fhi:
            ok, kt, ks = kstep(A, B, t, JUMP, s, JUMP, Y)
            if ok:
                elo, ehi = _meet(ball_lo(jt), ball_hi(jt), kt)
                flo, fhi = _meet(ball_lo(js), ball_hi(js), ks)
    An, Bn = _near(A, B, ball_of(elo, ehi)[0])
    for _ in range(TIGHTEN):
        bt, bs = ball_of(elo, ehi), ball_of(flo, fhi)
        _, kt, ks = kstep(An, Bn, bt[0], bt[1], bs[0], bs[1], Y)
        if not _finite(kt, ks):
            break
        nlo, nhi = _meet(elo, ehi, kt)
        mlo, mhi = _meet(flo, fhi, ks)
        if not (nlo <= nhi and mlo <= mhi):
            break  # cannot happen in exact arithmetic; be safe
        progress = (nhi - nlo) < 0.75 * (ehi - elo) or (mhi - mlo) < 0.75 * (fhi - flo)
        elo, ehi, flo, fhi = nlo, nhi, mlo, mhi
        if not progress:
            break
    bt, bs = ball_of(elo, ehi), ball_of(flo, fhi)
    _, _, pa, _ = A.at(bt[0], bt[1])
    _, _, pb, _ = B.at(bs[0], bs[1])
    return (elo, ehi, flo, fhi) + pa[0] + pa[1] + pa[2] + pb[0] + pb[1] + pb[2]
