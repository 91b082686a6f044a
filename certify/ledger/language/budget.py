"""Size estimates that decide whether a symbolic step is affordable.

``cancel``, ``together``, ``expand`` and ``factor`` multiply polynomials out: ``(a + b + c + d)**100`` is a
few characters and 176 851 terms, and SymPy needs seconds even for ``(c + d + 2)**60`` (1 891 terms with
60-bit coefficients).  :func:`expansion` bounds, from the tree alone (multinomial counts), the number of
terms of the expanded numerator and denominator and the work of the largest power expansion (terms times
exponent); :func:`within_budget` is the test every method applies before such a step (a step refused makes
the method ``undecided``, never wrong).
"""
from __future__ import annotations

from functools import lru_cache
from math import comb

import sympy

#: Largest estimated number of terms of an expansion the methods attempt.
EXPANSION_TERMS = 10_000
#: Largest estimated work (terms x exponent) of expanding one power.
EXPANSION_WORK = 40_000
_CAP = 10 ** 12


def _cap(n: int) -> int:
    return min(n, _CAP)


@lru_cache(maxsize=50_000)
def expansion(expr: sympy.Basic) -> tuple[int, int, int]:
    """``(numerator terms, denominator terms, work)``: upper bounds for ``expr`` brought to one fraction and
    expanded (non-rational subterms count as single generators)."""
    if isinstance(expr, (sympy.Add, sympy.Mul)):
        parts = [expansion(a) for a in expr.args]
        work = max(w for _, _, w in parts)
        den = 1
        for _, d, _ in parts:
            den = _cap(den * d)
        if isinstance(expr, sympy.Mul):
            num = 1
            for n, _, _ in parts:
                num = _cap(num * n)
            return num, den, _cap(max(work, num))
        num = 0
        for n, d, _ in parts:
            num = _cap(num + n * (den // max(d, 1)))
        return num, den, _cap(max(work, num))
    if isinstance(expr, sympy.Pow) and expr.exp.is_Integer:
        n, d, work = expansion(expr.base)
        k = abs(int(expr.exp))
        pn = _cap(comb(k + n - 1, k)) if n > 1 else 1
        pd = _cap(comb(k + d - 1, k)) if d > 1 else 1
        work = _cap(max(work, (pn + pd) * k))
        return (pn, pd, work) if expr.exp > 0 else (pd, pn, work)
    return 1, 1, 1


def expanded_terms(expr: sympy.Basic) -> tuple[int, int]:
    """Upper bounds on the numbers of terms of the expanded numerator and denominator of ``expr``."""
    n, d, _ = expansion(expr)
    return n, d


def within_budget(expr: sympy.Basic, limit: int = EXPANSION_TERMS) -> bool:
    """Whether expanding ``expr`` stays below ``limit`` terms and :data:`EXPANSION_WORK` (estimates)."""
    try:
        n, d, work = expansion(expr)
    except (RecursionError, TypeError):
        return False
    return n <= limit and d <= limit and work <= EXPANSION_WORK
