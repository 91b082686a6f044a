"""Numeric literals and line ends in claim texts (issue 18, classes 1 and 2): every Python numeric literal form
gives its exact value or a clear refusal, wherever a number is read — formulas, domains, box, witness,
counterexample, compactify, correction and condition — and line ends ``\\n``, ``\\r\\n`` and a bare ``\\r``
(a line break for Python's tokenizer) never change which characters a literal is read from.

The expected values are computed here independently of the engine: from the parts a literal is generated
from, and by Python's own ``ast.literal_eval``.
"""
from __future__ import annotations

import ast
from fractions import Fraction

import pytest
import sympy
from hypothesis import given, settings, strategies as st

from certify.errors import InvalidClaimError
from certify.ledger import claim_from_dict, resolve, verify_claim
from certify.ledger.methods.bnb import bnb_prove
from certify.ledger.run.engine import Options
from certify.ledger.language.parsing import parse, parse_rational
from certify.ledger.language.resolved import parse_box
from certify.ledger.language.syntax import LIMITS

T01 = ["t >= 0", "t <= 1"]
LIMIT = LIMITS["literal_digits"]


def claim(formula, domain=T01, **kw):
    d = {"id": "lit", "where": "test", "statement": "s", "formula": formula, "domain": domain}
    d.update(kw)
    return claim_from_dict(d, "test", require_expected=False)


def verdict(formula, domain=T01, **kw) -> str:
    return verify_claim(claim(formula, domain, **kw), opts=Options(samples=40)).verdict


# --- the instances of the issue ----------------------------------------------------------------------------

def test_hexadecimal_literals_with_an_e_digit_are_integers():
    assert verdict("t*0x1e5 <= t") == "refuted"  # 485 t <= t fails at t = 1
    assert verdict("Eq(0xae, 174)") == "proved"
    assert parse("0xE5") == 229
    assert parse("0x1e5") == 485 and parse("0XAE") == 174 and parse("0xe") == 14 and parse("0x_E_5") == 229


def test_a_bare_carriage_return_does_not_shift_the_literals():
    # Python reads 2 / 9 (the "# 8" is a comment); t(1 - t) <= 2/9 fails at t = 1/2
    assert parse("(t*(1 - t) <= 2\r/ 9\n# 8\n)").rhs == sympy.Rational(2, 9)
    assert verdict("(t*(1 - t) <= 2\r/ 9\n# 8\n)") == "refuted"


LINE_END_CASES = [
    ("(1\r+ 2)", 3), ("(1\r\n+ 2)", 3), ("(1\n+ 2)", 3), ("(10 # 7\r+ 2)", 12), ("(10 # 7\r\n+ 2\r)", 12),
    ("(\r3\r/\r4\r)", Fraction(3, 4)), ("(1.5\r\n+ 2.25\r+ 3e1)", Fraction(135, 4)),
    ("(\r\r\n0x1e5 # 1\r- 0xE5\n)", 256), ("\r\n7\r", 7), ("(1 +\r\r\r2)", 3), ("(2 # 0x1e5\r\n* 0b11)", 6),
]

LITERAL_CASES = [
    ("0x1e5", 485), ("0xE5", 229), ("0XAE", 174), ("0xe", 14), ("0x_E_5", 229), ("0o17", 15), ("0O17", 15),
    ("0b101", 5), ("0B1_0", 2), ("0x_1f", 31), ("1_000", 1000), ("0_0", 0), ("00", 0), ("0", 0), ("1.", 1),
    (".5", Fraction(1, 2)), ("09.5", Fraction(19, 2)), ("1E+5", 100000), ("1e-3", Fraction(1, 1000)),
    ("1_0.0_1e1_0", 100100000000), ("0e0", 0), ("1.e2", 100), (".5e-3", Fraction(1, 2000)),
    ("2.97", Fraction(297, 100)), ("0.1", Fraction(1, 10)),
]

