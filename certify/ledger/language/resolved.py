"""Turn a :class:`Claim` into SymPy objects: parse, resolve auxiliary definitions, collect definedness,
find free variables.

A domain item ``Eq(name, expr)`` whose left side is a name not occurring in ``expr`` *defines* ``name``.
Definitions are substituted in dependency order by :func:`.terms.substitute` (never by ``xreplace``, which
re-simplifies every rebuilt node); this is an equivalence (∀x∀a. a = e(x) ∧ D ⇒ F  ⟺  ∀x. D[e/a] ⇒ F[e/a]), so it is sound for
proofs and refutations alike.

**Definedness** (SCHEMA.md, "Semantics"): the conditions of every operation written in the formula, the
domain constraints and the definitions (:mod:`.parsing`) are part of the claim's hypotheses.  They are
appended to ``Resolved.domain``, so every method — z3, sympy, bnb, witness, the counterexample checker and
sampling — works with the same conditions: a point *counts* only where everything written is defined.

The remaining symbols are the claim's free variables; each must be a standard name, a defined auxiliary,
or declared in the claim's ``variables`` list.
"""
from __future__ import annotations

import ast
from dataclasses import dataclass, field

import sympy

from ...errors import InvalidClaimError
from .claims import Claim
from . import terms
from .parsing import (STANDARD_NAMES, Parsed, is_relational, parse_formula, parse_rational, real_symbol, syntax_tree, variables)


@dataclass
class Resolved:
    """A parsed claim: definitions inlined; ``domain`` is the constraints followed by the definedness
    conditions (``defined``); ``formula`` and ``domain`` use free variables only."""

    claim: Claim
    formula: sympy.Basic
    domain: list[sympy.Basic]
    free: list[sympy.Symbol]
    definitions: dict[sympy.Symbol, sympy.Basic] = field(default_factory=dict)
    constraints: list[sympy.Basic] = field(default_factory=list)
    defined: list[sympy.Basic] = field(default_factory=list)

    @property
    def names(self) -> list[str]:
        """Names of the free variables, sorted."""
        return [s.name for s in self.free]

    def point(self, values: dict, what: str) -> dict:
        """Parse an exact point ``{var: "p/q" | {"root_of": ..., "interval": [...]}}``; it must give every
        free variable.  Values are SymPy Rationals or :class:`.algebraic.AlgebraicReal`."""
        from .algebraic import parse_value

        cid = self.claim.id
        known = {s.name for s in self.free} | {s.name for s in self.definitions}
        for name in values:
            if name not in known:
                raise InvalidClaimError(f"claim {cid!r}: {what} gives {name!r}, which is not a variable of the claim")
        out = {}
        for sym in self.free:
            if sym.name not in values:
                raise InvalidClaimError(f"claim {cid!r}: {what} lacks a value for free variable {sym.name!r}")
            out[sym] = parse_value(values[sym.name], f"claim {cid!r}: {what}.{sym.name}")
        return out


def _definition(tree: ast.expr) -> tuple[str, ast.expr] | None:
    """``Eq(name, expr)`` with ``name`` not occurring in ``expr``: ``(name, expr)``."""
    if (isinstance(tree, ast.Call) and isinstance(tree.func, ast.Name) and tree.func.id == "Eq"
            and isinstance(tree.args[0], ast.Name)):
        name, rhs = tree.args[0].id, tree.args[1]
        if name not in variables(rhs):
            return name, rhs
    return None


def _order(defs: dict[str, ast.expr], cid: str) -> list[str]:
    """Definitions in dependency order; a cycle is an error."""
    order: list[str] = []
    state: dict[str, int] = {}

    def visit(name, chain):
        if state.get(name) == 2:
            return
        if state.get(name) == 1:
            cyc = " -> ".join(chain + [name])
            raise InvalidClaimError(f"claim {cid!r}: cyclic auxiliary definitions {cyc}")
        state[name] = 1
        for dep in sorted(variables(defs[name])):
            if dep in defs:
                visit(dep, chain + [name])
        state[name] = 2
        order.append(name)

    for name in defs:
        visit(name, [])
    return order


_cache: dict[tuple, Resolved] = {}


def resolve(claim: Claim) -> Resolved:
    """Parse and resolve ``claim``; raise :class:`InvalidClaimError` naming the claim on any problem.

    Memoised on the texts (a claim is resolved by the loader, the engine and every claim that uses it)."""
    key = (claim.formula, tuple(claim.domain), claim.kind, tuple(claim.variables))
    got = _cache.get(key)
    if got is None:
        got = _resolve(claim)
        if len(_cache) < 5000:
            _cache[key] = got
    return Resolved(claim, got.formula, list(got.domain), list(got.free), dict(got.definitions),
                    list(got.constraints), list(got.defined))


