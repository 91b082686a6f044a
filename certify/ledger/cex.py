"""Counterexample checking (Arb at >= 128 bits, exact where rational) and a cheap seeded random search."""
from __future__ import annotations

import hashlib
import random
from dataclasses import dataclass

import sympy

from .arbeval import compile_formula, exact_env, precision
from .resolve import Resolved, parse_box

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


def definedness(expr: sympy.Basic) -> list[sympy.Basic]:
    """Conditions under which ``expr`` is defined: ``base != 0`` for negative powers, ``base >= 0`` for
    fractional powers (sqrt, root) — the same conditions the Z3 encoding adds as hypotheses."""
    out: list[sympy.Basic] = []
    seen = set()
    for node in sympy.preorder_traversal(expr):
        if isinstance(node, sympy.Pow) and node.exp.is_Rational:
            base = node.base
            conds = []
            if node.exp.is_negative:
                conds.append(sympy.Ne(base, 0, evaluate=False) if not base.is_Number else sympy.Ne(base, 0))
            if not node.exp.is_Integer:
                conds.append(sympy.GreaterThan(base, 0, evaluate=False) if not base.is_Number
                             else sympy.GreaterThan(base, 0))
            for cond in conds:  # a constant condition is True (dropped) or False (kept: nothing is defined)
                if cond is not sympy.true and cond not in seen:
                    seen.add(cond)
                    out.append(cond)
    return out


class PointEvaluator:
    """Compiled domain/formula of a resolved claim, evaluated at exact rational points.

    The definedness conditions of domain and formula count as domain constraints, so a certified
    counterexample is always a point where every operation is defined (as in the Z3 encoding).
    """

    def __init__(self, res: Resolved):
        self.res = res
        conds = []
        for e in list(res.domain) + [res.formula]:
            conds.extend(definedness(e))
        conds.extend(c for c in res.written_defined if c not in conds)
        self.domain_fns = [compile_formula(d) for d in list(res.domain) + conds]
        self.formula_fn = compile_formula(res.formula)

    def check(self, point: dict) -> PointCheck:
        """Evaluate at ``point`` (``{Symbol|name: Rational}``), raising precision 128 -> 512 while undecided."""
        env = exact_env(point)
        missing = [n for n in self.res.names if n not in env]
        if missing:
            raise KeyError(f"point lacks {', '.join(missing)}")
        result = None
        for bits in PRECISIONS:
            with precision(bits):
                dom: bool | None = True
                for fn in self.domain_fns:
                    v = fn(env)
                    if v is False:
                        dom = False
                        break
                    if v is None:
                        dom = None
                form = self.formula_fn(env) if dom is not False else None
            result = PointCheck(dom, form, bits)
            if dom is False or (dom is True and form is not None):
                return result
        return result


def check_counterexample(res: Resolved, point: dict) -> PointCheck:
    """Check a candidate counterexample (exact rationals for every free variable)."""
    return PointEvaluator(res).check(point)


def point_to_strings(point: dict) -> dict[str, str]:
    """``{Symbol: Rational}`` -> ``{"name": "p/q"}``."""
    return {(k.name if hasattr(k, "name") else str(k)): str(sympy.Rational(v)) for k, v in sorted(
        point.items(), key=lambda kv: kv[0].name if hasattr(kv[0], "name") else str(kv[0]))}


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
