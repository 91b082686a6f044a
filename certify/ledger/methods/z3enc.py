"""SymPy -> Z3 (QF_NRA) encoding.

Non-polynomial operations become fresh variables with *guarded* defining constraints, plus definedness
conditions collected separately:

Fresh variables are distinct Z3 constants (``z3.FreshReal``), out of reach of any user variable name.

* ``e**(p/q)`` (``sqrt``, ``root``): fresh ``s``; guard ``e >= 0 => (s >= 0 and s**q == e)``; definedness ``e >= 0``.
* ``1/e`` (any negative power): fresh ``q``; guard ``e != 0 => q*e == 1``; definedness ``e != 0``.
* ``Abs, Min, Max``: ``If`` terms (exact).

The guarded definitions are satisfiable for every value of the other variables, so adding them never
restricts a domain; a claim is proved where its definedness conditions hold (they are hypotheses of the main
query).  Used lemmas are encoded as ``(domain_L and defined_L) => formula_L`` with the same guarded definitions,
which keeps them sound.
"""
from __future__ import annotations

import math
from fractions import Fraction

import sympy
import z3

from ..language import terms
from ..language.algebraic import AlgebraicReal


class Encoder:
    """Stateful encoder: shares fresh variables between equal subterms."""

    def __init__(self, ctx: z3.Context | None = None, prefix: str = "aux", abstract: bool = False):
        self.ctx = ctx or z3.main_ctx()
        #: abstract mode: each side of a relation that is not a number or a variable becomes an opaque variable
        #: (shared by structurally equal sides); forgetting these links only weakens the hypotheses, so an
        #: unsat answer is still a proof.  Definedness conditions and definitions stay concrete.
        self.abstract = abstract
        #: guarded mode (for lemma hypotheses): definitions only hold where their operation is defined
        self.guarded = False
        self._atoms: dict[sympy.Basic, z3.ArithRef] = {}
        self.vars: dict[str, z3.ArithRef] = {}
        self.guards: list[z3.BoolRef] = []
        self.defined: list[z3.BoolRef] = []
        self._memo: dict[sympy.Basic, z3.ArithRef] = {}
        self._fresh = 0
        self.prefix = prefix

    def var(self, name: str) -> z3.ArithRef:
        """The Z3 real variable of ``name``."""
        v = self.vars.get(name)
        if v is None:
            v = z3.Real(name, self.ctx)
            self.vars[name] = v
        return v

    def fresh(self, kind: str) -> z3.ArithRef:
        """A fresh auxiliary real variable: a distinct Z3 constant (``z3.FreshReal``, named ``kind!N``), so no
        user variable — a Python identifier, which cannot contain ``!`` — is ever the same constant."""
        self._fresh += 1
        return z3.FreshReal(f"{self.prefix}_{kind}", self.ctx)

    def const(self, r: sympy.Rational) -> z3.ArithRef:
        """Exact rational constant."""
        return z3.RealVal(Fraction(int(r.p), int(r.q)), self.ctx)

    def _power(self, base: z3.ArithRef, k: int) -> z3.ArithRef:
        acc = None
        for _ in range(k):
            acc = base if acc is None else acc * base
        return acc if acc is not None else z3.RealVal(1, self.ctx)

    def term(self, e: sympy.Basic) -> z3.ArithRef:
        """Encode a real-valued expression."""
        if e in self._memo:
            return self._memo[e]
        out = self._term(e)
        self._memo[e] = out
        return out

    def _term(self, e: sympy.Basic) -> z3.ArithRef:
        if e.is_Rational:
            return self.const(e)
        if isinstance(e, sympy.Symbol):
            return self.var(e.name)
        if isinstance(e, sympy.Add):
            return z3.Sum([self.term(a) for a in e.args]) if len(e.args) > 1 else self.term(e.args[0])
        if isinstance(e, sympy.Mul):
            num = [a for a in e.args if not (a.is_Pow and a.exp.is_Rational and a.exp.is_negative)]
            den = [terms.power(a.base, -a.exp) for a in e.args
                   if a.is_Pow and a.exp.is_Rational and a.exp.is_negative]
            acc = None
            for a in num:
                t = self.term(a)
                acc = t if acc is None else acc * t
            if den:
                d = terms.mul(*den)
                q = self.reciprocal(d)
                acc = q if acc is None else acc * q
            return acc if acc is not None else z3.RealVal(1, self.ctx)
        if isinstance(e, sympy.Pow):
            ex = e.exp
            if ex.is_Integer:
                k = int(ex)
                if k >= 0:
                    return self._power(self.term(e.base), k)
                return self.reciprocal(sympy.Pow(e.base, -k, evaluate=False) if -k > 1 else e.base)
            if ex.is_Rational:
                p, q = int(ex.p), int(ex.q)
                r = self.root(e.base, q)
                if p > 0:
                    return self._power(r, p)
                inv = self.fresh("inv")
                rp = self._power(r, -p)
                self.guards.append(self._guard(rp != 0, inv * rp == 1))
                self.defined.append(rp != 0)
                return inv
            raise ValueError(f"unsupported power {e}")
        if isinstance(e, sympy.Abs):
            a = self.term(e.args[0])
            return z3.If(a >= 0, a, -a)
        if isinstance(e, (sympy.Min, sympy.Max)):
            args = [self.term(a) for a in e.args]
            acc = args[0]
            for a in args[1:]:
                acc = z3.If(a < acc, a, acc) if isinstance(e, sympy.Min) else z3.If(a > acc, a, acc)
            return acc
        raise ValueError(f"cannot encode {type(e).__name__} for Z3: {e}")

    def reciprocal(self, d: sympy.Basic) -> z3.ArithRef:
        """Fresh ``q = 1/d`` (guarded), memoised on ``d``."""
        key = sympy.Pow(d, -1, evaluate=False)
        if key in self._memo:
            return self._memo[key]
        den = self.term(d)
        q = self.fresh("inv")
        self.guards.append(self._guard(den != 0, q * den == 1))
        self.defined.append(den != 0)
        self._memo[key] = q
        return q

    def root(self, base: sympy.Basic, q: int) -> z3.ArithRef:
        """Fresh ``s = base**(1/q)`` (principal, base >= 0), memoised."""
        key = sympy.Pow(base, sympy.Rational(1, q), evaluate=False)
        if key in self._memo:
            return self._memo[key]
        b = self.term(base)
        s = self.fresh("sqrt" if q == 2 else "root")
        self.guards.append(self._guard(b >= 0, z3.And(s >= 0, self._power(s, q) == b)))
        self.defined.append(b >= 0)
        self._memo[key] = s
        return s

    def _guard(self, cond, definition):
        # outside lemmas the definedness condition is itself a hypothesis, so the plain definition is equivalent
        return z3.Implies(cond, definition) if self.guarded else definition

    def side(self, e: sympy.Basic) -> z3.ArithRef:
        """A side of a relation (opaque in abstract mode)."""
        if not self.abstract or e.is_Rational or isinstance(e, sympy.Symbol):
            return self.term(e)
        self.term(e)  # concrete encoding only for its definedness conditions
        v = self._atoms.get(e)
        if v is None:
            v = self.fresh("atom")
            self._atoms[e] = v
        return v

    def hypothesis(self, f: sympy.Basic) -> z3.BoolRef:
        """Encode a domain item or definedness condition: always concretely (abstraction is for the sides
        of formulas, whose links lemmas provide; a hypothesis encoded exactly only adds information)."""
        abstract, self.abstract = self.abstract, False
        try:
            return self.formula(f)
        finally:
            self.abstract = abstract

    def formula(self, f: sympy.Basic) -> z3.BoolRef:
        """Encode a formula (relations, And, Or, Not, Implies)."""
        if f is sympy.true:
            return z3.BoolVal(True, self.ctx)
        if f is sympy.false:
            return z3.BoolVal(False, self.ctx)
        if isinstance(f, sympy.core.relational.Relational):
            a, b = self.side(f.args[0]), self.side(f.args[1])
            if isinstance(f, sympy.LessThan):
                return a <= b
            if isinstance(f, sympy.StrictLessThan):
                return a < b
            if isinstance(f, sympy.GreaterThan):
                return a >= b
            if isinstance(f, sympy.StrictGreaterThan):
                return a > b
            if isinstance(f, sympy.Eq):
                return a == b
            if isinstance(f, sympy.Ne):
                return a != b
        if isinstance(f, sympy.And):
            return z3.And([self.formula(a) for a in f.args])
        if isinstance(f, sympy.Or):
            return z3.Or([self.formula(a) for a in f.args])
        if isinstance(f, sympy.Not):
            return z3.Not(self.formula(f.args[0]))
        if isinstance(f, sympy.Implies):
            return z3.Implies(self.formula(f.args[0]), self.formula(f.args[1]))
        raise ValueError(f"cannot encode formula node {type(f).__name__}: {f}")

    def take_defined(self) -> list[z3.BoolRef]:
        """Definedness conditions collected since the last call."""
        out, self.defined = self.defined, []
        return out


