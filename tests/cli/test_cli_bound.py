"""`certify bound CURVE.json [--json] [--prec BITS]`: the JSON contract, its intervals, and bad input."""
from __future__ import annotations

import json
import random
import subprocess
import sys
from fractions import Fraction

import mpmath
import pytest

import reference as R  # noqa: E402

from certify import RationalBezier, all_bounds, max_height  # noqa: E402
from certify.cli import main  # noqa: E402

TOP_KEYS = ["degree", "dimension", "m", "standard_weights", "distances", "max_height", "bounds"]
BOUND_KEYS = ["lane_riesenfeld", "wang_xu", "eq7", "eq12", "eq13", "eq14", "eq15", "eq16", "eq17", "eq18", "general_n", "optimal", "best"]


def _write(tmp_path, data, name="c.json"):
    p = tmp_path / name
    p.write_text(data if isinstance(data, str) else json.dumps(data))
    return str(p)


def _run(capsys, *argv):
    code = main(["bound", *argv])
    out, err = capsys.readouterr()
    return code, out, err


def _interval(pair):
    assert isinstance(pair, list) and len(pair) == 2 and all(isinstance(s, str) for s in pair), pair
    lo, hi = Fraction(pair[0]), Fraction(pair[1])  # decimal strings, exactly
    assert lo <= hi
    return lo, hi


def _check_ball(pair, ball):
    """The interval contains the whole ball (so the exact value the ball encloses)."""
    lo, hi = _interval(pair)
    assert lo <= R.frac(R.lower(ball)) and R.frac(R.upper(ball)) <= hi, (pair, ball)


def _check_value(pair, x):
    lo, hi = _interval(pair)
    with mpmath.workdps(R.DPS):
        tol = abs(x) * mpmath.mpf(10) ** -45 + mpmath.mpf(10) ** -55
        assert R.mpq(lo) - tol <= x <= R.mpq(hi) + tol, (pair, x)


def _num(x):
    """My own reading of the test data (hex floats here have <= 53 bits, so float.fromhex is exact)."""
    if isinstance(x, str) and x.lower().startswith("0x"):
        return Fraction(float.fromhex(x))
    return Fraction(x)


CURVES = [
    ([(0, 0), (1, 2), (3, 1), (4, 0)], [1, 2, 3, "1/2"]),
    ([(1, 0), (1, 1), (0, 1)], [1, "0x1.6a09e667f3bcdp-1", 1]),
    ([(0, 0, 0), (1, 2, 0), (2, 3, 1), (3, 1, 2), (4, 0, 0)], [1, 2, "1/2", 3, 1]),
    ([(0, 0), (1, 2), (3, 1), (4, 0)], None),  # polynomial: eq7
    ([(0, 0), (1, 2), (3, 1), (4, 0)], [1, "7/3", "7/3", 1]),  # m = 7/3: eq15 and eq16
    ([(0, 0), (5, 1)], [1, 3]),  # degree 1
    ([(0, 0), (1, 1), (2, -1), (3, 2), (4, 1), (5, 0)], [1, 2, 1, 2, 1, 2]),  # degree 5
    # weights spread 1e-6 .. 1e6 (the max of (11) used to come back infinite here)
    ([(0, 0), ("-3/7", "1/9"), ("22/5", "-7/8"), (1, 0)], ["1e-6", "5e5", "3e-4", "2e-6"]),
]


