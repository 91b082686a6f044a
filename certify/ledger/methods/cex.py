"""Counterexample checking (Arb at >= 128 bits, exact where rational, exact zero proofs at algebraic points)
and a cheap seeded random search."""
from __future__ import annotations

import hashlib
import random
from dataclasses import dataclass

import sympy

from ..language.algebraic import REFINE_BITS, AlgebraicReal, is_algebraic_point, sign_at, value_to_json
from ..language.arbeval import atom_parts, compile_expr, compile_formula, exact_env, precision, to_fmpq
from ..language.definedness import definedness  # noqa: F401  (re-exported: the one definedness collector)
from ..language.resolved import Resolved, parse_box

PRECISIONS = (128, 512)


@dataclass
class PointCheck:
    """Result of evaluating a claim at one exact point."""

    domain: bool | None  # every domain constraint certainly holds (True), one certainly fails (False)
    formula: bool | None
    bits: int

    @property
    def counterexample(self) -> bool:
        """Certified counterexample: domain certainly holds, formula certainly fails."""
        return self.domain is True and self.formula is False

    @property
    def witness(self) -> bool:
        """Certified witness: domain and formula certainly hold."""
        return self.domain is True and self.formula is True


class PointEvaluator:
    """Compiled domain/formula of a resolved claim, evaluated at exact points.

    ``res.domain`` holds the definedness conditions of everything written (SCHEMA.md, "Semantics"), so a
    certified counterexample is always a point where every operation is defined, the domain holds and the
    formula fails.  Coordinates are rationals, or :class:`.algebraic.AlgebraicReal` numbers, whose signs are
    decided by Arb refinement and exact zero proofs (:func:`.algebraic.sign_at`).
    """

    def __init__(self, res: Resolved):
        self.res = res
        self.domain_fns = [compile_formula(d) for d in res.domain]
        self.formula_fn = compile_formula(res.formula)
        self._algebraic = None

    def check(self, point: dict) -> PointCheck:
        """Evaluate at ``point`` (``{Symbol|name: Rational | AlgebraicReal}``); rational points at 128 then
        512 bits while undecided."""
        missing = [n for n in self.res.names if n not in {(k.name if hasattr(k, "name") else k) for k in point}]
        if missing:
            raise KeyError(f"point lacks {', '.join(missing)}")
        if is_algebraic_point(point):
            return self._check_algebraic(point)
        env = exact_env(point)
        result = None
        for bits in PRECISIONS:
            with precision(bits):
                dom = _all(fn(env) for fn in self.domain_fns)
                form = self.formula_fn(env) if dom is not False else None
            result = PointCheck(dom, form, bits)
            if dom is False or (dom is True and form is not None):
                return result
        return result

    def _check_algebraic(self, point: dict) -> PointCheck:
        if self._algebraic is None:
            self._algebraic = ([compile_formula(d, _algebraic_atom) for d in self.res.domain],
                               compile_formula(self.res.formula, _algebraic_atom))
        domain_fns, formula_fn = self._algebraic
        env = {(k.name if hasattr(k, "name") else k): (v if isinstance(v, AlgebraicReal) else to_fmpq(v))
               for k, v in point.items()}
        dom = _all(fn(env) for fn in domain_fns)
        form = formula_fn(env) if dom is not False else None
        return PointCheck(dom, form, REFINE_BITS[-1])


def _all(values) -> bool | None:
    """Three-valued conjunction (stops at the first certain False)."""
    out: bool | None = True
    for v in values:
        if v is False:
            return False
        if v is None:
            out = None
    return out


def _algebraic_atom(rel: sympy.Basic):
    """Compile one relation for algebraic points: the sign of ``lhs - rhs`` by :func:`.algebraic.sign_at`."""
    op, g = atom_parts(rel)
    fn = compile_expr(g)

    def truth(env):
        s = sign_at(g, env, fn)
        if s is None:
            return None
        return {">=": s >= 0, ">": s > 0, "==": s == 0, "!=": s != 0}[op]
    return truth


def check_counterexample(res: Resolved, point: dict) -> PointCheck:
    """Check a candidate counterexample (exact rationals for every free variable)."""
    return PointEvaluator(res).check(point)


