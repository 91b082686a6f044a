"""Sums of squares: ``sum_i (b_i^T Q_i b_i) * G_i + sum_j c_j * T_j + sum_k q_k * h_k == 0`` with Gram matrices
``Q_i`` positive semidefinite, ``c_j >= 0`` (the strict ``T_j`` summing to 1) and free ideal multipliers,
by semidefinite programming (cvxpy with the Clarabel interior-point solver), then made exact: every
unknown is rounded to a rational and projected orthogonally onto the affine space of exact identities
(Peyrl & Parrilo 2008; the projection is computed exactly with python-flint), and the Gram matrices are
checked positive semidefinite by an exact LDL^T.  Only a certificate that passes is returned.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from .... import check as C
from . import lp

SOLVER = "CLARABEL"
DEBUG = False
MAX_GRAM_ENTRIES = 6000  # unknowns of the Gram matrices of one SDP (the exact rounding grows with it)


@dataclass
class Block:
    G: dict  # the fixed polynomial the square sum multiplies (a product of facts, or 1)
    factors: tuple  # ((fact index, exponent), ...) of G
    basis: list  # monomials


def _gram_poly(basis, i, j):
    """``basis[i] * basis[j]`` as a polynomial (basis entries are monomials or polynomials)."""
    a, b = basis[i], basis[j]
    if isinstance(a, dict) or isinstance(b, dict):
        return C.pmul(_basis_poly(a), _basis_poly(b))
    return {C.mono_mul(a, b): Fraction(1)}


def solve(blocks: list[Block], scalars: list[lp.Column], time_limit: float = 20.0, zero_ok=None):
    """Exact ``(blocks, grams, coefficients)`` of an identity, or None.  ``scalars`` are LP-type columns
    (nonneg or free); at least one strict one must get a positive coefficient.  ``zero_ok(point)``: whether an
    exact point lies where every term must vanish (then each block's basis is reduced to polynomials that
    vanish there: facial reduction, so that the rounded Gram matrices can be positive definite)."""
    import time

    t0 = time.process_time()  # CPU seconds, as every limit of the ledger
    for _ in range(4):  # drop basis entries the solution does not use (a zero diagonal entry), re-solve
        got = _solve(blocks, scalars, max(0.1, time_limit - (time.process_time() - t0)))
        if got is None or got[0] == "exact":
            return None if got is None else got[1]
        _, qv, xv = got
        solved = blocks  # the blocks qv belongs to (one Gram matrix each, in order)
        pruned = []
        for blk, q in zip(blocks, qv):
            d = np.diag(q)
            top = max(1e-12, float(np.max(np.abs(d)))) if len(d) else 1.0
            keep = [i for i in range(len(blk.basis)) if d[i] > 1e-7 * top]
            pruned.append(Block(blk.G, blk.factors, [blk.basis[i] for i in keep]) if keep else None)
        if all(p is not None and len(p.basis) == len(b.basis) for p, b in zip(pruned, blocks)):
            break
        blocks = [p for p in pruned if p is not None]
        if not blocks or time.process_time() - t0 > time_limit:
            return None
    if zero_ok is None:
        return None
    zeros = [z for z in candidate_zeros(solved, qv) + simple_points(blocks) if zero_ok(z)]
    if not zeros:
        return None
    reduced = [reduce_block(b, zeros) for b in blocks]
    reduced = [b for b in reduced if b is not None]
    left = time_limit - (time.process_time() - t0)
    if not reduced or left <= 0.1:
        return None
    got = _solve(reduced, scalars, left)
    return got[1] if got is not None and got[0] == "exact" else None


def candidate_zeros(blocks, qv, tol=1e-5):
    """Rational points read off the near-kernel vectors of the Gram matrices (basis values at a zero)."""
    out = []
    for blk, q in zip(blocks, qv):
        if q is None or not len(blk.basis):
            continue
        w, v = np.linalg.eigh((q + q.T) / 2)
        big = max(1e-12, float(np.max(np.abs(w))))
        for k in range(len(w)):
            if w[k] > tol * big:
                continue
            vec = v[:, k]
            index = {m: i for i, m in enumerate(blk.basis) if not isinstance(m, dict)}
            degs = {sum(e for _, e in m) for m in index}
            if len(degs) == 1 and degs != {0}:  # a homogeneous basis: ratios against one variable
                d = degs.pop()
                for var in sorted({x for mm in index for x, _ in mm}):
                    base = ((var, d),)
                    if base in index and abs(vec[index[base]]) > 1e-6:
                        point = {}
                        for m, i in index.items():
                            if sum(e for v, e in m if v == var) == d - 1 and len(m) <= 2:
                                other = [v for v, e in m if v != var]
                                if other:
                                    point[other[0]] = Fraction(float(vec[i] / vec[index[base]])).limit_denominator(1000)
                        point[var] = Fraction(1)
                        if point not in out:
                            out.append(point)
                        break
                continue
            point = {}
            for m, i in sorted(index.items(), key=lambda mi: -abs(vec[mi[1]])):
                if abs(vec[i]) < 1e-6:
                    break
                for var in {x for mm in blk.basis for x, _ in mm}:
                    if var in point:
                        continue
                    up = C.mono_mul(m, ((var, 1),))
                    if up in index:
                        point[var] = Fraction(float(vec[index[up]] / vec[i])).limit_denominator(1000)
            if point and point not in out:
                out.append(point)
    return out


def simple_points(blocks):
    """Guesses for exact zeros: all variables 1, or 1/2, and each variable 0 with the others 1."""
    vs = sorted({v for b in blocks for m in b.basis for v, _ in (m if not isinstance(m, dict) else
                                                                 [x for mm in m for x in mm])})
    pts = [{v: Fraction(1) for v in vs}, {v: Fraction(1, 2) for v in vs}]
    pts += [{v: Fraction(0 if v == w else 1) for v in vs} for w in vs]
    return pts


def reduce_block(blk: Block, zeros) -> Block | None:
    """The block with its basis replaced by a basis of the polynomials in its span vanishing at the zeros
    where its multiplier does not vanish (exact nullspace)."""
    from flint import fmpq, fmpq_mat

    pts = [z for z in zeros if _value(blk.G, z) != 0]
    if not pts:
        return blk
    n = len(blk.basis)
    e = fmpq_mat(len(pts), n)
    for r, z in enumerate(pts):
        for j, m in enumerate(blk.basis):
            v = _value({m: Fraction(1)}, z)
            e[r, j] = fmpq(v.numerator, v.denominator)
    red, rank = e.rref()
    pivots = []
    for r in range(rank):
        pivots.append(next(k for k in range(n) if red[r, k] != 0))
    free = [k for k in range(n) if k not in pivots]
    if not free:
        return None
    basis = []
    for f in free:  # u_f = e_f - sum_r red[r, f] e_{pivot r}
        poly = {blk.basis[f]: Fraction(1)}
        for r, p in enumerate(pivots):
            c = red[r, f]
            if c != 0:
                poly = C.padd(poly, {blk.basis[p]: -Fraction(int(c.p), int(c.q))})
        basis.append(poly)
    return Block(blk.G, blk.factors, basis)


def _value(p, z):
    total = Fraction(0)
    for m, c in p.items():
        t = c
        for v, e in m:
            t *= z.get(v, Fraction(0)) ** e
        total += t
    return total


def _basis_poly(b):
    return b if isinstance(b, dict) else {b: Fraction(1)}


def _solve(blocks: list[Block], scalars: list[lp.Column], time_limit: float):
    """("exact", result) when the rounded solution is exact, ("float", grams, x) otherwise, None if the
    SDP has no solution."""
    import cvxpy as cp

    if not any(c.strict for c in scalars):
        return None
    if sum(len(b.basis) * (len(b.basis) + 1) // 2 for b in blocks) > MAX_GRAM_ENTRIES:
        return None
    rows: dict = {}

    def row(m):
        return rows.setdefault(m, len(rows))

    # entries of the linear map: for each block, (row, i, j, value); for scalars (row, k, value)
    bentries = []
    for blk in blocks:
        ent = []
        n = len(blk.basis)
        for i in range(n):
            for j in range(i, n):
                for mono, mv in _gram_poly(blk.basis, i, j).items():
                    for gm, gv in blk.G.items():
                        ent.append((row(C.mono_mul(mono, gm)), i, j, float(gv * mv) * (1 if i == j else 2)))
        bentries.append(ent)
    sentries = [[(row(m), float(v)) for m, v in col.poly.items()] for col in scalars]
    nr = len(rows)
    qs = [cp.Variable((len(b.basis), len(b.basis)), symmetric=True) for b in blocks]
    x = cp.Variable(len(scalars))
    import scipy.sparse as sp

    expr = 0
    for blk, ent, q in zip(blocks, bentries, qs):
        if not ent:
            continue
        n = len(blk.basis)
        r = [e[0] for e in ent]
        c = [e[1] * n + e[2] for e in ent]
        v = [e[3] for e in ent]
        mat = sp.csr_matrix((v, (r, c)), shape=(nr, n * n))
        expr = expr + mat @ cp.vec(q, order="C")
    r = [e[0] for k, ent in enumerate(sentries) for e in ent]
    c = [k for k, ent in enumerate(sentries) for e in ent]
    v = [e[1] for ent in sentries for e in ent]
    smat = sp.csr_matrix((v, (r, c)), shape=(nr, len(scalars)))
    expr = expr + smat @ x
    keep = _independent_rows(blocks, bentries, sentries, nr)
    cons = [(expr[keep] if keep is not None else expr) == 0] + [q >> 0 for q in qs]
    nonneg = [k for k, col in enumerate(scalars) if col.nonneg]
    strict = [k for k, col in enumerate(scalars) if col.strict]
    if nonneg:
        cons.append(x[nonneg] >= 0)
    cons.append(cp.sum(x[strict]) == 1)
    prob = cp.Problem(cp.Minimize(0), cons)  # feasibility: the interior point ends near the analytic centre
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            wall = 4 * time_limit + 1  # the solvers' limits count wall seconds: room for a shared machine
            opts = {"CLARABEL": {"time_limit": wall}, "SCS": {"time_limit_secs": wall, "eps": 1e-9},
                    "CVXOPT": {}}.get(SOLVER, {})
            prob.solve(solver=SOLVER, verbose=False, **opts)
    except (cp.error.SolverError, ValueError, ArithmeticError) as exc:
        if DEBUG:
            print("sdp:", type(exc).__name__, exc)
        return None
    if prob.status not in ("optimal", "optimal_inaccurate") or x.value is None:
        return None
    qv = [np.array(q.value) for q in qs]
    singular = False
    for q in qv:  # a numerically singular Gram matrix: rounding would fail, reduce the face first
        w = np.linalg.eigvalsh((q + q.T) / 2) if len(q) else np.array([1.0])
        if float(np.min(w)) < 1e-7 * max(1e-12, float(np.max(np.abs(w)))):
            singular = True
    got = None if singular else round_exact(blocks, scalars, qv, np.array(x.value))
    return ("exact", (blocks,) + got) if got else ("float", qv, np.array(x.value))


def _independent_rows(blocks, bentries, sentries, nr):
    """Indices of linearly independent identity rows (zeros of the target make some rows redundant, which
    interior-point solvers do not like), or None to keep all."""
    import scipy.linalg

    ncols = sum(len(b.basis) ** 2 for b in blocks) + len(sentries)
    if nr * ncols > 4_000_000:
        return None
    a = np.zeros((nr, ncols))
    off = 0
    for blk, ent in zip(blocks, bentries):
        n = len(blk.basis)
        for r, i, j, v in ent:
            a[r, off + i * n + j] += v
        off += n * n
    for k, ent in enumerate(sentries):
        for r, v in ent:
            a[r, off + k] += v
    _, rr, piv = scipy.linalg.qr(a.T, mode="economic", pivoting=True)
    d = np.abs(np.diag(rr))
    rank = int(np.sum(d > 1e-9 * max(1.0, float(d[0]) if len(d) else 1.0)))
    return None if rank == nr else sorted(int(p) for p in piv[:rank])


def _rat(v: float, den: int = 10 ** 9) -> Fraction:
    return Fraction(v).limit_denominator(den)


def round_exact(blocks, scalars, qv, xv):
    """Round to rationals, project orthogonally onto the exact identities ``A u = 0`` (Gram entries, free
    scalars and the clearly positive nonnegative scalars move; the others are 0), then check exactly that
    the Gram matrices are positive semidefinite and the scalars nonnegative."""
    from flint import fmpq, fmpq_mat

    scale = max([1.0] + [abs(float(v)) for v in xv])
    live = [k for k, col in enumerate(scalars) if not col.nonneg or float(xv[k]) > 1e-8 * scale]
    if not any(scalars[k].strict for k in live):
        return None
    cols: list[dict] = []
    unknowns = []
    for b, blk in enumerate(blocks):
        n = len(blk.basis)
        for i in range(n):
            for j in range(i, n):
                d: dict = {}
                mult = 1 if i == j else 2
                for mono, mv in _gram_poly(blk.basis, i, j).items():
                    for gm, gv in blk.G.items():
                        m = C.mono_mul(mono, gm)
                        d[m] = d.get(m, 0) + gv * mv * mult
                cols.append({k: v for k, v in d.items() if v})
                unknowns.append(("g", b, i, j))
    for k in live:
        cols.append(dict(scalars[k].poly))
        unknowns.append(("s", k, 0, 0))
    rows: dict = {}
    for d in cols:
        for m in d:
            rows.setdefault(m, len(rows))
    m, n = len(rows), len(unknowns)
    got = _round_rref(blocks, scalars, qv, xv, unknowns, cols, rows, live)
    if got is not None:
        return got
    a = fmpq_mat(m, n)
    for jj, d in enumerate(cols):
        for mono, v in d.items():
            a[rows[mono], jj] = fmpq(v.numerator, v.denominator)
    at = a.transpose()
    aat = a * at
    for den in (10 ** 6, 10 ** 9, 10 ** 12):
        start = [_rat(float(qv[b][i, j]), den) if kind == "g" else _rat(float(xv[b]), den)
                 for kind, b, i, j in unknowns]
        u0 = fmpq_mat(n, 1, [fmpq(x.numerator, x.denominator) for x in start])
        resid = a * u0
        if any(resid[r, 0] != 0 for r in range(m)):
            y = _solve_consistent(aat, resid)
            if y is None:
                continue
            u0 = u0 - at * y
        u = [Fraction(int(u0[jj, 0].p), int(u0[jj, 0].q)) for jj in range(n)]
        grams = [[[Fraction(0)] * len(blk.basis) for _ in blk.basis] for blk in blocks]
        sol = [Fraction(0)] * len(scalars)
        for (kind, b, i, j), val in zip(unknowns, u):
            if kind == "g":
                grams[b][i][j] = grams[b][j][i] = val
            else:
                sol[b] = val
        if any(sol[k] < 0 for k in live if scalars[k].nonneg):
            continue
        if all(C.semidefinite(g) for g in grams) and exact_identity(blocks, scalars, grams, sol):
            return grams, sol
    return None


def _round_rref(blocks, scalars, qv, xv, unknowns, cols, rows, live):
    """Small rationals: round every unknown with a small denominator, then solve exactly for a set of pivot
    unknowns (scalars first, then Gram diagonals, then the rest) so that the identity holds."""
    from flint import fmpq, fmpq_mat

    order = sorted(range(len(unknowns)), key=lambda j: (0 if unknowns[j][0] == "s" else
                                                        1 if unknowns[j][2] == unknowns[j][3] else 2))
    m, n = len(rows), len(unknowns)
    perm = fmpq_mat(m, n)
    for newj, j in enumerate(order):
        for mono, v in cols[j].items():
            perm[rows[mono], newj] = fmpq(v.numerator, v.denominator)
    red, rank = perm.rref()
    pivots = []
    for r in range(rank):
        pivots.append(next(k for k in range(n) if red[r, k] != 0))
    pset = set(pivots)
    for den in (10 ** 3, 10 ** 6, 10 ** 9):
        vals = {}
        for newj, j in enumerate(order):
            kind, b, i, jj = unknowns[j]
            v = float(qv[b][i, jj]) if kind == "g" else float(xv[b])
            vals[newj] = _rat(v, den)
        for r, pc in enumerate(pivots):
            acc = Fraction(0)
            for k in range(pc + 1, n):
                if k not in pset and red[r, k] != 0:
                    acc += Fraction(int(red[r, k].p), int(red[r, k].q)) * vals[k]
            vals[pc] = -acc
        grams = [[[Fraction(0)] * len(blk.basis) for _ in blk.basis] for blk in blocks]
        sol = [Fraction(0)] * len(scalars)
        for newj, j in enumerate(order):
            kind, b, i, jj = unknowns[j]
            if kind == "g":
                grams[b][i][jj] = grams[b][jj][i] = vals[newj]
            else:
                sol[b] = vals[newj]
        if any(sol[k] < 0 for k in live if scalars[k].nonneg):
            continue
        if all(C.semidefinite(g) for g in grams) and exact_identity(blocks, scalars, grams, sol):
            return grams, sol
    return None


def _solve_consistent(mat, rhs):
    """A solution of ``mat y = rhs`` (exact; free variables 0), or None if there is none."""
    from flint import fmpq_mat

    try:
        return mat.solve(rhs)
    except (ZeroDivisionError, ValueError):
        pass
    m, n = mat.nrows(), mat.ncols()
    aug = fmpq_mat(m, n + 1)
    for i in range(m):
        for j in range(n):
            aug[i, j] = mat[i, j]
        aug[i, n] = rhs[i, 0]
    red, rank = aug.rref()
    y = fmpq_mat(n, 1)
    for r in range(rank):
        c = next(k for k in range(n + 1) if red[r, k] != 0)
        if c == n:
            return None
        y[c, 0] = red[r, n]
    return y


def exact_identity(blocks, scalars, grams, sol) -> bool:
    total: dict = {}
    for blk, g in zip(blocks, grams):
        s: dict = {}
        n = len(blk.basis)
        for i in range(n):
            for j in range(n):
                if g[i][j]:
                    for m, mv in _gram_poly(blk.basis, i, j).items():
                        s[m] = s.get(m, 0) + g[i][j] * mv
        total = C.padd(total, C.pmul({m: v for m, v in s.items() if v}, blk.G))
    for col, c in zip(scalars, sol):
        if c:
            total = C.padd(total, C.pscale(col.poly, c))
    return not total and any(c > 0 for col, c in zip(scalars, sol) if col.strict)