@pytest.mark.parametrize("pts,ws", CURVES)
def test_json_contract(tmp_path, capsys, pts, ws):
    data = {"points": [[str(c) if isinstance(c, Fraction) else c for c in p] for p in pts]}
    if ws is not None:
        data["weights"] = ws
    code, out, err = _run(capsys, _write(tmp_path, data), "--json")
    assert code == 0 and err == ""
    doc = json.loads(out)
    assert list(doc) == TOP_KEYS
    curve = RationalBezier(pts, ws)
    n = curve.degree
    assert doc["degree"] == n and doc["dimension"] == curve.dimension
    pts = [tuple(_num(c) for c in p) for p in pts]
    ws = [_num(w) for w in ws] if ws is not None else None
    ref = R.MP(pts, ws if ws is not None else [1] * (n + 1))
    # the bounds: keys exactly those that apply, each interval containing the API's ball and the
    # independent mpmath value of the formula
    api = all_bounds(curve, 128)
    expected = R.expected_keys(pts, ws if ws is not None else [1] * (n + 1)) - {"zhang_wang"}
    assert set(doc["bounds"]) == expected
    assert [k for k in BOUND_KEYS if k in doc["bounds"]] == list(doc["bounds"])  # documented order
    formulas = ref.bounds()
    for k, pair in doc["bounds"].items():
        _check_ball(pair, api[k])
        if k in formulas:
            _check_value(pair, formulas[k])
    _check_value(doc["bounds"]["optimal"], ref.optimal()) if n >= 2 else None
    # max height, standard weights, distances, m
    _check_ball(doc["max_height"], max_height(curve, 128).value)
    _check_value(doc["max_height"], ref.true_max())
    assert len(doc["standard_weights"]) == len(doc["distances"]) == n + 1
    for pair, x in zip(doc["standard_weights"], ref.ws):
        _check_value(pair, x)
    for pair, x in zip(doc["distances"], ref.d):
        _check_value(pair, x)
    assert doc["standard_weights"][0] == ["1", "1"] == doc["standard_weights"][-1]
    assert doc["distances"][0] == ["0", "0"] == doc["distances"][-1]
    if n >= 2:
        _check_value(doc["m"], ref.m)
    else:
        assert doc["m"] is None
    # every bound's upper end is at least the true max height's lower end
    mh_lo = _interval(doc["max_height"])[0]
    assert all(_interval(p)[1] >= mh_lo for p in doc["bounds"].values())


def test_json_random_curves(tmp_path, capsys):
    rng = random.Random(99)
    for i in range(12):
        pts, ws, fam = R.random_curve(rng, rng.choice((2, 3, 4)))
        data = {"points": [[str(c) for c in p] for p in pts], "weights": [str(w) for w in ws]}
        code, out, err = _run(capsys, _write(tmp_path, data, f"r{i}.json"), "--json", "--prec", "96")
        assert code == 0, err
        doc = json.loads(out)
        api = all_bounds(RationalBezier(pts, ws), 96)
        assert set(doc["bounds"]) == set(api) - {"zhang_wang"}
        for k, pair in doc["bounds"].items():
            _check_ball(pair, api[k])


@pytest.mark.parametrize("prec", ["16", "64", "300"])
def test_prec_flag(tmp_path, capsys, prec):
    path = _write(tmp_path, {"points": [[0, 0], [1, 2], [3, 1], [4, 0]], "weights": [1, 2, 3, "1/2"]})
    code, out, err = _run(capsys, path, "--json", "--prec", prec)
    assert code == 0 and err == ""
    doc = json.loads(out)
    lo, hi = _interval(doc["max_height"])
    ref = R.MP([(0, 0), (1, 2), (3, 1), (4, 0)], [1, 2, 3, Fraction(1, 2)]).true_max()
    _check_value(doc["max_height"], ref)
    assert hi - lo <= Fraction(2) ** -(int(prec) - 20) * hi + Fraction(1, 10**19)


def test_table_output(tmp_path, capsys):
    code, out, err = _run(capsys, _write(tmp_path, {"points": [[0, 0], [1, 2], [3, 1], [4, 0]], "weights": [1, 2, 3, "1/2"]}))
    assert code == 0 and err == ""
    for word in ("eq13", "eq14", "eq16", "optimal", "lane_riesenfeld", "max height"):
        assert word in out


BAD_FILES = [
    ("weight zero", {"points": [[0, 0], [1, 1], [2, 0]], "weights": [1, 0, 1]}, "weight 1 must be > 0"),
    ("weight negative", {"points": [[0, 0], [1, 1], [2, 0]], "weights": [1, -1, 1]}, "must be > 0"),
    ("NaN", '{"points": [[0, 0], [1, NaN], [2, 0]]}', "finite"),
    ("Infinity", '{"points": [[0, 0], [1, 1], [2, 0]], "weights": [1, Infinity, 1]}', "finite"),
    ("'nan' string", {"points": [[0, 0], [1, "nan"], [2, 0]]}, "finite"),
    ("one point", {"points": [[0, 0]]}, "at least 2"),
    ("ragged", {"points": [[0, 0], [1, 1, 1], [2, 0]]}, "mixed dimensions"),
    ("4-D", {"points": [[0, 0, 0, 0], [1, 1, 1, 1]]}, "2-D or 3-D"),
    ("1-D", {"points": [[0], [1]]}, "2-D or 3-D"),
    ("weights count", {"points": [[0, 0], [1, 1], [2, 0]], "weights": [1, 1]}, "2 weights given for 3"),
    ("non-numeric", {"points": [[0, 0], [1, "x"], [2, 0]]}, "not a number"),
    ("P0 == Pn", {"points": [[1, 1], [2, 3], [1, 1]]}, "P0 == Pn"),
    ("not JSON", "{nope", "not valid JSON"),
    ("not an object", "[1, 2]", "must be an object"),
    ("no points", {"weights": [1]}, "needs a 'points' list"),
]


