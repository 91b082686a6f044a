"""The last step of a lemma chain: a nonnegative combination of the facts *as rational functions*.

A fact ``a op b`` with denominators is the atom ``P = N * prod(g, e odd) op 0`` of ``N / prod(g**e) op 0``
(proofs/CERTIFICATES.md "Facts"), so ``N / prod(g**e) = P / Q`` with ``Q = prod(g**(2*ceil(e/2)))`` a square.
Chains such as (13) — ``h <= X*M`` (a lemma), ``X <= c`` (a lemma), ``h > c*M`` (the negated claim) —
are refuted by ``M*(c - X) + (X*M - h) + (h - c*M) = 0``: products of at most two linear facts times the
rational facts.  Over the common denominator ``L = prod(g**E_g)`` that is the polynomial identity
``sum lam_j * P_j * (L / Q_j) * m_j = 0``, where ``L / Q_j`` is an even power of each ``g``, i.e. a product of
the facts ``+-g > 0`` that cut the denominators' signs (:meth:`Search.normalize`).  Each column is then a
product of facts (the checker's term ``{"c", "f"}``), found by :func:`lp.solve`; nothing here is trusted.

The generic Handelman columns cap the degree by the goal's, which the multipliers ``L / Q_j`` exceed.
"""
from __future__ import annotations

import itertools
import time

from .... import check as C
from . import lp
from .polys import canon, degree


def sign_facts(facts, active):
    """``{canon(g): index}`` of the active strict facts ``c*g > 0`` (first one per ``g``)."""
    out: dict = {}
    for i in sorted(active):
        f = facts[i]
        if f[0] == "a" and f[2] == ">" and f[1] and degree(f[1]) >= 1:
            out.setdefault(canon(f[1]), i)
    return out


def rational_facts(facts, signs):
    """``[(index, {g: even exponent of g in Q})]``: the inequality atoms with denominators whose every factor
    has a sign fact (active or not: every fact holds in the state)."""
    out, seen = [], set()
    for i, f in enumerate(facts):
        if f[0] != "a" or f[2] == "=" or len(f) <= 3 or f[3][0] in ("Eq", "Ne") or not f[3][2]:
            continue
        dens = {g: e + e % 2 for g, e in f[3][2].items()}
        if not all(g in signs for g in dens):
            continue
        key = (canon(f[1]), f[2], tuple(sorted(dens.items())))
        if key not in seen:
            seen.add(key)
            out.append((i, dens))
    return out


def chain_columns(facts, active, deadline=None, pairs=2, limit=1500):
    """LP columns ``P_j * (L / Q_j) * m`` (``m`` a product of at most ``pairs`` distinct linear facts) for
    the rational facts, and the active facts without denominators times ``L``; [] when fewer than two
    rational facts.
    :class:`TimeoutError` once ``deadline`` (CPU seconds) passes while building them."""
    signs = sign_facts(facts, active)
    rats = rational_facts(facts, signs)
    if len(rats) < 2:
        return []
    top: dict = {}
    for _, dens in rats:
        for g, e in dens.items():
            top[g] = max(top.get(g, 0), e)
    lin, seen_lin = [], set()
    for i in sorted(active):
        f = facts[i]
        if f[0] == "a" and f[2] != "=" and degree(f[1]) == 1 and canon(f[1]) not in seen_lin:
            seen_lin.add(canon(f[1]))
            lin.append(i)
    mults = [()]
    for k in range(1, pairs + 1):
        mults += list(itertools.combinations_with_replacement(lin, k))
    plain = [i for i in sorted(active) if facts[i][0] == "a" and facts[i][2] != "=" and facts[i][1]
             and (len(facts[i]) <= 3 or (not facts[i][3][2] and facts[i][3][0] != "Ne"))]
    rows = [(i, dens, mults) for i, dens in rats] + [(i, {}, [()]) for i in plain]
    cols = []
    for i, dens, ms in rows:
        base = {signs[g]: top[g] - dens.get(g, 0) for g in top}
        base[i] = base.get(i, 0) + 1
        for m in ms:
            if deadline is not None and time.process_time() > deadline:
                raise TimeoutError
            key = dict(base)
            for j in m:
                key[j] = key.get(j, 0) + 1
            fs = tuple(sorted((j, e) for j, e in key.items() if e))
            poly = C.pconst(1)
            for j, e in fs:
                poly = C.pmul(poly, C.ppow(facts[j][1], e))
            strict = all(facts[j][2] == ">" for j, _ in fs)
            cols.append(lp.Column(poly, True, strict, ("term", fs), 1.0 + len(m)))
            if len(cols) > limit:
                return cols
    return cols


def chain_close(facts, active, time_limit=5.0, pairs=2):
    """A psatz proof from :func:`chain_columns`, or None (also when building the columns takes the time)."""
    t0 = time.process_time()
    try:
        cols = chain_columns(facts, active, t0 + time_limit, pairs)
    except TimeoutError:
        return None
    if len(cols) < 2:
        return None
    sol = lp.solve(cols, max(0.05, time_limit - (time.process_time() - t0)))
    if sol is None or not lp.check_identity(cols, sol):
        return None
    return lp.psatz_proof(cols, sol)
