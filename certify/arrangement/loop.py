"""The self-intersections of a polynomial cubic in closed form, exactly: no loop, or its one double point.

Write the cubic in power form B(t) = a t^3 + b t^2 + c t + d (a, b, c, d exact rational 2-vectors). For
s != t, with sigma = s + t and pi = s t,

    (B(t) - B(s)) / (t - s) = a (sigma^2 - pi) + b sigma + c,                                         (1)
    B'(t) x B'(s) = (t - s) [6 (a x b) pi + 3 (a x c) sigma + 2 (b x c)].                             (2)

**Lemma.** Let a x b != 0 (then a != 0). The system a (sigma^2 - pi) + b sigma + c = 0 has exactly one
solution, obtained by crossing and dotting it with a (a basis with a's normal):

    sigma = -(a x c) / (a x b),    pi = sigma^2 + ((a . b) sigma + a . c) / (a . a),                  (3)

and every pair s != t with B(s) = B(t), and every cusp (t = s, B'(t) = 0, the system at sigma = 2t,
pi = t^2), has this (sigma, pi). Let D = sigma^2 - 4 pi, the discriminant of z^2 - sigma z + pi.

* D < 0: no real t != s has B(t) = B(s) and B' never vanishes: no self-intersection, no cusp.
* D > 0: the only pair is t0 < s0 = (sigma -+ sqrt D) / 2, and B' never vanishes; by (2) and (3)
  B'(t0) x B'(s0) = -(t0 - s0) (a x b) D, of absolute value |a x b| D^(3/2) != 0: the branches cross
  transversally. It is a self-intersection of the curve iff 0 <= t0 and s0 <= 1; with no root at 0 or 1
  (pi != 0, 1 - sigma + pi != 0), both roots lie in (0, 1) iff pi > 0, sigma > 0, sigma < 2 and
  1 - sigma + pi > 0 (the product and sum of the roots, and of 1 minus the roots, are positive).

Everything else — a x b = 0 (degree drop, a curve on one line that may overlap itself), D = 0 (a cusp), a
root exactly at 0 or 1 — is left to the general path (:mod:`.selfx`), as are rational curves, closed
contours and other degrees (:func:`cubic_loop` returns None there). All decisions are exact (``fmpq``);
only the box of the double point uses Arb: sqrt(D) at a precision where t0 and s0 are apart, inside (0, 1)
and narrower than tol / 4 (the general path's unique boxes), the point as B over the t ball.
"""
from __future__ import annotations

from flint import arb, ctx, fmpq

from ..kernel.bernstein import evaluate_power, to_power
from .pieces import UNIQUE, Box

START_PREC = 64
MAX_PREC = 1 << 14  # a double point the precision loop has not separated by then is left to the general path


def power_form(points) -> tuple:
    """(a, b, c, d) with B(t) = a t^3 + b t^2 + c t + d for the cubic with control points ``points``."""
    xs, ys = (to_power([p[k] for p in points]) for k in (0, 1))
    return tuple((xs[k], ys[k]) for k in (3, 2, 1, 0))


def _cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def _dot(u, v):
    return u[0] * v[0] + u[1] * v[1]


def double_point(form):
    """(sigma, pi, D) of (3) for the cubic of power form ``form`` (:func:`power_form`), or None when a x b = 0
    (the lemma does not apply)."""
    a, b, c, _d = form
    ab = _cross(a, b)
    if ab == 0:
        return None
    sigma = -_cross(a, c) / ab
    pi = sigma * sigma + (_dot(a, b) * sigma + _dot(a, c)) / _dot(a, a)
    u = sigma * sigma - pi
    if any(ak * u + bk * sigma + ck != 0 for ak, bk, ck in zip(a, b, c)):
        return None  # (3) solves (1) = 0 whenever a x b != 0; kept as an exact check
    return sigma, pi, sigma * sigma - 4 * pi


def _box(form, sigma: fmpq, d: fmpq, tol: fmpq):
    """The UNIQUE box of the double point (sigma -+ sqrt d) / 2 (both in (0, 1)) of the cubic of power form
    ``form``, or None if the precision loop gives up."""
    a, b, c, p0 = form
    prec = START_PREC
    while prec <= MAX_PREC:
        with ctx.workprec(prec):
            r = arb(d).sqrt()
            t, s = (arb(sigma) - r) / 2, (arb(sigma) + r) / 2
            box = Box(t, s, tuple(evaluate_power((p0[k], c[k], b[k], a[k]), t) for k in (0, 1)), UNIQUE)
        t, s = box.t, box.s  # as the records keep them (:func:`certify.kernel.balls.stable`)
        if t.lower() > 0 and t.upper() < s.lower() and s.upper() < 1 and 8 * t.rad() <= tol and 8 * s.rad() <= tol:
            return box
        prec *= 2
    return None


def cubic_loop(curve, tol: fmpq):
    """The self-intersections of a polynomial cubic settled by the lemma: a list of boxes (empty, or the one
    UNIQUE box of the double point: t, s balls narrower than tol / 4 holding t0 < s0, the point as balls), or
    None when the lemma leaves the case to the general path (see the module docstring)."""
    if curve.degree != 3 or curve.dimension != 2 or not curve.is_polynomial:
        return None
    form = power_form(curve.points)
    got = double_point(form)
    if got is None:
        return None
    sigma, pi, d = got
    if d < 0:
        return []
    if d == 0:
        return None
    q = 1 - sigma + pi  # (1 - t0)(1 - s0)
    if pi == 0 or q == 0:
        return None
    if pi > 0 and sigma > 0 and sigma < 2 and q > 0:
        box = _box(form, sigma, d, tol)
        return None if box is None else [box]
    return []


__all__ = ["cubic_loop", "double_point", "power_form"]
