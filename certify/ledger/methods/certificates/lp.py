"""Positivstellensatz identities by linear programming.

Find ``sum_j c_j * T_j + sum_k q_k * h_k == 0`` with ``c_j >= 0`` for given products ``T_j`` of inequality
facts, free coefficients for the given multiples ``m * h_k`` of equality facts, and the coefficients of the
strictly positive terms summing to 1 (so one is positive): scipy's HiGHS finds a floating-point solution,
then the exact system restricted to its support is solved in rationals (python-flint ``fmpq_mat``) with
the free variables rounded; the result is only returned when it satisfies everything exactly.  A small LP
whose coefficients are finer than HiGHS's tolerances (``1e-9``) resolve — their magnitudes span more than
``FLOAT_BITS`` binary orders, or one has more significant bits (the float error model's ``1 - 2**-53``,
``2**-1074``: its certificates' coefficients are such numbers, and ``float(2**-1075) == 0``) — is solved in
exact rationals instead (:mod:`.exactlp`).
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
from flint import fmpq, fmpq_mat
from scipy.optimize import linprog
from scipy.sparse import coo_matrix

from .... import check as C
from .exactlp import feasible
from .polys import pstr

FLOAT_BITS = 30  # coefficients' binary range or precision beyond which the LP is solved exactly
EXACT_SIZE = 40000  # at most (rows x columns) for the exact LP


@dataclass
class Column:
    poly: dict  # the polynomial this unknown multiplies
    nonneg: bool  # c >= 0 (a product of inequality facts) or free (an ideal multiple)
    strict: bool = False  # a positive constant times strict facts only
    data: object = None  # what it is, for building the certificate
    weight: float = 1.0


def solve(columns: list[Column], time_limit: float = 10.0) -> list[Fraction] | None:
    """Exact coefficients (one per column) of a valid identity, or None."""
    if not columns or not any(c.strict for c in columns):
        return None
    rows: dict = {}
    ri, ci, vals = [], [], []
    for j, col in enumerate(columns):
        for m, v in col.poly.items():
            r = rows.setdefault(m, len(rows))
            ri.append(r)
            ci.append(j)
            vals.append(float(v))
    norm = len(rows)
    if len(columns) * (norm + 1) <= EXACT_SIZE and wide(columns):
        return exact_solve(columns, rows, time_limit)
    for j, col in enumerate(columns):
        if col.strict:
            ri.append(norm)
            ci.append(j)
            vals.append(1.0)
    m, n = norm + 1, len(columns)
    a = coo_matrix((vals, (ri, ci)), shape=(m, n)).tocsc()
    b = np.zeros(m)
    b[norm] = 1.0
    cost = np.array([c.weight if c.nonneg else 0.0 for c in columns])
    bounds = [(0, None) if c.nonneg else (None, None) for c in columns]
    try:
        res = linprog(cost, A_eq=a, b_eq=b, bounds=bounds, method="highs",
                      options={"time_limit": max(0.05, time_limit), "presolve": True})
    except (ValueError, MemoryError):
        return None
    if res.status != 0 or res.x is None:
        return None
    return exact(columns, res.x, rows)


def wide(columns: list[Column]) -> bool:
    """Whether the non-zero coefficients' magnitudes span more than ``FLOAT_BITS`` binary orders, or one has a
    numerator or denominator of more than ``FLOAT_BITS`` bits."""
    lo = hi = None
    for col in columns:
        for v in col.poly.values():
            a, d = abs(v.numerator).bit_length(), v.denominator.bit_length()
            if a > FLOAT_BITS or d > FLOAT_BITS:
                return True
            lo = a - d if lo is None or a - d < lo else lo
            hi = a - d if hi is None or a - d > hi else hi
    return lo is not None and hi - lo > FLOAT_BITS


def exact_solve(columns: list[Column], rows: dict, time_limit: float) -> list[Fraction] | None:
    """The LP of :func:`solve` (its monomial rows ``rows``) in exact rationals."""
    eqs = [dict() for _ in range(len(rows) + 1)]
    for j, col in enumerate(columns):
        for m, v in col.poly.items():
            eqs[rows[m]][j] = v
        if col.strict:
            eqs[-1][j] = Fraction(1)
    b = [0] * len(rows) + [1]
    free = {j for j, col in enumerate(columns) if not col.nonneg}
    return feasible(eqs, b, free, len(columns), time.process_time() + max(0.05, time_limit))


def exact(columns: list[Column], x, rows: dict) -> list[Fraction] | None:
    """Solve the identity exactly on the support of the float solution ``x``."""
    scale = max(1.0, float(np.max(np.abs(x))))
    for tol in (1e-9, 1e-7, 1e-11):
        support = [j for j in range(len(columns)) if abs(x[j]) > tol * scale]
        got = _exact_on(columns, x, support)
        if got is not None:
            return got
    return None


def _exact_on(columns, x, support):
    if not support or not any(columns[j].strict for j in support):
        return None
    rows: dict = {}
    for j in support:
        for mono in columns[j].poly:
            rows.setdefault(mono, len(rows))
    m, n = len(rows) + 1, len(support)
    mat = fmpq_mat(m, n + 1)
    for k, j in enumerate(support):
        for mono, v in columns[j].poly.items():
            mat[rows[mono], k] = fmpq(v.numerator, v.denominator)
        if columns[j].strict:
            mat[m - 1, k] = 1
    mat[m - 1, n] = 1
    red, rank = mat.rref()
    pivots = []
    for r in range(rank):
        c = next(k for k in range(n + 1) if red[r, k] != 0)
        if c == n:
            return None  # inconsistent on this support
        pivots.append(c)
    free = [k for k in range(n) if k not in set(pivots)]
    for digits in (10 ** 6, 10 ** 12, None):
        vals = {}
        for k in free:
            f = Fraction(float(x[support[k]]))
            f = f.limit_denominator(digits) if digits else f
            if columns[support[k]].nonneg and f < 0:
                f = Fraction(0)
            vals[k] = f
        sol = [Fraction(0)] * len(columns)
        ok = True
        for r, p in enumerate(pivots):
            v = _frac(red[r, n]) - sum((_frac(red[r, k]) * vals[k] for k in free if red[r, k] != 0), Fraction(0))
            vals[p] = v
        for k, v in vals.items():
            if columns[support[k]].nonneg and v < 0:
                ok = False
                break
            sol[support[k]] = v
        if ok and sum(sol[j] for j in support if columns[j].strict) > 0:
            return sol
    return None


def _frac(q) -> Fraction:
    return Fraction(int(q.p), int(q.q))


def check_identity(columns: list[Column], sol: list[Fraction]) -> bool:
    """Exact re-check of the identity (the checker does it again from the certificate)."""
    total: dict = {}
    for col, c in zip(columns, sol):
        if c:
            for mono, v in col.poly.items():
                w = total.get(mono, 0) + c * v
                if w:
                    total[mono] = w
                else:
                    total.pop(mono, None)
    return not total


def psatz_proof(columns, sol):
    terms, ideal = [], {}
    for col, c in zip(columns, sol):
        if not c:
            continue
        kind, data = col.data
        if kind == "term":
            t = {"c": str(c)}
            if data:
                t["f"] = [[i, e] for i, e in data]
            terms.append(t)
        elif kind == "sq":
            terms.append({"c": str(c), **data})
        else:
            idx, mono = data
            ideal[idx] = C.padd(ideal.get(idx, {}), {mono: c})
    out = {"psatz": terms}
    if ideal:
        out["ideal"] = [[i, pstr(q)] for i, q in sorted(ideal.items()) if q]
    return out


__all__ = ["Column", "check_identity", "psatz_proof", "solve", "time"]
