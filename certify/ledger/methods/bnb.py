"""The ``bnb`` method: rigorous branch-and-bound with python-flint ``arb`` over a compact box.

On each box: a domain constraint that certainly fails discards the box; constraints that certainly hold are
dropped for the sub-boxes; the formula (an ``And``/``Or`` tree of atoms ``g op 0``) is decided per atom by
(1) the natural Arb enclosure, (2) *monotonicity reduction*: when a partial derivative of ``g`` has a certain
sign on the box (checked directly, or through the sign of the second derivative and the first derivative on
the relevant face), the extremum lies on a face and ``g`` is evaluated there — symbolically specialised with
``cancel`` so that identities such as ``g(1/2, w, d) == 0`` are exact — and (3) the mean-value form
``g(c) + sum g_i(B) (B_i - c_i)``.  Otherwise the widest side is bisected at an exact rational midpoint.
Midpoints where the formula certainly fails are handed to the Arb counterexample checker (``refuted``).
The box/time budget exhausted gives ``undecided`` with the number of unresolved boxes.

``compactify = {w1 = "x1/(1-x1)"}`` substitutes the variables so that the box covers the whole domain; the
engine checks each map sends its own fresh box variable monotonically and continuously onto the domain's
range of its variable (otherwise the result only concerns the box, scope ``box``).  The definedness
conditions are part of the domain (``Resolved.domain``): a box where one certainly fails is discarded.
"""
from __future__ import annotations

import time
from collections import deque

import sympy
from flint import arb, fmpq

from ..language import terms
from ..language.arbeval import atom_parts, compile_expr, compile_formula, interval, precision, sign_truth, to_fmpq
from ..language.budget import within_budget
from .cex import PointEvaluator, point_to_strings, simple_bounds
from ..language.parsing import parse, real_symbol
from ..results import MethodResult
from ..language.resolved import Resolved, parse_box

DEFAULT_BOXES = 4000
DEFAULT_SECONDS = 3.0  # CPU seconds (of the thread running the search), like every budget below
BITS = 64
SPECIALISE_LIMIT = 400
SPECIALISE_SECONDS = 0.6  # SymPy time allowed for face specialisations, per atom
SYMBOLIC_SECONDS = 1.0  # SymPy time allowed for derivatives and specialisations, per atom

#: the clock of every budget here: CPU seconds of this thread, so that a busy machine (or other threads of the
#: process) slows the search down without changing how far it gets, hence its result
cpu_clock = time.thread_time


def _safe(fn, env):
    try:
        return fn(env)
    except (ZeroDivisionError, ValueError, OverflowError):
        return arb.nan()