REFUSED_CASES = [
    ("1j", "imaginary"), ("2.5J", "imaginary"), ("1e5j", "imaginary"), ("t <= 0xaj", "cannot parse"),
    ("0x" + "a" * 200, "too large"), ("0x" + "f" * 101, "too large"), ("0b" + "1" * 101, "too large"),
    ("0o" + "7" * 101, "too large"), ("0" * 101, "too large"), ("0x" + "0" * 101, "too large"),
    ("1" * 101, "too large"), ("1e101", "too large"), ("1e-101", "too large"), ("0." + "0" * 100 + "1", "too large"),
]


def _rational(value) -> sympy.Rational:
    value = Fraction(value)
    return sympy.Rational(value.numerator, value.denominator)


def _reads(text):
    try:
        return parse(text)
    except Exception as exc:  # noqa: BLE001 (a crash is a wrong reading too)
        return exc


def test_line_end_placements_that_used_to_shift_or_crash():
    wrong = [(text, _reads(text)) for text, value in LINE_END_CASES if _reads(text) != _rational(value)]
    assert not wrong, wrong


def test_every_literal_form_is_exact():
    for text, value in LITERAL_CASES:  # the table agrees with Python's own reading
        assert ast.literal_eval(text) == value or float(Fraction(value)) == ast.literal_eval(text), text
    wrong = [(text, _reads(text)) for text, value in LITERAL_CASES if _reads(text) != _rational(value)]
    assert not wrong, wrong


def test_imaginary_and_oversized_literals_are_refused_clearly():
    for text, message in REFUSED_CASES:
        got = _reads(text)
        assert isinstance(got, InvalidClaimError), (text, got)
        assert message in str(got) and "\n" not in str(got), (text, got)


def test_literals_at_the_limit_are_accepted():
    assert parse("0x" + "f" * LIMIT) == 16 ** LIMIT - 1
    assert parse("0b" + "1" * LIMIT) == 2 ** LIMIT - 1
    assert parse("1e100") == 10 ** 100 and parse("1e-100") == sympy.Rational(1, 10 ** 100)


# --- every field where a number is read --------------------------------------------------------------------

def test_box_values_are_read_exactly():
    c = claim("t <= 1", box={"t": ["0", "0x1e5/485"]}, methods=["bnb"])
    assert parse_box(c) == {"t": (0, 1)}
    assert bnb_prove(resolve(c), 200, 2.0).scope == "domain"  # the box [0, 1] covers the domain


def test_box_values_must_be_exact():
    # a TOML float (1e-400 is 0.0, 0.1 is not 1/10) is not an exact value: refused as for witnesses
    for bad in (0.5, 1e-400, True):
        with pytest.raises(InvalidClaimError, match="box.t must be exact rationals"):
            claim("t <= 1", box={"t": [0, bad]}, methods=["bnb"])
    assert parse_box(claim("t <= 1", box={"t": [0, 1]}, methods=["bnb"])) == {"t": (0, 1)}


def test_witness_values_are_read_exactly():
    # 0x1e5 = 485 lies outside the domain: no witness (it used to be read as 1, a witness)
    c = claim("Eq(t, 1)", ["t >= 0", "t <= 2"], kind="exists", witness={"t": "0x1e5"})
    r = verify_claim(c, opts=Options(samples=0))
    (m,) = r.methods
    assert m.details["witness"] == {"t": "485"} and m.status == "undecided" and r.verdict == "open"
    c = claim("Eq(t, 485)", ["t >= 0"], kind="exists", witness={"t": "0x1e5"})
    assert verify_claim(c, opts=Options(samples=0)).verdict == "proved"


def test_algebraic_witness_interval_is_read_exactly():
    c = claim("Eq(x**2, 2)", ["x > 0"], kind="exists",
              witness={"x": {"root_of": "x**2 - 0x2", "interval": ["0xe/0xa", "0x1e/0x14"]}})
    assert verify_claim(c, opts=Options(samples=0)).verdict == "proved"


def test_counterexample_values_are_read_exactly():
    r = verify_claim(claim("t <= 228", ["t >= 0"], counterexample={"t": "0xE5"}), opts=Options(samples=0))
    assert r.verdict == "refuted" and r.decided_by == "counterexample" and r.counterexample == {"t": "229"}


