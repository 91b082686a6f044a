"""certify.kernel.numbers.to_fmpq: every accepted number is exact; everything else raises InvalidCurveError."""
from __future__ import annotations

import math
from decimal import Decimal
from fractions import Fraction

import pytest
from flint import fmpq, fmpz
from hypothesis import given
from hypothesis import strategies as st

import reference as R  # noqa: E402

from certify import InvalidCurveError  # noqa: E402
from certify.kernel.numbers import exact_root, fmpq_to_fraction, to_fmpq  # noqa: E402


def test_float_taken_exactly():
    assert to_fmpq(0.1) == fmpq(3602879701896397, 36028797018963968)
    assert to_fmpq(0.1) != fmpq(1, 10)
    assert to_fmpq(-2.5) == fmpq(-5, 2)
    assert to_fmpq(5e-324) == fmpq(1, 2**1074)
    assert to_fmpq(1e300) == fmpq(int(1e300))


@pytest.mark.parametrize(
    "text,value",
    [
        ("3/7", Fraction(3, 7)),
        ("-3/7", Fraction(-3, 7)),
        (" 22/7 ", Fraction(22, 7)),
        ("0.125", Fraction(1, 8)),
        ("0.1", Fraction(1, 10)),  # a decimal string is exact, unlike the float 0.1
        ("1e-3", Fraction(1, 1000)),
        ("-1.5E2", Fraction(-150)),
        ("1e-400", Fraction(1, 10**400)),
        ("17", Fraction(17)),
        ("0x1.8p-3", Fraction(3, 16)),
        ("-0x1.8p-3", Fraction(-3, 16)),
        ("0X1P4", Fraction(16)),
        ("0x10", Fraction(16)),
        ("0x.8", Fraction(1, 2)),
        ("0x1.6a09e667f3bcdp-1", Fraction(float.fromhex("0x1.6a09e667f3bcdp-1"))),
        # beyond a double: not rounded, not flushed to zero
        ("0x1.00000000000000001p0", 1 + Fraction(1, 16**17)),
        ("0x1p-1100", Fraction(1, 2**1100)),
    ],
)
def test_strings_exact(text, value):
    got = to_fmpq(text)
    assert isinstance(got, fmpq)
    assert fmpq_to_fraction(got) == value


def test_other_exact_types():
    assert to_fmpq(Fraction(-22, 7)) == fmpq(-22, 7)
    assert to_fmpq(fmpq(5, 9)) == fmpq(5, 9)
    assert to_fmpq(fmpz(12)) == fmpq(12)
    assert to_fmpq(10**40 + 1) == fmpq(10**40 + 1)
    assert to_fmpq(Decimal("0.1")) == fmpq(1, 10)  # a Decimal is exact too
    assert to_fmpq(Decimal("-1.25E-30")) == fmpq(-125, 10**32)


@pytest.mark.parametrize(
    "bad,words",
    [
        (float("nan"), "finite"),
        (float("inf"), "finite"),
        (-float("inf"), "finite"),
        ("nan", "finite"),
        ("NaN", "finite"),
        ("inf", "finite"),
        ("-Infinity", "finite"),
        ("abc", "not a number"),
        ("", "not a number"),
        ("1/0", "not a number"),
        ("3/", "not a number"),
        ("0x", "hex"),
        ("0x1.8p", "hex"),
        ("0xg", "hex"),
        ("0x1p99999999999", "hex"),
        (None, "must be a number"),
        (True, "boolean"),
        ([1], "must be a number"),
        (Decimal("NaN"), "finite"),
        (Decimal("-Infinity"), "finite"),
        (1 + 2j, "must be a number"),
    ],
)
def test_bad_numbers(bad, words):
    with pytest.raises(InvalidCurveError, match=words) as info:
        to_fmpq(bad, "weight 2")
    assert isinstance(info.value, ValueError)
    assert "weight 2" in str(info.value)


@R.PROFILE
@given(st.floats(allow_nan=False, allow_infinity=False))
def test_property_float_exact(x):
    assert fmpq_to_fraction(to_fmpq(x)) == Fraction(x)
    assert fmpq_to_fraction(to_fmpq(x.hex())) == Fraction(x)
    assert fmpq_to_fraction(to_fmpq(repr(x))) == Fraction(repr(x))


