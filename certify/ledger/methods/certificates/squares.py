"""Positivstellensatz identities over "Handelman products times fixed squares" by exact linear programming.

Columns: the goal fact, products of the linear inequality facts (Handelman), and such products times one
square ``(x - c)**2`` of a variable minus a rational centre ``c`` (the checker's term ``{"f", "sq"}``,
proofs/CERTIFICATES.md "Proof steps"), plus ideal multiples of the equality facts.  An identity over
these columns with nonnegative coefficients is found by :func:`lp.solve` (float LP, then the exact system
on its support), so no Gram matrix is rounded: certificates whose zero set is a whole curve or surface
(``f + 3*d1*(t - 1/2)**2 + 3*t**2*(1-t)*(d1 - d2) = 0``), where the SDP's rounding fails, come out exact.

The centres are read off the facts' zeros: a small grid of the box's simple rationals and the
coordinates of near-maximisers of the goal on the facts (scipy, only a guess; the LP and the checker
decide).  Nothing here is trusted.
"""
from __future__ import annotations

import time
from fractions import Fraction

from .... import check as C
from . import lp
from .polys import canon, degree, fact_counts, linear_products, monomials_upto, pstr, var_degrees

GRID = (Fraction(0), Fraction(1), Fraction(1, 2), Fraction(1, 3), Fraction(2, 3), Fraction(1, 4), Fraction(3, 4))
MAX_COLUMNS = 6000


def square_columns(facts, goal, active, centres, elevate=0):
    """LP columns for refuting fact ``goal``: itself, Handelman products of the active linear facts and those
    products times ``(x - c)**2`` for ``c`` in ``centres[x]``, all within the goal's degree (+ ``elevate``)
    and its degree in each variable (+ ``elevate``)."""
    g = facts[goal][1]
    top = degree(g) + elevate
    caps = {v: e + elevate for v, e in var_degrees(g).items()}
    seen_lin, lin = set(), []
    for i in sorted(active):
        f = facts[i]
        if f[0] == "a" and f[2] != "=" and degree(f[1]) == 1 and canon(f[1]) not in seen_lin:
            seen_lin.add(canon(f[1]))
            lin.append(i)
    cols = [lp.Column(g, True, facts[goal][2] == ">", ("term", ((goal, 1),)))]
    prods = linear_products(lin, facts, top, caps, MAX_COLUMNS)
    seen = set()
    for fac, _, poly in prods:
        key = fact_counts(fac)
        if key in seen:
            continue
        seen.add(key)
        strict = all(facts[i][2] == ">" for i in fac)
        cols.append(lp.Column(poly, True, strict, ("term", key), 1.0 + len(fac)))
    for x in sorted(centres):
        if caps.get(x, 0) < 2:
            continue
        for c in centres[x]:
            s = {((x, 1),): Fraction(1)}
            if c:
                s[()] = -c
            sq = C.ppow(s, 2)
            for fac, vd, poly in prods:
                if len(fac) + 2 > top or vd.get(x, 0) + 2 > caps[x]:
                    continue
                data = {"sq": [["1", pstr(s)]]}
                if fac:
                    data["f"] = [[i, e] for i, e in fact_counts(fac)]
                cols.append(lp.Column(C.pmul(poly, sq), True, False, ("sq", data), 2.0 + len(fac)))
                if len(cols) > MAX_COLUMNS:
                    return cols
    vs = sorted(var_degrees(g))
    for i in sorted(active):
        f = facts[i]
        if f[0] == "a" and f[2] == "=" and f[1]:
            for mono in monomials_upto(vs, max(0, top - degree(f[1]))):
                cols.append(lp.Column(C.pmul(f[1], {mono: Fraction(1)}), False, False, ("ideal", (i, mono))))
    return cols


def grid_centres(facts, goal):
    """Simple rationals for every variable of the goal."""
    return {x: list(GRID) for x in sorted(var_degrees(facts[goal][1]))}


def square_lp_close(facts, active, goal, time_limit=5.0, centres=None):
    """A psatz proof refuting ``goal`` with the columns of :func:`square_columns`, or None."""
    t0 = time.process_time()
    centres = centres if centres is not None else grid_centres(facts, goal)
    for elevate in (0, 1):
        left = time_limit - (time.process_time() - t0)
        if left <= 0.05:
            return None
        cols = square_columns(facts, goal, active, centres, elevate)
        sol = lp.solve(cols, left)
        if sol is not None and lp.check_identity(cols, sol):
            return lp.psatz_proof(cols, sol)
    return None

