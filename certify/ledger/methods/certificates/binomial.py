"""Goals next to a binomial equation ``a*u**k - b = 0`` (``u`` a monomial in variables with facts
``x >= 0``), as root auxiliaries give them: ``W0**3*c**3*r**3 - 1 = 0`` says ``x = W0*c*r`` has
``x**3 = 1``, so a goal ``g = W1*(1 - x) > 0`` is refuted by ``g*(1 + x + x**2) = -W1*(x**3 - 1)``.

The LP columns are the goal times ``u**j`` (``j < k``; ``u**j`` a product of the facts ``x >= 0``, a
checker term ``{"f"}``), the goal alone, and ideal multiples of the equation by the monomials that cancel
the columns' multiples of ``u**k`` (exact division, so the column set stays small where the generic
Handelman products of all linear facts up to that degree would be thousands).  Found by
:func:`lp.solve` (exact on its support); nothing here is trusted.
"""
from __future__ import annotations

from fractions import Fraction

from .... import check as C
from . import lp
from .polys import variable_sign_facts


def _monomial_root(m, k):
    """``u`` with ``u**k == m`` (monomials as ``((var, exp), ...)``), or None."""
    if not m or any(e % k for _, e in m):
        return None
    return tuple((v, e // k) for v, e in m)


def _nonneg_vars(facts, active):
    """``{x: index}`` of active facts ``c*x >= 0`` or ``> 0`` (``c > 0``)."""
    return {x: fs[0][0] for x, fs in variable_sign_facts(facts, active).items()}


def binomials(facts, active):
    """``[(index, u, k)]``: active equations ``a*u**k + b = 0`` (two terms, ``b`` constant, ``k >= 2``)."""
    out = []
    for i in sorted(active):
        f = facts[i]
        if f[0] != "a" or f[2] != "=" or len(f[1]) != 2 or () not in f[1]:
            continue
        (m,) = [m for m in f[1] if m != ()]
        k = min((e for _, e in m), default=0)
        for kk in range(k, 1, -1):
            u = _monomial_root(m, kk)
            if u is not None:
                out.append((i, u, kk))
                break
    return out


def binomial_columns(facts, active, goal):
    """LP columns for refuting ``goal`` with the binomial equations of :func:`binomials`, or []."""
    nonneg = _nonneg_vars(facts, active)
    g = facts[goal][1]
    strict = facts[goal][2] == ">"
    cols = [lp.Column(g, True, strict, ("term", ((goal, 1),)))]
    eqs = []
    for i, u, k in binomials(facts, active):
        if not all(v in nonneg for v, _ in u):
            continue
        eqs.append(i)
        for j in range(1, k):
            fac: dict = {goal: 1}
            for v, e in u:
                fac[nonneg[v]] = fac.get(nonneg[v], 0) + e * j
            key = tuple(sorted(fac.items()))
            poly = C.pconst(1)
            for idx, e in key:
                poly = C.pmul(poly, C.ppow(facts[idx][1], e))
            cols.append(lp.Column(poly, True, False, ("term", key)))
    if not eqs:
        return []
    monos = {m for col in cols for m in col.poly}
    for i in eqs:
        (lead,) = [m for m in facts[i][1] if m != ()]
        mults = {()}
        for m in monos:
            q = _divide(m, lead)
            if q is not None:
                mults.add(q)
        for q in sorted(mults):
            cols.append(lp.Column(C.pmul(facts[i][1], {q: Fraction(1)}), False, False, ("ideal", (i, q))))
    return cols


def _divide(m, d):
    """The monomial ``m / d`` when ``d`` divides ``m``, else None."""
    dm = dict(m)
    for v, e in d:
        if dm.get(v, 0) < e:
            return None
        dm[v] -= e
    return tuple(sorted((v, e) for v, e in dm.items() if e))


def binomial_close(facts, active, goal, time_limit=2.0):
    """A psatz proof refuting ``goal`` with :func:`binomial_columns`, or None."""
    cols = binomial_columns(facts, active, goal)
    if len(cols) < 2:
        return None
    sol = lp.solve(cols, time_limit)
    if sol is None or not lp.check_identity(cols, sol):
        return None
    return lp.psatz_proof(cols, sol)