def test_compactify_maps_are_read_exactly():
    c = claim("w/(1 + w) <= 1", ["w >= 0"], box={"x": ["0", "1"]}, compactify={"w": "0xe*x/(1 - x)"},
              methods=["bnb"], variables=["w", "x"])
    r = bnb_prove(resolve(c), 2000, 3.0)
    assert r.status == "proved" and r.scope == "domain", r.details


def test_correction_values_are_read_exactly():
    # the correction t*0x1e5 <= t (485 t <= t) is false on [0, 1]: no erratum
    r = verify_claim(claim("t*0xe5 <= t", correction={"formula": "t*0x1e5 <= t"}), opts=Options(samples=40))
    assert r.verdict == "refuted" and r.correction.verdict != "proved"
    r = verify_claim(claim("t*0xe5 <= t", correction={"formula": "t <= 0x1e5*t"}), opts=Options(samples=40))
    assert r.verdict == "erratum"


def test_condition_values_are_read_exactly():
    # under t*0x1e5 <= 1 (t <= 1/485), t <= 1/2 holds
    r = verify_claim(claim("t <= 1/2", condition={"domain": ["t*0x1e5 <= 1"]}), opts=Options(samples=40))
    assert r.verdict == "conditional" and r.condition.verdict == "proved"


def test_rational_fields_take_every_literal_form():
    assert parse_rational("0x1e5", "w") == 485 and parse_rational("0b11/0o7", "w") == sympy.Rational(3, 7)
    assert parse_rational("1_0.5", "w") == sympy.Rational(21, 2)


# --- property: every literal form, against Python's own reading ---------------------------------------------

def _underscores(draw, digits: str) -> str:
    """``digits`` with single underscores between some of them."""
    out = digits[0]
    for ch in digits[1:]:
        out += ("_" if draw(st.booleans()) and draw(st.booleans()) else "") + ch
    return out


_DIGITS = {2: "01", 8: "01234567", 10: "0123456789", 16: "0123456789abcdef"}


@st.composite
def integer_literals(draw):
    """``(text, exact value, number of digits)`` of an integer literal in base 2, 8, 10 or 16."""
    base = draw(st.sampled_from([2, 8, 10, 16]))
    n = draw(st.one_of(st.integers(0, 10 ** 6), st.integers(0, 16 ** 110)))
    digits = ""
    k = n
    while k:
        digits = _DIGITS[base][k % base] + digits
        k //= base
    digits = digits or "0"
    if base != 10 or n == 0:
        digits = "0" * draw(st.integers(0, 3)) + digits  # leading zeros: "0x00ff", "0_0", "000"
    if base == 16:
        digits = "".join(c.upper() if draw(st.booleans()) else c for c in digits)
    body = _underscores(draw, digits)
    if base == 10:
        return body, n, len(digits)
    prefix = {2: "0b", 8: "0o", 16: "0x"}[base]
    prefix = prefix.upper() if draw(st.booleans()) else prefix
    return prefix + ("_" if draw(st.booleans()) and draw(st.booleans()) else "") + body, n, len(digits)


@st.composite
def decimal_literals(draw, long: int = 60, exp_long: int = 4):
    """``(text, exact value, number of digits, exponent)`` of a float literal: ``1.5``, ``1.``, ``.5``,
    ``1e5``, ``1.5E-3``, leading zeros, underscores."""
    def digit_string(lo, hi):
        return draw(st.one_of(st.text("0123456789", min_size=lo, max_size=min(hi, 4)),
                              st.text("0123456789", min_size=lo, max_size=hi)))

    whole = digit_string(0, long)
    frac = digit_string(0 if whole else 1, long)
    dot = draw(st.booleans()) or not whole
    exp_digits = draw(st.one_of(st.none(), st.text("0123456789", min_size=1, max_size=exp_long)))
    if not dot and exp_digits is None:
        exp_digits = "0"
    if not dot:
        frac = ""
    text = _underscores(draw, whole) if whole else ""
    if dot:
        text += "." + (_underscores(draw, frac) if frac else "")
    exponent = 0
    if exp_digits is not None:
        sign = draw(st.sampled_from(["", "+", "-"]))
        exponent = int(exp_digits) * (-1 if sign == "-" else 1)
        text += draw(st.sampled_from("eE")) + sign + _underscores(draw, exp_digits)
    value = Fraction(int(whole + frac or "0"), 10 ** len(frac)) * Fraction(10) ** exponent
    return text, value, len(whole) + len(frac) + len(exp_digits or ""), exponent


