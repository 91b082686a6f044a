"""Exact rational input: every number certify accepts becomes a python-flint ``fmpq``.

Accepted: ``int``, ``float`` (its exact binary value), ``fractions.Fraction``, ``decimal.Decimal``, ``fmpq``/``fmpz``,
numpy scalars (integer and floating types, ``longdouble`` included: each is taken at its exact binary value),
and strings: ``"3/7"``, ``"0.125"`` or ``"1e-3"`` (exact decimals), C99 hex floats ``"0x1.8p-3"``. Nothing is
rounded. Booleans, complex numbers, None and containers raise :class:`CurveTypeError`; NaN and infinities raise
:class:`InvalidCurveError`.
"""
from __future__ import annotations

import math
import numbers
import re
import reprlib
from fractions import Fraction

from flint import arb, fmpq, fmpz

from ..errors import CurveTypeError, InvalidCurveError

_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxstring, _REPR.maxother = 3, 40, 40


def short_repr(value) -> str:
    """A bounded repr for error messages (safe on huge or deeply nested values)."""
    return _REPR.repr(value)


def to_fmpq(value, what: str = "value") -> fmpq:
    """Return ``value`` as an exact ``fmpq``; raise :class:`InvalidCurveError` naming ``what`` otherwise
    (:class:`CurveTypeError`, also a TypeError, when ``value`` is not a number at all)."""
    if isinstance(value, fmpq):
        return value
    if isinstance(value, bool) or _is_numpy_bool(value):
        raise CurveTypeError(f"{what} must be a number, got the boolean {value!r}")
    if isinstance(value, (int, fmpz)):
        return fmpq(int(value))
    if isinstance(value, Fraction):
        return fmpq(value.numerator, value.denominator)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise InvalidCurveError(f"{what} must be finite, got {value!r}")
        return exact_float(value)
    if isinstance(value, str):
        return _parse_string(value, what)
    if isinstance(value, numbers.Integral):
        return fmpq(int(value))
    if isinstance(value, numbers.Rational):
        return fmpq(int(value.numerator), int(value.denominator))
    if isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real):
        raise CurveTypeError(f"{what} must be a number, got the complex {short_repr(value)} (not real)")
    ratio = getattr(value, "as_integer_ratio", None)
    if ratio is not None and isinstance(value, numbers.Number):
        # Decimal, numpy floating types (longdouble too): their exact value, never a rounded float
        try:
            p, q = ratio()
        except (ValueError, OverflowError):
            raise InvalidCurveError(f"{what} must be finite, got {short_repr(value)}") from None
        return fmpq(int(p), int(q))
    if isinstance(value, numbers.Real):
        return to_fmpq(float(value), what)
    raise CurveTypeError(f"{what} must be a number, got {type(value).__name__} {short_repr(value)}")


def _is_numpy_bool(value) -> bool:
    t = type(value)
    return t.__module__ == "numpy" and t.__name__ in ("bool", "bool_")


def _parse_string(text: str, what: str) -> fmpq:
    s = text.strip()
    low = s.lower()
    if low.lstrip("+-").startswith("0x"):
        frac = _parse_hex(low)
        if frac is None:
            raise InvalidCurveError(f"{what}: {text!r} is not a valid hex float")
        return fmpq(frac.numerator, frac.denominator)
    if any(word in low for word in ("nan", "inf")):
        raise InvalidCurveError(f"{what} must be finite, got {text!r}")
    exp = _EXP.search(low)
    if exp is not None and (len(exp.group(1)) > 12 or abs(int(exp.group(1))) > _MAX_EXP):
        # Fraction("1e999999999") would build 10**999999999 (hours, gigabytes)
        raise InvalidCurveError(f"{what}: the exponent of {text!r} is out of range (|e| <= {_MAX_EXP})")
    if len(s) > _SHORT:
        return _parse_long(s, text, what)
    try:
        frac = Fraction(s)
    except (ValueError, ZeroDivisionError):
        raise InvalidCurveError(f"{what}: {text!r} is not a number (use e.g. '3/7', '0.125' or '0x1.8p-3')") from None
    return fmpq(frac.numerator, frac.denominator)


