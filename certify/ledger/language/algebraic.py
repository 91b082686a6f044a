"""Real algebraic numbers: exact counterexamples and witnesses at irrational points.

An :class:`AlgebraicReal` is the ``index``-th real root (increasing order) of an irreducible integer
polynomial of degree >= 2 — Z3 returns such values for claims that fail only at irrational points
(``(x**2 - 2)**2 > 0`` fails at ``x = sqrt(2)`` only).  Its enclosures are python-flint's certified root
isolation (``fmpz_poly.complex_roots``) at any precision.

:func:`sign_at` decides the sign of an expression at a point whose coordinates are rationals or
algebraic numbers: by Arb evaluation on ever tighter enclosures (a sign is never read off an enclosure that
contains 0), and, when the value may be 0, by an exact proof — the minimal polynomial of the value
(SymPy ``minimal_polynomial``) is ``X`` exactly when the value is 0.

JSON form (SCHEMA.md): ``{"root_of": "x**2 - 2", "interval": ["1.41421", "1.41422"]}``, the interval
containing exactly this one root of the polynomial.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import flint
import sympy
from flint import arb, fmpq

from ...errors import InvalidClaimError
from .arbeval import compile_expr, precision
from .budget import within_budget

_X = sympy.Dummy("X")
REFINE_BITS = (64, 128, 256, 512)
EXTRA_BITS = (1024, 2048, 4096)  # after the value is proved non-zero
MINPOLY_OPS = 300  # largest expression (SymPy count_ops) given to minimal_polynomial


@dataclass(frozen=True)
class AlgebraicReal:
    """The ``index``-th real root of the irreducible primitive polynomial with integer coefficients
    ``coeffs`` (highest degree first)."""

    coeffs: tuple[int, ...]
    index: int

    @staticmethod
    def root(coeffs, index: int) -> "sympy.Rational | AlgebraicReal":
        """The ``index``-th real root (0-based, increasing) of the integer polynomial ``coeffs`` (highest
        degree first; need not be irreducible): a Rational when it is rational."""
        poly = sympy.Poly([int(c) for c in coeffs], _X)
        r = sympy.rootof(poly, index, radicals=False)
        if r.is_Rational:
            return r
        return AlgebraicReal(tuple(int(c) for c in r.poly.all_coeffs()), int(r.index))

    def rootof(self) -> sympy.Basic:
        """The SymPy ``CRootOf`` of this number (exact)."""
        return sympy.CRootOf(sympy.Poly(list(self.coeffs), _X), self.index, radicals=False)

    def ball(self, bits: int) -> arb:
        """A certified enclosure of the number at about ``bits`` bits (flint root isolation)."""
        with precision(bits):
            roots = flint.fmpz_poly(list(reversed(self.coeffs))).complex_roots()
            real = sorted((r.real for r, _ in roots if r.imag.is_zero()), key=lambda b: b.mid())
            return real[self.index]

    def bounds(self, digits: int) -> tuple[Fraction, Fraction]:
        """Decimal ``(lo, hi)`` with ``digits`` places, rounded outwards, enclosing the number."""
        b = self.ball(int(digits * 3.33) + 20)
        scale = 10 ** digits
        lo, hi = exact_value(b.lower()), exact_value(b.upper())
        return Fraction(math.floor(lo * scale), scale), Fraction(math.ceil(hi * scale), scale)

    def isolating(self) -> tuple[Fraction, Fraction]:
        """The shortest decimal interval (at least 5 places) that contains this root and no other root."""
        poly = sympy.Poly(list(self.coeffs), _X)
        for digits in range(5, 200):
            lo, hi = self.bounds(digits)
            if poly.count_roots(sympy.Rational(lo.numerator, lo.denominator),
                                sympy.Rational(hi.numerator, hi.denominator)) == 1:
                return lo, hi
        raise ArithmeticError("root not isolated at 200 digits")  # pragma: no cover (distinct roots)

    def polynomial_text(self, name: str) -> str:
        """The polynomial in the variable ``name``, e.g. ``"x**2 - 2"``."""
        return str(sympy.Poly(list(self.coeffs), _X).as_expr().subs(_X, sympy.Symbol(name)))

    def to_json(self, name: str) -> dict:
        """``{"root_of": "x**2 - 2", "interval": ["1.41421", "1.41422"]}``"""
        lo, hi = self.isolating()
        return {"root_of": self.polynomial_text(name), "interval": [_decimal(lo), _decimal(hi)]}

    def __str__(self) -> str:
        lo, hi = self.isolating()
        return f"root of {self.polynomial_text('x')} in [{_decimal(lo)}, {_decimal(hi)}]"


def exact_value(x: arb) -> Fraction:
    """The exact rational value of an exact ``arb`` (e.g. an endpoint of a ball)."""
    man, exp = (int(v) for v in x.mid().man_exp())
    return Fraction(man * 2 ** exp) if exp >= 0 else Fraction(man, 2 ** -exp)


def _decimal(q: Fraction) -> str:
    """A decimal string of a rational whose denominator divides a power of 10."""
    s = sympy.Rational(q.numerator, q.denominator)
    digits = 0
    while (s * 10 ** digits).q != 1:
        digits += 1
    text = f"{abs(q.numerator) * 10 ** digits // q.denominator:0{digits + 1}d}"
    body = text[:-digits] + "." + text[-digits:] if digits else text
    return ("-" if q < 0 else "") + body


def parse_value(value, where: str):
    """A point coordinate: ``"p/q"`` / int -> Rational, or ``{"root_of": ..., "interval": [lo, hi]}`` ->
    :class:`AlgebraicReal` (the interval must contain exactly one root of the polynomial)."""
    from .parsing import parse, parse_rational

    if not isinstance(value, dict):
        return parse_rational(value, where)
    if set(value) != {"root_of", "interval"} or not isinstance(value["interval"], (list, tuple)) \
            or len(value["interval"]) != 2:
        raise InvalidClaimError(f"{where}: an algebraic value is {{root_of = \"poly\", interval = [\"lo\", \"hi\"]}}")
    expr = parse(value["root_of"], f"{where}.root_of")
    syms = sorted(expr.free_symbols, key=lambda s: s.name)
    lo = parse_rational(value["interval"][0], f"{where}.interval[0]")
    hi = parse_rational(value["interval"][1], f"{where}.interval[1]")
    if len(syms) != 1 or not expr.is_polynomial(syms[0]) or not lo < hi:
        raise InvalidClaimError(f"{where}: root_of must be a polynomial in one variable, interval lo < hi")
    poly = sympy.Poly(expr, syms[0])
    if poly.degree() < 1 or not all(c.is_Rational for c in poly.all_coeffs()):
        raise InvalidClaimError(f"{where}: root_of must be a non-constant polynomial with rational coefficients")
    if poly.count_roots(lo, hi) != 1:
        raise InvalidClaimError(f"{where}: the interval does not contain exactly one root of {value['root_of']}")
    _, ints = poly.clear_denoms()
    below = ints.count_roots(None, lo) - (1 if ints.eval(lo) == 0 else 0)
    return AlgebraicReal.root(ints.all_coeffs(), below)


def value_to_json(name: str, value):
    """JSON of a coordinate: ``"p/q"`` or the algebraic form."""
    if isinstance(value, AlgebraicReal):
        return value.to_json(name)
    return str(sympy.Rational(value))


# --- signs at algebraic points ----------------------------------------------------------------------------

def _env(point: dict, bits: int) -> dict:
    return {name: (v.ball(bits) if isinstance(v, AlgebraicReal) else v) for name, v in point.items()}


def _certain_sign(v) -> int | None:
    if isinstance(v, fmpq):
        return (v > 0) - (v < 0)
    if v.is_nan() or not v.is_finite():
        return None
    if v > 0:
        return 1
    if v < 0:
        return -1
    return 0 if v.is_zero() else None


def _univariate_zero(expr: sympy.Basic, x: sympy.Symbol, a: AlgebraicReal) -> bool | None:
    """For ``expr`` rational in the one variable ``x = a``: zero iff the minimal polynomial of ``a`` divides
    the numerator (None if not rational, too large, or the denominator vanishes at ``a``)."""
    if not within_budget(expr):
        return None
    num, den = sympy.fraction(sympy.cancel(sympy.together(expr)))
    if not (num.is_polynomial(x) and den.is_polynomial(x)):
        return None
    minimal = sympy.Poly(list(a.coeffs), x, domain="QQ")
    if sympy.Poly(den, x, domain="QQ").rem(minimal).is_zero:
        return None
    return sympy.Poly(num, x, domain="QQ").rem(minimal).is_zero


def is_zero_exactly(expr: sympy.Basic, point: dict) -> bool | None:
    """Whether ``expr`` is exactly 0 at ``point`` (its minimal polynomial is ``X``); None if SymPy fails."""
    syms = list(expr.free_symbols)
    if len(syms) == 1 and isinstance(point[syms[0].name], AlgebraicReal):
        try:
            fast = _univariate_zero(expr, syms[0], point[syms[0].name])
        except (sympy.polys.polyerrors.PolynomialError, sympy.polys.polyerrors.CoercionFailed, TypeError, ValueError):
            fast = None  # e.g. irrational coefficients: the general route below
        if fast is not None:
            return fast
    if sympy.count_ops(expr) > MINPOLY_OPS or not within_budget(expr):
        return None  # too large for an exact proof: undecided
    sub = {}
    for sym in expr.free_symbols:
        v = point[sym.name]
        sub[sym] = v.rootof() if isinstance(v, AlgebraicReal) else sympy.Rational(int(v.p), int(v.q))
    try:
        value = expr.xreplace(sub)
        if value.is_Rational:
            return value == 0
        return sympy.minimal_polynomial(value, _X) == _X
    except (NotImplementedError, ValueError, TypeError, ZeroDivisionError, RecursionError,
            sympy.polys.polyerrors.PolynomialError):
        return None


def sign_at(expr: sympy.Basic, point: dict, fn=None) -> int | None:
    """Sign (-1, 0, 1) of ``expr`` at ``point`` (``{name: fmpq | AlgebraicReal}``), or None if undecided
    (e.g. undefined there).  ``fn`` is ``compile_expr(expr)`` when already compiled."""
    fn = fn or compile_expr(expr)
    s = _refined_sign(fn, point, REFINE_BITS)
    if s is not None:
        return s
    zero = is_zero_exactly(expr, point)
    if zero:
        return 0
    if zero is None:
        return None
    return _refined_sign(fn, point, EXTRA_BITS)


def _refined_sign(fn, point: dict, ladder) -> int | None:
    """The certain sign of ``fn`` at ``point`` at the first precision of ``ladder`` (bits) that decides it."""
    for bits in ladder:
        with precision(bits + 32):
            try:
                s = _certain_sign(fn(_env(point, bits)))
            except (ZeroDivisionError, ValueError, OverflowError):
                s = None
        if s is not None:
            return s
    return None


def sign_poly_at(poly: sympy.Poly, a: AlgebraicReal) -> int:
    """Exact sign of the univariate rational polynomial ``poly`` at ``a``: 0 iff the minimal polynomial of
    ``a`` divides it, otherwise read off an Arb enclosure refined until it excludes 0."""
    minimal = sympy.Poly(list(a.coeffs), *poly.gens)
    if poly.rem(minimal.set_domain(poly.domain)).is_zero:
        return 0
    coeffs = [fmpq(int(c.p), int(c.q)) for c in poly.all_coeffs()]
    bits = 64
    while True:  # terminates: the value is not 0
        with precision(bits + 32):
            b = a.ball(bits)
            acc = arb(0)
            for c in coeffs:
                acc = acc * b + c
            if acc > 0:
                return 1
            if acc < 0:
                return -1
        bits *= 2


def is_algebraic_point(point: dict) -> bool:
    """Whether some coordinate of ``point`` is irrational."""
    return any(isinstance(v, AlgebraicReal) for v in point.values())
