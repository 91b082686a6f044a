"""The ``sympy`` method: exact certificates.

* Identities ``Eq(a, b)`` (any number of variables): ``a - b`` reduces to 0 under ``cancel``/``together``,
  ``radsimp`` or ``simplify`` (with the sign information ``x > 0`` / ``x >= 0`` of the domain attached to the
  symbols as assumptions).  Where square roots remain, ``a`` and ``b`` are compared squared, with a check that
  both sides have the same sign (``a**2 == b**2`` and ``a*b >= 0`` proved the same way).
* Univariate rational inequalities on an interval read from the domain: with ``g = N/D`` (``cancel``), the
  exact real roots of ``N`` and ``D`` (SymPy ``real_roots``: rationals and ``CRootOf``) split the interval into
  root-free pieces; the sign of ``g`` is tested exactly at one rational point per piece, at included endpoints
  and at the roots of ``N`` (where ``g = 0``).  Roots of ``D`` are outside the definedness domain.
"""
from __future__ import annotations

import time

import sympy

from ..language import terms
from ..language.algebraic import AlgebraicReal, sign_poly_at
from ..language.arbeval import atom_parts
from ..language.budget import within_budget
from .cex import simple_bounds
from ..results import MethodResult
from ..language.resolved import Resolved

MAX_DEGREE = 60  # exact real-root isolation beyond this degree is left to the other methods


def _assume(res: Resolved):
    """Replacement of free symbols by symbols carrying the domain's sign information."""
    bounds = simple_bounds(res)
    rep = {}
    for sym in res.free:
        lo, strict, _, _ = bounds[sym.name]
        if lo is not None and lo > 0 or (lo == 0 and strict):
            rep[sym] = sympy.Symbol(sym.name, positive=True)
        elif lo is not None and lo >= 0:
            rep[sym] = sympy.Symbol(sym.name, nonnegative=True)
    return rep


def is_zero(expr: sympy.Basic) -> bool:
    """Exact zero test by successively stronger SymPy simplifications (True only when certainly 0)."""
    if not within_budget(expr):
        return False
    for fn in (sympy.cancel, lambda e: sympy.cancel(sympy.radsimp(sympy.together(e))),
               lambda e: sympy.simplify(e) if sympy.count_ops(e) <= 400 else e):
        try:
            if fn(expr) == 0:
                return True
        except (TypeError, ValueError, NotImplementedError, RecursionError):
            continue
    return False


def _identity(lhs, rhs, details) -> bool:
    if is_zero(lhs - rhs):
        details["certificate"] = "simplify(lhs - rhs) == 0"
        return True
    if sympy.count_ops(lhs - rhs) > 300:
        return False
    if lhs.has(sympy.Pow) and any(p.exp.is_Rational and not p.exp.is_Integer for p in (lhs - rhs).atoms(sympy.Pow)):
        if within_budget(lhs**2 - rhs**2) and is_zero(sympy.expand(lhs**2 - rhs**2)):
            prod = sympy.simplify(lhs * rhs)
            if prod.is_nonnegative:
                details["certificate"] = "lhs**2 == rhs**2 and lhs*rhs >= 0"
                return True
    return False


def simplest_between(a: sympy.Rational, b: sympy.Rational) -> sympy.Rational:
    """The rational with the smallest denominator strictly inside (a, b), a < b (Stern-Brocot descent)."""
    fl = sympy.floor(a)
    if fl + 1 < b:
        return sympy.Integer(fl + 1) if fl + 1 > a else sympy.Integer(fl + 1)
    # a and b share the integer part n (or b == n + 1): recurse on the reciprocals of the fractional parts
    n = fl
    fa, fb = a - n, b - n
    if fa == 0:
        # (n, b) with b <= n + 1: look for 1/k < fb
        k = sympy.floor(1 / fb) + 1
        return n + sympy.Rational(1, k)
    inner = simplest_between(1 / fb, 1 / fa)
    return n + 1 / inner