#: the most digits a number written in decimal may have (the command line's limit too)
MAX_DIGITS = 100_000
_SHORT = 4000  # below Python's default limit of int/str conversion (4300 digits): Fraction reads these
_LONG_DECIMAL = re.compile(r"([+-]?)([0-9]*)(?:\.([0-9]*))?(?:e([+-]?[0-9]+))?")
_LONG_RATIO = re.compile(r"([+-]?[0-9]+)\s*/\s*([0-9]+)")  # as Fraction: no sign below


def parse_integer(digits: str, what: str = "value") -> int:
    """The integer written in decimal as ``digits`` (optional sign, digits only), exactly, up to
    :data:`MAX_DIGITS` digits, without Python's int/str digit limit (python-flint's fmpz reads it)."""
    body = digits.lstrip("+-")
    if len(body) > MAX_DIGITS:
        raise InvalidCurveError(f"{what}: a number has more than {MAX_DIGITS} digits, the limit of certify")
    if len(digits) <= _SHORT:
        return int(digits)
    value = fmpz(body)
    return int(-value if digits.startswith("-") else value)


def _parse_long(s: str, text: str, what: str) -> fmpq:
    """A number longer than :data:`_SHORT` characters: ``p/q`` or a decimal (``-123.45e-6``), exactly."""
    ratio = _LONG_RATIO.fullmatch(s)
    if ratio is not None:
        p, q = (parse_integer(g, what) for g in ratio.groups())
        if q == 0:
            raise InvalidCurveError(f"{what}: division by zero in {short_repr(text)}")
        return fmpq(p, q)
    m = _LONG_DECIMAL.fullmatch(s.lower())
    if m is None or not (m.group(2) or m.group(3)):
        raise InvalidCurveError(f"{what}: {short_repr(text)} is not a number (use e.g. '3/7', '0.125' or '0x1.8p-3')")
    sign, whole, frac, exp = m.group(1), m.group(2), m.group(3) or "", int(m.group(4) or 0)
    mantissa = parse_integer(sign + ((whole + frac).lstrip("0") or "0"), what)
    e = exp - len(frac)
    return fmpq(mantissa * 10 ** e) if e >= 0 else fmpq(mantissa, 10 ** -e)


_EXP = re.compile(r"e([+-]?[0-9_]+)$")
_MAX_EXP = 1_000_000
_HEX = re.compile(r"([+-]?)0x([0-9a-f]*)(?:\.([0-9a-f]*))?(?:p([+-]?[0-9]+))?")


def _parse_hex(low: str) -> Fraction | None:
    """The exact value of a C99 hex float (lower case, stripped), or None if malformed. Not rounded to a
    double: float.fromhex would round long mantissas and flush tiny values such as 0x1p-1100 to 0."""
    match = _HEX.fullmatch(low)
    if match is None:
        return None
    sign, whole, frac, exp = match.groups()
    frac = frac or ""
    if not whole and not frac:
        return None
    value = Fraction(int(whole + frac, 16), 16 ** len(frac))
    e = int(exp or 0)
    if abs(e) > 1_000_000:
        return None
    value = value * 2 ** e if e >= 0 else value / 2 ** -e
    return -value if sign == "-" else value


def exact_float(x: float) -> fmpq:
    """The exact value of a finite float."""
    p, q = x.as_integer_ratio()
    return fmpq(p, q)


def fmpq_to_fraction(q: fmpq) -> Fraction:
    return Fraction(int(q.p), int(q.q))


def exact_root(q: fmpq, n: int) -> fmpq | None:
    """The rational n-th root of ``q >= 0`` if it is rational, else None."""
    if q < 0:
        return None
    if n == 1 or q == 0:
        return q
    p, d = fmpz(q.p), fmpz(q.q)
    rp, rd = p.root(n), d.root(n)
    if rp ** n == p and rd ** n == d:
        return fmpq(rp, rd)
    return None


def arb_of(q: fmpq) -> arb:
    """An Arb ball containing the rational ``q`` (exact when q is dyadic), at the working precision."""
    return arb(q)
