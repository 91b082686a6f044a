"""certify.arrange on SVG drawings (tests/data/arrange/, made for this project) read with certify.io.read_svg:
joins of subpaths, crossings against the exact oracle, a loop, tangencies."""
from __future__ import annotations

from pathlib import Path

import pytest
from flint import arb

import certify.io
from certify import arrange
from certify.oracle import intersect as oracle_intersect

read_svg = getattr(certify.io, "read_svg", None)
pytestmark = pytest.mark.skipif(read_svg is None, reason="certify.io.read_svg is not available")

DATA = Path(__file__).resolve().parents[1] / "data" / "arrange"


def _join_params(d, i, j):
    """(t, s) of the exact join points between curves i < j of the drawing."""
    out = []
    for a, b in d.joins():
        if (a, b) == (i, j):
            out.append((1, 0))
        elif (a, b) == (j, i):
            out.append((0, 1))
    return out


def check_against_oracle(d, res):
    curves = d.curves
    for i in range(len(curves)):
        for j in range(i + 1, len(curves)):
            recs = [x for x in res.intersections if (x.a, x.b) == (i, j)]
            o = oracle_intersect(curves[i], curves[j])
            joins = _join_params(d, i, j)
            assert sum(1 for x in recs if x.join) == len(joins)
            for p in o.points:
                tb, sb = p.ball(200)
                assert any(x.t.overlaps(tb) and x.s.overlaps(sb) for x in recs), (i, j, p)
            for x in recs:
                if x.status == "unique" and not x.join:
                    hits = [p for p in o.points if x.t.overlaps(p.ball(200)[0]) and x.s.overlaps(p.ball(200)[1])]
                    assert hits, (i, j, x)
                if x.join:
                    assert any(x.t.contains(arb(t)) and x.s.contains(arb(s)) for t, s in joins)


def test_shapes():
    d = read_svg(DATA / "shapes.svg")
    res = arrange(d)
    assert res.complete
    paths = {c["id"]: c["path"] for c in res.to_dict()["curves"]}
    assert len(res.joins) == len(d.joins()) and all(j.status == "unique" for j in res.joins)
    star = {i for i, p in paths.items() if p == 2}
    assert len(star) == 5
    star_x = [x for x in res.crossings if x.a in star and x.b in star]
    assert len(star_x) == 5 and all(x.status == "unique" for x in star_x)  # a pentagram crosses itself 5 times
    check_against_oracle(d, res)


def test_knot_and_loop():
    d = read_svg(DATA / "knot.svg")
    res = arrange(d)
    assert res.complete
    paths = {c["id"]: c["path"] for c in res.to_dict()["curves"]}
    pretzel = {i for i, p in paths.items() if p == 0}
    crossings = [x for x in res.crossings if x.a in pretzel and x.b in pretzel]
    assert crossings and all(x.status == "unique" for x in crossings)
    loop_selfs = [x for x in res.self_intersections if paths[x.a] == 1]
    assert len(loop_selfs) == 1 and loop_selfs[0].status == "unique"
    check_against_oracle(d, res)


def test_tangent_circles_are_clusters():
    d = read_svg(DATA / "tangent.svg")
    res = arrange(d)
    assert res.complete
    paths = {c["id"]: c["path"] for c in res.to_dict()["curves"]}
    between = [x for x in res.crossings if paths[x.a] != paths[x.b]]
    points = sorted({(round(float(x.point[0].mid()), 6), round(float(x.point[1].mid()), 6)) for x in between})
    assert points == [(30.0, 60.0), (50.0, 40.0), (70.0, 60.0)]
    assert all(x.status == "cluster" for x in between if abs(float(x.point[1].mid()) - 60) < 1e-6)


def test_cli_svg_json(capsys):
    import json

    from certify.cli import main

    assert main(["arrange", str(DATA / "shapes.svg"), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    joins = [x for x in out["intersections"] if x["join"]]
    assert joins and all(x["t"] in (["1", "1"], ["0", "0"]) for x in joins)
    ids = [c["id"] for c in out["curves"]]
    assert ids == list(range(len(ids)))
    assert [(c["path"], c["segment"]) for c in out["curves"]] == sorted((c["path"], c["segment"]) for c in out["curves"])


def test_records_are_sorted_by_curves_then_parameters():
    """Arrangement.intersections is sorted by (a, b, t, s): checked on the exact midpoints of the balls."""
    from fractions import Fraction

    from certify import arrange
    from certify.io import read_svg

    def mid(x):
        m, e = x.mid().man_exp()
        return Fraction(int(m)) * Fraction(2) ** int(e)

    res = arrange(read_svg(str(DATA / "shapes.svg")))
    keys = [(x.a, x.b, mid(x.t), mid(x.s)) for x in res.intersections]
    assert len(keys) > 10
    assert keys == sorted(keys)