def _between(a, b):
    """A simple rational strictly between a < b (either may be None for -oo / +oo), or None."""
    if a is None and b is None:
        return sympy.Integer(0)
    if a is None:
        return sympy.floor(b) - 1
    if b is None:
        return sympy.ceiling(a) + 1
    if a.is_Rational and b.is_Rational:
        return simplest_between(a, b)
    for digits in (30, 60, 120):
        ea, eb = a.evalf(digits), b.evalf(digits)
        gap = (eb - ea) / 4
        lo = sympy.Rational(str(ea + gap))
        hi = sympy.Rational(str(eb - gap))
        p = simplest_between(lo, hi) if lo < hi else sympy.Rational(str((ea + eb) / 2))
        if bool(a < p) and bool(p < b):
            return p
    return None


def _sign_ok(op, val) -> bool:
    if op == ">=":
        return val >= 0
    if op == ">":
        return val > 0
    if op == "==":
        return val == 0
    return val != 0


def _rational_parts(expr, x) -> tuple[sympy.Poly, sympy.Poly] | None:
    """``expr`` as ``N/D`` (``cancel``; polynomials over QQ in ``x``), or None if it is not rational in ``x``.

    ``cancel`` only removes common factors, so the roots of ``D`` are roots of denominators as written:
    points where the expression as written is undefined too."""
    if not within_budget(expr):
        return None
    try:
        num, den = sympy.fraction(sympy.cancel(sympy.together(expr)))
        if not (num.is_polynomial(x) and den.is_polynomial(x)):
            return None
        return sympy.Poly(num, x, domain="QQ"), sympy.Poly(den, x, domain="QQ")
    except (sympy.polys.polyerrors.PolynomialError, sympy.polys.polyerrors.CoercionFailed, TypeError, ValueError):
        return None


def _sign(parts, r) -> int | None:
    """Sign of ``N/D`` at the exact point ``r`` (Rational or CRootOf); None where ``D(r) == 0`` (undefined)."""
    num, den = parts
    if r.is_Rational:
        n, d = num.eval(r), den.eval(r)
        return None if d == 0 else int(sympy.sign(n) * sympy.sign(d))
    a = AlgebraicReal(tuple(int(c) for c in r.poly.all_coeffs()), int(r.index))
    sd = sign_poly_at(den, a)
    return None if not sd else sign_poly_at(num, a) * sd


def _truth(op, sign) -> bool:
    return _sign_ok(op, sympy.Integer(sign))


def _univariate(op, g, x, lo, lo_strict, hi, hi_strict, details, constraints=()) -> tuple[str, object]:
    """Exact decision of ``g op 0`` for ``x`` in the interval (see :func:`decide_univariate`)."""
    return decide_univariate([(op, g)], lambda truths: truths[0], x, (lo, lo_strict, hi, hi_strict),
                             constraints, details)


