"""Real roots of exact rational polynomials in [0, 1]: rational roots exactly (from the factorisation over
Q), irrational ones as certified Arb balls (python-flint's root isolation), refined until their position
relative to 0 and 1 is decided."""
from __future__ import annotations

from flint import arb, ctx, fmpq, fmpq_poly

_REFINE = (1, 2, 4, 8)


def _factor_roots(fac: fmpq_poly) -> tuple[list[arb], bool]:
    """Irrational real roots of an irreducible factor (degree >= 2) lying in (0, 1); flag if undecided."""
    base = ctx.prec
    for scale in _REFINE:
        with ctx.workprec(base * scale):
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
