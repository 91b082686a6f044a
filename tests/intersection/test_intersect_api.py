"""Smoke and soundness tests of the intersector's API and CLI (the large suite lives in other files)."""
from __future__ import annotations

import json

import pytest
from flint import arb, ctx, fmpq

from certify import InvalidCurveError, RationalBezier, intersect
from certify.cli import main


def _contains(ball: arb, q) -> bool:
    """Exact enough: unique boxes are ~1e-38 wide, so compare at 256 bits."""
    with ctx.workprec(256):
        return bool(ball.contains(arb(fmpq(q))))


def test_lines_cross_at_rational_point():
    a = RationalBezier([[0, 0], [3, 3]])
    b = RationalBezier([[0, 2], [2, 0]])  # crosses a at (1, 1): t = 1/3, s = 1/2
    r = intersect(a, b)
    assert r.complete and not r.overlaps
    assert len(r.intersections) == 1
    x = r.intersections[0]
    assert x.status == "unique"
    assert _contains(x.t, fmpq(1, 3)) and _contains(x.s, fmpq(1, 2))
    assert _contains(x.point[0], 1) and _contains(x.point[1], 1)
    assert x.t.rad() < 1e-20


def test_disjoint_curves():
    a = RationalBezier([[0, 0], [1, 2], [2, 0]])
    b = RationalBezier([[0, 3], [1, 5], [2, 3]])
    r = intersect(a, b)
    assert r.complete and r.intersections == [] and r.overlaps == []


def test_shared_endpoint_is_exact_and_unique():
    a = RationalBezier([[0, 0], [1, 2], [2, 0]])
    b = RationalBezier([[2, 0], [3, 1], [4, -1]])  # a(1) = b(0), transversal
    r = intersect(a, b)
    assert len(r.intersections) == 1
    x = r.intersections[0]
    assert x.status == "unique"
    assert x.t.rad() == 0 and x.t == 1 and x.s.rad() == 0 and x.s == 0


def test_t_junction_interior_of_one_curve():
    a = RationalBezier([[0, 0], [4, 0]])
    b = RationalBezier([[1, 0], [1, 3], [2, 5]])  # b starts on the interior of a
    r = intersect(a, b)
    assert len(r.intersections) == 1
    x = r.intersections[0]
    assert x.status == "unique" and _contains(x.t, fmpq(1, 4)) and x.s == 0


def test_tangency_is_a_cluster_containing_the_point():
    a = RationalBezier([[0, 0], [1, 2], [2, 0]])  # top at (1, 1), t = 1/2
    b = RationalBezier([[0, 1], [2, 1]])
    r = intersect(a, b)
    assert r.complete and len(r.intersections) == 1
    x = r.intersections[0]
    assert x.status == "cluster" and _contains(x.t, fmpq(1, 2)) and _contains(x.s, fmpq(1, 2))


def test_rational_curve_quarter_circle():
    # quarter circle x^2 + y^2 = 1 (weights 1, 1/sqrt2 replaced by the exact rational form with w = 1, 1, 2)
    a = RationalBezier([[1, 0], [1, 1], [0, 1]], weights=[1, 1, 2])
    b = RationalBezier([[0, 0], [2, 2]])
    r = intersect(a, b)
    assert len(r.intersections) == 1 and r.intersections[0].status == "unique"
    x, y = r.intersections[0].point
    assert x.overlaps(y)


def test_overlap_found_exactly():
    a = RationalBezier([[0, 0], ["1/2", 1], [1, 0]])
    b = RationalBezier([["1/4", "3/8"], ["3/4", "7/8"], ["5/4", "-5/8"]])  # peer case 20
    r = intersect(a, b)
    assert len(r.overlaps) == 1
    o = r.overlaps[0]
    assert o.t.contains(arb(fmpq(1, 4))) and o.t.contains(1) and o.s.contains(0) and o.s.contains(arb(0.75))


