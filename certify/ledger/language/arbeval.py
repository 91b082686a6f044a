"""Rigorous evaluation of SymPy trees with python-flint: exact ``fmpq`` where possible, ``arb`` balls otherwise.

:func:`compile_expr` turns an expression into a function ``env -> value`` where ``env`` maps variable names to
``fmpq`` (exact points) or ``arb`` (balls).  Values stay exact rationals as long as the operations allow
(``+ - * /``, integer powers, square roots of rational squares); anything else becomes an ``arb`` ball at the
current ``flint.ctx.prec``.  Undefined operations (division by a ball containing 0, sqrt of a negative ball)
give ``arb.nan()``, which makes every comparison undecided.

:func:`compile_formula` compiles relations and ``And/Or/Not/Implies`` to three-valued functions returning
``True`` (certainly holds), ``False`` (certainly fails) or ``None`` (undecided).  No lambdify, no floats.
"""
from __future__ import annotations

from contextlib import contextmanager
from typing import Callable

import flint
import sympy
from flint import arb, fmpq

from . import terms


def nan() -> arb:
    """An arb NaN (all comparisons with it are False)."""
    return arb.nan()


@contextmanager
def precision(bits: int):
    """Temporarily set ``flint.ctx.prec``."""
    old = flint.ctx.prec
    flint.ctx.prec = bits
    try:
        yield
    finally:
        flint.ctx.prec = old


def to_fmpq(r: sympy.Rational) -> fmpq:
    """SymPy Rational -> fmpq (exact)."""
    return fmpq(int(r.p), int(r.q))


def _as_arb(x) -> arb:
    return x if isinstance(x, arb) else arb(x)


def _pow_int(x, k: int):
    if isinstance(x, fmpq):
        if k < 0 and x == 0:
            return nan()
        return x ** k
    if k == 0:
        return arb(1)
    if k < 0:
        return _recip(_pow_int(x, -k))
    if x.is_exact():
        return x ** k
    if k == 1:
        return x
    if not x.is_finite():
        return arb.nan()
    # x**k is monotone on each sign of x: use the endpoints (ball arithmetic on wide balls overestimates)
    lo, hi = x.lower(), x.upper()
    if k % 2 == 1 or x >= 0:
        return (lo ** k).union(hi ** k)
    if x <= 0:
        return (hi ** k).union(lo ** k)
    return arb(0).union(abs(lo).max(abs(hi)) ** k)


def _pow_general(b, e):
    """b**e = exp(e log b) for b certainly > 0 (NaN otherwise)."""
    b = _as_arb(b)
    if not (b > 0):
        return nan()
    return (_as_arb(e) * b.log()).exp()


def _root(x, q: int):
    """Principal real q-th root, defined for x >= 0 only (as in the Z3 encoding)."""
    if isinstance(x, fmpq):
        if x < 0:
            return nan()
        if x == 0:
            return fmpq(0)
        p, qq = int(x.p), int(x.q)
        rp, rq = _iroot(p, q), _iroot(qq, q)
        if rp is not None and rq is not None:
            return fmpq(rp, rq)
        x = arb(x)
    if x < 0:
        return nan()
    if not (x >= 0):
        x = x.nonnegative_part() if x.upper() >= 0 else nan()
        if isinstance(x, arb) and x.is_nan():
            return x
        # a ball that straddles 0: the function is undefined on part of it -> undecided
        return nan()
    if q == 2:
        return x.sqrt()
    return x.root(q)


