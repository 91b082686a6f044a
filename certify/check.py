"""The certificate checker: the trusted base of certify's proofs (format: ``proofs/CERTIFICATES.md``).

A certificate states one claim of the ledger as written and a proof of its verdict.  This module is the
only code a reader has to trust to accept it: it reads the texts itself (``ast`` over a whitelist, literals
exact from their source text), reduces the claim to cases of polynomial facts (definitions substituted,
definedness conditions as hypotheses, ``Abs``/``Min``/``Max`` split, denominators cleared with their signs,
roots as auxiliaries with their facts, the negated formula last) and checks every proof step in exact
integer/rational arithmetic: no floating point, no solver, the standard library only and nothing else of
certify (a test enforces the imports).  Anything it does not understand is ``rejected: reason``.

What a checked certificate proves, by verdict:

* ``proved`` (``forall``/``identity``): a domain point counts, and every case's proof refutes its facts, so
  the formula holds wherever the texts are defined and the domain holds;
* ``proved`` (``exists``): the witness counts and makes the formula true;
* ``refuted``: the counterexample counts and makes the formula false (``exists``: every case's proof
  refutes its facts, the formula itself the last, so the formula fails at every point that counts);
* ``erratum`` / ``conditional``: the counterexample, and a proof of the correction / of the claim with its
  condition, as for ``proved``.

A proof may use as lemmas only the claims of ``uses`` whose own certificates are checked and ``proved``
(``forall``/``identity``).

Run: ``python -m certify.check DIR [--ledger PROOFS_CLAIMS_DIR] [--json]``; exit status 0 iff all checked.
"""
from __future__ import annotations

import ast
import hashlib
import io
import json
import math
import os
import sys
import tokenize
from fractions import Fraction

FORMAT, VERSION = "certify-certificate", 1
LIMITS = {"text": 20000, "nodes": 5000, "digits": 100, "exponent": 100, "root": 32, "bits": 4096,
          "terms": 300000, "cases": 4096, "depth": 400, "poly": 10 ** 8}
FUNCS = {"sqrt": (1, 1), "root": (2, 2), "Abs": (1, 1), "Min": (1, 64), "Max": (1, 64), "Rational": (1, 2),
         "diff": (2, 5), "Eq": (2, 2), "Ne": (2, 2), "And": (1, 999), "Or": (1, 999), "Not": (1, 1),
         "Implies": (2, 2)}
CONSTANTS = {"pi", "E", "I", "oo", "zoo", "nan", "inf", "infinity", "EulerGamma", "Catalan", "GoldenRatio",
             "TribonacciConstant", "True", "False", "None"}
RELS = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">="}
NEGATE = {"<": ">=", "<=": ">", ">": "<=", ">=": "<", "Eq": "Ne", "Ne": "Eq"}
BOOL = ("<", "<=", ">", ">=", "Eq", "Ne", "And", "Or", "Not", "Implies", "T", "F")
ZERO = ("n", Fraction(0))


class Reject(Exception):
    """The certificate is not accepted; the message is the reason."""


def need(cond, msg: str) -> None:
    if not cond:
        raise Reject(msg)


# --- polynomials: {monomial: Fraction}, a monomial a sorted tuple of (variable, exponent >= 1) -------------

def mono(d):
    return tuple(sorted((v, e) for v, e in d.items() if e))


def mono_mul(a, b):
    if not a or not b:
        return a or b
    d = dict(a)
    for v, e in b:
        d[v] = d.get(v, 0) + e
    return mono(d)


def padd(a, b, s=1):
    r = dict(a)
    for m, c in b.items():
        r[m] = r.get(m, 0) + s * c
        if not r[m]:
            del r[m]
    return r


def pmul(a, b):
    need(len(a) * len(b) <= 50 * LIMITS["terms"], "polynomial too large")
    r = {}
    for m1, c1 in a.items():
        for m2, c2 in b.items():
            m = mono_mul(m1, m2)
            r[m] = r.get(m, 0) + c1 * c2
            if not r[m]:
                del r[m]
    need(len(r) <= LIMITS["terms"], "polynomial too large")
    return r


def pconst(c):
    return {(): Fraction(c)} if c else {}


def pvar(v):
    return {((v, 1),): Fraction(1)}


def ppow(a, k):
    r, b = pconst(1), a
    while k:
        if k & 1:
            r = pmul(r, b)
        k >>= 1
        b = pmul(b, b) if k else b
    return r


def pscale(a, c):
    return {m: v * c for m, v in a.items()} if c else {}


def pvars(p):
    return {v for m in p for v, _ in m}


def pdiff(p, x):
    return {mono(dict(m) | {x: e - 1}): c * e for m, c in p.items() if (e := dict(m).get(x, 0))}


def psubst(p, x, q):
    """``p`` with the variable ``x`` replaced by the polynomial ``q``."""
    r, powers = {}, {}
    for m, c in p.items():
        e = dict(m).get(x, 0)
        if e not in powers:
            powers[e] = ppow(q, e)
        r = padd(r, pmul({mono(dict(m) | {x: 0}): c}, powers[e]))
    return r


def primitive(p):
    """``p = c * q`` with ``q`` of coprime integer coefficients, its first term positive: ``(c, q as tuple)``."""
    items = sorted(p.items())
    c = Fraction(math.gcd(*(c.numerator for _, c in items)), math.lcm(*(c.denominator for _, c in items)))
    c *= 1 if items[0][1] > 0 else -1
    return c, tuple((m, v / c) for m, v in items)


def expand(factors):
    r = pconst(1)
    for f, e in factors.items():
        r = pmul(r, ppow(dict(f), e))
    return r


# --- the reader: formula texts -> trees (tuples), literals exact from their source text ------------------

def literal(text: str) -> Fraction:
    s = text.replace("_", "").lower()
    need(sum(ch.isdigit() for ch in s) <= LIMITS["digits"] and "j" not in s, f"unsupported literal {text[:30]}")
    if s.startswith(("0x", "0o", "0b")):
        return Fraction(int(s, 0))
    exp = s.partition("e")[2]
    need(not exp or abs(int(exp)) <= LIMITS["digits"], f"literal {text[:30]} too large")
    return Fraction(s)


def allowed_name(s, aux):
    return (s.isidentifier() and s not in FUNCS and s not in CONSTANTS
            and (not s.startswith("_") or (aux and s[1:].isdigit())))