class _Expr:
    """An expression with its compiled evaluator, derivatives and face specialisations (lazy, cached)."""

    def __init__(self, expr: sympy.Basic, owner: "AtomProver"):
        self.expr = expr
        self.fn = compile_expr(expr)
        self.owner = owner
        self._d: dict[str, _Expr | None] = {}
        self._spec: dict[tuple, _Expr] = {}

    def d(self, name: str) -> "_Expr | None":
        """Partial derivative (None when ``expr`` does not depend on ``name``)."""
        if name not in self._d:
            sym = real_symbol(name)
            if sym not in self.expr.free_symbols or self.expr.has(sympy.Min, sympy.Max, sympy.Abs):
                self._d[name] = None  # no derivative information for non-smooth expressions
            elif self.owner.spec_seconds > SYMBOLIC_SECONDS:
                return None  # symbolic budget spent: no derivative (not cached; the budget is per atom)
            else:
                t0 = cpu_clock()
                de = sympy.diff(self.expr, sym)
                try:
                    de = sympy.factor(sympy.together(de)) if sympy.count_ops(de) < 200 and within_budget(de) else de
                except (sympy.PolynomialError, TypeError, ValueError, RecursionError):
                    pass
                self._d[name] = _Expr(de, self.owner)
                self.owner.spec_seconds += cpu_clock() - t0
        return self._d[name]

    def spec(self, fixed: tuple) -> "_Expr":
        """This expression with the variables in ``fixed`` (sorted ``(name, fmpq)``) substituted and cancelled."""
        if not fixed:
            return self
        got = self._spec.get(fixed)
        if got is not None:
            return got
        if self.owner.specialisations >= SPECIALISE_LIMIT or self.owner.spec_seconds > SPECIALISE_SECONDS:
            return self
        self.owner.specialisations += 1
        t0 = cpu_clock()
        try:
            return self._make_spec(fixed)
        finally:
            self.owner.spec_seconds += cpu_clock() - t0

    def _make_spec(self, fixed: tuple) -> "_Expr":
        sub = {real_symbol(n): sympy.Rational(int(v.p), int(v.q)) for n, v in fixed}
        e = self.expr.xreplace(sub)
        try:
            e2 = sympy.cancel(sympy.together(e)) if within_budget(e) else e
            if sympy.count_ops(e2) <= 2 * sympy.count_ops(e) + 10:
                e = e2
        except (sympy.PolynomialError, TypeError, ValueError, RecursionError):
            pass
        got = _Expr(e, self.owner)
        self._spec[fixed] = got
        return got

    def eval(self, env: dict):
        """Enclosure on ``env``."""
        return _safe(self.fn, env)

    def factors(self):
        """``[(compiled factor, exponent, multilinear variable names or None)]`` of a product, else None."""
        if not hasattr(self, "_factors"):
            self._factors = None
            e = self.expr
            if isinstance(e, (sympy.Mul, sympy.Pow)) and not e.has(sympy.Min, sympy.Max, sympy.Abs):
                out = []
                for f in sympy.Mul.make_args(e):
                    base, ex = (f.base, f.exp) if isinstance(f, sympy.Pow) else (f, sympy.Integer(1))
                    if not ex.is_Integer:
                        base, ex = f, sympy.Integer(1)
                    names = None
                    syms = sorted(base.free_symbols, key=lambda x: x.name)
                    if syms and len(syms) <= 4 and within_budget(base) and base.is_polynomial(*syms):
                        p = sympy.Poly(base, *syms)
                        if all(p.degree(x) <= 1 for x in syms):
                            names = [x.name for x in syms]
                    out.append((compile_expr(base), int(ex), names))
                self._factors = out
        return self._factors

    def sign_by_factors(self, box: dict) -> int | None:
        """Weak sign of a product from the signs of its factors; multilinear factors are evaluated exactly
        at the corners of the box (their extrema over a box are attained at corners)."""
        fs = self.factors()
        if not fs:
            return None
        env = {n: interval(lo, hi) for n, (lo, hi) in box.items()}
        sign = 1
        for fn, ex, names in fs:
            if ex % 2 == 0 and ex > 0:
                continue  # even power: >= 0
            s = _sign(_safe(fn, env))
            if s is None and names is not None:
                s = _corner_sign(fn, names, box)
            if s is None:
                return None
            if ex < 0:
                v = _safe(fn, env)
                if isinstance(v, fmpq) and v == 0 or isinstance(v, arb) and v.contains(0):
                    return None  # a denominator that may vanish: no information
            if s == 0:
                return 0 if ex > 0 else None
            if ex % 2 != 0:
                sign *= s
        return sign


def _ge(a, b) -> bool:
    """a >= b certainly."""
    d = a - b
    return bool(d >= 0)


def _corner_sign(fn, names: list[str], box: dict) -> int | None:
    """Weak sign of a multilinear polynomial on the box from its exact values at the corners."""
    import itertools

    free = [n for n in names if box[n][0] != box[n][1]]
    base = {n: box[n][0] for n in names if n not in free}
    vals = []
    for corner in itertools.product(*[box[n] for n in free]):
        env = dict(base)
        env.update(zip(free, corner))
        v = _safe(fn, env)
        if not isinstance(v, fmpq):
            return None
        vals.append(v)
    if all(v == 0 for v in vals):
        return 0
    if all(v >= 0 for v in vals):
        return 1
    if all(v <= 0 for v in vals):
        return -1
    return None