def decide_univariate(atoms, combine, x, interval, constraints, details) -> tuple[str, object]:
    """Exact decision of a formula in one variable ``x`` on an interval, at the points where every constraint
    ``(op_h, h)`` (``h op_h 0``: domain items, definedness conditions) holds: ``(status, counterexample)``.

    ``atoms`` are the formula's relations ``(op, g)`` (``g op 0``), ``combine(truths)`` its truth from theirs.
    The real roots of every numerator and denominator split the interval into pieces on which every sign
    is constant; each piece is decided at one rational point, each root exactly (rational, or algebraic:
    zero by division by the minimal polynomial, sign by Arb refinement).  The counterexample is a Rational
    or an :class:`.algebraic.AlgebraicReal`."""
    lo, lo_strict, hi, hi_strict = interval
    g_parts = [_rational_parts(g, x) for _, g in atoms]
    cons = [(cop, _rational_parts(h, x)) for cop, h in constraints]
    if any(p is None for p in g_parts) or any(c is None for _, c in cons):
        return "undecided", None
    polys = [p for parts in g_parts + [c for _, c in cons] for p in parts if p.degree() > 0]
    if sum(p.degree() for p in polys) > MAX_DEGREE:
        details["reason"] = f"total degree above {MAX_DEGREE}"
        return "undecided", None

    def inside(r):
        if lo is not None and (r < lo or (lo_strict and r == lo)):
            return False
        if hi is not None and (r > hi or (hi_strict and r == hi)):
            return False
        return True

    roots = {r for p in polys for r in sympy.real_roots(p, radicals=False) if inside(r)}
    pts = sorted(roots, key=lambda r: sympy.Float(r.evalf(50), 50))
    for a, b in zip(pts, pts[1:]):
        if not bool(a < b):  # exact check of the numeric order (a gap must never be skipped)
            return "undecided", None
    tests = []
    edges = [lo] + pts + [hi]
    for a, b in zip(edges, edges[1:]):
        if a is not None and b is not None and not (a < b):
            continue
        p = _between(a, b)
        if p is None:
            return "undecided", None
        tests.append(p)
    for end, strict in ((lo, lo_strict), (hi, hi_strict)):
        if end is not None and not strict and end not in roots:
            tests.append(end)
    for r in tests + pts:
        signs = [_sign(c, r) for _, c in cons]
        if any(s is None for s in signs) or not all(_truth(cop, s) for (cop, _), s in zip(cons, signs)):
            continue  # a constraint fails or is undefined here: not a point of the domain
        gs = [_sign(parts, r) for parts in g_parts]
        if any(s is None for s in gs):
            continue  # the formula is undefined here (excluded by its definedness conditions anyway)
        if not combine([_truth(op, s) for (op, _), s in zip(atoms, gs)]):
            return "refuted", r if r.is_Rational else AlgebraicReal(tuple(int(c) for c in r.poly.all_coeffs()),
                                                                    int(r.index))
    degs = ", ".join(f"{n.degree()}/{d.degree()}" for n, d in g_parts)
    details["certificate"] = (f"exact sign analysis of N/D (degrees {degs}), {len(cons)} constraint(s), "
                              f"{len(pts)} root(s) in the interval, {len(tests)} test point(s)")
    return "proved", None


def _atoms(formula):
    if isinstance(formula, sympy.And):
        out = []
        for a in formula.args:
            sub = _atoms(a)
            if sub is None:
                return None
            out += sub
        return out
    if isinstance(formula, sympy.core.relational.Relational):
        return [formula]
    if formula is sympy.true:
        return []
    return None


def sympy_prove(res: Resolved) -> MethodResult:
    """Run the exact SymPy method on ``res``."""
    t0 = time.monotonic()
    details: dict = {}
    if res.formula is sympy.false:  # the formula is identically false: any domain point refutes it
        from .cex import PointEvaluator, point_to_strings, random_search_domain

        point = random_search_domain(res, 64)
        if point is not None and PointEvaluator(res).check(point).counterexample:
            return MethodResult("sympy", "refuted", time.monotonic() - t0, {"certificate": "formula is False"},
                                counterexample=point_to_strings(point))
        return MethodResult("sympy", "undecided", time.monotonic() - t0, {"reason": "formula is False"})
    if res.formula is sympy.true:
        return MethodResult("sympy", "proved", time.monotonic() - t0, {"certificate": "formula is True"})
    atoms = _atoms(res.formula)
    if atoms and all(isinstance(a, sympy.Eq) for a in atoms):
        # 1. identities (a cheap exact/Arb probe at a domain point first: simplify() on a false identity can
        #    take minutes, and a certainly non-zero difference means it is not an identity anyway)
        probe = _probe_nonzero(res, atoms)
        if probe is not None:
            from .cex import PointEvaluator, point_to_strings

            if PointEvaluator(res).check(probe).counterexample:
                return MethodResult("sympy", "refuted", time.monotonic() - t0, details,
                                    counterexample=point_to_strings(probe))
            details["reason"] = "lhs - rhs is non-zero at a domain point: not an identity"
            return MethodResult("sympy", "undecided", time.monotonic() - t0, details)
        rep = _assume(res)
        if all(_identity(a.lhs.xreplace(rep), a.rhs.xreplace(rep), details) for a in atoms):
            return MethodResult("sympy", "proved", time.monotonic() - t0, details)
    # 2. univariate: any formula of relations, exact on the domain's interval under its other constraints
    if len(res.free) == 1:
        return _univariate_method(res, t0, details)
    details["reason"] = "not an identity and not univariate"
    return MethodResult("sympy", "undecided", time.monotonic() - t0, details)