def read(text):
    """The tree of one text of the formula language."""
    need(isinstance(text, str) and 0 < len(text) <= LIMITS["text"], "a formula must be a non-empty string")
    src = text.replace("\r\n", "\n").replace("\r", "\n").replace("^", "**").strip()
    try:
        node = ast.parse(src, mode="eval").body
    except (SyntaxError, ValueError, RecursionError, MemoryError) as exc:
        raise Reject(f"cannot parse {text[:60]!r}: {exc}") from None
    need(sum(1 for _ in ast.walk(node)) <= LIMITS["nodes"], "formula too large")

    def tree(n, depth):
        need(depth < 60, "formula nested too deeply")
        d = depth + 1
        if isinstance(n, ast.Constant):
            if n.value is True or n.value is False:
                return ("T",) if n.value else ("F",)
            need(type(n.value).__name__ in ("int", "float"), f"unsupported literal {n.value!r}")  # value unused
            return ("n", literal(ast.get_source_segment(src, n)))
        if isinstance(n, ast.Name):
            need(allowed_name(n.id, False), f"name {n.id!r} not allowed")
            return ("v", n.id)
        if isinstance(n, ast.UnaryOp) and isinstance(n.op, (ast.USub, ast.UAdd)):
            return ("neg", tree(n.operand, d)) if isinstance(n.op, ast.USub) else tree(n.operand, d)
        if isinstance(n, ast.BinOp) and isinstance(n.op, ast.Pow):
            return ("**", tree(n.left, d), tree(n.right, d))
        if isinstance(n, ast.BinOp):
            add = isinstance(n.op, (ast.Add, ast.Sub))
            group = (ast.Add, ast.Sub) if add else (ast.Mult, ast.Div)
            need(isinstance(n.op, group), f"operator {type(n.op).__name__} not allowed")
            items = []  # a long chain a + b - c ... is one level: a balanced tree of signed terms / factors
            while isinstance(n, ast.BinOp) and isinstance(n.op, group):
                t = tree(n.right, d)
                if isinstance(n.op, (ast.Sub, ast.Div)):
                    t = ("neg", t) if add else ("/", ("n", Fraction(1)), t)
                items.append(t)
                n = n.left
            items.append(tree(n, d))
            return balanced("+" if add else "*", items[::-1])
        if isinstance(n, ast.Compare):
            need(len(n.ops) == 1 and type(n.ops[0]) in RELS, "only one of < <= > >= per relation (write Eq/Ne)")
            return (RELS[type(n.ops[0])], tree(n.left, d), tree(n.comparators[0], d))
        if isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and n.func.id in FUNCS and not n.keywords:
            f, (lo, hi) = n.func.id, FUNCS[n.func.id]
            need(lo <= len(n.args) <= hi and not any(isinstance(a, ast.Starred) for a in n.args),
                 f"{f} takes {lo}..{hi} arguments")
            args = [tree(a, d) for a in n.args]
            if f == "Rational":
                vals = [const(a) for a in args]
                need(None not in vals and vals[-1] != 0, "Rational(p, q) needs constants, q != 0")
                return ("n", vals[0] / (vals[1] if len(vals) == 2 else 1))
            need(f != "diff" or all(a[0] == "v" for a in args[1:]),
                 "diff(expr, x, ...) differentiates by variable names")
            return (f, *args)
        raise Reject(f"{type(n).__name__} is not part of the formula language")

    return tree(node, 0)


