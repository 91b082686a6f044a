"""Definedness of real expressions: where is a formula *as written* meaningful?

The formula language is real arithmetic, so an operation is undefined where its real value does not exist:

* ``b**k``, ``k`` a negative integer (division ``a/b`` is ``a*b**-1``): ``b != 0``;
* ``b**(p/q)``, ``q > 1`` (``sqrt``, ``root``; principal real root, also for odd ``q``): ``b >= 0``, and
  ``b > 0`` when ``p < 0``;
* ``c**e`` with a non-constant exponent: ``c > 0``.

:func:`pow_conditions` is that rule, the only one; :func:`definedness` applies it to every node of a SymPy
tree.  The parser applies it to every operation of the text as written (before any simplification), see
:mod:`.parsing`; :mod:`.terms` uses :func:`adds_conditions` (and :class:`Knowledge`, a conservative
implication test) to refuse a SymPy simplification that would *add* a condition (``sqrt(v*t**4) ->
t**2*sqrt(v)`` needs ``v >= 0``, the written form only ``v*t**4 >= 0``).
"""
from __future__ import annotations

from functools import lru_cache

import sympy

from .budget import within_budget

TRUE = sympy.true


def pow_conditions(base: sympy.Basic, exp: sympy.Basic) -> list[sympy.Basic]:
    """Conditions under which ``base**exp`` is a real number (relations; ``[]`` when always defined).

    A condition that SymPy decides is ``sympy.true`` (dropped) or ``sympy.false`` (kept: never defined)."""
    if exp.is_Rational:
        if exp.is_Integer:
            conds = [sympy.Ne(base, 0)] if exp.is_negative else []
        elif exp.is_negative:
            conds = [sympy.StrictGreaterThan(base, 0)]
        else:
            conds = [sympy.GreaterThan(base, 0)]
    else:
        conds = [sympy.StrictGreaterThan(base, 0)]
    return [c for c in conds if c is not TRUE]


@lru_cache(maxsize=200_000)
def _tree_conditions(expr: sympy.Basic) -> frozenset:
    out: set = set()
    for arg in expr.args:
        if isinstance(arg, sympy.Basic):
            out |= _tree_conditions(arg)
    if isinstance(expr, sympy.Pow):
        out.update(pow_conditions(expr.base, expr.exp))
    return frozenset(out)


def definedness(expr: sympy.Basic) -> list[sympy.Basic]:
    """Definedness conditions of every node of the SymPy tree ``expr`` (sorted for reproducibility)."""
    return sorted(_tree_conditions(expr), key=sympy.default_sort_key)


# --- implication: does what we know imply a condition? (conservative: False when unsure) -----------------

def _vanishing_parts(e: sympy.Basic):
    """Subterms ``f`` with ``f == 0  =>  e == 0`` (so ``e != 0`` implies ``f != 0``)."""
    yield e
    for f in sympy.Mul.make_args(e):
        if f.is_Number or f == e:
            continue
        yield from _vanishing_parts(f)
    if isinstance(e, sympy.Pow) and e.exp.is_Rational and e.exp.is_positive or isinstance(e, sympy.Abs):
        yield from _vanishing_parts(e.args[0])


@lru_cache(maxsize=50_000)
def _norm(e: sympy.Basic) -> sympy.Basic:
    """A canonical form for comparing bases (expanded when cheap; ``(1 - t)**3`` and ``-(t - 1)**3`` agree)."""
    if e.is_Atom or sympy.count_ops(e) > 200 or not within_budget(e, 2000):
        return e
    try:
        return sympy.expand(e)
    except (TypeError, ValueError, RecursionError):  # pragma: no cover
        return e


@lru_cache(maxsize=50_000)
def _split(e: sympy.Basic) -> tuple[sympy.Basic, sympy.Basic]:
    """``e = c * p`` with ``c`` a positive rational and ``p`` canonical (its sign kept)."""
    c, p = _norm(e).as_content_primitive()
    return c, p


