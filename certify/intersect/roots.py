"""Real roots of exact rational polynomials in [0, 1]: rational roots exactly (from the factorisation over
Q), irrational ones as certified Arb balls (python-flint's root isolation), refined until their position
relative to 0 and 1 is decided."""
from __future__ import annotations

from math import isqrt

from flint import arb, ctx, fmpq, fmpq_poly

_REFINE = (1, 2, 4, 8)


def quadratic_roots(f: fmpq_poly, bits: int) -> list[tuple[fmpq, fmpq]]:
    """The real roots of an irreducible quadratic f, each in a rational interval (lo, hi) of width at most
    2^-bits that holds no other root, from the quadratic formula with exact integer square roots: with
    f = a x^2 + b x + c (integers), D = b^2 - 4ac and s = isqrt(D 4^k), sqrt(D) lies in [s, s + 1] / 2^k.
    (Arb's root finder takes seconds on quadratics whose coefficients have hundreds of digits.)"""
    c, b, a = (int(x) for x in f.numer().coeffs())
    D = b * b - 4 * a * c
    if D <= 0:
        return []
    k = max(bits, 0) + 2
    r = isqrt(D << (2 * k))
    out = []
    for sign in (-1, 1):
        ends = [fmpq(-b * 2 ** k + sign * v, 2 * a * 2 ** k) for v in (r, r + 1)]
        out.append((min(ends), max(ends)))
    return sorted(out)


def tall_quadratic(f: fmpq_poly) -> bool:
    """f is a quadratic whose integer coefficients have more than 512 bits (where :func:`quadratic_roots`
    is used instead of Arb's root finder)."""
    return f.degree() == 2 and max(abs(int(c)) for c in f.numer().coeffs()).bit_length() > 512


def _factor_roots(fac: fmpq_poly) -> tuple[list[arb], bool]:
    """Irrational real roots of an irreducible factor (degree >= 2) lying in (0, 1); flag if undecided."""
    base = ctx.prec
    for scale in _REFINE:
        with ctx.workprec(base * scale):
            if tall_quadratic(fac):
                balls = [arb(lo).union(arb(hi)) for lo, hi in quadratic_roots(fac, ctx.prec)]
            else:
                balls = [z.real for z, _ in fac.complex_roots() if z.imag.is_zero()]
        inside, pending = [], False
        for z in balls:
            if z.lower() > 0 and z.upper() < 1:
                inside.append(+z)
            elif not (z.upper() < 0 or z.lower() > 1):
                pending = True
        if not pending:
            return inside, False
    return inside, True


def unit_roots(p: fmpq_poly, open_interval: bool = False) -> tuple[list[tuple[arb, fmpq | None]], bool]:
    """Roots of ``p`` (nonzero) in [0, 1] (or (0, 1) when ``open_interval``) as (ball, exact rational or None),
    sorted, and a flag: True when some irrational root could not be placed inside or outside (it then lies
    within ~2^-prec of 0 or 1 and is left out). An irrational root is never exactly 0 or 1."""
    if p.is_zero():
        raise ValueError("the zero polynomial has every number as a root")
    out, undecided = [], False
    if p.degree() <= 0:
        return out, undecided
    for fac, _ in p.factor()[1]:
        if fac.degree() == 1:
            c0, c1 = fac.coeffs()
            r = -fmpq(c0) / fmpq(c1)
            if (0 < r < 1) if open_interval else (0 <= r <= 1):
                out.append((arb(r), r))
            continue
        balls, flag = _factor_roots(fac)
        undecided = undecided or flag
        out += [(z, None) for z in balls]
    out.sort(key=lambda r: float(r[0].mid()))
    return out, undecided
