"""Feasibility of a small linear program in exact rationals: the two-phase simplex method's first phase
with Bland's rule (which terminates: no basis repeats), over python-flint ``fmpq``.

For the LP of :mod:`.lp` when its coefficients span too many orders of magnitude for floating point
(the float error model's ``u = 2**-53``, ``eta = 2**-1074``: ``float(2**-1075) == 0``).  A point returned
satisfies ``A x = b`` and the sign bounds exactly; ``None`` means infeasible or out of time.

Why not a library: SymPy's exact simplex (``sympy.solvers.simplex.linprog``, 1.14) returns the point (1, 0) for
x0 - x1 = 1, x1 - x0 = 2**-1074 - 1 (inconsistent by 2**-1074), and pycddlib's GMP LP does not build without the
system cddlib; HiGHS and the other PyPI solvers are floating point. Whatever this returns is re-checked exactly,
and every certificate by :mod:`certify.check`.
"""
from __future__ import annotations

import time
from fractions import Fraction

from flint import fmpq


def feasible(rows: list[dict], b: list, free: set, n: int, deadline: float | None = None) -> list[Fraction] | None:
    """A rational ``x`` (length ``n``) with ``sum_j rows[r][j] * x[j] == b[r]`` for every row ``r``, ``x[j] >= 0``
    for ``j`` not in ``free``; ``rows[r]`` maps column indices to rationals (``Fraction``).  ``None`` if there is
    none, or once ``deadline`` (``time.process_time``) passes."""
    zero = _forced_zero(rows, b, free)
    keep = [j for j in range(n) if j not in zero]
    at = {j: k for k, j in enumerate(keep)}
    sub_rows, sub_b = [], []
    for row, rhs in zip(rows, b):
        r = {at[j]: v for j, v in row.items() if j not in zero and v}
        if r:
            sub_rows.append(r)
            sub_b.append(rhs)
        elif rhs:
            return None  # 0 = rhs != 0
    got = _phase1(sub_rows, sub_b, {at[j] for j in free if j in at}, len(keep), deadline)
    if got is None:
        return None
    x = [Fraction(0)] * n
    for k, j in enumerate(keep):
        x[j] = got[k]
    return x


def _forced_zero(rows, b, free) -> set:
    """Columns that are 0 in every solution (presolve): in a row with right-hand side 0, the last column not yet
    forced 0, or all of them if they are sign-bounded with coefficients of one sign; repeated until nothing
    changes."""
    zero: set = set()
    changed = True
    while changed:
        changed = False
        for row, rhs in zip(rows, b):
            if rhs:
                continue
            live = [(j, v) for j, v in row.items() if v and j not in zero]
            one_signed = all(j not in free for j, _ in live) and len({v > 0 for _, v in live}) == 1
            if live and (len(live) == 1 or one_signed):
                zero.update(j for j, _ in live)
                changed = True
    return zero


def _phase1(rows: list[dict], b: list, free: set, n: int, deadline: float | None) -> list[Fraction] | None:
    """:func:`feasible` without the presolve."""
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
