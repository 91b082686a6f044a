"""The intersector on the 53 curve-curve fixtures of the `bezier` package (78 expected pairs).

Truth, twice over:
* the fixture itself: exact rationals where given, the exact root of the minimal polynomial where
  ``curve1_polys``/``curve2_polys`` are given, and a tolerance ball of radius 2^-40 around the double for
  values that are only "the double nearest to an irrational" (cases 50-53 and the hex curves; case 46's
  polynomials describe an idealised curve, so it is treated as doubles too, and its first pair, the ideal
  tangency, is not an intersection of the given data at all: it is checked against the oracle only);
* the exact oracle (certify.oracle), which also says which points are transversal.

Naming: the fixture's curve1_params (its ``s``) are our ``.t`` on curve1, curve2_params our ``.s``.
"""
from __future__ import annotations

import json

import pytest
from flint import arb, fmpq

from certify.oracle import intersect as oracle_intersect

from cli_runner import completed
from intersect_helpers import (
    check_result, expected_pairs, load_peer, truth_from_fixture, truth_from_oracle,
)

TOL = 2.0 ** -40

def _intersect():
    try:
        from certify.intersection import intersect
    except ImportError:
        pytest.skip("certify.intersect not available yet")
    return intersect


@pytest.fixture(scope="module")
def peer():
    return load_peer()


def _ids():
    return [c["id"] for c in load_peer()[1]]


@pytest.fixture(scope="module")
def results(peer):
    fn = _intersect()
    curves, cases = peer
    return {c["id"]: fn(curves[c["curve1"]], curves[c["curve2"]], tol=TOL) for c in cases}


@pytest.mark.parametrize("cid", _ids())
def test_fixture_against_oracle(peer, results, cid):
    curves, cases = peer
    case = next(c for c in cases if c["id"] == cid)
    o = oracle_intersect(curves[case["curve1"]], curves[case["curve2"]])
    assert o.complete
    fails = check_result(results[cid], truth_from_oracle(o), TOL, name=f"case {cid}")
    assert not fails, "\n".join(fails)


@pytest.mark.parametrize("cid", _ids())
def test_fixture_expected_values(peer, results, cid):
    """Each expected pair of the fixture lies in a box (or an overlap); unique boxes hold exactly one."""
    curves, cases = peer
    case = next(c for c in cases if c["id"] == cid)
    truth = truth_from_fixture(case)
    if cid == 46:
        truth.points = truth.points[1:]  # the idealised tangency: not a point of the given curves
    if cid == 20:
        truth.overlaps = [(fmpq(1, 4), fmpq(1), fmpq(0), fmpq(3, 4))]  # from the fixture's note
    fails = check_result(results[cid], truth, TOL, name=f"case {cid}", check_overlaps=False)
    if cid == 46:
        # the two crossings the ideal tangency split into are both inside the fixture's tolerance? No:
        # they are 1.4e-9 apart; unique boxes there each hold one oracle point, not a fixture point.
        fails = [f for f in fails if "FALSE unique" not in f]
    assert not fails, "\n".join(fails)


def test_counts(peer, results):
    """Every fixture has as many boxes as expected points, give or take clusters (tangencies may
    legitimately split into more than one cluster box); never fewer than the distinct expected points."""
    curves, cases = peer
    short = []
    for c in cases:
        r = results[c["id"]]
        n_exp = len(c["curve1_params"])
        if c["type"] == "coincident" and c["id"] == 20:
            continue
        if len(r.intersections) < n_exp:
            short.append((c["id"], n_exp, len(r.intersections)))
    assert not short


def test_coincident_case_20_is_an_overlap(results):
    r = results[20]
    assert r.overlaps, "case 20: curve1([1/4, 1]) == curve24([0, 3/4]) must be reported as an overlap"
    o = max(r.overlaps, key=lambda v: float(v.t.rad()))
    assert o.t.contains(arb(fmpq(1, 4))) and o.t.contains(1)
    assert o.s.contains(0) and o.s.contains(arb(fmpq(3, 4)))
    assert not any(b.status == "unique" for b in r.intersections)


@pytest.mark.parametrize("cid", [34, 35])
def test_endpoint_touch_only(results, cid):
    """Same algebraic curve, but the pieces only touch at curve1(1) = curve2(0): no overlap of positive
    length, a box at (1, 0) that is not `unique` (the contact is not transversal)."""
    r = results[cid]
    assert all(float(2 * o.t.rad()) <= TOL and float(2 * o.s.rad()) <= TOL for o in r.overlaps)
    boxes = [b for b in r.intersections if b.t.contains(1) and b.s.contains(0)]
    assert boxes or r.overlaps
    assert all(b.status != "unique" for b in boxes)


def test_case_33_self_crossing(peer, results):
    """Case 33: the supporting cubic crosses itself: a transversal crossing (unique allowed) at
    t = root of 9t^2 - 18t + 4, s = root of 9s^2 - 5, plus the touching endpoint (1, 0)."""
    r = results[33]
    exp = expected_pairs(next(c for c in peer[1] if c["id"] == 33))
    for et, es in exp:
        assert any(b.t.contains(et.ball()) and b.s.contains(es.ball()) for b in r.intersections)
    assert not any(float(2 * o.t.rad()) > TOL for o in r.overlaps)


