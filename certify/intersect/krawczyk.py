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


def krawczyk_step(system, T: arb, S: arb):
    """One Krawczyk step: (proved, K_t, K_s), or None when no preconditioner exists."""
    mt, ms = T.mid(), S.mid()
    _, jf = system.fFJ(float(mt), float(ms))
    Y = _inverse(jf)
    if Y is None:
        return None
    y00, y01, y10, y11 = (arb(v) for v in Y)
    f1, f2 = system.F(mt, ms)
    j00, j01, j10, j11 = system.J(T, S)
    dt, ds = T - mt, S - ms
    kt = mt - (y00 * f1 + y01 * f2) + (1 - (y00 * j00 + y01 * j10)) * dt - (y00 * j01 + y01 * j11) * ds
    ks = ms - (y10 * f1 + y11 * f2) - (y10 * j00 + y11 * j10) * dt + (1 - (y10 * j01 + y11 * j11)) * ds
    if not (kt.is_finite() and ks.is_finite()):
        return None
    proved = bool(T.contains_interior(kt) and S.contains_interior(ks))
    return proved, kt, ks


def krawczyk(system, T: arb, S: arb, shrink: int = 12) -> KrawczykResult | None:
    """Test the box T x S; when proved, iterate X <- K(X) ∩ X (at most ``shrink`` times, while it still
    shrinks) to tighten the enclosure of the zero. None when the test fails (no conclusion) or the weights
    may vanish on X."""
    if not system.weights_positive(T, S):
        return None
    step = krawczyk_step(system, T, S)
    if step is None or not step[0]:
        return None
    kt, ks = T.intersection(step[1]), S.intersection(step[2])
    for _ in range(shrink):
        if kt.rel_accuracy_bits() >= ctx.prec - 8 and ks.rel_accuracy_bits() >= ctx.prec - 8:
            break
        step = krawczyk_step(system, kt, ks)
        if step is None or not (kt.overlaps(step[1]) and ks.overlaps(step[2])):
            break
        nt, ns = kt.intersection(step[1]), ks.intersection(step[2])
        progress = nt.rad() < kt.rad() * 0.75 or ns.rad() < ks.rad() * 0.75
        kt, ks = nt, ns
        if not progress:
            break
    return KrawczykResult(True, kt, ks)