def _sign(v) -> int | None:
    """Certain weak sign of a value: 0 (exactly zero), +1 (>= 0), -1 (<= 0), None (unknown / NaN)."""
    if isinstance(v, fmpq):
        return 0 if v == 0 else (1 if v > 0 else -1)
    if v.is_nan():
        return None
    if v.is_zero():
        return 0
    if v >= 0:
        return 1
    if v <= 0:
        return -1
    return None


class AtomProver:
    """Decides ``g op 0`` on boxes (True certainly on the whole box, False certainly nowhere, None).

    For ``>=``/``>`` atoms the box is first tried with the natural enclosure, then with the recursive
    monotonicity prover :meth:`prove` (``depth`` levels of derivatives), then with the mean-value form.
    """

    DEPTH = 2

    def __init__(self, rel: sympy.Basic, compact: bool, start: dict | None = None):
        self.op, g = atom_parts(rel)
        self.specialisations = 0
        self.spec_seconds = 0.0
        self.constant = None  # the atom's truth when g is identically a rational constant
        try:
            g0 = sympy.cancel(sympy.together(g)) if sympy.count_ops(g) < 300 and within_budget(g) else g
            if g0.is_Rational:
                self.constant = sign_truth(self.op, to_fmpq(g0))
        except (sympy.PolynomialError, TypeError, ValueError, RecursionError):
            pass
        self._minmax_cache: dict = {}
        self.forms = [_Expr(g, self)]
        if compact and within_budget(g):
            try:
                g2 = sympy.cancel(sympy.together(g))
                if g2 != g:
                    self.forms.insert(0, _Expr(g2, self))
            except (sympy.PolynomialError, TypeError, ValueError, RecursionError):
                pass
        self.main = self.forms[0]
        self.start = start or {}
        self.minmax = list(dict.fromkeys(n for n in sympy.preorder_traversal(self.main.expr)
                                         if isinstance(n, (sympy.Min, sympy.Max))))
        self.minmax_args = [[compile_expr(a) for a in node.args] for node in self.minmax]

    def _nice(self, name: str, v: fmpq) -> bool:
        """Values worth a symbolic specialisation: initial box ends and simple rationals inside."""
        lo_hi = self.start.get(name)
        if lo_hi is not None and v in lo_hi:
            return True
        q = 1
        if lo_hi is not None:
            q = max(int(lo_hi[0].q), int(lo_hi[1].q))
        return int(v.q) <= 16 * q

    def _face_sign(self, e: _Expr, box: dict) -> int | None:
        """Sign of ``e`` on ``box`` (degenerate sides are exact points, specialised symbolically when nice)."""
        env = {n: interval(lo, hi) for n, (lo, hi) in box.items()}
        s = _sign(e.eval(env))
        if s is not None:
            return s
        s = e.sign_by_factors(box)
        if s is not None:
            return s
        key = tuple(sorted((n, lo) for n, (lo, hi) in box.items() if lo == hi and self._nice(n, lo)))
        if key and len(key) < len(box):
            es = e.spec(key)
            if es is not e:
                return _sign(es.eval(env))
        return None

    def prove(self, e: _Expr, box: dict, want: int, depth: int) -> bool:
        """Certify ``e >= 0`` (want = +1) or ``e <= 0`` (want = -1) on ``box``.

        If a partial derivative of ``e`` has a certain sign on the box (proved recursively, ``depth - 1``),
        the extremum over the box lies on a face: that side is fixed and the check continues on the face.
        """
        s = self._face_sign(e, box)
        if s is not None and s in (0, want):
            return True
        if depth <= 0:
            return False
        cur = dict(box)
        changed = True
        while changed:
            changed = False
            for name in sorted(cur):
                lo, hi = cur[name]
                if lo == hi:
                    continue
                ds = self.derivative_sign(e, name, cur, depth - 1)
                if ds is None:
                    continue
                at = (lo if want > 0 else hi) if ds >= 0 else (hi if want > 0 else lo)
                cur[name] = (at, at)
                changed = True
                s = self._face_sign(e, cur)
                if s is not None and s in (0, want):
                    return True
        return depth == self.DEPTH and self._mvf_sign(e, cur, want)

    def derivative_sign(self, e: _Expr, name: str, box: dict, depth: int) -> int | None:
        """+1 if ``e`` is non-decreasing in ``name`` on the box, -1 if non-increasing (certified), else None."""
        de = e.d(name)
        if de is None:
            return None
        s = self._face_sign(de, box)
        if s is not None:
            return 1 if s >= 0 else -1
        if depth <= 0:
            return None
        for want in (1, -1):
            if self.prove(de, box, want, depth):
                return want
        return None

    def decide(self, box: dict) -> bool | None:
        """Three-valued truth of the atom on ``box`` (``{name: (lo, hi)}`` with fmpq bounds)."""
        if self.constant is not None:
            return self.constant
        env = {n: interval(lo, hi) for n, (lo, hi) in box.items()}
        for f in self.forms:
            v = sign_truth(self.op, f.eval(env))
            if v is not None:
                return v
        main = self.main
        if self.minmax:
            main = self._smooth(box, env)
            if main is None:
                return None
        if self.op == ">=" and (self._mvf_sign(main, box, 1) or self.prove(main, box, 1, self.DEPTH)):
            return True
        if self.op == ">":
            # strict: the minimum must be certainly positive; prove() accepts 0, so check g - 0 > 0 via mvf
            return True if self._mvf_sign(main, box, 1, strict=True) else None
        return None

    def _smooth(self, box: dict, env: dict) -> "_Expr | None":
        """On this box, ``g`` with every ``Min``/``Max`` replaced by the argument that certainly attains it
        (None if some ``Min``/``Max`` is not resolved on the box)."""
        choice = []
        for node, fns in zip(self.minmax, self.minmax_args):
            vals = [_safe(fn, env) for fn in fns]
            pick = None
            for i, vi in enumerate(vals):
                if isinstance(vi, arb) and vi.is_nan():
                    return None
                if all(i == j or (_ge(vi, vj) if isinstance(node, sympy.Max) else _ge(vj, vi))
                       for j, vj in enumerate(vals)):
                    pick = i
                    break
            if pick is None:
                return None
            choice.append(pick)
        key = tuple(choice)
        got = self._minmax_cache.get(key)
        if got is None:
            rep = {node: node.args[i] for node, i in zip(self.minmax, choice)}
            got = _Expr(self.main.expr.xreplace(rep), self)
            if got.expr.has(sympy.Min, sympy.Max):
                return None  # nested Min/Max: leave to the natural enclosure
            self._minmax_cache[key] = got
        return got

    def _mvf_sign(self, g: _Expr, box: dict, want: int, strict: bool = False) -> bool:
        names = [n for n, (lo, hi) in box.items() if lo != hi]
        if not names or g.expr.has(sympy.Min, sympy.Max, sympy.Abs):
            return False  # no mean-value form without derivatives
        c = {n: (lo + hi) / 2 for n, (lo, hi) in box.items()}
        val = g.eval(dict(c))
        if isinstance(val, arb) and val.is_nan():
            return False
        env = {n: interval(lo, hi) for n, (lo, hi) in box.items()}
        acc = val if isinstance(val, arb) else arb(val)
        for n in names:
            dg = g.d(n)
            if dg is None:
                if real_symbol(n) in g.expr.free_symbols:
                    return False
                continue
            dv = dg.eval(env)
            if isinstance(dv, arb) and (dv.is_nan() or not dv.is_finite()):
                return False
            lo, hi = box[n]
            acc = acc + dv * (interval(lo, hi) - c[n])
        if strict:
            return bool(acc > 0) if want > 0 else bool(acc < 0)
        return bool(acc >= 0) if want > 0 else bool(acc <= 0)