@lru_cache(maxsize=50_000)
def _nonneg_polynomial(e: sympy.Basic, max_degree: int = 30) -> bool:
    """Exact: ``e`` is a polynomial in one variable that is >= 0 on the whole real line (every real root
    has even multiplicity and the value at a point off the roots is positive)."""
    syms = e.free_symbols
    if len(syms) != 1 or not e.is_polynomial(*syms):
        return False
    try:
        p = sympy.Poly(e, *syms, domain="QQ")
    except (sympy.polys.polyerrors.PolynomialError, sympy.polys.polyerrors.CoercionFailed):
        return False
    if p.degree() > max_degree or p.degree() < 1:
        return False
    _, factors = p.sqf_list()
    if any(k % 2 == 1 and f.degree() > 0 and f.count_roots() > 0 for f, k in factors):
        return False
    for x in range(p.degree() + 1):  # some integer among 0..deg is not a root
        v = p.eval(x)
        if v != 0:
            return v > 0
    return False  # pragma: no cover


class Knowledge:
    """Sign facts implied by a set of definedness conditions (``b != 0``, ``b >= 0``, ``b > 0``), each base
    compared in canonical form and up to a positive constant factor."""

    def __init__(self, conditions):
        self.nonneg: set = set()
        self.pos: set = set()
        self.nonzero: set = set()
        for c in conditions:
            self.add(c)

    def add(self, c: sympy.Basic) -> None:
        """Record the facts of one condition."""
        if not self.can_imply(c):
            return
        if isinstance(c, (sympy.Ne, sympy.StrictGreaterThan)):
            for f in _vanishing_parts(c.lhs):
                p = _split(f)[1]
                self.nonzero.update((p, -p))
        if isinstance(c, sympy.GreaterThan):
            self.nonneg.add(_split(c.lhs)[1])
        if isinstance(c, sympy.StrictGreaterThan):
            self.pos.add(_split(c.lhs)[1])

    def _has(self, facts: set, e: sympy.Basic) -> bool:
        return e in facts or _split(e)[1] in facts

    def nonzero_(self, e: sympy.Basic) -> bool:
        """``e != 0`` certainly (where everything is defined)."""
        if e.is_nonzero or self._has(self.nonzero, e) or self._has(self.pos, e):
            return True
        if isinstance(e, sympy.Mul):
            return all(self.nonzero_(f) for f in e.args)
        if isinstance(e, sympy.Pow) and e.exp.is_Rational:
            return self.nonzero_(e.base)
        if isinstance(e, sympy.Abs):
            return self.nonzero_(e.args[0])
        return False

    def nonneg_(self, e: sympy.Basic) -> bool:
        """``e >= 0`` certainly (where ``e`` is defined): known, or built of squares, roots, ``Abs`` and
        non-negative constants by ``+``, ``*`` and powers."""
        if e.is_nonnegative or self._has(self.nonneg, e) or self._has(self.pos, e):
            return True
        if isinstance(e, (sympy.Add, sympy.Mul)) and all(self.nonneg_(a) for a in e.args):
            return True
        if isinstance(e, sympy.Pow) and e.exp.is_Rational:
            return (e.exp.is_Integer and e.exp.p % 2 == 0) or not e.exp.is_Integer or self.nonneg_(e.base)
        return isinstance(e, sympy.Abs) or _nonneg_polynomial(e)

    def pos_(self, e: sympy.Basic) -> bool:
        """``e > 0`` certainly."""
        return bool(e.is_positive) or self._has(self.pos, e) or (self.nonneg_(e) and self.nonzero_(e))

    @staticmethod
    def can_imply(c: sympy.Basic) -> bool:
        """Whether ``c`` has a form :meth:`implies` may accept (``e != 0``, ``e >= 0``, ``e > 0``)."""
        return isinstance(c, (sympy.Ne, sympy.GreaterThan, sympy.StrictGreaterThan)) and c.rhs == 0

    def implies(self, c: sympy.Basic) -> bool:
        """Whether ``c`` (a condition in the form :func:`pow_conditions` makes) certainly follows."""
        if c is TRUE:
            return True
        if not self.can_imply(c):
            return False
        if isinstance(c, sympy.Ne):
            return self.nonzero_(c.lhs)
        if isinstance(c, sympy.GreaterThan):
            return self.nonneg_(c.lhs)
        return self.pos_(c.lhs)


def adds_conditions(result: sympy.Basic, parts: list[sympy.Basic], own: list[sympy.Basic]) -> bool:
    """Whether the tree ``result`` needs a definedness condition not implied by those of ``parts`` (the
    operands it was built from) and ``own`` (the operation's own conditions)."""
    new = _tree_conditions(result)
    known = set(own)
    for p in parts:
        known |= _tree_conditions(p)
    extra = new - known
    if not extra:
        return False
    k = Knowledge(known)
    return not all(k.implies(c) for c in extra)
