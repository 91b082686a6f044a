"""Size estimates that decide whether a symbolic step is affordable.

``cancel``, ``together``, ``expand`` and ``factor`` multiply polynomials out: ``(a + b + c + d)**100`` is a
few characters and 176 851 terms.  :func:`expanded_terms` bounds the number of terms of the expanded
numerator and denominator from the tree alone (multinomial counts), and :func:`within_budget` is the test
every method applies before such a step (a step refused makes the method ``undecided``, never wrong).
"""
from __future__ import annotations

from functools import lru_cache
from math import comb

import sympy

#: Largest estimated number of terms of an expansion the methods attempt.
EXPANSION_TERMS = 20_000
_CAP = 10 ** 12


def _cap(n: int) -> int:
    return min(n, _CAP)


@lru_cache(maxsize=50_000)
def expanded_terms(expr: sympy.Basic) -> tuple[int, int]:
    """Upper bounds on the numbers of terms of the numerator and the denominator of ``expr`` brought to
    one fraction and expanded (non-rational subterms count as single generators)."""
    if isinstance(expr, sympy.Add):
        parts = [expanded_terms(a) for a in expr.args]
        den = 1
        for _, d in parts:
            den = _cap(den * d)
        num = 0
        for n, d in parts:
            num = _cap(num + n * (den // max(d, 1) if d else 1))
        return num, den
    if isinstance(expr, sympy.Mul):
        num = den = 1
        for a in expr.args:
            n, d = expanded_terms(a)
            num, den = _cap(num * n), _cap(den * d)
        return num, den
    if isinstance(expr, sympy.Pow) and expr.exp.is_Integer:
        n, d = expanded_terms(expr.base)
        k = abs(int(expr.exp))
        pn, pd = _cap(comb(k + n - 1, k)) if n > 1 else 1, _cap(comb(k + d - 1, k)) if d > 1 else 1
        return (pn, pd) if expr.exp > 0 else (pd, pn)
    return 1, 1


def within_budget(expr: sympy.Basic, limit: int = EXPANSION_TERMS) -> bool:
    """Whether expanding ``expr`` stays below ``limit`` terms (estimate)."""
    try:
        n, d = expanded_terms(expr)
    except (RecursionError, TypeError):
        return False
    return n <= limit and d <= limit