class FormulaProver:
    """And/Or/Not tree of :class:`AtomProver`."""

    def __init__(self, f: sympy.Basic, compact: bool, start: dict | None = None):
        f = _nnf(f)
        self.kind, self.children = _tree(f, compact, start)

    def decide(self, box):
        return _decide(self.kind, self.children, box)


def _nnf(f):
    if isinstance(f, sympy.Implies):
        return _nnf(sympy.Or(sympy.Not(f.args[0]), f.args[1], evaluate=False))
    if isinstance(f, sympy.Not):
        a = f.args[0]
        if isinstance(a, sympy.core.relational.Relational):
            return a.negated
        if isinstance(a, sympy.And):
            return sympy.Or(*[_nnf(sympy.Not(x)) for x in a.args], evaluate=False)
        if isinstance(a, sympy.Or):
            return sympy.And(*[_nnf(sympy.Not(x)) for x in a.args], evaluate=False)
        if isinstance(a, sympy.Not):
            return _nnf(a.args[0])
        return _nnf(sympy.simplify_logic(f))
    if isinstance(f, (sympy.And, sympy.Or)):
        return type(f)(*[_nnf(x) for x in f.args], evaluate=False)
    return f


def _tree(f, compact, start):
    if isinstance(f, sympy.And):
        return "and", [_tree(a, compact, start) for a in f.args]
    if isinstance(f, sympy.Or):
        return "or", [_tree(a, compact, start) for a in f.args]
    if f is sympy.true or f is sympy.false:
        return "const", bool(f)
    return "atom", AtomProver(f, compact, start)


