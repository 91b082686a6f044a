"""Strict signs of root auxiliaries: a cut ``r > 0`` for an auxiliary ``r`` (facts ``r >= 0`` and an
equation ``D*r**k - N = 0``, proofs/CERTIFICATES.md "Facts") where ``r = 0`` contradicts the facts, e.g.
``W0*r**3 - W3 = 0`` with ``W3 > 0``.  A denominator such as ``s + r*(1 - s)`` is then positive by a
Handelman product (``r*(v - s)`` strict), which the sign search needs.

The cut's by-branch refutes ``-r >= 0`` with an LP over products of the facts that mention ``r`` and of
the facts in the variables of its equations; nothing here is trusted (the checker re-checks the cut).
"""
from __future__ import annotations

from fractions import Fraction

from .... import check as C
from .polys import pstr, variable_sign_facts


def _aux_nonneg(facts, active):
    """``{r: index}`` of the active facts ``c*r >= 0`` (``c > 0``) of auxiliaries ``r``."""
    return {r: fs[0][0] for r, fs in variable_sign_facts(facts, active).items()
            if r.startswith("_") and not any(strict for _, strict in fs)}  # a strict one: nothing to cut


def positive_roots(state, active, polys, lp_close, seconds=1.0):
    """Cuts ``(text, ">", proof)`` of ``r > 0`` for the auxiliaries in ``polys`` whose positivity
    ``lp_close(view, level, seconds)`` (the search's LP over products of facts) proves; each cut's by-branch
    state is ``state`` plus the cuts before it plus ``-r >= 0``."""
    wanted = set().union(*(C.pvars(p) for p in polys)) if polys else set()
    cur, cuts = state, []
    for r, i in sorted(_aux_nonneg(state.facts, active).items()):
        if r not in wanted:
            continue
        facts = cur.facts
        eqs = [j for j in active if facts[j][0] == "a" and facts[j][2] == "=" and r in C.pvars(facts[j][1])]
        if not eqs:
            continue
        vs = set().union(*(C.pvars(facts[j][1]) for j in eqs))
        keep = {i, *eqs} | {j for j in active if facts[j][0] == "a" and facts[j][2] != "="
                            and C.pvars(facts[j][1]) <= vs}
        s2 = cur.extend([("a", {((r, 1),): Fraction(-1)}, ">=")])
        view = [f if j in keep or j == len(facts) else ("done",) for j, f in enumerate(s2.facts)]
        by = lp_close(view, 3, seconds)
        if by is None:
            continue
        q = {((r, 1),): Fraction(1)}
        cuts.append((pstr(q), ">", by))
        cur = cur.extend([("a", q, ">")])
    return cuts
