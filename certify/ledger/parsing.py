"""Exact parsing of claim formulas: strings -> SymPy expressions with real symbols, no floats.

The parser accepts the language of ``proofs/SCHEMA.md``: arithmetic (``+ - * / ** ^``), relations
(``<= < >= > Eq Ne``), logic (``And Or Not Implies``), the functions ``sqrt root Max Min Abs`` and
``Rational``.  Every identifier that is not one of those names becomes a *real* SymPy symbol.  Decimal
literals such as ``2.97`` are turned into exact rationals (``297/100``), and ``1/2`` stays ``Rational(1, 2)``.
"""
from __future__ import annotations

import re
import tokenize
import io

import sympy
from sympy.parsing.sympy_parser import (
    auto_number,
    auto_symbol,
    convert_xor,
    factorial_notation,
    parse_expr,
    rationalize,
)

from ..errors import InvalidClaimError

#: Standard variable names of the ledger (SCHEMA.md, "Variable names").
STANDARD_NAMES: frozenset[str] = frozenset(
    ["t", "u", "m", "w1", "w2", "w3", "eps", "d1", "d2", "d3"]
    + [f"W{i}" for i in range(5)]
    + [f"{c}{i}" for c in "xyz" for i in range(5)]
)

#: Function and constant names a formula may use.
FUNCTIONS: dict[str, object] = {
    "sqrt": sympy.sqrt,
    "root": sympy.root,
    "Max": sympy.Max,
    "Min": sympy.Min,
    "Abs": sympy.Abs,
    "Eq": sympy.Eq,
    "Ne": sympy.Ne,
    "And": sympy.And,
    "Or": sympy.Or,
    "Not": sympy.Not,
    "Implies": sympy.Implies,
    "Rational": sympy.Rational,
    "diff": sympy.diff,  # extension: derivatives are computed exactly at parse time
    "Integer": sympy.Integer,
    "Symbol": sympy.Symbol,
    "Float": sympy.Float,  # only ever reached through auto_number; rationalize removes it
}

_ALLOWED = re.compile(r"^[A-Za-z0-9_+\-*/^()., <>=!\s]*$")
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_TRANSFORMS = (auto_symbol, auto_number, factorial_notation, rationalize, convert_xor)

_symbol_cache: dict[str, sympy.Symbol] = {}


def real_symbol(name: str) -> sympy.Symbol:
    """The real SymPy symbol used for variable ``name`` (one object per name)."""
    sym = _symbol_cache.get(name)
    if sym is None:
        sym = sympy.Symbol(name, real=True)
        _symbol_cache[name] = sym
    return sym


def identifiers(text: str) -> set[str]:
    """Names used in ``text`` (Python tokens of type NAME)."""
    names = set()
    try:
        for tok in tokenize.generate_tokens(io.StringIO(text).readline):
            if tok.type == tokenize.NAME:
                names.add(tok.string)
    except (tokenize.TokenError, IndentationError, SyntaxError):
        names.update(_IDENT.findall(text))
    return names


_cache: dict[tuple[str, bool], object] = {}


def parse(text: object, where: str = "formula", evaluate: bool = True) -> sympy.Basic:
    """Parse one formula / expression exactly (memoised on the text); raise :class:`InvalidClaimError` with
    ``where`` on failure."""
    if isinstance(text, str):
        key = (text, evaluate)
        got = _cache.get(key)
        if got is None:
            try:
                got = _parse(text, "{where}", evaluate)
            except InvalidClaimError as exc:
                got = exc
            if len(_cache) < 20000:
                _cache[key] = got
        if isinstance(got, InvalidClaimError):
            raise InvalidClaimError(str(got).replace("{where}", where, 1)) from None
        return got
    return _parse(text, where, evaluate)


def _parse(text: object, where: str = "formula", evaluate: bool = True) -> sympy.Basic:
    """Parse one formula / expression exactly; raise :class:`InvalidClaimError` with ``where`` on failure.

    ``evaluate=False`` keeps the tree as written (used to collect definedness conditions that SymPy's
    automatic evaluation may drop, e.g. when a relation evaluates to ``True``/``False``)."""
    if isinstance(text, bool):
        return sympy.true if text else sympy.false
    if isinstance(text, int):
        return sympy.Integer(text)
    if not isinstance(text, str):
        raise InvalidClaimError(f"{where}: expected a string, got {type(text).__name__}")
    if not text.strip():
        raise InvalidClaimError(f"{where}: empty formula")
    if not _ALLOWED.match(text):
        bad = sorted({c for c in text if not _ALLOWED.match(c)})
        raise InvalidClaimError(f"{where}: unexpected character(s) {''.join(bad)!r} in {text!r}")
    if re.search(r"[A-Za-z_)\]]\s*\.", text):
        raise InvalidClaimError(f"{where}: attribute access is not allowed in {text!r}")
    local: dict[str, object] = {}
    for name in identifiers(text):
        if name.startswith("_"):
            raise InvalidClaimError(f"{where}: identifier {name!r} not allowed")
        if name in FUNCTIONS:
            continue
        if name in ("lambda", "True", "False", "None", "and", "or", "not", "if", "else", "for", "in", "is"):
            raise InvalidClaimError(f"{where}: Python keyword {name!r} not allowed (use And/Or/Not)")
        local[name] = real_symbol(name)
    global_dict = {"__builtins__": {}}
    global_dict.update(FUNCTIONS)
    if not evaluate:  # the unevaluated tree is built from these node constructors
        for name in ("Add", "Mul", "Pow", "Lt", "Le", "Gt", "Ge", "StrictLessThan", "LessThan",
                     "StrictGreaterThan", "GreaterThan", "Unequality", "Equality"):
            global_dict[name] = getattr(sympy, name)
    try:
        expr = parse_expr(text, local_dict=local, global_dict=global_dict, transformations=_TRANSFORMS,
                          evaluate=evaluate)
    except InvalidClaimError:
        raise
    except Exception as exc:  # SymPy raises many kinds (SyntaxError, TypeError, TokenError...)
        raise InvalidClaimError(f"{where}: cannot parse {text!r}: {type(exc).__name__}: {exc}") from None
    if not isinstance(expr, sympy.Basic):
        raise InvalidClaimError(f"{where}: {text!r} is not a SymPy expression")
    if expr.has(sympy.Float):
        raise InvalidClaimError(f"{where}: {text!r} contains a floating-point number")
    if expr.has(sympy.I) or expr.has(sympy.zoo) or expr.has(sympy.nan) or expr.has(sympy.oo):
        raise InvalidClaimError(f"{where}: {text!r} is not a finite real expression")
    return expr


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
    return isinstance(expr, (sympy.core.relational.Relational, sympy.logic.boolalg.Boolean))