def _decide(kind, children, box):
    if kind == "const":
        return children
    if kind == "atom":
        return children.decide(box)
    res = kind == "and"
    for ck, cc in children:
        v = _decide(ck, cc, box)
        if kind == "and":
            if v is False:
                return False
            if v is None:
                res = None
        else:
            if v is True:
                return True
            if v is None:
                res = None
    return res


def _compactify(res: Resolved) -> tuple[dict, bool, list[str]]:
    """Substitution map of ``compactify`` (parsed) and whether it provably covers the domain.

    It covers the domain when every map sends its own fresh box variable (not a variable of the claim, not
    used by another map) continuously and monotonically onto the domain's range of its variable; anything
    else (two variables from one box variable, a claim variable as box variable, ...) could check a
    diagonal only, so the result keeps scope ``box``."""
    claim = res.claim
    sub: dict = {}
    notes: list[str] = []
    free = {s.name for s in res.free}
    taken = free | {s.name for s in res.definitions} | set(claim.compactify)
    bounds = simple_bounds(res)
    owner: dict[str, str] = {}
    for var, text in claim.compactify.items():
        phi = parse(text, f"claim {claim.id!r}: compactify.{var}")
        sub[real_symbol(var)] = phi
        note = _map_problem(var, phi, free, taken, owner, claim)
        if note is None:
            ok, note = _covers(phi, var, bounds.get(var), claim)
            note = None if ok else note
        if note:
            notes.append(note)
    return sub, not notes, notes


def _map_problem(var: str, phi, free: set, taken: set, owner: dict, claim) -> str | None:
    """Why ``var = phi`` is not a change of variables from a fresh box variable of its own (None if it is)."""
    if var not in free:
        return f"compactify.{var}: {var!r} is not a free variable of the claim"
    syms = sorted(phi.free_symbols, key=lambda s: s.name)
    if len(syms) != 1 or syms[0].name not in claim.box:
        return f"compactify.{var}: map must use exactly one box variable"
    x = syms[0].name
    if x in taken:
        return f"compactify.{var}: box variable {x!r} is a variable of the claim, not a fresh one"
    if x in owner:
        return f"compactify.{var}: box variable {x!r} is already used by compactify.{owner[x]}"
    owner[x] = var
    return None


