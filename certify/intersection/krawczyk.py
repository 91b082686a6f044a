"""The Krawczyk test on a parameter box X = T x S for F(t, s) = 0 (see :mod:`.system`).

K(X) = m - Y F(m) + (I - Y J(X)) (X - m), with m the midpoint of X, J(X) an Arb enclosure of the Jacobian
over X and Y a float approximation of the inverse of J(m) (any Y is valid; a good one makes K small).
Every zero of F in X lies in K(X); if K(X) lies in the interior of X, F has exactly one zero in X
(Krawczyk 1969, Moore 1977). The test itself is done in Arb, so the conclusion is rigorous.
"""
from __future__ import annotations

from dataclasses import dataclass

from flint import arb, ctx


@dataclass(frozen=True)
class KrawczykResult:
    proved: bool  # K(X) in the interior of X: exactly one zero in X
    t: arb  # K(X) intersected with X: contains every zero of F in X
    s: arb


def _inverse(j) -> tuple | None:
    a, b, c, d = j
    det = a * d - b * c
    scale = (abs(a) + abs(c)) * (abs(b) + abs(d))
    if not det or scale == 0 or abs(det) <= 1e-14 * scale or det != det:
        return None
    return (d / det, -b / det, -c / det, a / det)


def preconditioner(system, t: float, s: float) -> tuple | None:
    """Y: a float approximation of J(t, s)^-1 as four exact arb numbers, or None (near-singular)."""
    _, jf = system.fFJ(t, s)
    Y = _inverse(jf)
    if Y is None:
        return None
    return tuple(arb(v) for v in Y)


def arb_preconditioner(system, t: arb, s: arb) -> tuple | None:
    """Y: the midpoints of an Arb inverse of J(t, s) (t, s balls, usually exact points), as four exact arb
    numbers; None when the enclosure of det J contains 0. For boxes below float resolution, where the
    float Jacobian is too coarse (close zeros: J nearly singular)."""
    a, b, c, d = system.J(t, s)
    det = a * d - b * c
    if det.contains(0):
        return None
    return tuple(arb(v.mid()) for v in (d / det, -b / det, -c / det, a / det))


def krawczyk_step(system, T: arb, S: arb, Y: tuple | None = None):
    """One Krawczyk step: (proved, K_t, K_s), or None when no preconditioner exists. ``Y`` (from
    :func:`preconditioner`) defaults to the inverse Jacobian at the midpoint."""
    mt, ms = T.mid(), S.mid()
    if Y is None:
        Y = preconditioner(system, float(mt), float(ms))
        if Y is None:
            return None
    y00, y01, y10, y11 = Y
    f1, f2 = system.F(mt, ms)
    j00, j01, j10, j11 = system.J(T, S)
    dt, ds = T - mt, S - ms
    kt = mt - (y00 * f1 + y01 * f2) + (1 - (y00 * j00 + y01 * j10)) * dt - (y00 * j01 + y01 * j11) * ds
    ks = ms - (y10 * f1 + y11 * f2) - (y10 * j00 + y11 * j10) * dt + (1 - (y10 * j01 + y11 * j11)) * ds
    if not (kt.is_finite() and ks.is_finite()):
        return None
    proved = bool(T.contains_interior(kt) and S.contains_interior(ks))
    return proved, kt, ks


def krawczyk(system, T: arb, S: arb, shrink: int = 12, target: float | None = None,
             seed: tuple | None = None, precond=None) -> KrawczykResult | None:
    """Test the box T x S; when proved, tighten the enclosure of its zero: first, when a float ``seed``
    (t, s) near the zero is given, by one step on a box of radius 2^-40 around it (proved too, so the
    zero lies there), then by X <- K(X) ∩ X (at most ``shrink`` times, while it shrinks, until the radius is
    below ``target``, default 2^(8 - prec)). None when the test fails (no conclusion) or the weights may
    vanish on X. One preconditioner Y (float inverse Jacobian at the seed or the midpoint, from
    ``precond(t, s)`` when given) serves every step: any Y is valid, and a float-accurate one is as good as
    any once the box is small."""
    if not system.weights_positive(T, S):
        return None
    st, ss = seed if seed is not None else (float(T.mid()), float(S.mid()))
    Y = (precond or (lambda t, s: preconditioner(system, t, s)))(st, ss)
    if Y is None:
        return None
    step = krawczyk_step(system, T, S, Y)
    if step is None or not step[0]:
        return None
    kt, ks = T.intersection(step[1]), S.intersection(step[2])
    goal = arb(2) ** (8 - ctx.prec) if target is None else arb(target)

    def done(x, y):
        return (x.rad() <= goal * (1 + abs(x.mid())) and y.rad() <= goal * (1 + abs(y.mid()))) or (
            x.rel_accuracy_bits() >= ctx.prec - 8 and y.rel_accuracy_bits() >= ctx.prec - 8)

    if seed is not None and not done(kt, ks):
        bt, bs = arb(st, 2.0 ** -40), arb(ss, 2.0 ** -40)
        if kt.contains(bt) and ks.contains(bs):
            jump = krawczyk_step(system, bt, bs, Y)
            if jump is not None and jump[0]:
                kt, ks = bt.intersection(jump[1]), bs.intersection(jump[2])
    for _ in range(shrink):
        if done(kt, ks):
            break
        step = krawczyk_step(system, kt, ks, Y)
        if step is None or not (kt.overlaps(step[1]) and ks.overlaps(step[2])):
            break
        nt, ns = kt.intersection(step[1]), ks.intersection(step[2])
        progress = nt.rad() < kt.rad() * 0.75 or ns.rad() < ks.rad() * 0.75
        kt, ks = nt, ns
        if not progress:
            break
    return KrawczykResult(True, kt, ks)
