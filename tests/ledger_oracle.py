"""An evaluator of claim texts for the ledger's soundness tests, independent of the engine.

It reads the formula with Python's ``ast`` and evaluates it *as written* at one point: exact ``Fraction``
arithmetic where the operations allow, mpmath interval arithmetic at 400 bits otherwise, SymPy (exact) only to
settle a sign an interval cannot.  The semantics is the one of proofs/SCHEMA.md ("Semantics"): a point counts
only where every operation written in the domain, the formula and the definitions it uses is defined (no
short-circuit), ``sqrt``/``root``/fractional powers need a base >= 0 (> 0 for a negative exponent), division a
non-zero divisor.

``truth(claim, point)`` returns ``(defined, domain, formula)``: ``defined`` is False when some operation is
undefined at the point (then the other two are None).  :class:`Undecided` is raised when neither intervals nor
SymPy decide a sign (the caller skips such a point).
"""
from __future__ import annotations

import ast
import copy
from decimal import Decimal
from fractions import Fraction

import mpmath
import sympy

IV = mpmath.iv
IV.prec = 400
LOGIC = {"And", "Or", "Not", "Implies"}


class Undefined(Exception):
    """An operation of the text is undefined at the point."""


class Undecided(Exception):
    """A sign cannot be decided at the point."""


def _iv(x):
    return IV.mpf([x.numerator, x.numerator]) / x.denominator if isinstance(x, Fraction) else x


def _sign(x, exact) -> int:
    """Sign of a value; ``exact()`` gives the SymPy value when the interval contains 0."""
    if isinstance(x, Fraction):
        return (x > 0) - (x < 0)
    if x.a > 0:
        return 1
    if x.b < 0:
        return -1
    if exact is not None:
        value = sympy.sympify(exact())
        X = sympy.Symbol("X")
        if value == 0 or (not value.is_Rational and sympy.minimal_polynomial(value, X) == X):
            return 0
        approx = value.evalf(300)
        if abs(approx) > sympy.Float(10, 300) ** -250:
            return 1 if approx > 0 else -1
    raise Undecided(str(x))


def literal(text: str, node: ast.Constant) -> Fraction:
    """The exact value of a numeric literal: Python's own value for an integer (any base), the decimal text
    (``ast.get_source_segment``, Python's line splitting) for a float."""
    if type(node.value) is int:
        return Fraction(node.value)
    if type(node.value) is not float:
        raise ValueError(f"oracle: not a real literal {node.value!r}")
    segment = ast.get_source_segment(text, node)
    assert float(segment) == node.value, (segment, node.value)
    return Fraction(Decimal(segment))