def model_value(model: z3.ModelRef, v: z3.ArithRef) -> list:
    """Candidate exact values for a model value: the value itself when rational; for an algebraic value
    nearby rationals (coarse to fine) and finally the exact :class:`.algebraic.AlgebraicReal`."""
    val = model.eval(v, model_completion=True)
    if z3.is_rational_value(val):
        return [Fraction(val.numerator_as_long(), val.denominator_as_long())]
    if z3.is_algebraic_value(val):
        out: list = []
        for digits in (20, 40):
            txt = val.approx(digits).as_fraction()
            out.append(Fraction(txt.numerator, txt.denominator))
        exact = algebraic_value(val)
        if exact is not None:
            out.append(exact)
        return out
    try:
        return [Fraction(str(val))]
    except (ValueError, ZeroDivisionError):
        return []


def algebraic_value(val: z3.AlgebraicNumRef) -> "AlgebraicReal | Fraction | None":
    """The exact value of a Z3 algebraic number: the ``index()``-th real root of ``poly()`` (Z3 numbers the
    real roots from 1 in increasing order)."""
    try:
        fracs = [Fraction(str(c)) for c in val.poly()][::-1]  # Z3 lists coefficients from degree 0 up
        scale = math.lcm(*(f.denominator for f in fracs))
        coeffs = [int(f * scale) for f in fracs]
        exact = AlgebraicReal.root(coeffs, int(val.index()) - 1)
    except (z3.Z3Exception, ValueError, IndexError, TypeError):
        return None
    return exact if isinstance(exact, AlgebraicReal) else Fraction(int(exact.p), int(exact.q))