def _iroot(n: int, q: int) -> int | None:
    if n < 0:
        return None
    r = int(round(n ** (1.0 / q))) if n < 2**1000 else None
    if r is None:
        lo, hi = 0, 1 << (n.bit_length() // q + 1)
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if mid**q <= n:
                lo = mid
            else:
                hi = mid - 1
        r = lo
    for c in (r - 1, r, r + 1):
        if c >= 0 and c**q == n:
            return c
    return None


def _abs(x):
    if isinstance(x, fmpq):
        return x if x >= 0 else -x
    if x >= 0:
        return x
    if x <= 0:
        return -x
    hi = abs(x.lower()).max(abs(x.upper()))
    return arb(0).union(hi)


def _min2(a, b):
    if isinstance(a, fmpq) and isinstance(b, fmpq):
        return a if a <= b else b
    return arb.min(_as_arb(a), _as_arb(b))


def _max2(a, b):
    if isinstance(a, fmpq) and isinstance(b, fmpq):
        return a if a >= b else b
    return arb.max(_as_arb(a), _as_arb(b))


def _wide(x) -> bool:
    return isinstance(x, arb) and not x.is_exact() and x.rad() > abs(x.mid()) * 2.0 ** -20


def _mul(a, b):
    """Product; for two wide balls the hull of the endpoint products (mid-rad products overestimate badly)."""
    if type(a) is fmpq or type(b) is fmpq or a.is_exact() or b.is_exact():
        return a * b  # exact scaling of a ball is tight
    if not (_wide(a) or _wide(b)) or not (a.is_finite() and b.is_finite()):
        return a * b
    if a >= 0 and b >= 0:
        return (a.lower() * b.lower()).union(a.upper() * b.upper())
    ea = (a.lower(), a.upper())
    eb = (b.lower(), b.upper())
    acc = ea[0] * eb[0]
    for x, y in ((ea[0], eb[1]), (ea[1], eb[0]), (ea[1], eb[1])):
        acc = acc.union(x * y)
    return acc


def _finite(x) -> bool:
    return not isinstance(x, arb) or x.is_finite()


def _recip(b):
    """1/b for b not containing 0 (hull of the endpoint reciprocals for wide balls)."""
    if isinstance(b, fmpq):
        return nan() if b == 0 else 1 / b
    if b.contains(0) or not b.is_finite():
        return nan()
    if not _wide(b):
        return 1 / b
    return (1 / b.lower()).union(1 / b.upper())


def _div_safe(a, b):
    if isinstance(b, fmpq):
        if b == 0:
            return nan()
        return a / b
    r = _recip(b)
    if r.is_nan():
        return r
    return _mul(a, r)


def compile_expr(expr: sympy.Basic) -> Callable[[dict], object]:
    """Compile a real SymPy expression to ``f(env) -> fmpq | arb``; raise ValueError on unsupported nodes."""
    if expr.is_Rational:
        c = to_fmpq(expr)
        return lambda env: c
    if isinstance(expr, sympy.Symbol):
        name = expr.name
        return lambda env: env[name]
    if expr is sympy.pi:
        return lambda env: arb.pi()
    if expr is sympy.E:
        return lambda env: arb(1).exp()
    if isinstance(expr, sympy.exp):
        a = compile_expr(expr.args[0])
        return lambda env: _as_arb(a(env)).exp()
    if isinstance(expr, sympy.Add):
        parts = [compile_expr(a) for a in expr.args]

        def add(env):
            acc = parts[0](env)
            for p in parts[1:]:
                acc = acc + p(env)
            return acc
        return add
    if isinstance(expr, sympy.Mul):
        num = [a for a in expr.args if not (a.is_Pow and a.exp.is_Rational and a.exp.is_negative)]
        den = [terms.power(a.base, -a.exp) for a in expr.args if a.is_Pow and a.exp.is_Rational and a.exp.is_negative]
        nparts = [compile_expr(a) for a in num]
        dparts = [compile_expr(a) for a in den]

        def mul(env):
            acc = fmpq(1)
            for p in nparts:
                acc = _mul(acc, p(env))
            if dparts:
                d = fmpq(1)
                for p in dparts:
                    d = _mul(d, p(env))
                acc = _div_safe(acc, d)
            return acc
        return mul
    if isinstance(expr, sympy.Pow):
        base = compile_expr(expr.base)
        e = expr.exp
        if e.is_Integer:
            k = int(e)
            return lambda env: _pow_int(base(env), k)
        if e.is_Rational:
            p, q = int(e.p), int(e.q)
            return lambda env: _pow_int(_root(base(env), q), p)
        ex = compile_expr(e)
        return lambda env: _pow_general(base(env), ex(env))
    if isinstance(expr, sympy.Abs):
        a = compile_expr(expr.args[0])
        return lambda env: _abs(a(env))
    if isinstance(expr, (sympy.Min, sympy.Max)):
        parts = [compile_expr(a) for a in expr.args]
        op = _min2 if isinstance(expr, sympy.Min) else _max2

        def mm(env):
            acc = parts[0](env)
            for p in parts[1:]:
                acc = op(acc, p(env))
            return acc
        return mm
    if isinstance(expr, sympy.Piecewise):
        raise ValueError("Piecewise is not supported")
    raise ValueError(f"unsupported expression node {type(expr).__name__}: {expr}")


def sign_ge0(x) -> bool | None:
    """Three-valued x >= 0."""
    if isinstance(x, fmpq):
        return x >= 0
    if x >= 0:
        return True
    if x < 0:
        return False
    return None


def sign_gt0(x) -> bool | None:
    """Three-valued x > 0."""
    if isinstance(x, fmpq):
        return x > 0
    if x > 0:
        return True
    if x <= 0:
        return False
    return None


def sign_eq0(x) -> bool | None:
    """Three-valued x == 0."""
    if isinstance(x, fmpq):
        return x == 0
    if x.is_zero():
        return True
    if x > 0 or x < 0:
        return False
    return None


def _not(v):
    return None if v is None else (not v)


def atom_parts(rel: sympy.Basic) -> tuple[str, sympy.Basic]:
    """Normalise a relation to ``(op, g)`` meaning ``g op 0`` with op in ``>= > == !=`` (``g`` built by
    :mod:`.terms`, so it is defined wherever the relation is)."""
    lhs, rhs = rel.args
    if isinstance(rel, sympy.GreaterThan):
        return ">=", terms.sub(lhs, rhs)
    if isinstance(rel, sympy.StrictGreaterThan):
        return ">", terms.sub(lhs, rhs)
    if isinstance(rel, sympy.LessThan):
        return ">=", terms.sub(rhs, lhs)
    if isinstance(rel, sympy.StrictLessThan):
        return ">", terms.sub(rhs, lhs)
    if isinstance(rel, sympy.Eq):
        return "==", terms.sub(lhs, rhs)
    if isinstance(rel, sympy.Ne):
        return "!=", terms.sub(lhs, rhs)
    raise ValueError(f"unsupported relation {rel}")


def sign_truth(op: str, val) -> bool | None:
    """Three-valued ``val op 0``."""
    if isinstance(val, arb) and val.is_nan():
        return None
    if op == ">=":
        return sign_ge0(val)
    if op == ">":
        return sign_gt0(val)
    if op == "==":
        return sign_eq0(val)
    return _not(sign_eq0(val))


def _compile_rel(rel: sympy.Basic):
    lhs, rhs = rel.args
    op, _ = atom_parts(rel)
    fl, fr = compile_expr(lhs), compile_expr(rhs)
    flip = isinstance(rel, (sympy.LessThan, sympy.StrictLessThan))

    def f(env):
        a, b = fl(env), fr(env)
        for v in (a, b):
            if isinstance(v, arb) and v.is_nan():
                return None
        return sign_truth(op, (b - a) if flip else (a - b))
    return f


def compile_formula(formula: sympy.Basic, atom=None) -> Callable[[dict], bool | None]:
    """Compile a formula to a three-valued function ``env -> True | False | None``.

    ``atom(relation)`` compiles one relation (default: Arb evaluation of both sides on ``env``)."""
    atom = atom or _compile_rel
    if formula is sympy.true:
        return lambda env: True
    if formula is sympy.false:
        return lambda env: False
    if isinstance(formula, sympy.core.relational.Relational):
        return atom(formula)
    if isinstance(formula, (sympy.And, sympy.Or)):
        parts = [compile_formula(a, atom) for a in formula.args]
        decisive = isinstance(formula, sympy.Or)  # one False decides an And, one True an Or

        def f_junction(env):
            res = not decisive
            for p in parts:
                v = p(env)
                if v is decisive:
                    return decisive
                if v is None:
                    res = None
            return res
        return f_junction
    if isinstance(formula, sympy.Not):
        inner = compile_formula(formula.args[0], atom)
        return lambda env: _not(inner(env))
    if isinstance(formula, sympy.Implies):
        a, b = (compile_formula(x, atom) for x in formula.args)

        def f_imp(env):
            va = a(env)
            if va is False:
                return True
            vb = b(env)
            if vb is True:
                return True
            if va is True and vb is False:
                return False
            return None
        return f_imp
    raise ValueError(f"unsupported formula node {type(formula).__name__}: {formula}")


def exact_env(point: dict) -> dict:
    """``{Symbol or name: Rational}`` -> ``{name: fmpq}``."""
    return {(k.name if hasattr(k, "name") else k): to_fmpq(sympy.Rational(v)) for k, v in point.items()}


def interval(lo: fmpq, hi: fmpq):
    """A value enclosing [lo, hi]: the exact fmpq when lo == hi, else an arb ball."""
    if lo == hi:
        return lo
    return arb(lo).union(arb(hi))