class _Eval:
    def __init__(self, text: str, env: dict, exact_env: dict):
        self.text = text.replace("^", "**").strip()
        self.env = env  # name -> Fraction | interval | callable (definition)
        self.exact_env = exact_env  # name -> exact SymPy value (for undecided signs)

    def value(self, name):
        v = self.env[name]
        if callable(v):
            v = v()
            self.env[name] = v
        return v

    def exact(self, node):
        """The exact SymPy value of an arithmetic node (used only to settle an undecided sign)."""
        return _sympy_value(node, self.text, self.exact_env)

    def num(self, node):
        if isinstance(node, ast.Constant):
            return literal(self.text, node)
        if isinstance(node, ast.Name):
            return self.value(node.id)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            x = self.num(node.operand)
            return -x if isinstance(node.op, ast.USub) else x
        if isinstance(node, ast.BinOp):
            a, b = self.num(node.left), self.num(node.right)
            if isinstance(node.op, ast.Add):
                return a + b if isinstance(a, Fraction) and isinstance(b, Fraction) else _iv(a) + _iv(b)
            if isinstance(node.op, ast.Sub):
                return a - b if isinstance(a, Fraction) and isinstance(b, Fraction) else _iv(a) - _iv(b)
            if isinstance(node.op, ast.Mult):
                return a * b if isinstance(a, Fraction) and isinstance(b, Fraction) else _iv(a) * _iv(b)
            if isinstance(node.op, ast.Div):
                if _sign(b, lambda: self.exact(node.right)) == 0:
                    raise Undefined("division by zero")
                return a / b if isinstance(a, Fraction) and isinstance(b, Fraction) else _iv(a) / _iv(b)
            if isinstance(node.op, ast.Pow):
                return self.power(a, b, node.left)
        if isinstance(node, ast.Call):
            name = node.func.id
            if name == "sqrt":
                return self.power(self.num(node.args[0]), Fraction(1, 2), node.args[0])
            if name == "root":
                return self.power(self.num(node.args[0]), 1 / self.num(node.args[1]), node.args[0])
            if name == "Abs":
                x = self.num(node.args[0])
                return abs(x) if isinstance(x, Fraction) else IV.mpf([0 if x.a < 0 < x.b else min(abs(x.a), abs(x.b)),
                                                                     max(abs(x.a), abs(x.b))])
            if name in ("Min", "Max"):
                vals = [self.num(a) for a in node.args]
                if all(isinstance(v, Fraction) for v in vals):
                    return min(vals) if name == "Min" else max(vals)
                vals = [_iv(v) for v in vals]
                pick = min if name == "Min" else max
                return IV.mpf([pick(v.a for v in vals), pick(v.b for v in vals)])
            if name == "Rational":
                vals = [self.num(a) for a in node.args]
                return vals[0] / (vals[1] if len(vals) > 1 else 1)
            if name == "diff":
                return self.derivative(node)
        raise ValueError(f"oracle: unsupported node {ast.dump(node)[:80]}")

    def derivative(self, node):
        """``diff(expr, x, ...)``: SymPy differentiates the written expression; the value at the point is
        exact (a rational) or enclosed at 150 digits."""
        names = {n.id for n in ast.walk(node.args[0]) if isinstance(n, ast.Name)}
        syms = {n: sympy.Symbol(n, real=True) for n in names}
        expr = _sympy_value(node.args[0], self.text, syms)
        d = sympy.diff(expr, *[syms[a.id] for a in node.args[1:]])
        value = d.xreplace({syms[n]: sympy.sympify(self.exact_env[n]) for n in names})
        if value.has(sympy.zoo, sympy.nan, sympy.oo, -sympy.oo):
            raise Undefined("derivative undefined")
        if value.is_Rational:
            return Fraction(int(value.p), int(value.q))
        text = str(value.evalf(150))
        return IV.mpf([text, text]) + IV.mpf(["-1e-140", "1e-140"])

    def power(self, base, exp, base_node):
        if not isinstance(exp, Fraction):
            raise ValueError("oracle: symbolic exponent")
        s = _sign(base, lambda: self.exact(base_node))
        if exp.denominator == 1:
            if exp < 0 and s == 0:
                raise Undefined("0 to a negative power")
            k = exp.numerator
            return base ** k if isinstance(base, Fraction) else _iv(base) ** k
        if s < 0 or (s == 0 and exp < 0):
            raise Undefined("root of a negative number")
        if s == 0:
            return Fraction(0)
        if isinstance(base, Fraction):
            p, q = exp.numerator, exp.denominator
            rn, rd = _iroot(base.numerator, q), _iroot(base.denominator, q)
            if rn is not None and rd is not None:
                return Fraction(rn, rd) ** p
        return IV.exp(IV.log(_iv(base)) * _iv(exp))

    def truth(self, node) -> bool:
        if isinstance(node, ast.Constant) and isinstance(node.value, bool):
            return node.value
        if isinstance(node, ast.Call) and node.func.id in LOGIC:
            vals = [self.truth(a) for a in node.args]  # every argument: no short-circuit
            name = node.func.id
            if name == "And":
                return all(vals)
            if name == "Or":
                return any(vals)
            if name == "Not":
                return not vals[0]
            return (not vals[0]) or vals[1]
        if isinstance(node, ast.Call) and node.func.id in ("Eq", "Ne"):
            a, b = node.args
            zero = self.diff_sign(a, b) == 0
            return zero if node.func.id == "Eq" else not zero
        if isinstance(node, ast.Compare):
            s = self.diff_sign(node.left, node.comparators[0])
            op = type(node.ops[0])
            return {ast.Lt: s < 0, ast.LtE: s <= 0, ast.Gt: s > 0, ast.GtE: s >= 0}[op]
        raise ValueError(f"oracle: not a relation {ast.dump(node)[:80]}")

    def diff_sign(self, a, b) -> int:
        va, vb = self.num(a), self.num(b)
        d = va - vb if isinstance(va, Fraction) and isinstance(vb, Fraction) else _iv(va) - _iv(vb)
        return _sign(d, lambda: self.exact(a) - self.exact(b))


def _iroot(n: int, q: int):
    if n < 0:
        return None
    r = round(n ** (1.0 / q)) if n < 2 ** 900 else int(sympy.integer_nthroot(n, q)[0])
    for c in (r - 1, r, r + 1):
        if c >= 0 and c ** q == n:
            return c
    return None