def _covers(phi, var, vb, claim) -> tuple[bool, str]:
    """Check phi (univariate) is continuous and monotone on its box and its image covers the domain bounds."""
    from .exact import _univariate

    syms = list(phi.free_symbols)
    if len(syms) != 1 or syms[0].name not in claim.box:
        return False, f"compactify.{var}: map must use exactly one box variable"
    x = syms[0]
    blo, bhi = parse_box(claim)[x.name]
    if blo == bhi:
        return False, f"compactify.{var}: the box of {x.name} is a single point"
    if not within_budget(phi):
        return False, f"compactify.{var}: map too large to analyse"
    try:
        num, den = sympy.fraction(sympy.cancel(sympy.together(phi)))
        if not (num.is_polynomial(x) and den.is_polynomial(x)):
            return False, f"compactify.{var}: map is not a rational function"
        for r in sympy.real_roots(sympy.Poly(den, x)) if sympy.Poly(den, x).degree() > 0 else []:
            if blo < r < bhi:
                return False, f"compactify.{var}: pole inside the box"
        dphi = sympy.diff(num / den, x)
        inc = _univariate(">=", dphi, x, blo, False, bhi, False, {})[0] == "proved"
        dec = not inc and _univariate(">=", -dphi, x, blo, False, bhi, False, {})[0] == "proved"
        if not (inc or dec):
            return False, f"compactify.{var}: map not monotone on the box"
        a = sympy.limit(num / den, x, blo, "+")
        b = sympy.limit(num / den, x, bhi, "-")
        lo_img, hi_img = (a, b) if inc else (b, a)
        lo, lo_strict, hi, hi_strict = vb if vb else (None, False, None, False)
        ok_lo = lo_img == -sympy.oo or (lo is not None and lo >= lo_img)
        ok_hi = hi_img == sympy.oo or (hi is not None and hi <= hi_img)
        if ok_lo and ok_hi:
            return True, ""
        return False, f"compactify.{var}: image [{lo_img}, {hi_img}] does not cover the domain's bounds"
    except (NotImplementedError, TypeError, ValueError, sympy.PolynomialError) as exc:
        return False, f"compactify.{var}: cannot analyse the map ({exc})"


