"""Exact parsing of claim formulas: text -> checked syntax tree (:mod:`.syntax`) -> SymPy, meaning unchanged.

The language (``proofs/SCHEMA.md``): arithmetic ``+ - * / ** ^`` on exact rationals and real variables,
relations ``< <= > >= Eq Ne``, logic ``And Or Not Implies``, the functions ``sqrt root Abs Min Max``,
``Rational(p, q)`` and ``diff(expr, x)``.  Every name that is not a function is a *real* variable.

:func:`parse_formula` returns a :class:`Parsed`: the SymPy tree the methods check (built by the
definedness-preserving constructors of :mod:`.terms`) and the **definedness conditions of the text as
written** — one per square root, root, division and power of the syntax tree, by the rule
:func:`.definedness.pow_conditions`, collected before SymPy simplifies anything.  The tree is defined
wherever those conditions hold and has there the value of the formula as written.
"""
from __future__ import annotations

import ast
from dataclasses import dataclass
from functools import lru_cache

import sympy
from sympy.core.relational import Relational
from sympy.logic.boolalg import BooleanAtom, BooleanFunction

from ...errors import InvalidClaimError
from . import terms
from .definedness import definedness, pow_conditions
from .syntax import LOGIC, Literals, chain, check, show

#: Standard variable names of the ledger (SCHEMA.md, "Variable names").
STANDARD_NAMES: frozenset[str] = frozenset(
    ["t", "u", "m", "w1", "w2", "w3", "eps", "d1", "d2", "d3"]
    + [f"W{i}" for i in range(5)]
    + [f"{c}{i}" for c in "xyz" for i in range(5)]
)

_symbol_cache: dict[str, sympy.Symbol] = {}


def real_symbol(name: str) -> sympy.Symbol:
    """The real SymPy symbol used for variable ``name`` (one object per name)."""
    sym = _symbol_cache.get(name)
    if sym is None:
        sym = sympy.Symbol(name, real=True)
        _symbol_cache[name] = sym
    return sym


@dataclass(frozen=True)
class Parsed:
    """A parsed formula or expression: the tree the methods check and its definedness conditions."""

    expr: sympy.Basic
    conditions: tuple[sympy.Basic, ...]


_tree_cache: dict[str, tuple[ast.expr, Literals] | InvalidClaimError] = {}


def checked(text: object, where: str) -> tuple[ast.expr, Literals]:
    """The checked syntax tree of ``text`` and the exact values of its literals (memoised; errors name
    ``where``)."""
    if not isinstance(text, str):
        raise InvalidClaimError(f"{where}: expected a string, got {type(text).__name__}")
    return _memoised(_tree_cache, text, lambda: check(text, "{where}"), where)


def _memoised(cache: dict, key, compute, where: str):
    """``compute()`` (which names its place ``{where}``), remembered in ``cache`` (up to 20 000 entries) with
    its InvalidClaimError too, so that a bad text is refused every time; errors name ``where``."""
    got = cache.get(key)
    if got is None:
        try:
            got = compute()
        except InvalidClaimError as exc:
            got = exc
        if len(cache) < 20000:
            cache[key] = got
    if isinstance(got, InvalidClaimError):
        raise InvalidClaimError(str(got).replace("{where}", where, 1)) from None
    return got


def syntax_tree(text: object, where: str) -> ast.expr:
    """The checked syntax tree of ``text`` (memoised; errors name ``where``)."""
    return checked(text, where)[0]


@lru_cache(maxsize=50_000)
def variables(tree: ast.expr) -> frozenset[str]:
    """Variable names used in a checked syntax tree (function names excluded; memoised per node)."""
    funcs = {id(n.func) for n in ast.walk(tree) if isinstance(n, ast.Call)}
    return frozenset(n.id for n in ast.walk(tree) if isinstance(n, ast.Name) and id(n) not in funcs)


_parse_cache: dict[tuple, Parsed | InvalidClaimError] = {}


def parse_formula(text: str, where: str = "formula", node: ast.expr | None = None) -> Parsed:
    """Parse ``text`` (or only its subtree ``node``, e.g. the right side of a definition; memoised)."""
    tree, literals = checked(text, where)
    if node is not None:
        tree = node
    span = None if node is None else (node.lineno, node.col_offset, node.end_lineno, node.end_col_offset)
    return _memoised(_parse_cache, (text, span), lambda: _Builder(text, literals, "{where}").parsed(tree), where)


def parse(text: object, where: str = "formula") -> sympy.Basic:
    """The SymPy tree of one formula or expression (no definitions); see :func:`parse_formula`."""
    if isinstance(text, bool):
        return sympy.true if text else sympy.false
    if isinstance(text, int):
        return sympy.Integer(text)
    return parse_formula(text, where).expr


def parse_rational(text: object, where: str) -> sympy.Rational:
    """Parse an exact rational such as ``"3/7"``, ``"-2"``, ``"0.25"`` or an int."""
    if isinstance(text, bool):
        raise InvalidClaimError(f"{where}: expected an exact rational, got {text!r}")
    if isinstance(text, int):
        return sympy.Integer(text)
    if isinstance(text, float):
        raise InvalidClaimError(f"{where}: write exact rationals as strings (\"p/q\"), not the float {text!r}")
    if not isinstance(text, str):
        raise InvalidClaimError(f"{where}: expected an exact rational string, got {type(text).__name__}")
    value = parse(text, where)
    if not value.is_Rational:
        raise InvalidClaimError(f"{where}: {text!r} is not an exact rational")
    return value