def _sympy_value(node, text, env):
    ns = {"sqrt": sympy.sqrt, "root": sympy.root, "Abs": sympy.Abs, "Min": sympy.Min, "Max": sympy.Max,
          "Rational": sympy.Rational, "__builtins__": {}}
    ns.update({k: (v._sympy_() if isinstance(v, _LazyExact) else v) for k, v in env.items()})
    tree = _RationalLiterals(text).visit(ast.Expression(copy.deepcopy(node)))
    code = compile(ast.fix_missing_locations(tree), "<oracle>", "eval")
    return eval(code, ns)  # noqa: S307 (a test's own parsed arithmetic, no names beyond ns)


class _RationalLiterals(ast.NodeTransformer):
    def __init__(self, text):
        self.text = text

    def visit_Constant(self, node):
        if isinstance(node.value, (int, float)) and not isinstance(node.value, bool):
            f = literal(self.text, node)
            return ast.Call(ast.Name("Rational", ast.Load()), [ast.Constant(f.numerator), ast.Constant(f.denominator)],
                            [])
        return node


def algebraic_value(spec: dict, name: str):
    """``{"root_of": "x**2 - 2", "interval": ["1.41421", "1.41422"]}`` -> (interval at 400 bits, exact SymPy
    root), computed here by bisection on exact rationals and SymPy ``CRootOf``."""
    x = sympy.Symbol(name)
    poly = sympy.Poly(sympy.sympify(spec["root_of"], locals={name: x}), x)
    lo, hi = (Fraction(v) for v in spec["interval"])
    lo0, hi0 = sympy.Rational(str(lo)), sympy.Rational(str(hi))
    assert poly.count_roots(lo0, hi0) == 1, spec
    exact = next(r for r in poly.real_roots() if lo0 <= r <= hi0)
    f = lambda v: poly.eval(sympy.Rational(v.numerator, v.denominator))  # noqa: E731
    flo = f(lo)
    for _ in range(300):
        mid = (lo + hi) / 2
        fm = f(mid)
        if fm == 0:
            lo = hi = mid
            break
        if (fm > 0) == (flo > 0):
            lo, flo = mid, fm
        else:
            hi = mid
    a, b = _iv(lo), _iv(hi)  # rigorous enclosures of the two (exact rational) ends
    return IV.mpf([a.a, b.b]), exact


def _definition(tree):
    if (isinstance(tree, ast.Call) and isinstance(tree.func, ast.Name) and tree.func.id == "Eq"
            and isinstance(tree.args[0], ast.Name)):
        name = tree.args[0].id
        if name not in {n.id for n in ast.walk(tree.args[1]) if isinstance(n, ast.Name)}:
            return name, tree.args[1]
    return None


def truth(claim: dict, point: dict):
    """``(defined, domain holds, formula holds)`` of the claim (a dict in the schema format) at ``point``
    (``{name: "p/q" | Fraction | {"root_of": ..., "interval": [...]}}``)."""
    env, exact_env = {}, {}
    for name, v in point.items():
        if isinstance(v, dict):
            env[name], exact_env[name] = algebraic_value(v, name)
        else:
            env[name] = Fraction(v)
            exact_env[name] = sympy.Rational(env[name].numerator, env[name].denominator)
    items = []
    for text in claim["domain"]:
        tree = ast.parse(text.replace("^", "**").strip(), mode="eval").body
        d = _definition(tree)
        if d is not None and d[0] not in env:
            name, rhs = d
            ev = _Eval(text, env, exact_env)
            env[name] = (lambda ev=ev, rhs=rhs: ev.num(rhs))
            exact_env[name] = _LazyExact(text, rhs, exact_env)
        else:
            items.append((text, tree))
    try:
        domain = [_Eval(text, env, exact_env).truth(tree) for text, tree in items]
        ftext = claim["formula"]
        formula = _Eval(ftext, env, exact_env).truth(ast.parse(ftext.replace("^", "**").strip(), mode="eval").body)
    except Undefined:
        return False, None, None
    return True, all(domain), formula


class _LazyExact:
    """Exact SymPy value of a definition, computed on first use (sympify-able through ``_sympy_value``)."""

    def __init__(self, text, node, env):
        self.text, self.node, self.env = text, node, env

    def _sympy_(self):
        return _sympy_value(self.node, self.text.replace("^", "**").strip(), self.env)