def _resolve(claim: Claim) -> Resolved:
    cid = claim.id
    where_f = f"claim {cid!r}: formula"
    ftree = syntax_tree(claim.formula, where_f)
    trees = [syntax_tree(text, f"claim {cid!r}: domain[{k}]") for k, text in enumerate(claim.domain)]
    defs: dict[str, ast.expr] = {}
    item_of: dict[str, int] = {}
    rest: list[tuple[int, ast.expr]] = []
    for k, tree in enumerate(trees):
        d = _definition(tree)
        if d is not None and d[0] not in defs:
            defs[d[0]], item_of[d[0]] = d[1], k
        else:
            rest.append((k, tree))
    order = _order(defs, cid)
    _check_names(claim, ftree, defs, [t for _, t in rest])
    full: dict[sympy.Symbol, sympy.Basic] = {}
    conditions: list[sympy.Basic] = []

    used = _used_definitions(ftree, [t for _, t in rest], defs)

    def take(p: Parsed, where: str, counts: bool = True) -> sympy.Basic:
        """The tree with the definitions so far substituted (by :func:`.terms.substitute`, which never adds
        a definedness condition); its conditions join the claim's (a definition's only if it is used)."""
        for c in p.conditions if counts else ():
            c = terms.substitute(c, full)
            if c is sympy.false:
                raise InvalidClaimError(f"{where}: an operation is undefined for every value ({p.conditions})")
            conditions.append(c)
        return terms.substitute(p.expr, full)

    for name in order:
        k = item_of[name]
        where = f"claim {cid!r}: domain[{k}]"
        full[real_symbol(name)] = take(parse_formula(claim.domain[k], where, node=defs[name]), where, name in used)
    constraints = []
    for k, _ in rest:
        where = f"claim {cid!r}: domain[{k}]"
        item = take(parse_formula(claim.domain[k], where), where)
        if not is_relational(item):
            raise InvalidClaimError(f"claim {cid!r}: domain item {claim.domain[k]!r} is not a relation")
        constraints.append(item)
    formula = take(parse_formula(claim.formula, where_f), where_f)
    if not is_relational(formula):
        raise InvalidClaimError(f"claim {cid!r}: formula {claim.formula!r} is not a relation (use <=, <, Eq(...), ...)")
    is_eq = isinstance(ftree, ast.Call) and isinstance(ftree.func, ast.Name) and ftree.func.id == "Eq"
    if claim.kind == "identity" and not is_eq:
        raise InvalidClaimError(f"claim {cid!r}: kind 'identity' needs a formula Eq(a, b)")
    defined = list(dict.fromkeys(c for c in conditions if c is not sympy.true))
    # a constraint that is identically True is dropped; one that is identically False is kept: the
    # domain is then empty, which the z3 method reports as a vacuous claim (an error, never a proof)
    constraints = list(dict.fromkeys(c for c in constraints if c is not sympy.true))
    domain = constraints + [c for c in defined if c not in constraints]
    syms: set[sympy.Symbol] = set(formula.free_symbols)
    for d in domain:
        syms |= d.free_symbols
    free = sorted(syms, key=lambda s: s.name)
    return Resolved(claim, formula, domain, free, full, constraints, defined)


def _used_definitions(ftree: ast.expr, constraints: list[ast.expr], defs: dict[str, ast.expr]) -> set[str]:
    """Definitions the formula or a constraint uses, directly or through other definitions (a definition
    is an abbreviation: its definedness conditions count where it is used)."""
    used: set[str] = set()
    todo = [n for t in [ftree] + constraints for n in variables(t) if n in defs]
    while todo:
        name = todo.pop()
        if name not in used:
            used.add(name)
            todo.extend(n for n in variables(defs[name]) if n in defs)
    return used


def _check_diff(cid: str, trees: list[ast.expr], defs: dict[str, ast.expr]) -> None:
    """``diff`` is taken when the text is parsed, before definitions are substituted: it must not involve
    a defined auxiliary (its derivative would silently be 0)."""
    for tree in trees:
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "diff":
                bad = sorted(variables(node) & set(defs))
                if bad:
                    raise InvalidClaimError(f"claim {cid!r}: diff(...) involves {', '.join(bad)}, defined by "
                                            f"Eq({bad[0]}, ...) in the domain; write the expression out")


def _check_names(claim: Claim, ftree: ast.expr, defs: dict[str, ast.expr], constraints: list[ast.expr]) -> None:
    """Every variable is standard, defined, constrained in the domain or listed in ``variables``."""
    cid = claim.id
    _check_diff(cid, [ftree] + constraints + list(defs.values()), defs)
    declared = set(claim.variables)
    for name in declared:
        if not name.isidentifier():
            raise InvalidClaimError(f"claim {cid!r}: variables entry {name!r} is not a name")
    for tree in constraints + list(defs.values()):
        declared |= variables(tree)
    used = variables(ftree) | declared | set(defs)
    for name in sorted(used):
        if name not in STANDARD_NAMES and name not in declared and name not in defs:
            raise InvalidClaimError(
                f"claim {cid!r}: unknown variable {name!r} in the formula (not a standard name, not defined "
                f"by Eq({name}, ...) or constrained in the domain, not listed in 'variables')"
            )


def parse_box(claim: Claim) -> dict[str, tuple[sympy.Rational, sympy.Rational]]:
    """The claim's ``box`` as exact rationals; lo <= hi checked."""
    out = {}
    for var, (lo, hi) in claim.box.items():
        a = parse_rational(lo, f"claim {claim.id!r}: box.{var}[0]")
        b = parse_rational(hi, f"claim {claim.id!r}: box.{var}[1]")
        if a > b:
            raise InvalidClaimError(f"claim {claim.id!r}: box.{var} has lo > hi")
        out[var] = (a, b)
    return out


def symbol(name: str) -> sympy.Symbol:
    """Shortcut to the real symbol of ``name``."""
    return real_symbol(name)
