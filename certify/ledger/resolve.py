"""Turn a :class:`Claim` into SymPy objects: parse, resolve auxiliary definitions, find free variables.

A domain item ``Eq(name, expr)`` whose left side is a symbol (not occurring in ``expr``) *defines* ``name``.
Definitions are substituted everywhere in dependency order; this is an equivalence
(∀x∀a. a = e(x) ∧ D ⇒ F  ⟺  ∀x. D[e/a] ⇒ F[e/a]), so it is sound for proofs and refutations alike.
The remaining symbols are the claim's free variables; each must be a standard name, a defined auxiliary,
or declared in the claim's ``variables`` list.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from ..errors import InvalidClaimError
from .claims import Claim
from .parsing import STANDARD_NAMES, is_relational, parse, parse_rational, real_symbol


@dataclass
class Resolved:
    """A parsed claim: definitions substituted; ``domain`` and ``formula`` use free variables only."""

    claim: Claim
    formula: sympy.Basic
    domain: list[sympy.Basic]
    free: list[sympy.Symbol]
    definitions: dict[sympy.Symbol, sympy.Basic] = field(default_factory=dict)
    original_formula: sympy.Basic | None = None
    original_domain: list[sympy.Basic] = field(default_factory=list)
    written_defined: list[sympy.Basic] = field(default_factory=list)

    @property
    def names(self) -> list[str]:
        """Names of the free variables, sorted."""
        return [s.name for s in self.free]

    def point(self, values: dict[str, str], what: str) -> dict[sympy.Symbol, sympy.Rational]:
        """Parse an exact point ``{var: "p/q"}``; it must give every free variable."""
        cid = self.claim.id
        known = {s.name for s in self.free} | {s.name for s in self.definitions}
        for name in values:
            if name not in known:
                raise InvalidClaimError(f"claim {cid!r}: {what} gives {name!r}, which is not a variable of the claim")
        out = {}
        for sym in self.free:
            if sym.name not in values:
                raise InvalidClaimError(f"claim {cid!r}: {what} lacks a value for free variable {sym.name!r}")
            out[sym] = parse_rational(values[sym.name], f"claim {cid!r}: {what}.{sym.name}")
        return out


def _definition(item: sympy.Basic) -> tuple[sympy.Symbol, sympy.Basic] | None:
    if isinstance(item, sympy.Eq):
        lhs, rhs = item.args
        if isinstance(lhs, sympy.Symbol) and lhs not in rhs.free_symbols:
            return lhs, rhs
    return None


def resolve(claim: Claim) -> Resolved:
    """Parse and resolve ``claim``; raise :class:`InvalidClaimError` naming the claim on any problem."""
    cid = claim.id
    formula = parse(claim.formula, f"claim {cid!r}: formula")
    if not is_relational(formula):
        raise InvalidClaimError(f"claim {cid!r}: formula {claim.formula!r} is not a relation (use <=, <, Eq(...), ...)")
    if claim.kind == "identity" and not (isinstance(formula, sympy.Eq) or formula in (sympy.true, sympy.false)):
        raise InvalidClaimError(f"claim {cid!r}: kind 'identity' needs a formula Eq(a, b)")
    items = []
    for k, text in enumerate(claim.domain):
        item = parse(text, f"claim {cid!r}: domain[{k}]")
        if not is_relational(item):
            raise InvalidClaimError(f"claim {cid!r}: domain item {text!r} is not a relation")
        items.append(item)
    defs: dict[sympy.Symbol, sympy.Basic] = {}
    rest: list[sympy.Basic] = []
    for item in items:
        d = _definition(item)
        if d is not None and d[0] not in defs:
            defs[d[0]] = d[1]
        else:
            rest.append(item)
    # dependency order (topological), cycle -> error
    order: list[sympy.Symbol] = []
    state: dict[sympy.Symbol, int] = {}

    def visit(sym, chain):
        if state.get(sym) == 2:
            return
        if state.get(sym) == 1:
            cyc = " -> ".join(s.name for s in chain + [sym])
            raise InvalidClaimError(f"claim {cid!r}: cyclic auxiliary definitions {cyc}")
        state[sym] = 1
        for dep in defs[sym].free_symbols:
            if dep in defs:
                visit(dep, chain + [sym])
        state[sym] = 2
        order.append(sym)

    for sym in list(defs):
        visit(sym, [])
    full: dict[sympy.Symbol, sympy.Basic] = {}
    for sym in order:
        full[sym] = defs[sym].xreplace(full)
    formula_r = formula.xreplace(full) if full else formula
    domain_r = [d.xreplace(full) for d in rest] if full else list(rest)
    declared = set(claim.variables)
    for item in rest:  # a non-standard name constrained in the domain is declared by that constraint
        declared |= {s.name for s in item.free_symbols}
    for d in defs.values():
        declared |= {s.name for s in d.free_symbols}
    for name in declared:
        if not name.isidentifier():
            raise InvalidClaimError(f"claim {cid!r}: variables entry {name!r} is not a name")
    syms: set[sympy.Symbol] = set(formula_r.free_symbols)
    for d in domain_r:
        syms |= d.free_symbols
    for sym in syms | set(defs):
        if sym.name not in STANDARD_NAMES and sym.name not in declared and sym not in defs:
            raise InvalidClaimError(
                f"claim {cid!r}: unknown variable {sym.name!r} in the formula (not a standard name, not defined "
                f"by Eq({sym.name}, ...) or constrained in the domain, not listed in 'variables')"
            )
    # a constraint that is identically True is dropped; one that is identically False is kept: the
    # domain is then empty, which the z3 method reports as a vacuous claim (an error, never a proof)
    domain_r = [d for d in domain_r if d is not sympy.true]
    free = sorted(syms, key=lambda s: s.name)
    res = Resolved(claim, formula_r, domain_r, free, full, formula, items)
    if formula in (sympy.true, sympy.false) or any(i in (sympy.true, sympy.false) for i in items):
        # SymPy evaluated a relation to a constant: keep the definedness conditions of the text as written
        res.written_defined = _written_definedness(claim, full, syms)
    return res


def _written_definedness(claim: Claim, full: dict, syms: set) -> list[sympy.Basic]:
    """Definedness conditions of the formula and domain *as written* (before SymPy's evaluation), with the
    definitions substituted: the counterexample checker requires them too."""
    from .cex import definedness

    out = []
    texts = [claim.formula] + list(claim.domain)
    for text in texts:
        try:
            raw = parse(text, "definedness", evaluate=False)
        except InvalidClaimError:
            continue
        for cond in definedness(raw):
            if cond is sympy.false:
                if sympy.false not in out:
                    out.append(sympy.false)
                continue
            try:  # re-parse the base to evaluate the unevaluated tree exactly; build the relation lazily
                base = parse(str(cond.lhs), "definedness")
                base = base.xreplace(full) if full else base
            except (InvalidClaimError, TypeError, ValueError, ZeroDivisionError):
                continue
            if base.is_Rational:
                ok = base != 0 if isinstance(cond, sympy.Ne) else base >= 0
                if ok:
                    continue
                c = sympy.false
            else:
                c = type(cond)(base, 0, evaluate=False)
            if c in out:
                continue
            if not c.free_symbols <= syms and c is not sympy.false:
                continue
            out.append(c)
    return out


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
