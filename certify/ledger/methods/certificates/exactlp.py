"""Feasibility of a small linear program in exact rationals: the two-phase simplex method's first phase
with Bland's rule (which terminates: no basis repeats), over python-flint ``fmpq``.

For the LP of :mod:`.lp` when its coefficients span too many orders of magnitude for floating point
(the float error model's ``u = 2**-53``, ``eta = 2**-1074``: ``float(2**-1075) == 0``).  A point returned
satisfies ``A x = b`` and the sign bounds exactly; ``None`` means infeasible or out of time.
"""
from __future__ import annotations

import time
from fractions import Fraction

from flint import fmpq


def feasible(rows: list[dict], b: list, free: set, n: int, deadline: float | None = None) -> list[Fraction] | None:
    """A rational ``x`` (length ``n``) with ``sum_j rows[r][j] * x[j] == b[r]`` for every row ``r``, ``x[j] >= 0``
    for ``j`` not in ``free``; ``rows[r]`` maps column indices to rationals (``Fraction``).  ``None`` if there is
    none, or once ``deadline`` (``time.process_time``) passes."""
    # x = x+ - x- for a free column: tableau columns 0..n-1 are x (or x+), n.. the x- of the free ones, then
    # one artificial per row (phase 1 minimizes their sum, from the basis of artificials with b >= 0)
    neg = {j: n + k for k, j in enumerate(sorted(free))}
    width = n + len(neg)
    m = len(rows)
    tab = []
    for r, row in enumerate(rows):
        sgn = -1 if b[r] < 0 else 1
        t = [fmpq(0)] * (width + m + 1)
        for j, v in row.items():
            q = fmpq(v.numerator, v.denominator) * sgn
            t[j] = q
            if j in neg:
                t[neg[j]] = -q
        t[width + r] = fmpq(1)
        t[-1] = fmpq(Fraction(b[r]).numerator, Fraction(b[r]).denominator) * sgn
        tab.append(t)
    basis = [width + r for r in range(m)]
    # reduced costs of the phase-1 objective (sum of artificials) in the artificial basis: -sum of the rows
    cost = [fmpq(0)] * (width + m + 1)
    for t in tab:
        for j in range(width):
            if t[j]:
                cost[j] -= t[j]
        cost[-1] -= t[-1]
    while True:
        if deadline is not None and time.process_time() > deadline:
            return None
        enter = next((j for j in range(width + m) if cost[j] < 0), None)  # Bland: the lowest index
        if enter is None:
            break
        best, leave = None, None
        for r in range(m):
            a = tab[r][enter]
            if a > 0:
                ratio = tab[r][-1] / a
                if best is None or ratio < best or (ratio == best and basis[r] < basis[leave]):
                    best, leave = ratio, r
        if leave is None:  # unbounded direction: cannot happen for phase 1 (objective >= 0)
            return None
        _pivot(tab, cost, leave, enter)
        basis[leave] = enter
    if cost[-1] != 0:  # the minimal sum of artificials is positive: infeasible
        return None
    vals = [fmpq(0)] * (width + m)
    for r, j in enumerate(basis):
        vals[j] = tab[r][-1]
    x = [Fraction(int(vals[j].p), int(vals[j].q)) for j in range(n)]
    for j, k in neg.items():
        x[j] -= Fraction(int(vals[k].p), int(vals[k].q))
    return x


def _pivot(tab, cost, r, c):
    row = tab[r]
    inv = 1 / row[c]
    nz = [j for j, v in enumerate(row) if v]
    for j in nz:
        row[j] *= inv
    for other in tab + [cost]:
        if other is row:
            continue
        f = other[c]
        if f:
            for j in nz:
                other[j] -= f * row[j]


__all__ = ["feasible"]