@R.PROFILE
@given(st.fractions())
def test_property_fraction_strings(f):
    assert fmpq_to_fraction(to_fmpq(str(f))) == f
    assert fmpq_to_fraction(to_fmpq(f)) == f


@R.PROFILE
@given(st.integers(1, 10**6), st.integers(1, 10**6), st.integers(1, 5))
def test_property_exact_root(p, d, n):
    x = fmpq(p, d)
    assert exact_root(x**n, n) == x
    r = exact_root(x, n)
    expected = R.ratio_of_roots(x, n)
    assert (r is None) == (expected is None)
    if r is not None:
        assert r**n == x and fmpq_to_fraction(r) == expected
    assert exact_root(fmpq(-1), 3) is None
    assert exact_root(fmpq(0), n) == 0


def test_inf_word_check_does_not_hide_numbers():
    # decimal strings are exact; "inf"/"nan" substrings only reject non-numbers
    assert to_fmpq("2.5e0") == fmpq(5, 2)
    assert math.isclose(float(fmpq_to_fraction(to_fmpq("1e308"))), 1e308)


@pytest.mark.parametrize("text", ["1e999999999", "-2.5E-999999999", "1e" + "9" * 5000])
def test_huge_decimal_exponent_rejected_fast(text):
    """Fraction('1e999999999') would build 10**999999999 (hours); the exponent is refused instead."""
    with pytest.raises(InvalidCurveError, match="exponent"):
        to_fmpq(text, "coordinate 0")


def test_large_but_sane_exponents_exact():
    assert to_fmpq("1e1000") == fmpq(10**1000)
    assert to_fmpq("3e-1000") == fmpq(3, 10**1000)


# --- numbers longer than Python's int/str limit (4300 digits), exactly, without touching that limit ------------

def _exact(text: str):
    """Independently: Fraction of ``text`` with Python's digit limit lifted for the call."""
    import sys
    from fractions import Fraction

    old = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)
    try:
        return Fraction(text)
    finally:
        sys.set_int_max_str_digits(old)


@pytest.mark.parametrize("text", ["9" * 10_000, "-" + "7" * 5000, "+" + "3" * 4500 + "/" + "1" * 4400,
                                  "1." + "25" * 3000 + "e-7", "-" + "4" * 4100 + ".5", "." + "1" * 5000,
                                  "8" * 4001 + "e+12", "12/" + "9" * 4300])
def test_long_decimal_strings_are_read_exactly(text):
    import sys
    from certify.kernel.numbers import to_fmpq

    limit = sys.get_int_max_str_digits()
    q = to_fmpq(text)
    assert sys.get_int_max_str_digits() == limit  # nothing global is changed
    e = _exact(text)
    assert (q.p, q.q) == (e.numerator, e.denominator)


@pytest.mark.parametrize("text, message", [("9" * 100_001, "more than 100000 digits"), ("1" * 5000 + "x", "not a number"),
                                           ("1" * 5000 + "/0", "division by zero"), ("1_0" * 3000, "not a number"),
                                           ("." * 4500, "not a number"),
                                           ("12/-" + "9" * 4300, "not a number")])
def test_long_strings_that_are_not_numbers_or_too_long(text, message):
    from certify.kernel.numbers import to_fmpq

    with pytest.raises(InvalidCurveError, match=message):
        to_fmpq(text, "coordinate")


def test_a_json_file_with_a_10000_digit_integer(tmp_path):
    """Through the API (no command line lifting Python's limit): the JSON integer is read exactly."""
    from certify.io import read

    big = "9" * 10_000
    f = tmp_path / "big.json"
    f.write_text('{"points": [[0, 0], [' + big + ', -' + big + '], [2, 0]]}')
    curve = read(str(f)).curves[0]
    assert int(curve.points[1][0]) == _exact(big) and int(curve.points[1][1]) == -_exact(big)
    f.write_text('{"points": [[0, 0], [1' + "0" * 100_000 + ', 1], [2, 0]]}')
    with pytest.raises(InvalidCurveError, match="more than 100000 digits"):
        read(str(f))


def test_the_command_line_and_the_api_share_one_digit_limit():
    from certify.cli.output import MAX_DIGITS as CLI_LIMIT  # a constant of its own: the CLI starts without flint
    from certify.kernel.numbers import MAX_DIGITS

    assert CLI_LIMIT == MAX_DIGITS