def test_tangent_fixtures_never_unique(peer, results):
    """At a tangency (oracle: non-transversal) no box may be `unique`."""
    curves, cases = peer
    bad = []
    for c in cases:
        if c["type"] != "tangent":
            continue
        o = oracle_intersect(curves[c["curve1"]], curves[c["curve2"]])
        for p in o.points:
            if p.transversal:
                continue
            tb, sb = p.ball(200)
            for b in results[c["id"]].intersections:
                if b.status == "unique" and b.t.overlaps(tb) and b.s.overlaps(sb):
                    bad.append((c["id"], str(b.t), str(b.s)))
    assert not bad


def test_all_complete(results):
    assert [cid for cid, r in results.items() if not r.complete] == []


# -------------------------------------------------------------------------------------------------
# the CLI on a few fixtures (JSON output contract)
# -------------------------------------------------------------------------------------------------

def _write(tmp_path, name, data):
    p = tmp_path / name
    p.write_text(json.dumps(data))
    return p


def _cli(*args):
    return completed(["intersect", *map(str, args)])


@pytest.mark.parametrize("cid", [1, 10, 20, 34])
def test_cli_json(tmp_path, cid):
    _intersect()
    raw_curves = json.loads((__import__("intersect_helpers").PEER_DIR / "curves.json").read_text())
    case = next(c for c in load_peer()[1] if c["id"] == cid)
    a = _write(tmp_path, "a.json", raw_curves[case["curve1"]])
    b = _write(tmp_path, "b.json", raw_curves[case["curve2"]])
    r = _cli(a, b, "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert set(out) == {"intersections", "overlaps", "complete", "stats"}
    assert out["complete"] is True
    from fractions import Fraction

    def iv(x):
        assert isinstance(x, list) and len(x) == 2 and all(isinstance(v, str) for v in x)
        lo, hi = Fraction(x[0]), Fraction(x[1])
        assert lo <= hi
        return lo, hi

    boxes = []
    for it in out["intersections"]:
        assert set(it) == {"t", "s", "point", "status", "mid"} and it["status"] in ("unique", "cluster")
        assert set(it["mid"]) == {"t", "s", "point"}
        boxes.append((iv(it["t"]), iv(it["s"])))
        assert len(it["point"]) == 2 and all(iv(v) for v in it["point"])
    ovs = [(iv(o["t"]), iv(o["s"])) for o in out["overlaps"]]
    for et, es in expected_pairs(case):
        t_in = _ball_in(et)
        s_in = _ball_in(es)
        assert any(t_in(lo, hi) and s_in(slo, shi) for (lo, hi), (slo, shi) in boxes + ovs), (cid, float(et), float(es))


def _ball_in(e):
    """Predicate (lo, hi) -> bool: the expected value lies in [lo, hi] (exact values: the whole ball, at
    200 bits; double-only values: the tolerance ball meets [lo, hi])."""
    from fractions import Fraction

    from certify.kernel.balls import endpoints as arb_endpoints

    b = e.ball(200)
    blo, bhi = (Fraction(int(q.p), int(q.q)) for q in arb_endpoints(b))
    if e.exact:
        return lambda lo, hi: lo <= blo and bhi <= hi
    return lambda lo, hi: lo <= bhi and blo <= hi


def test_cli_errors(tmp_path):
    _intersect()
    good = _write(tmp_path, "g.json", {"points": [[0, 0], [1, 1]]})
    three = _write(tmp_path, "t.json", {"points": [[0, 0, 0], [1, 1, 1]]})
    bad = _write(tmp_path, "b.json", {"points": [[0, "x"], [1, 1]]})
    notjson = tmp_path / "n.json"
    notjson.write_text("{")
    for args in ((good, three), (good, bad), (good, notjson), (good, tmp_path / "missing.json")):
        r = _cli(*args)
        assert r.returncode == 2, (args, r.returncode, r.stdout, r.stderr)
        assert r.stderr.strip() and len(r.stderr.strip().splitlines()) == 1, r.stderr
    closed = _write(tmp_path, "c.json", {"points": [[0, 0], [1, 0], [1, 1], [0, 0]]})
    r = _cli(good, closed, "--json")
    assert r.returncode == 0, r.stderr


def test_cli_criterion_and_plot(tmp_path):
    _intersect()
    a = _write(tmp_path, "a.json", {"points": [[0, 0], ["1/2", 1], [1, 0]], "weights": [1, 2, 1]})
    b = _write(tmp_path, "b.json", {"points": [[0, "1/2"], [1, "1/2"]]})
    for name in ("lane_riesenfeld", "wang_xu", "zhang_wang", "general_n", "optimal", "best"):
        r = _cli(a, b, "--json", "--criterion", name)
        assert r.returncode == 0, r.stderr
        out = json.loads(r.stdout)
        assert out["stats"]["criterion"] == name and out["complete"] is True
        assert len(out["intersections"]) == 2
    r = _cli(a, b, "--criterion", "nope")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    png = tmp_path / "out.png"
    r = _cli(a, b, "--plot", png)
    assert r.returncode == 0, r.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