def balanced(op, xs):
    return xs[0] if len(xs) == 1 else (op, balanced(op, xs[:len(xs) // 2]), balanced(op, xs[len(xs) // 2:]))


def powbits(a, e):
    return abs(e) * max(abs(a.numerator), a.denominator, 2).bit_length()


def const(t):
    """The rational value of a constant tree of + - * / and integer powers, or None."""
    k = t[0]
    if k == "n":
        return t[1]
    if k == "neg":
        v = const(t[1])
        return None if v is None else -v
    if k not in ("+", "-", "*", "/", "**"):
        return None
    a, b = const(t[1]), const(t[2])
    if a is None or b is None or (k == "**" and b.denominator != 1):
        return None
    if k == "**":
        need(a != 0 or b >= 0, "0 to a negative power")
        need(powbits(a, b.numerator) <= LIMITS["bits"], "constant too large")
        return a ** b.numerator
    need(k != "/" or b != 0, "division by zero")
    return {"+": a + b, "-": a - b, "*": a * b, "/": a / b if b else None}[k]


def boolean(t, want=True):
    """Check that ``t`` is a formula (``want``) or a number (``not want``) throughout."""
    k = t[0]
    need((k in BOOL) == want, f"{'a relation' if want else 'a number'} expected, got {k!r}")
    if k not in ("T", "F", "n", "v"):
        for a in t[1:]:
            boolean(a, k in ("And", "Or", "Not", "Implies"))


def walk(t):
    yield t
    if t[0] not in ("n", "v"):
        for a in t[1:]:
            yield from walk(a)


def names(t):
    return {n[1] for n in walk(t) if n[0] == "v"}


def replace(t, old, new):
    """``t`` with every subtree equal to ``old`` replaced by ``new``."""
    if t[0] == old[0] and t == old:
        return new
    if t[0] in ("n", "v", "T", "F"):
        return t
    return (t[0], *(replace(a, old, new) for a in t[1:]))


def subst(t, env):
    """``t`` with its variables replaced by trees (``env``: name -> tree)."""
    if t[0] in ("n", "v", "T", "F"):
        return env.get(t[1], t) if t[0] == "v" else t
    return (t[0], *(subst(a, env) for a in t[1:]))


# --- a claim as written -> hypotheses, formula, definedness ------------------------------------------------

def resolve(formula: str, domain: list, kind: str = "forall"):
    """``(constraints, conditions, formula, definitions)`` as trees, definitions substituted (SCHEMA.md)."""
    need(isinstance(domain, list) and all(isinstance(d, str) for d in domain), "domain must be a list of strings")
    need(kind in ("forall", "exists", "identity"), f"unknown kind {kind!r}")
    ftree, trees = read(formula), [read(d) for d in domain]
    need(kind != "identity" or ftree[0] == "Eq", "kind identity needs a formula Eq(a, b)")
    defs, rest = {}, []
    for t in trees:
        if t[0] == "Eq" and t[1][0] == "v" and t[1][1] not in names(t[2]) and t[1][1] not in defs:
            boolean(t[2], False)
            defs[t[1][1]] = t[2]
        else:
            boolean(t)
            rest.append(t)
    boolean(ftree)
    full = {}

    def expand_def(name, path):
        need(name not in path, f"cyclic definitions through {name!r}")
        if name not in full:
            uses = names(defs[name]) & set(defs)
            full[name] = subst(defs[name], {d: expand_def(d, path | {name}) for d in sorted(uses)})
        return full[name]

    for name in defs:
        expand_def(name, frozenset())
    need(not any(n[0] == "diff" and names(n) & set(defs) for t in [ftree] + rest for n in walk(t)),
         "diff(...) of a defined auxiliary is not allowed (write the expression out)")
    cons, form = [subst(t, full) for t in rest], subst(ftree, full)
    return cons, conditions(cons + [form]), form, {d: full[d] for d in defs}


def conditions(trees):
    """The definedness condition of every operation as written (SCHEMA.md "Semantics"), in order."""
    out = []
    for n in (n for t in trees for n in walk(t)):
        c = None
        if n[0] == "/":
            c = ("Ne", n[2], ZERO)
        elif n[0] == "sqrt" or (n[0] == "root" and const(n[2]) != 1):
            c = (">=", n[1], ZERO)
        elif n[0] == "**":
            e = const(n[2])
            if e is None:
                b = const(n[1])
                need(b is not None and b > 0, "a non-constant exponent needs a positive rational base")
            elif e.denominator == 1:
                c = ("Ne", n[1], ZERO) if e < 0 else None
            else:
                c = (">=" if e > 0 else ">", n[1], ZERO)
        v = None if c is None else const(c[1])
        if v is not None:  # a constant condition: true (dropped) or never defined
            need(v > 0 or (v == 0 and c[0] == ">="), "an operation is undefined for every value")
        elif c is not None and c not in out:
            out.append(c)
    return out


def nnf(t, neg=False):
    """Negation normal form (``neg``: of ``Not(t)``); relations stay relations."""
    k = t[0]
    if k == "Not":
        return nnf(t[1], not neg)
    if k == "Implies":
        return nnf(("Or", ("Not", t[1]), t[2]), neg)
    if k in ("And", "Or"):  # constants absorbed: And() is True, Or() is False
        op = "Or" if (k == "And") == neg else "And"
        unit, zero = (("T",), ("F",)) if op == "And" else (("F",), ("T",))
        args = [a for a in (nnf(a, neg) for a in t[1:]) if a != unit]
        return zero if zero in args else (args[0] if len(args) == 1 else (op, *args) if args else unit)
    if k in ("T", "F"):
        return ("T",) if (k == "T") != neg else ("F",)
    return (NEGATE[k], t[1], t[2]) if neg else t


def total(t):
    """Whether the number tree is defined everywhere (polynomial operations, Abs, Min, Max)."""
    return all(n[0] in ("n", "v", "+", "-", "*", "neg", "Abs", "Min", "Max")
               or (n[0] == "**" and const(n[2]) is not None and const(n[2]) >= 0 and const(n[2]).denominator == 1)
               for n in walk(t))


def split_cases(trees):
    """Every way to replace each ``Abs``/``Min``/``Max`` (innermost first) by one of its arguments, as
    ``(facts, trees)``, the facts (relation trees) saying which argument it equals: together every point."""
    def innermost(n):
        return n[0] in ("Abs", "Min", "Max") and not any(m[0] in ("Abs", "Min", "Max") for a in n[1:] for m in walk(a))

    out, todo = [], [([], list(trees))]
    while todo:
        facts, ts = todo.pop()
        n = next((n for t in ts for n in walk(t) if innermost(n)), None)
        if n is None:
            out.append((facts, ts))
            need(len(out) <= LIMITS["cases"], "too many Abs/Min/Max cases")
            continue
        if n[0] == "Abs":
            choices = [([(">=", n[1], ZERO)], n[1]), ([("<=", n[1], ZERO)], ("neg", n[1]))]
        else:
            rel = "<=" if n[0] == "Min" else ">="
            choices = [([(rel, a, b) for j, b in enumerate(n[1:]) if j != i], a) for i, a in enumerate(n[1:])]
        todo.extend((facts + cf, [replace(t, n, arg) for t in ts]) for cf, arg in reversed(choices))
    return out


# --- rational functions (N, {factor: exponent}) with auxiliaries for roots --------------------------------

class Aux:
    """The auxiliaries of one case: key -> (name, facts); ``conditional`` facts for roots of lemmas."""

    def __init__(self):
        self.table, self.conditional = {}, False

    def get(self, key, make, state):
        if key not in self.table:  # named by its key, so that names do not depend on the order of use
            name = "_" + str(int(hashlib.sha256(repr(key).encode()).hexdigest()[:12], 16))
            need(all(nm != name for nm, _ in self.table.values()), "auxiliary name collision")
            self.table[key] = (name, make(name))
        name, fs = self.table[key]
        if name not in state.present:
            state.present.add(name)
            state.facts.extend(fs)
        return name


def rat(t, aux, state):
    """The tree as ``(N, {D: e})``: ``N / prod D**e``, the ``D`` primitive polynomials (``primitive``)."""
    def r(x):
        return rat(x, aux, state)

    k = t[0]
    if k in ("n", "v"):
        return (pconst(t[1]) if k == "n" else pvar(t[1])), {}
    if k == "neg":
        n, f = r(t[1])
        return pscale(n, -1), f
    if k in ("+", "-"):
        return radd(r(t[1]), r(t[2]), 1 if k == "+" else -1)
    if k == "*":
        (na, fa), (nb, fb) = r(t[1]), r(t[2])
        return pmul(na, nb), {g: fa.get(g, 0) + fb.get(g, 0) for g in set(fa) | set(fb)}
    if k == "/":
        return rdiv(r(t[1]), r(t[2]))
    if k == "**":
        e = const(t[2])
        if e is None:
            return exp_aux(const(t[1]), r(t[2]), aux, state)
        if e.denominator == 1:
            b = const(t[1])
            need(abs(e) <= LIMITS["exponent"] if b is None else powbits(b, e.numerator) <= LIMITS["bits"],
                 "exponent too large")
            n, f = r(t[1])
            q = abs(e.numerator)
            p = ppow(n, q), {g: x * q for g, x in f.items()}
            return rdiv((pconst(1), {}), p) if e < 0 else p
        need(e.denominator <= LIMITS["root"] and abs(e.numerator) <= LIMITS["exponent"], "exponent too large")
        return r(("**", root_aux(t[1], e.denominator, aux, state), ("n", Fraction(e.numerator))))
    if k in ("sqrt", "root"):
        q = 2 if k == "sqrt" else const(t[2])
        need(q is not None and q.denominator == 1 and 1 <= q <= LIMITS["root"], "root(x, k) needs 1 <= k <= 32")
        return r(root_aux(t[1], int(q), aux, state)) if q > 1 else r(t[1])
    if k == "diff":
        n, f = r(t[1])
        need(not any(v.startswith("_") for v in pvars(n) | {v for g in f for v in pvars(dict(g))}),
             "diff of roots is not supported by the checker")
        for x in t[2:]:
            q = expand(f)
            n, f = padd(pmul(pdiff(n, x[1]), q), pmul(n, pdiff(q, x[1])), -1), {g: 2 * e for g, e in f.items()}
        return n, f
    raise Reject(f"{k} cannot be reduced here")


def radd(a, b, s):
    (na, fa), (nb, fb) = a, b
    lcm = {g: max(fa.get(g, 0), fb.get(g, 0)) for g in set(fa) | set(fb)}
    ma = expand({g: e - fa.get(g, 0) for g, e in lcm.items() if e > fa.get(g, 0)})
    mb = expand({g: e - fb.get(g, 0) for g, e in lcm.items() if e > fb.get(g, 0)})
    return padd(pmul(na, ma), pmul(nb, mb), s), lcm


def rdiv(a, b):
    (na, fa), (nb, fb) = a, b
    need(nb, "division by an expression that is identically 0")
    c, q = primitive(nb)
    f = dict(fa)
    if len(q) > 1 or q[0][0] != ():
        f[q] = f.get(q, 0) + 1
    return pscale(pmul(na, expand(fb)), 1 / c), f


def root_aux(arg, k, aux, state):
    """The tree of ``root(arg, k)``: a rational constant when exact, else an auxiliary variable."""
    n, f = rat(arg, aux, state)
    constant = not f and all(m == () for m in n)
    if constant:
        c = n.get((), Fraction(0))
        need(c >= 0, f"root of the negative constant {c}")
        r = [iroot(c.numerator, k), iroot(c.denominator, k)]
        if r[0] ** k == c.numerator and r[1] ** k == c.denominator:
            return ("n", Fraction(r[0], r[1]))
    cond = aux.conditional and not constant

    def make(name):
        facts = [("a", pvar(name), ">="), ("a", padd(pmul(ppow(pvar(name), k), expand(f)), n, -1), "=")]
        if not cond:
            return facts
        zero = [[("a", expand({g: 1 for g in f}), "=")]] if f else []
        return [("or", [[("a", pscale(pmul(n, odd(f)), -1), ">")], facts] + zero)]
    return ("v", aux.get(("root", k, tuple(sorted(n.items())), tuple(sorted(f.items()))), make, state))


def exp_aux(base, e, aux, state):
    need(base is not None and base > 0, "a non-constant exponent needs a positive rational base")
    n, f = e
    need(not f, "a non-constant exponent must be a polynomial")
    e0 = n.get((), Fraction(0))
    need(e0.denominator == 1, "c**(e + k) needs an integer k")
    rest = tuple(sorted(padd(n, pconst(e0), -1).items()))
    name = aux.get(("exp", base, rest), lambda nm: [("a", pvar(nm), ">")], state)
    return pscale(pvar(name), base ** e0.numerator), {}


def iroot(n, k):
    """floor(n ** (1/k)) for an integer n >= 0."""
    if n < 2:
        return n
    x = 1 << -(-n.bit_length() // k)
    while True:
        y = ((k - 1) * x + n // x ** (k - 1)) // k
        if y >= x:
            return x
        x = y


def odd(f):
    return expand({g: 1 for g, e in f.items() if e % 2})


def facts_of(t, aux, state):
    """Facts of a formula in negation normal form: ``("a", p, op, how)`` means ``p op 0`` (op ``>=``, ``>``,
    ``=``; ``how``, where it comes from, is for the certificate search only); ``("or", [facts, ...])``."""
    k = t[0]
    if k in ("And", "Or", "T", "F"):
        parts = [facts_of(a, aux, state) for a in t[1:]]
        return [x for p in parts for x in p] if k == "And" else [] if k == "T" else [("or", parts)]
    n, f = rat(("-", t[1], t[2]), aux, state)
    how = (k, n, f)
    if k == "Eq":
        return [("a", n, "=", how)]
    if k == "Ne":
        return [("a", pmul(n, n), ">", how)]
    s = pmul(n, odd(f))  # N * D_odd has the sign of N / D
    return [("a", s if k in (">=", ">") else pscale(s, -1), ">=" if k in (">=", "<=") else ">", how)]


class State:
    def __init__(self, facts, present):
        self.facts, self.present = facts, present

    def extend(self, new):
        return State(self.facts + new, set(self.present))

    def add(self, tree, aux):
        """The facts of ``tree`` (NNF) appended, after any auxiliary facts its conversion creates."""
        s = self.extend([])
        s.facts.extend(facts_of(tree, aux, s))
        return s


# --- proofs -------------------------------------------------------------------------------------------------

def poly(text):
    """A polynomial of a certificate: terms ``c*x**e*y...`` joined by ``+``/``-`` (``c`` may be ``p/q``),
    read token by token (``tokenize``), numbers exactly from their text."""
    need(isinstance(text, str) and len(text) <= LIMITS["poly"], "a polynomial must be a string")
    try:
        toks = [(t.type, t.string) for t in tokenize.generate_tokens(io.StringIO(text).readline)
                if t.type not in (tokenize.NEWLINE, tokenize.NL, tokenize.ENDMARKER)]
    except (tokenize.TokenError, SyntaxError) as exc:
        raise Reject(f"cannot read polynomial: {exc}") from None
    toks.append((None, "end of text"))
    out, sign, i = {}, -1 if toks[0][1] == "-" else 1, int(toks[0][1] in ("+", "-"))
    while True:
        coef, m = Fraction(sign), {}
        while True:  # a term: factors x**e joined by *, each factor divided by a number at most once
            kind, tok = toks[i]
            need(kind in (tokenize.NUMBER, tokenize.NAME), "a term must be numbers and names")
            e, i = 1, i + 1
            if toks[i][1] == "**":
                need(toks[i + 1][0] == tokenize.NUMBER, "an exponent must be a number")
                e, i = literal(toks[i + 1][1]), i + 2
                need(e.denominator == 1 and 0 <= e <= 1000, "exponents are integers 0..1000")
            if kind == tokenize.NUMBER:
                coef *= literal(tok) ** int(e)
            else:
                need(allowed_name(tok, True), f"name {tok!r} not allowed")
                m[tok] = m.get(tok, 0) + int(e)
            if toks[i][1] == "/":
                need(toks[i + 1][0] == tokenize.NUMBER, "division by numbers only")
                d, i = literal(toks[i + 1][1]), i + 2
                need(d != 0, "division by zero")
                coef /= d
            if toks[i][1] != "*":
                break
            i += 1
        out = padd(out, {mono(m): coef})
        if toks[i][0] is None:
            return out
        need(toks[i][1] in ("+", "-"), f"unexpected {toks[i][1]!r} in a polynomial")
        sign, i = (-1 if toks[i][1] == "-" else 1), i + 1


def frac(x):
    """A rational of a certificate: an integer or ``"p/q"`` (decimal digits, at most 4000 each)."""
    need(isinstance(x, (str, int)) and not isinstance(x, bool), f"expected a rational string, got {x!r}")
    if isinstance(x, int):
        return Fraction(x)
    num, slash, den = x.strip().partition("/")
    sign, num = (-1 if num.startswith("-") else 1), (num[1:] if num[:1] in "+-" else num)
    ok = all(p.isascii() and p.isdigit() and len(p) <= 4000 for p in ([num, den] if slash else [num]))
    need(ok and (not slash or int(den) != 0), f"{x[:40]!r} is not a rational p/q")
    return Fraction(sign * int(num), int(den) if slash else 1)


def number(x):
    """A coordinate of a point: an exact rational in the formula language (``"3/7"``, ``"0.25"``, ``2``)."""
    need(isinstance(x, (str, int)) and not isinstance(x, bool), f"expected an exact rational, got {x!r}")
    v = const(read(str(x)))
    need(v is not None, f"{x!r} is not a rational number")
    return v


def prove(p, state, aux, lemmas, depth=0):
    """Check that proof ``p`` derives a contradiction from ``state``."""
    need(isinstance(p, dict) and depth < LIMITS["depth"], "a proof step must be an object")

    def sub(q, s):
        return prove(q, s, aux, lemmas, depth + 1)

    if "psatz" in p:
        return psatz(p, state.facts)
    if "bernstein" in p:
        return bernstein(p, state.facts)
    if "cut" in p:
        need(isinstance(p["cut"], list) and len(p["cut"]) == 2, "cut is [poly, op]")
        q, op = poly(p["cut"][0]), p["cut"][1]
        neg = {">=": ("a", pscale(q, -1), ">"), ">": ("a", pscale(q, -1), ">="), "=": ("a", pmul(q, q), ">")}
        need(op in neg, f"cut op must be >=, > or =, not {op!r}")
        sub(p["by"], state.extend([neg[op]]))
        return sub(p["then"], state.extend([("a", q, op)]))
    if "split" in p:
        q = poly(p["split"])
        sub(p["pos"], state.extend([("a", q, ">=")]))
        return sub(p["neg"], state.extend([("a", pscale(q, -1), ">")]))
    if "cases" in p:
        f = fact(state.facts, p["cases"])
        need(f[0] == "or" and isinstance(p["each"], list) and len(p["each"]) == len(f[1]),
             "cases needs a disjunction and one proof per disjunct")
        for alt, q in zip(f[1], p["each"]):
            sub(q, state.extend(alt))
        return None
    if "lemma" in p:
        need(p["lemma"] in lemmas, f"lemma {p['lemma']!r} is not among the checked lemmas of this claim")
        by, then = lemma_states(state, aux, *lemmas[p["lemma"]])
        sub(p["by"], by)
        return sub(p["then"], then)
    raise Reject(f"unknown proof step {sorted(p)[:3]}")


def lemma_states(state, aux, hyp, form):
    """Using a lemma: the state in which its hypothesis is to be proved (its negation added) and the state
    after it (hypothesis and formula added).  Roots new to the claim get conditional facts first."""
    s0 = state.extend([])
    aux.conditional = True
    try:
        facts_of(hyp, aux, s0)
        facts_of(form, aux, s0)
    finally:
        aux.conditional = False
    return s0.add(nnf(hyp, True), aux), s0.add(("And", hyp, form), aux)


def fact(facts, i):
    need(isinstance(i, int) and not isinstance(i, bool) and 0 <= i < len(facts), f"no fact {i!r}")
    return facts[i]


def psatz(p, facts):
    """``sum_t c_t * s_t * prod facts**e + sum q_k * h_k == 0`` with every term >= 0 on the facts and one
    term a positive constant times strict facts only: a contradiction."""
    need(isinstance(p["psatz"], list), "psatz is a list of terms")
    acc, strict = {}, False
    for term in p["psatz"]:
        need(isinstance(term, dict) and set(term) <= {"c", "f", "sq", "gram"}, "a term has c, f, sq or gram")
        c = frac(term.get("c", "1"))
        need(c >= 0, "a term's constant must be >= 0")
        val, all_strict = pconst(c), "sq" not in term and "gram" not in term
        for i, e in term.get("f", []):
            f = fact(facts, i)
            need(f[0] == "a" and f[2] in (">=", ">") and isinstance(e, int) and 1 <= e <= 64,
                 "a term multiplies inequality facts with exponents >= 1")
            val, all_strict = pmul(val, ppow(f[1], e)), all_strict and f[2] == ">"
        if "sq" in term:
            s = {}
            for w, q in term["sq"]:
                need(frac(w) >= 0, "a square's weight must be >= 0")
                s = padd(s, pscale(ppow(poly(q), 2), frac(w)))
            val = pmul(val, s)
        if "gram" in term:
            val = pmul(val, gram(term["gram"]))
        strict = strict or (c > 0 and all_strict)
        acc = padd(acc, val)
    for i, q in p.get("ideal", []):
        f = fact(facts, i)
        need(f[0] == "a" and f[2] == "=", "ideal terms multiply equality facts")
        acc = padd(acc, pmul(poly(q), f[1]))
    need(strict, "no term is strictly positive (a positive constant times strict facts)")
    need(not acc, "the Positivstellensatz identity does not hold")


def gram(g):
    """``sum_ij G_ij b_i b_j`` after checking ``G`` symmetric positive semidefinite by exact LDL^T."""
    need(isinstance(g, dict) and isinstance(g.get("basis"), list) and isinstance(g.get("matrix"), list),
         "gram is {basis, matrix}")
    b, m = [poly(x) for x in g["basis"]], [[frac(x) for x in row] for row in g["matrix"]]
    n = len(b)
    need(len(m) == n and all(len(r) == n for r in m), "the Gram matrix must be square, one row per basis entry")
    need(all(m[i][j] == m[j][i] for i in range(n) for j in range(i)), "the Gram matrix is not symmetric")
    need(semidefinite(m), "the Gram matrix is not positive semidefinite")
    s = {}
    for i in range(n):
        row = {}
        for j in (j for j in range(n) if m[i][j]):
            row = padd(row, pscale(b[j], m[i][j]))
        s = padd(s, pmul(b[i], row))
    return s


def semidefinite(m) -> bool:
    """Whether the symmetric rational matrix ``m`` is positive semidefinite, by exact LDL^T: no negative
    pivot, and a zero pivot only with a zero column below it."""
    a, n = [r[:] for r in m], len(m)
    for k in range(n):
        if a[k][k] < 0 or (a[k][k] == 0 and any(a[i][k] for i in range(k + 1, n))):
            return False
        for i in (i for i in range(k + 1, n) if a[k][k] and a[i][k]):
            r = a[i][k] / a[k][k]
            for j in range(k + 1, n):
                a[i][j] -= r * a[k][j]
    return True


def bernstein(p, facts):
    """Fact ``p['bernstein']`` fails on every box (all Bernstein coefficients of the right sign), the boxes
    tile their hull, and the hull's bounds are facts."""
    f = fact(facts, p["bernstein"])
    need(f[0] == "a", "bernstein refutes an atom")
    boxes = p.get("boxes")
    need(isinstance(boxes, list) and boxes and all(isinstance(b, dict) for b in boxes), "boxes is a list")
    xs = sorted(boxes[0])
    need(pvars(f[1]) <= set(xs), "every variable of the fact needs a range")
    bs = []
    for b in boxes:
        need(sorted(b) == xs and all(isinstance(b[x], list) and len(b[x]) == 2 for x in xs), "box ranges differ")
        bs.append([(frac(b[x][0]), frac(b[x][1])) for x in xs])
        need(all(lo < hi for lo, hi in bs[-1]), "a box must have lo < hi in every variable")
    hull = [(min(b[k][0] for b in bs), max(b[k][1] for b in bs)) for k in range(len(xs))]
    bounds = [primitive(g[1]) for g in facts if g[0] == "a" and g[2] in (">=", ">") and g[1]]
    for x, (lo, hi) in zip(xs, hull):
        for c, q in map(primitive, (padd(pvar(x), pconst(lo), -1), padd(pconst(hi), pvar(x), -1))):
            need(any(q == q2 and c * c2 > 0 for c2, q2 in bounds), f"the range of {x} is not a fact")
    volumes = [math.prod(hi - lo for lo, hi in b) for b in bs + [hull]]
    need(sum(volumes[:-1]) == volumes[-1], "the boxes do not cover their hull")
    need(all(any(a[1] <= c[0] or c[1] <= a[0] for a, c in zip(bs[i], bs[j])) for i in range(len(bs))
             for j in range(i)), "two boxes overlap")
    for b in bs:
        cs = bernstein_coefficients(f[1], xs, b)
        if f[2] == "=":
            need(all(c > 0 for c in cs) or all(c < 0 for c in cs), "Bernstein coefficients of both signs")
        else:
            need(all(c < 0 if f[2] == ">=" else c <= 0 for c in cs), "a Bernstein coefficient has the wrong sign")


def bernstein_coefficients(p, xs, box):
    for x, (lo, hi) in zip(xs, box):
        p = psubst(p, x, padd(pconst(lo), pscale(pvar(x), hi - lo)))
    deg = [max([dict(m).get(x, 0) for m in p] + [0]) for x in xs]
    size = math.prod(d + 1 for d in deg)
    need(size <= LIMITS["terms"], "too many Bernstein coefficients")
    c = {tuple(dict(m).get(x, 0) for x in xs): v for m, v in p.items()}
    for k, n in enumerate(deg):  # power basis -> Bernstein basis, one variable at a time
        new = {}
        for e, v in c.items():
            for i in range(e[k], n + 1):
                key = e[:k] + (i,) + e[k + 1:]
                new[key] = new.get(key, 0) + v * Fraction(math.comb(i, e[k]), math.comb(n, e[k]))
        c = new
    return list(c.values()) + [Fraction(0)] * (size - len(c))


# --- exact points: rational or algebraic coordinates, evaluated by rational interval arithmetic -----------

class Unsure(Exception):
    """The intervals at this precision do not decide."""


UNDEFINED = "the formula is undefined at the point"
SIGNS = {">=": lambda x: x >= 0, ">": lambda x: x > 0, "<=": lambda x: x <= 0, "<": lambda x: x < 0,
         "Eq": lambda x: x == 0, "Ne": lambda x: x != 0}


def uv(p, x):
    return sum(c * x ** i for i, c in enumerate(p))


def sturm_count(p, lo, hi):
    """The number of distinct real roots of ``p`` (coefficients, lowest degree first) in ``(lo, hi)``,
    neither end a root."""
    seq = [p, [i * c for i, c in enumerate(p)][1:]]
    while len(seq[-1]) > 1:
        a, b = seq[-2][:], seq[-1]  # the remainder of a / b, negated
        while len(a) >= len(b) and any(a):
            q = a[-1] / b[-1]
            for i in range(len(b)):
                a[len(a) - len(b) + i] -= q * b[i]
            a.pop()
            while a and a[-1] == 0:
                a.pop()
        if not a:
            break
        seq.append([-c for c in a])

    def changes(x):
        s = [v for v in (uv(q, x) for q in seq) if v]
        return sum(1 for i in range(len(s) - 1) if s[i] * s[i + 1] < 0)
    return changes(lo) - changes(hi)


def imul(a, b):
    ps = [x * y for x in a for y in b]
    return min(ps), max(ps)


def inv(a):
    need(a != (0, 0), UNDEFINED)
    if a[0] <= 0 <= a[1]:
        raise Unsure()
    return 1 / a[1], 1 / a[0]


class Point:
    """Values of the variables: rationals exactly, algebraic numbers as refinable isolating intervals; the
    number and formula trees evaluated there as intervals ``(lo, hi)`` with rational ends narrower than
    ``2**-prec`` (``lo == hi`` when exact)."""

    def __init__(self, values):
        need(isinstance(values, dict), "a point is {var: value}")
        self.exact, self.alg = {}, {}
        for k, v in values.items():
            if not isinstance(v, dict):
                self.exact[k] = number(v)
                continue
            need(set(v) == {"root_of", "interval"} and len(v["interval"]) == 2, "algebraic: root_of, interval")
            p, lo, hi = poly(v["root_of"]), number(v["interval"][0]), number(v["interval"][1])
            need(len(pvars(p)) == 1, "root_of must be a polynomial in one variable")
            x = pvars(p).pop()  # the coefficients, lowest degree first
            p = [p.get(((x, i),) if i else (), Fraction(0)) for i in range(max(dict(m).get(x, 0) for m in p) + 1)]
            need(lo < hi and uv(p, lo) != 0 and uv(p, hi) != 0, "the interval must be lo < hi, no root at an end")
            need(sturm_count(p, lo, hi) == 1, f"the interval of {k} does not isolate one root")
            need(uv(p, lo) * uv(p, hi) < 0, f"the polynomial of {k} must change sign over its interval")
            self.alg[k] = [p, lo, hi]

    def refine(self, prec):
        """Narrow the algebraic values to width ``2**-prec`` (bisection, keeping the sign change)."""
        self.prec, self.env = prec, {k: (v, v) for k, v in self.exact.items()}
        for k, a in self.alg.items():
            p, lo, hi = a
            while hi - lo > Fraction(1, 2 ** prec):
                mid = (lo + hi) / 2
                s = uv(p, mid)
                if s == 0:
                    lo = hi = mid
                elif (s > 0) == (uv(p, hi) > 0):
                    hi = mid
                else:
                    lo = mid
            a[1], a[2] = lo, hi
            self.env[k] = (lo, hi)

    def ev(self, t):
        """The interval of a number tree."""
        k = t[0]
        if k == "n":
            return t[1], t[1]
        if k == "v":
            need(t[1] in self.env, f"the point gives no value for {t[1]!r}")
            return self.env[t[1]]
        if k == "neg":
            lo, hi = self.ev(t[1])
            return -hi, -lo
        if k in ("+", "-", "*", "/"):
            a, b = self.ev(t[1]), self.ev(t[2])
            if k in ("+", "-"):
                return (a[0] + b[0], a[1] + b[1]) if k == "+" else (a[0] - b[1], a[1] - b[0])
            return imul(a, inv(b) if k == "/" else b)
        if k == "**":
            x = const(t[2])
            if x is None:  # c**x, c a positive constant: x must be rational at the point
                lo, hi = self.ev(t[2])
                need(lo == hi and abs(lo.numerator) <= LIMITS["exponent"], "irrational exponent at a point")
                x, b = lo, (const(t[1]), const(t[1]))
            else:
                b = self.ev(t[1])
            need(abs(x.numerator) <= LIMITS["exponent"] or b[0] == b[1], "exponent too large")
            b, r = (self.root(b, x.denominator) if x.denominator > 1 else b), (Fraction(1), Fraction(1))
            for _ in range(abs(x.numerator)):
                r = imul(r, b)
            return inv(r) if x < 0 else r
        if k in ("sqrt", "root"):
            return self.root(self.ev(t[1]), 2 if k == "sqrt" else int(const(t[2])))
        if k == "Abs":
            lo, hi = self.ev(t[1])
            return max(lo, -hi, 0), max(-lo, hi)
        if k in ("Min", "Max"):
            vs, f = [self.ev(a) for a in t[1:]], (min if k == "Min" else max)
            return f(v[0] for v in vs), f(v[1] for v in vs)
        if k == "diff":  # the derivative, a rational function, evaluated as a tree of its terms
            n, fs = rat(t, Aux(), State([], set()))
            return self.ev(("/", self.tree(n), self.tree(expand(fs))))
        raise Reject(f"cannot evaluate {k}")

    @staticmethod
    def tree(p):
        powers = {m: [("**", ("v", v), ("n", Fraction(e))) for v, e in m] for m in p}
        return balanced("+", [ZERO] + [balanced("*", [("n", c), *powers[m]]) for m, c in p.items()])

    def root(self, iv, k):
        lo, hi = iv
        need(hi >= 0, UNDEFINED)
        if lo < 0:
            raise Unsure()
        a, b = iroot(lo.numerator, k), iroot(lo.denominator, k)
        if lo == hi and a ** k == lo.numerator and b ** k == lo.denominator:
            return Fraction(a, b), Fraction(a, b)
        s = 2 ** self.prec
        return Fraction(iroot(math.floor(lo * s ** k), k), s), Fraction(iroot(math.ceil(hi * s ** k), k) + 1, s)

    def truth(self, t):
        """True / False of a formula in negation normal form, or :class:`Unsure`."""
        k = t[0]
        if k in ("T", "F"):
            return k == "T"
        if k in ("And", "Or"):  # decided by one false conjunct / true disjunct, even if others are unsure
            vals, unsure = [], False
            for a in t[1:]:
                try:
                    vals.append(self.truth(a))
                except Unsure:
                    unsure = True
            if (k == "Or") in vals:
                return k == "Or"
            if unsure:
                raise Unsure()
            return k == "And"
        lo, hi = self.ev(("-", t[1], t[2]))
        holds = SIGNS[k]
        if holds(lo) != holds(hi) or (k in ("Eq", "Ne") and lo < 0 < hi):
            raise Unsure()
        return holds(lo)


def at_point(values, cons, conds, form, want):
    """Check that the point counts (every constraint and definedness condition holds) and that the
    formula has truth value ``want`` there (``None``: only that it counts)."""
    point = Point(values)
    for prec in (64, 256, 1024, 4096):
        point.refine(prec)
        try:
            for t in conds + cons:
                need(point.truth(nnf(t)), "the point is not in the domain (or the formula is undefined there)")
            need(want is None or point.truth(nnf(form)) == want, f"the formula is not {want} at the point")
            return
        except Unsure:
            continue
    raise Reject("cannot decide the point's truth values exactly")


# --- certificates ------------------------------------------------------------------------------------------

def reduce_claim(text, lemmas=None, negate=False):
    """The claim as cases of facts: ``(cons, conds, form, cases)``; each case ``(aux, state, lemmas)`` with the
    initial facts (for each hypothesis in order — case facts, constraints, definedness conditions, the
    negated formula — the facts of the auxiliaries it introduces, then its own) and the lemma instances:
    ``(hypothesis, formula)`` of each used claim over its own definitions, its free variables read as this
    claim's variables (or this claim's definitions of the same names)."""
    cons, conds, form, env = resolve(text["formula"], text["domain"], text.get("kind", "forall"))
    goal, inst = nnf(form, not negate), []
    for _, v in sorted((lemmas or {}).items()):
        lc, ld, lf, _ = resolve(v["formula"], v["domain"], v.get("kind", "forall"))
        inst += [subst(("And", ("T",), *(nnf(c) for c in lc + ld)), env), subst(nnf(lf), env)]
    mine = {n for t in cons + conds + [goal] for n in walk(t)}
    for n in (n for t in inst for n in walk(t) if n[0] in ("Abs", "Min", "Max") and n not in mine):
        need(all(map(total, n[1:])), "a lemma's Abs/Min/Max of partial arguments (not in the claim) is not supported")
    nc, nd, out = len(cons), len(conds), []
    for cf, ts in split_cases(cons + conds + [goal] + inst):
        aux, state = Aux(), State([], set())
        for t in list(cf) + [nnf(c) for c in ts[:nc]] + ts[nc:nc + nd + 1]:
            state = state.add(t, aux)
        ls = ts[nc + nd + 1:]
        out.append((aux, state, {k: (ls[2 * i], ls[2 * i + 1]) for i, k in enumerate(sorted(lemmas or {}))}))
    return cons, conds, form, out


def check_forall(text, proof, lemmas, negate=False):
    """A proof that the formula holds at every point that counts (``negate``: that it fails at each)."""
    need(isinstance(proof, dict) and isinstance(proof.get("cases"), list), "proof needs cases")
    cons, conds, form, cases = reduce_claim(text, lemmas, negate)
    if not negate:
        need("nonempty" in proof, "a proof needs a domain point (nonempty), or the claim could be vacuous")
        at_point(proof["nonempty"], cons, conds, form, None)
    need(len(proof["cases"]) == len(cases), f"{len(cases)} case(s), {len(proof['cases'])} proof(s)")
    for (aux, state, lem), pr in zip(cases, proof["cases"]):
        prove(pr, state, aux, lem)


def entry_hash(entry) -> str:
    """SHA-256 of what the ledger entry claims: id, expected verdict, the texts of claim, correction, condition."""
    data = {"id": entry["id"], "expected": entry.get("expected"), "texts": sub_texts(entry)}
    return hashlib.sha256(json.dumps(data, sort_keys=True, ensure_ascii=True).encode()).hexdigest()


def sub_texts(entry):
    """The claim texts the ledger entry states: the claim, its correction, its condition (SCHEMA.md)."""
    base = {"formula": entry["formula"], "domain": list(entry["domain"]), "kind": entry.get("kind", "forall")}
    out = {"claim": base}
    if "correction" in entry:
        c = entry["correction"]
        out["correction"] = {"formula": c.get("formula", base["formula"]),
                             "domain": list(c.get("domain", base["domain"])), "kind": base["kind"]}
    if "condition" in entry:
        c = entry["condition"]
        out["condition"] = {"formula": c.get("formula", base["formula"]), "kind": base["kind"],
                            "domain": base["domain"] + [d for d in c.get("domain", []) if d not in base["domain"]]}
    return out


def check_certificate(cert, checked, ledger=None):
    """Check one certificate (a dict); ``checked``: id -> claim texts of lemma certificates already checked.
    Returns the claim texts; raises :class:`Reject` (also for any malformed part)."""
    try:
        return _check_certificate(cert, checked, ledger)
    except (RecursionError, MemoryError, ArithmeticError, ValueError, TypeError, KeyError, IndexError,
            AttributeError) as exc:  # Reject passes through
        raise Reject(f"malformed certificate ({type(exc).__name__}: {str(exc)[:80]})") from None


def _check_certificate(cert, checked, ledger):
    need(isinstance(cert, dict) and cert.get("format") == FORMAT and cert.get("version") == VERSION,
         f"not a {FORMAT} version {VERSION} file")
    claim = cert.get("claim")
    need(isinstance(claim, dict) and isinstance(claim.get("id"), str), "claim: {id, formula, domain, ...}")
    cid, verdict, kind = claim["id"], cert.get("verdict"), claim.get("kind", "forall")
    need(verdict in ("proved", "refuted", "erratum", "conditional"), f"unknown verdict {verdict!r}")
    texts = {"claim": {"formula": claim.get("formula"), "domain": claim.get("domain"), "kind": kind}}
    for role in ("correction", "condition"):
        if role in cert:
            need(isinstance(cert[role], dict), f"{role} must be an object")
            texts[role] = {"formula": cert[role].get("formula"), "domain": cert[role].get("domain"), "kind": kind}
    if ledger is not None:
        entry = ledger.get(cid)
        need(entry is not None, "no claim with this id in the ledger")
        need(entry.get("expected") == verdict, f"the ledger expects {entry.get('expected')}, not {verdict}")
        need(sub_texts(entry) == texts, "the claim's texts differ from the ledger's")
        need(claim.get("sha256") == entry_hash(entry), "the ledger entry changed (sha256 differs)")

    def used(section):
        ids = section.get("uses", [])
        need(isinstance(ids, list) and all(isinstance(u, str) for u in ids), "uses is a list of ids")
        for u in ids:
            need(u in checked, f"used claim {u!r} has no checked proof")
        return {u: checked[u] for u in ids}

    if verdict == "proved" and kind != "exists":
        check_forall(texts["claim"], cert.get("proof"), used(cert))
    elif verdict == "refuted" and kind == "exists":
        check_forall(texts["claim"], cert.get("proof"), used(cert), negate=True)
    else:
        need(verdict == "proved" or kind != "exists", "an exists claim is proved or refuted")
        point = "witness" if verdict == "proved" else "counterexample"
        need(point in cert, "an exists claim is proved by a witness" if verdict == "proved"
             else "a refutation needs a counterexample")
        cons, conds, form, _ = resolve(texts["claim"]["formula"], texts["claim"]["domain"], kind)
        at_point(cert[point], cons, conds, form, verdict == "proved")
        role = {"erratum": "correction", "conditional": "condition"}.get(verdict)
        if role:
            need(role in texts, f"an {verdict} needs its {role}")
            check_forall(texts[role], cert[role].get("proof"), used(cert[role]))
    return texts["claim"]


def load_ledger(path):
    """Claim entries by id from a directory of ledger TOML files (or one file)."""
    import tomllib

    files = [path] if os.path.isfile(path) else sorted(os.path.join(path, f) for f in os.listdir(path)
                                                       if f.endswith(".toml"))
    out = {}
    for f in files:
        with open(f, "rb") as fh:
            out.update((e["id"], e) for e in tomllib.load(fh).get("claim", []))
    return out


def check_dir(path, ledger=None):
    """Check every ``*.json`` certificate in ``path``, lemmas first: ``{id: "checked" | "rejected: why"}``."""
    certs, out, texts, state = {}, {}, {}, {}
    for name in sorted(os.listdir(path)):
        if name.endswith(".json") and name != "index.json":  # index.json: the writer's list, not a proof
            cid = name[:-5]
            try:
                with open(os.path.join(path, name), encoding="utf-8") as fh:
                    certs[cid] = json.load(fh)
                need(isinstance(certs[cid], dict) and isinstance(certs[cid].get("claim"), dict)
                     and certs[cid]["claim"].get("id") == cid, "the file name must be the claim id + .json")
            except (OSError, ValueError, Reject) as exc:
                certs.pop(cid, None)
                out[cid] = f"rejected: {exc}"

    def visit(cid):
        if state.get(cid) == 1:
            out[cid] = "rejected: cyclic uses"
        if state.get(cid) or cid not in certs:
            return
        state[cid], c = 1, certs[cid]
        for sec in (c, c.get("correction"), c.get("condition")):
            for u in (sec.get("uses") if isinstance(sec, dict) and isinstance(sec.get("uses"), list) else []):
                if isinstance(u, str):
                    visit(u)
        try:
            t = check_certificate(c, texts, ledger)
            if c["verdict"] == "proved" and t["kind"] != "exists":
                texts[cid] = t
            out.setdefault(cid, "checked")
        except Reject as exc:
            out.setdefault(cid, f"rejected: {exc}")  # a claim found on a cycle of uses keeps that reason
        state[cid] = 2

    for cid in sorted(certs):
        visit(cid)
    return dict(sorted(out.items()))


def arguments(ap):
    ap.add_argument("dir", help="directory of <claim-id>.json certificates")
    ap.add_argument("--ledger", metavar="PATH", help="claims TOML directory or file: the certificates must "
                    "state these claims exactly (texts, verdict, sha256)")
    ap.add_argument("--complete", action="store_true", help="with --ledger: every decided claim needs a certificate")
    ap.add_argument("--json", action="store_true", help='print {"results": {id: result}, "ok": ...} as JSON')


def run(args) -> int:
    """Check, print one line per claim (a table on a terminal) and a summary; 0 iff all checked."""
    try:
        ledger = load_ledger(args.ledger) if args.ledger else None
        results = check_dir(args.dir, ledger)
    except (OSError, ValueError, KeyError) as exc:
        print(f"certify check: error: {exc}", file=sys.stderr)
        return 2
    if ledger is not None and args.complete:
        for cid, e in ledger.items():
            if e.get("expected") != "open" and cid not in results:
                results[cid] = "rejected: no certificate"
    ok = bool(results) and all(v == "checked" for v in results.values())
    if args.json:
        print(json.dumps({"results": results, "ok": ok}, indent=1))
        return 0 if ok else 1
    width = max((len(k) for k in results), default=5)
    tty = sys.stdout.isatty()
    if tty:
        print(f"{'claim':<{width}}  result\n{'-' * width}  {'-' * 6}")
    for cid, r in results.items():
        print(f"{cid:<{width}}  {r}" if tty else f"{cid}: {r}")
    n = sum(v == "checked" for v in results.values())
    print(f"{len(results)} certificates: {n} checked, {len(results) - n} rejected")
    return 0 if ok else 1


def main(argv=None) -> int:
    import argparse

    ap = argparse.ArgumentParser(prog="python -m certify.check", description=__doc__.split("\n\n")[0])
    arguments(ap)
    return run(ap.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
