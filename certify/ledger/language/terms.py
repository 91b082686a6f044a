"""Building SymPy trees without changing definedness.

SymPy simplifies every node it builds.  Simplification may *lose* a definedness condition
(``t**5/t**3 -> t**2``; harmless, the parser keeps the conditions of the text as written) or *add* one
(``sqrt(v*t**4) -> t**2*sqrt(v)`` is undefined at ``v = -1, t = 0`` where the written form is ``0``).  Each
constructor here builds the node the SymPy way and keeps it only if it adds no condition
(:func:`.definedness.adds_conditions`); otherwise it keeps the node unevaluated.  So the tree the methods
check is defined wherever the formula as written is, and has the same value there.

:func:`substitute` rebuilds a tree with symbols replaced, through the same constructors (``xreplace``
would re-simplify every rebuilt node).
"""
from __future__ import annotations

import sympy
from sympy.core.relational import Relational

from .definedness import adds_conditions, pow_conditions

RELATIONS = {
    "<": sympy.StrictLessThan, "<=": sympy.LessThan, ">": sympy.StrictGreaterThan, ">=": sympy.GreaterThan,
    "Eq": sympy.Eq, "Ne": sympy.Ne,
}


def _checked(build, parts, own=()):
    """``build(evaluate)`` evaluated, unless that adds a definedness condition."""
    result = build(True)
    if adds_conditions(result, list(parts), list(own)):
        return build(False)
    return result


def add(*xs: sympy.Basic) -> sympy.Basic:
    """``x1 + x2 + ...``"""
    return _checked(lambda ev: sympy.Add(*xs, evaluate=ev), xs)


def mul(*xs: sympy.Basic) -> sympy.Basic:
    """``x1 * x2 * ...``"""
    return _checked(lambda ev: sympy.Mul(*xs, evaluate=ev), xs)


def power(base: sympy.Basic, exp: sympy.Basic) -> sympy.Basic:
    """``base**exp``"""
    return _checked(lambda ev: sympy.Pow(base, exp, evaluate=ev), (base, exp), pow_conditions(base, exp))


def neg(x: sympy.Basic) -> sympy.Basic:
    """``-x``"""
    return mul(sympy.Integer(-1), x)


def sub(a: sympy.Basic, b: sympy.Basic) -> sympy.Basic:
    """``a - b``"""
    return add(a, neg(b))


def div(a: sympy.Basic, b: sympy.Basic) -> sympy.Basic:
    """``a / b`` (as ``a * b**-1``)."""
    return mul(a, power(b, sympy.Integer(-1)))


def call(fn, *xs: sympy.Basic) -> sympy.Basic:
    """``Abs``, ``Min``, ``Max`` (and any SymPy function that accepts ``evaluate``)."""
    return _checked(lambda ev: fn(*xs, evaluate=ev), xs)


def relation(op: str, a: sympy.Basic, b: sympy.Basic) -> sympy.Basic:
    """``a op b`` for ``op`` in ``< <= > >= Eq Ne``."""
    cls = RELATIONS[op]
    return _checked(lambda ev: cls(a, b, evaluate=ev), (a, b))


def logic(fn, *xs: sympy.Basic) -> sympy.Basic:
    """``And``, ``Or``, ``Not``, ``Implies`` (evaluated; logic never adds arithmetic)."""
    return fn(*xs)


def _rebuild(e: sympy.Basic, args: list) -> sympy.Basic:
    if isinstance(e, sympy.Add):
        return add(*args)
    if isinstance(e, sympy.Mul):
        return mul(*args)
    if isinstance(e, sympy.Pow):
        return power(*args)
    if isinstance(e, (sympy.Abs, sympy.Min, sympy.Max)):
        return call(e.func, *args)
    if isinstance(e, Relational):
        op = next(k for k, v in RELATIONS.items() if isinstance(e, v))
        return relation(op, *args)
    if isinstance(e, (sympy.And, sympy.Or, sympy.Not, sympy.Implies)):
        return logic(e.func, *args)
    return e.func(*args)


def substitute(expr: sympy.Basic, mapping: dict) -> sympy.Basic:
    """``expr`` with the symbols in ``mapping`` replaced, every changed node rebuilt by the constructors
    above (so the result is defined wherever ``expr`` is, given the mapped values are defined)."""
    if not mapping or not (expr.free_symbols & set(mapping)):
        return expr
    memo: dict = {}

    def walk(e):
        got = memo.get(e)
        if got is not None:
            return got
        if e in mapping:
            out = mapping[e]
        elif not e.args or not (e.free_symbols & set(mapping)):
            out = e
        else:
            out = _rebuild(e, [walk(a) for a in e.args])
        memo[e] = out
        return out

    return walk(expr)