def point_to_strings(point: dict) -> dict:
    """``{Symbol: Rational | AlgebraicReal}`` -> ``{"name": "p/q" | {"root_of": ..., "interval": [...]}}``."""
    named = {(k.name if hasattr(k, "name") else str(k)): v for k, v in point.items()}
    return {name: value_to_json(name, named[name]) for name in sorted(named)}


def simple_bounds(res: Resolved) -> dict[str, list]:
    """Bounds ``[lo, lo_strict, hi, hi_strict]`` on variables read off domain items ``x op c`` / ``c op x``."""
    bounds = {s.name: [None, False, None, False] for s in res.free}
    for item in res.domain:
        if not isinstance(item, sympy.core.relational.Relational) or isinstance(item, (sympy.Eq, sympy.Ne)):
            continue
        lhs, rhs = item.args
        strict = isinstance(item, (sympy.StrictLessThan, sympy.StrictGreaterThan))
        less = isinstance(item, (sympy.LessThan, sympy.StrictLessThan))
        if isinstance(lhs, sympy.Symbol) and rhs.is_Rational:
            var, c, upper = lhs, rhs, less
        elif isinstance(rhs, sympy.Symbol) and lhs.is_Rational:
            var, c, upper = rhs, lhs, not less
        else:
            continue
        b = bounds.get(var.name)
        if b is None:
            continue
        if upper:
            if b[2] is None or c < b[2] or (c == b[2] and strict):
                b[2], b[3] = c, strict
        else:
            if b[0] is None or c > b[0] or (c == b[0] and strict):
                b[0], b[1] = c, strict
    return bounds


_SCALES = [sympy.Rational(1, 100), sympy.Rational(1, 10), sympy.Rational(1, 2), 1, 2, 3, 10, 100]


def _sample(rng: random.Random, lo, hi) -> sympy.Rational:
    den = rng.choice([2, 3, 4, 7, 8, 10, 16, 64, 100, 1000])
    if lo is not None and hi is not None:
        if rng.random() < 0.15:
            return sympy.Rational(rng.choice([lo, hi]))
        k = rng.randint(0, den)
        return sympy.Rational(lo) + (sympy.Rational(hi) - sympy.Rational(lo)) * sympy.Rational(k, den)
    base = lo if lo is not None else (hi if hi is not None else 0)
    step = sympy.Rational(rng.randint(0, 4 * den), den) * rng.choice(_SCALES)
    if lo is not None:
        return sympy.Rational(base) + step
    if hi is not None:
        return sympy.Rational(base) - step
    return step if rng.random() < 0.5 else -step


def random_search(res: Resolved, samples: int = 200, seed: str | None = None) -> dict | None:
    """Sample exact rational points inside the box / simple domain bounds; return a certified counterexample."""
    rng = random.Random(int(hashlib.sha256((seed or res.claim.id).encode()).hexdigest()[:12], 16))
    bounds = simple_bounds(res)
    try:
        box = parse_box(res.claim)
    except Exception:
        box = {}
    ev = PointEvaluator(res)
    for _ in range(samples):
        point = {}
        for sym in res.free:
            lo, _, hi, _ = bounds[sym.name]
            if sym.name in box:
                blo, bhi = box[sym.name]
                lo = blo if lo is None else max(lo, blo)
                hi = bhi if hi is None else min(hi, bhi)
                if lo > hi:
                    lo, hi = box[sym.name]
            point[sym] = _sample(rng, lo, hi)
        try:
            pc = ev.check(point)
        except (ZeroDivisionError, ValueError):
            continue
        if pc.counterexample:
            return point
    return None


def random_search_domain(res: Resolved, samples: int = 64, seed: str | None = None) -> dict | None:
    """A sampled exact point where every domain constraint (and definedness condition) certainly holds."""
    rng = random.Random(int(hashlib.sha256(("domain:" + (seed or res.claim.id)).encode()).hexdigest()[:12], 16))
    bounds = simple_bounds(res)
    ev = PointEvaluator(res)
    for _ in range(samples):
        point = {sym: _sample(rng, bounds[sym.name][0], bounds[sym.name][2]) for sym in res.free}
        try:
            if ev.check(point).domain is True:
                return point
        except (ZeroDivisionError, ValueError):
            continue
    return None