@pytest.mark.parametrize("criterion", ["lane_riesenfeld", "wang_xu", "zhang_wang", "general_n", "optimal", "best"])
def test_every_criterion_gives_the_same_answer(criterion):
    a = RationalBezier([[0, 0], [1, 3], [2, -2], [3, 1]])
    b = RationalBezier([[0, 1], [3, 0]])
    r = intersect(a, b, criterion=criterion)
    assert r.stats["criterion"] == criterion
    assert [x.status for x in r.intersections] == ["unique"] * 3


def test_scale_invariance():
    base_a = [[0, 0], [1, 3], [2, -2], [3, 1]]
    base_b = [[0, 1], [3, 0]]
    ref = intersect(RationalBezier(base_a), RationalBezier(base_b))
    for k in (fmpq(1, 10 ** 6), fmpq(10 ** 6)):
        r = intersect(RationalBezier([[k * x, k * y] for x, y in base_a]),
                      RationalBezier([[k * x, k * y] for x, y in base_b]))
        assert [x.status for x in r.intersections] == [x.status for x in ref.intersections]
        for u, v in zip(r.intersections, ref.intersections):
            assert u.t.overlaps(v.t) and u.s.overlaps(v.s)


def test_bad_input():
    line = RationalBezier([[0, 0], [1, 1]])
    with pytest.raises(InvalidCurveError):
        intersect(line, RationalBezier([[0, 0, 0], [1, 1, 1]]))
    with pytest.raises(InvalidCurveError, match="known"):
        intersect(line, line, criterion="nope")
    with pytest.raises(InvalidCurveError):
        intersect(line, RationalBezier([[1, 1], [1, 1], [1, 1]]))
    with pytest.raises(InvalidCurveError):
        intersect(line, line, tol=0)


def test_cli_json_shape(tmp_path, capsys):
    pa, pb = tmp_path / "a.json", tmp_path / "b.json"
    pa.write_text(json.dumps({"points": [[0, 0], [3, 3]]}))
    pb.write_text(json.dumps({"control_points": [[0, 2], [2, 0]]}))
    assert main(["intersect", str(pa), str(pb), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) == {"intersections", "overlaps", "complete", "stats"}
    assert out["complete"] is True and out["overlaps"] == []
    (x,) = out["intersections"]
    assert set(x) == {"t", "s", "point", "status"} and x["status"] == "unique"
    lo, hi = x["t"]
    assert float(lo) <= 1 / 3 <= float(hi)
    assert len(x["point"]) == 2 and all(len(i) == 2 for i in x["point"])


def test_cli_bad_input_exit_2(tmp_path, capsys):
    pa = tmp_path / "a.json"
    pa.write_text(json.dumps({"points": [[0, 0, 0], [1, 1, 1]]}))
    assert main(["intersect", str(pa), str(pa)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "2-D" in err[0]


def test_closed_curve_is_valid():
    loop = RationalBezier([[0, 0], [2, 2], [-2, 2], [0, 0]])  # P0 == P3
    r = intersect(loop, RationalBezier([[-1, 1], [1, 1]]))
    assert r.complete and [x.status for x in r.intersections] == ["unique", "unique"]


def test_high_order_contact_is_one_small_cluster():
    # y = x^3 (as a cubic) against the x-axis: a triple contact at the origin, t = s = 1/2
    a = RationalBezier([[-1, -1], [fmpq(-1, 3), 1], [fmpq(1, 3), -1], [1, 1]])
    b = RationalBezier([[-1, 0], [1, 0]])
    tol = 2.0 ** -40
    r = intersect(a, b, tol=tol)
    assert len(r.intersections) == 1
    x = r.intersections[0]
    assert x.status == "cluster" and 2 * x.t.rad() <= tol and 2 * x.s.rad() <= tol
    assert _contains(x.t, fmpq(1, 2)) and _contains(x.s, fmpq(1, 2))