@st.composite
def literals(draw):
    """``(text, exact value, number of digits, decimal exponent)`` of any real literal form."""
    return draw(st.one_of(integer_literals().map(lambda x: (*x, 0)), decimal_literals()))


@settings(max_examples=800, deadline=None)
@given(literals())
def test_every_literal_form_agrees_with_python(lit):
    text, value, digits, exponent = lit
    try:
        rounded = float(value)
    except OverflowError:
        rounded = float("inf")
    python = ast.literal_eval(text)
    assert python == value if isinstance(python, int) else python == rounded  # the text means value for Python
    refused = digits > LIMIT or abs(exponent) > LIMIT
    for form, sign in ((text, 1), (f"-{text}", -1), (f"(\r{text}\r\n)", 1)):
        if refused:
            with pytest.raises(InvalidClaimError, match="too large"):
                parse(form)
        else:
            assert parse(form) == sign * _rational(value), form
    if not refused:
        assert parse_rational(text, "box") == _rational(value)
        assert parse(f"t*{text} - {text}*t") == 0


@settings(max_examples=100, deadline=None)
@given(st.one_of(integer_literals().map(lambda x: x[0]).filter(lambda x: not x[1:2].isalpha()),
                 decimal_literals().map(lambda x: x[0])),
       st.sampled_from("jJ"))
def test_imaginary_literals_are_refused(text, j):
    assert isinstance(ast.literal_eval(text + j), complex)
    with pytest.raises(InvalidClaimError, match="imaginary|too large"):
        parse(f"t <= {text}{j}")


# --- property: line ends and comments anywhere inside a formula ---------------------------------------------

LINE_ENDS = ["\n", "\r", "\r\n"]
small_literals = st.one_of(integer_literals().filter(lambda x: x[2] <= 30), decimal_literals(12, 1).map(lambda x: x[:3]))


@st.composite
def gaps(draw):
    """Blanks, line ends and comments (full of digits) between two tokens, inside parentheses."""
    parts = []
    for _ in range(draw(st.integers(0, 3))):
        kind = draw(st.sampled_from(["blank", "end", "comment"]))
        if kind == "blank":
            parts.append(draw(st.sampled_from([" ", "  ", "\t"])))
        elif kind == "end":
            parts.append(draw(st.sampled_from(LINE_ENDS)))
        else:
            bait = draw(st.sampled_from(["8", "0x1e5", "1.5e3", "99 / 7", "0b1"]))
            parts.append(f"# {bait}" + draw(st.sampled_from(LINE_ENDS)))
    return "".join(parts)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(["+", "-"]), small_literals), min_size=1, max_size=5), st.data())
def test_line_ends_and_comments_never_move_a_literal(terms, data):
    text = "(" + data.draw(gaps()) + "t"
    expected = sympy.Symbol("t", real=True)
    for op, (lit, value, _) in terms:
        text += data.draw(gaps()) + op + data.draw(gaps()) + lit + data.draw(gaps())
        v = sympy.Rational(Fraction(value).numerator, Fraction(value).denominator)
        expected = expected + v if op == "+" else expected - v
    text += ")"
    suffix = data.draw(st.sampled_from(["", "\r", "\n", "\r\n", " # 7", " # 7\r"]))
    # Python reads the generated literals, in order, from the text
    constants = sorted((n for n in ast.walk(ast.parse(text + suffix, mode="eval")) if isinstance(n, ast.Constant)),
                       key=lambda n: (n.lineno, n.col_offset))
    assert [n.value for n in constants] == [ast.literal_eval(lit) for _, (lit, _, _) in terms], repr(text)
    assert sympy.expand(parse(text + suffix) - expected) == 0, repr(text + suffix)
    formula = resolve(claim(text + " <= x0" + suffix, ["t >= 0", "t <= 1", "x0 >= 0"])).formula
    assert sympy.expand(formula.lhs - formula.rhs - expected + sympy.Symbol("x0", real=True)) == 0