@pytest.mark.parametrize("label,data,message", BAD_FILES, ids=[b[0] for b in BAD_FILES])
def test_bad_input_one_line_exit_2(tmp_path, capsys, label, data, message):
    code, out, err = _run(capsys, _write(tmp_path, data), "--json")
    assert code == 2
    assert out == ""
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], err
    assert lines[0].startswith("certify bound: error:")


def test_missing_file_and_bad_prec(tmp_path, capsys):
    code, out, err = _run(capsys, str(tmp_path / "nope.json"))
    assert code == 2 and len(err.strip().splitlines()) == 1 and "cannot read" in err and "Traceback" not in err
    path = _write(tmp_path, {"points": [[0, 0], [1, 1], [2, 0]]})
    code, out, err = _run(capsys, path, "--prec", "8")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "--prec" in err and "Traceback" not in err


def test_subprocess_entry_point(tmp_path):
    """The real command line, in a fresh interpreter: JSON on stdout, and bad input's single stderr line."""
    good = _write(tmp_path, {"points": [[0, 0], [1, 2], [2, 0]], "weights": [1, "1/2", 1]}, "good.json")
    bad = _write(tmp_path, {"points": [[0, 0], [1, 2], [2, 0]], "weights": [1, "nan", 1]}, "bad.json")
    cmd = [sys.executable, "-c", "import sys; from certify.cli import main; sys.exit(main())"]
    r = subprocess.run(cmd + ["bound", good, "--json"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert list(doc) == TOP_KEYS
    # eq (12) is the exact max: w1 d1 / (w1 + sqrt(w0 w2)) = (1/2)(2)/(3/2) = 2/3
    lo, hi = _interval(doc["bounds"]["eq12"])
    assert lo <= Fraction(2, 3) <= hi
    lo, hi = _interval(doc["max_height"])
    assert lo <= Fraction(2, 3) <= hi
    r = subprocess.run(cmd + ["bound", bad], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stdout == ""
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1 and "finite" in r.stderr


# ------------------------------------------------------------------------------------------------------
# the decimal intervals themselves
# ------------------------------------------------------------------------------------------------------
from hypothesis import given  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from certify.kernel.decimals import decimal_string, interval  # noqa: E402


@R.PROFILE
@given(st.fractions(), st.integers(1, 30), st.integers(-40, 40))
def test_property_decimal_strings_round_outward(q, digits, e):
    q = q * Fraction(10) ** e
    down, up = decimal_string(q, digits, up=False), decimal_string(q, digits, up=True)
    d, u = Fraction(down), Fraction(up)
    assert d <= q <= u
    if q != 0:
        assert u - d <= abs(q) * Fraction(10) ** (1 - digits) * 2
    else:
        assert down == up == "0"


@R.PROFILE
@given(st.fractions(-10**9, 10**9), st.integers(20, 300))
def test_property_interval_contains_ball(q, prec):
    from flint import arb, ctx

    with ctx.workprec(prec):
        ball = arb(R.q(q)).sqrt() if q >= 0 else arb(R.q(q)) / 3
        lo, hi = interval(ball)
        assert Fraction(lo) <= R.frac(R.lower(ball)) and R.frac(R.upper(ball)) <= Fraction(hi)


def test_huge_exponent_in_json_is_bad_input(tmp_path, capsys):
    code, out, err = _run(capsys, _write(tmp_path, '{"points": [[0, 0], [1, 1e999999999], [2, 0]]}'))
    assert code == 2 and "exponent" in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err