def is_relational(expr: sympy.Basic) -> bool:
    """Whether ``expr`` is a truth-valued formula (relation or boolean combination)."""
    return isinstance(expr, (Relational, BooleanFunction, BooleanAtom))


_RELATION_OPS = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">="}
_LOGIC = {"And": sympy.And, "Or": sympy.Or, "Not": sympy.Not, "Implies": sympy.Implies}
_CALLS = {"Abs": sympy.Abs, "Min": sympy.Min, "Max": sympy.Max}
_SMOOTH = (sympy.Add, sympy.Mul, sympy.Pow, sympy.Symbol, sympy.Number)


class _Builder:
    """Checked syntax tree -> SymPy tree through :mod:`.terms`, collecting definedness conditions."""

    def __init__(self, text: str, literals: Literals, where: str):
        self.text = text
        self.literals = literals
        self.where = where
        self.conditions: list[sympy.Basic] = []

    def fail(self, msg: str):
        raise InvalidClaimError(f"{self.where}: {msg} in {show(self.text)}")

    def parsed(self, tree: ast.expr) -> Parsed:
        expr = self.build(tree)
        if expr.has(sympy.I, sympy.zoo, sympy.nan, sympy.oo, -sympy.oo):
            self.fail("not a finite real expression")
        return Parsed(expr, tuple(self.conditions))

    def note(self, conds, node: ast.AST) -> None:
        """Record the definedness conditions of one operation as written."""
        for c in conds:
            if c is sympy.false:
                self.fail(f"{ast.unparse(node)} is undefined for every value of its variables")
            if c not in self.conditions:
                self.conditions.append(c)

    def real(self, node: ast.AST) -> sympy.Basic:
        x = self.build(node)
        if not isinstance(x, sympy.Expr):
            self.fail(f"{ast.unparse(node)} is a formula where a number is expected")
        return x

    def boolean(self, node: ast.AST) -> sympy.Basic:
        x = self.build(node)
        if not is_relational(x):
            self.fail(f"{ast.unparse(node)} is a number where a relation is expected")
        return x

    def pow(self, base: sympy.Basic, exp: sympy.Basic, node: ast.AST) -> sympy.Basic:
        self.note(pow_conditions(base, exp), node)
        return terms.power(base, exp)

    def build(self, node: ast.AST) -> sympy.Basic:
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool):
                return sympy.true if node.value else sympy.false
            v = self.literals[node.lineno, node.col_offset]
            return sympy.Rational(v.numerator, v.denominator)
        if isinstance(node, ast.Name):
            return real_symbol(node.id)
        if isinstance(node, ast.UnaryOp):
            x = self.real(node.operand)
            return terms.neg(x) if isinstance(node.op, ast.USub) else x
        if isinstance(node, ast.BinOp):
            return self.binop(node)
        if isinstance(node, ast.Compare):
            return terms.relation(_RELATION_OPS[type(node.ops[0])], self.real(node.left),
                                  self.real(node.comparators[0]))
        if isinstance(node, ast.Call):
            return self.call(node)
        self.fail(f"unsupported syntax {type(node).__name__}")  # unreachable after syntax.check

    def binop(self, node: ast.BinOp) -> sympy.Basic:
        if isinstance(node.op, ast.Pow):
            return self.pow(self.real(node.left), self.real(node.right), node)
        first, rest = chain(node)  # left to right, pairwise, as Python evaluates it (iteratively)
        acc = self.real(first)
        for op, operand in rest:
            x = self.real(operand)
            if op is ast.Add:
                acc = terms.add(acc, x)
            elif op is ast.Sub:
                acc = terms.sub(acc, x)
            elif op is ast.Mult:
                acc = terms.mul(acc, x)
            else:
                acc = terms.mul(acc, self.pow(x, sympy.Integer(-1), operand))
        return acc

    def call(self, node: ast.Call) -> sympy.Basic:
        name = node.func.id
        if name in LOGIC:
            return terms.logic(_LOGIC[name], *[self.boolean(a) for a in node.args])
        if name in ("Eq", "Ne"):
            return terms.relation(name, self.real(node.args[0]), self.real(node.args[1]))
        if name == "diff":
            return self.diff(node)
        args = [self.real(a) for a in node.args]
        if name == "sqrt":
            return self.pow(args[0], sympy.Rational(1, 2), node)
        if name == "root":
            k = int(args[1])
            return args[0] if k == 1 else self.pow(args[0], sympy.Rational(1, k), node)
        if name == "Rational":
            return args[0] if len(args) == 1 else args[0] / args[1]
        if name in _CALLS:
            return terms.call(_CALLS[name], *args)
        self.fail(f"unsupported function {name!r}")  # unreachable after syntax.check

    def diff(self, node: ast.Call) -> sympy.Basic:
        """``diff(expr, x, ...)``: the exact derivative; defined where ``expr`` and the derivative are."""
        expr = self.real(node.args[0])
        names = [a.id for a in node.args[1:]]
        if any(isinstance(x, (sympy.Abs, sympy.Min, sympy.Max)) for x in sympy.preorder_traversal(expr)):
            self.fail("diff of Abs/Min/Max is not supported (they are not differentiable everywhere)")
        d = sympy.diff(expr, *[real_symbol(n) for n in names])
        if not all(isinstance(x, _SMOOTH) for x in sympy.preorder_traversal(d)):
            self.fail("the derivative is not an algebraic expression")
        self.note(definedness(d), node)
        return d