def _relations(f) -> list | None:
    """The relations of a formula built with And/Or/Not/Implies (None if something else occurs)."""
    if isinstance(f, sympy.core.relational.Relational):
        return [f]
    if isinstance(f, (sympy.And, sympy.Or, sympy.Not, sympy.Implies)):
        out = []
        for a in f.args:
            sub = _relations(a)
            if sub is None:
                return None
            out += [r for r in sub if r not in out]
        return out
    return [] if f in (sympy.true, sympy.false) else None


def _univariate_method(res: Resolved, t0: float, details: dict) -> MethodResult:
    """The exact univariate decision (:func:`decide_univariate`) of the whole claim."""
    from .cex import PointEvaluator, point_to_strings

    x = res.free[0]
    rels = _relations(res.formula)
    cons_rels = [d for d in res.domain if not _is_bound(d, x)]
    if rels is None or any(_relations(d) != [d] for d in cons_rels):
        details["reason"] = "univariate check needs relations combined by And/Or/Not/Implies"
        return MethodResult("sympy", "undecided", time.monotonic() - t0, details)
    if any(r.has(sympy.Min, sympy.Max, sympy.Abs) for r in rels + cons_rels):
        details["reason"] = "Min/Max/Abs in a univariate inequality"
        return MethodResult("sympy", "undecided", time.monotonic() - t0, details)
    atoms = [atom_parts(r) for r in rels]
    constraints = [atom_parts(d) for d in cons_rels]

    def combine(truths):
        return bool(res.formula.xreplace({r: sympy.true if v else sympy.false for r, v in zip(rels, truths)}))

    status, cx = decide_univariate(atoms, combine, x, tuple(simple_bounds(res)[x.name]), constraints, details)
    if status == "refuted":
        point = {x: cx}
        if PointEvaluator(res).check(point).counterexample:
            return MethodResult("sympy", "refuted", time.monotonic() - t0, details,
                                counterexample=point_to_strings(point))
        status = "undecided"
        details["reason"] = f"counterexample {point_to_strings(point)} not confirmed"
    if status != "proved":
        details.setdefault("reason", "sign analysis undecided")
        return MethodResult("sympy", "undecided", time.monotonic() - t0, details)
    return MethodResult("sympy", "proved", time.monotonic() - t0, details)


def _probe_nonzero(res: Resolved, atoms):
    """A sampled domain point where some atom's ``lhs - rhs`` is certainly non-zero (Arb, 128 bits), or None."""
    from ..language.arbeval import compile_expr, exact_env, precision, sign_eq0
    from .cex import random_search_domain

    try:
        point = random_search_domain(res, 32)
        if point is None:
            return None
        env = exact_env(point)
        with precision(128):
            if any(sign_eq0(compile_expr(terms.sub(a.lhs, a.rhs))(env)) is False for a in atoms):
                return point
    except (ValueError, TypeError, ZeroDivisionError):
        pass
    return None


def _is_bound(d, x) -> bool:
    if not isinstance(d, sympy.core.relational.Relational) or isinstance(d, (sympy.Eq, sympy.Ne)):
        return False
    a, b = d.args
    return (a == x and b.is_Rational) or (b == x and a.is_Rational)