def bnb_prove(res: Resolved, max_boxes: int | None = None, max_seconds: float | None = None) -> MethodResult:
    """Run the branch-and-bound on ``res`` over its box (or the compactified whole domain).

    It stops, undecided, after ``max_boxes`` boxes or ``max_seconds`` CPU seconds (:data:`cpu_clock`; the
    claim's ``budget`` overrides both); ``seconds`` of the result is wall time, ``details["cpu_seconds"]``
    the CPU time."""
    t0 = time.monotonic()
    c0 = cpu_clock()
    claim = res.claim
    max_boxes = int(claim.budget.get("boxes", max_boxes or DEFAULT_BOXES))
    max_seconds = float(claim.budget.get("seconds", max_seconds or DEFAULT_SECONDS))
    details: dict = {}
    if not claim.box:
        details["reason"] = "no box given"
        return MethodResult("bnb", "undecided", time.monotonic() - t0, details, scope="box")
    box = parse_box(claim)
    compact = bool(claim.compactify)
    sub, covers, notes = ({}, True, []) if not compact else _compactify(res)
    formula = terms.substitute(res.formula, sub)
    domain = [terms.substitute(d, sub) for d in res.domain]
    domain = [d for d in domain if d is not sympy.true]
    names = sorted({s.name for d in domain + [formula] for s in d.free_symbols})
    missing = [n for n in names if n not in box]
    if missing:
        details["reason"] = f"variables missing from the box: {', '.join(missing)}"
        return MethodResult("bnb", "undecided", time.monotonic() - t0, details, scope="box")
    # whole domain?  every non-compactified free variable must be confined to the box by the domain
    bounds = simple_bounds(res)
    whole = covers
    for sym in res.free:
        if sym in sub:
            continue
        lo, _, hi, _ = bounds[sym.name]
        blo, bhi = box.get(sym.name, (None, None))
        if lo is None or hi is None or blo is None or lo < blo or hi > bhi:
            whole = False
    if notes:
        details["compactify"] = notes
    scope = "domain" if whole else "box"
    start = {n: (to_fmpq(lo), to_fmpq(hi)) for n, (lo, hi) in box.items() if n in names}
    dom_fns = [compile_formula(d) for d in domain]
    scale = {n: (hi - lo) if hi != lo else fmpq(1) for n, (lo, hi) in start.items()}
    prover = FormulaProver(formula, compact, start)
    formula_fn = compile_formula(formula)
    checker = PointEvaluator(res)
    queue = deque([(start, tuple(range(len(dom_fns))))])
    boxes = discarded = closed = stuck = 0
    exhausted = None
    with precision(BITS):
        while queue:
            if boxes >= max_boxes:
                exhausted = "boxes"
                break
            if cpu_clock() - c0 > max_seconds:
                exhausted = "seconds"
                break
            b, active = queue.popleft()
            boxes += 1
            env = {n: interval(lo, hi) for n, (lo, hi) in b.items()}
            keep = []
            dead = False
            for k in active:
                v = _safe_bool(dom_fns[k], env)
                if v is False:
                    dead = True
                    break
                if v is None:
                    keep.append(k)
            if dead:
                discarded += 1
                continue
            v = prover.decide(b)
            if v is True:
                closed += 1
                continue
            # midpoint: certified counterexample?
            mid = {n: (lo + hi) / 2 for n, (lo, hi) in b.items()}
            if _safe_bool(formula_fn, dict(mid)) is False and all(
                    _safe_bool(dom_fns[k], dict(mid)) is True for k in keep):
                point = _back(mid, res, sub)
                if point is not None and checker.check(point).counterexample:
                    cex = point_to_strings(point)
                    details.update(boxes=boxes, closed=closed, discarded=discarded,
                                   cpu_seconds=round(cpu_clock() - c0, 4))
                    return MethodResult("bnb", "refuted", time.monotonic() - t0, details, counterexample=cex,
                                        scope=scope)
            widths = [((hi - lo) / scale[n], n) for n, (lo, hi) in b.items() if lo != hi]
            if not widths:
                stuck += 1  # a point we cannot decide: stays unresolved
                continue
            _, n = max(widths, key=lambda wn: (wn[0], wn[1]))
            lo, hi = b[n]
            m = (lo + hi) / 2
            left, right = dict(b), dict(b)
            left[n] = (lo, m)
            right[n] = (m, hi)
            queue.append((left, tuple(keep)))
            queue.append((right, tuple(keep)))
    details.update(boxes=boxes, closed=closed, discarded=discarded,
                   specialisations=sum(_count_spec(prover)), bits=BITS, cpu_seconds=round(cpu_clock() - c0, 4))
    unresolved = len(queue) + (1 if exhausted else 0) + stuck
    details["unresolved"] = unresolved
    if unresolved == 0:
        if scope == "box":
            details["note"] = "holds on the box only (the box does not cover the whole domain)"
        return MethodResult("bnb", "proved", time.monotonic() - t0, details, scope=scope)
    if not exhausted:
        details["reason"] = f"{stuck} point box(es) where the formula could not be decided"
        return MethodResult("bnb", "undecided", time.monotonic() - t0, details, scope=scope)
    details["unresolved_sample"] = [{n: [str(lo), str(hi)] for n, (lo, hi) in bx.items()}
                                    for bx, _ in list(queue)[:3]]
    details["reason"] = (f"budget exhausted ({exhausted}); {unresolved} unresolved box(es)" if exhausted
                         else "undecided point boxes")
    return MethodResult("bnb", "undecided", time.monotonic() - t0, details, scope=scope)


def _count_spec(prover: FormulaProver):
    out = []

    def walk(kind, ch):
        if kind == "atom":
            out.append(ch.specialisations)
        elif kind in ("and", "or"):
            for k, c in ch:
                walk(k, c)
    walk(prover.kind, prover.children)
    return out


def _safe_bool(fn, env):
    try:
        return fn(env)
    except (ZeroDivisionError, ValueError, OverflowError):
        return None


def _back(mid: dict, res: Resolved, sub: dict):
    """Map a box midpoint back to exact values of the claim's free variables."""
    vals = {real_symbol(n): sympy.Rational(int(v.p), int(v.q)) for n, v in mid.items()}
    point = {}
    for sym in res.free:
        if sym in sub:
            try:
                val = sympy.cancel(sub[sym].xreplace(vals))
            except ZeroDivisionError:
                return None
            if not val.is_Rational:
                return None
            point[sym] = val
        elif sym in vals:
            point[sym] = vals[sym]
        else:
            return None
    return point
