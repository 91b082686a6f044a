"""Tangencies routed to elimination early, the grid index of boxes, and the grouping of regions: every
answer checked against the exact oracle (certify.oracle, independent of the intersector) or by brute force."""
from __future__ import annotations

import random
import sys
from pathlib import Path

import pytest
from flint import fmpq

from certify import RationalBezier, intersect
from certify.intersection.boxindex import BoxIndex, Boxes
from certify.intersection.clusters import components
from certify.oracle import intersect as oracle_intersect
from intersect_helpers import check_result, load_peer, random_pairs, truth_from_oracle

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
from bench_intersect import contact_pairs, reflected_pairs  # noqa: E402  (the benchmark's tangency corpora)

TOL = 2.0 ** -40


def _check(a, b, **kw):
    r = intersect(a, b, tol=TOL, **kw)
    o = oracle_intersect(a, b)
    fails = check_result(r, truth_from_oracle(o), TOL, name=f"{a.points} / {b.points}")
    assert not fails, "\n".join(fails)
    return r, o


@pytest.mark.parametrize("k", range(8))
def test_reflected_cubics_touch_and_are_routed(k):
    a, b = reflected_pairs(8, 99)[k]
    r, o = _check(a, b)
    assert any(not p.transversal for p in o.points)  # the construction: a tangency at t = s = t0
    assert r.stats.get("routed") == 1 and r.stats["pairs_eliminated"] >= 1


@pytest.mark.parametrize("k", range(8))
def test_contacts_of_order_3_and_4(k):
    a, b = contact_pairs()[k]
    r, o = _check(a, b)
    assert len(o.points) == 1 and not o.points[0].transversal
    (x,) = r.intersections
    assert x.status == "cluster" and 2 * x.t.rad() <= TOL


@pytest.mark.parametrize("gap", [fmpq(1, 10 ** 6), fmpq(1, 10 ** 12), fmpq(1, 10 ** 30)])
def test_close_transversal_crossings_next_to_a_tangency_stay_unique(gap):
    """A parabola against a line just below its vertex: two transversal crossings about sqrt(gap) apart
    (the Jacobian nearly singular, so the pair is routed to elimination), each proved unique."""
    a = RationalBezier([(-1, 1), (0, -1), (1, 1)])  # y = x^2
    b = RationalBezier([(-1, gap), (1, gap)])
    r, o = _check(a, b)
    assert len(o.points) == 2 and all(p.transversal for p in o.points)
    assert [x.status for x in r.intersections] == ["unique", "unique"]


@pytest.mark.parametrize("cid", [46, 47])
def test_tangency_plus_crossings_against_method_exact(cid):
    """The peer's fixtures 46 and 47: tangent and crossing; the default (routed) and method="exact" agree
    with the oracle (the routing loses no crossing, and the crossings stay unique)."""
    curves, cases = load_peer()
    case = next(c for c in cases if c["id"] == cid)
    a, b = curves[case["curve1"]], curves[case["curve2"]]
    truth = truth_from_oracle(oracle_intersect(a, b))
    crossings = sum(1 for p in oracle_intersect(a, b).points if p.transversal)
    assert crossings >= 2
    for method in ("subdivision", "exact"):
        r = intersect(a, b, tol=TOL, method=method)
        assert not check_result(r, truth, TOL)
        assert len(r.unique) == crossings


def test_shallow_search_falls_back_when_leaves_are_not_parallel():
    """Rational pairs with extreme weights need the floats beyond 2^-12 without any tangency: the search
    reruns to the full depth (no routing) and the answers stay right."""
    reruns = 0
    for a, b in random_pairs(40, seed=777):
        r, _ = _check(a, b)
        reruns += bool(r.stats.get("float_rerun"))
        assert not r.stats.get("routed")
    assert reruns >= 1


def test_routing_off_with_a_small_max_depth():
    a, b = reflected_pairs(1, 99)[0]
    r = intersect(a, b, tol=TOL, max_depth=10)
    assert not r.stats.get("routed")
    o = oracle_intersect(a, b)
    for p in o.points:  # still complete: every true point in a returned box
        t, s = p.ball(200)
        assert any(x.t.overlaps(t) and x.s.overlaps(s) for x in r.intersections)


def _meet(a, b):
    return a[0] <= b[1] and b[0] <= a[1] and a[2] <= b[3] and b[2] <= a[3]


def _random_box(rng):
    kind = rng.random()
    t, s = rng.uniform(-0.1, 1.1), rng.uniform(-0.1, 1.1)
    w = 10 ** rng.uniform(-12, -0.5) if kind < 0.9 else rng.choice([float("inf"), 1e300])
    h = 10 ** rng.uniform(-12, -0.5)
    return (t - w, t + w, s - h, s + h)


def test_box_index_finds_every_box_that_meets():
    rng = random.Random(11)
    idx, boxes = BoxIndex(), {}
    for k in range(400):
        b = _random_box(rng)
        idx.add(k, b)
        boxes[k] = b
        if k % 7 == 3:  # replace and remove some
            nb = _random_box(rng)
            idx.add(k - 1, nb)
            boxes[k - 1] = nb
        if k % 11 == 5:
            idx.remove(k - 2)
            del boxes[k - 2]
    assert len(idx) == len(boxes)
    for _ in range(300):
        q = _random_box(rng)
        near = idx.near(q)
        assert near == sorted(near) and set(near) <= set(boxes)
        assert {k for k, b in boxes.items() if _meet(b, q)} <= set(near)


def test_boxes_containing_is_the_scan():
    rng = random.Random(5)
    bx = Boxes()
    plain = []
    for _ in range(300):
        b = _random_box(rng)
        bx.append(b)
        plain.append(b)
    bx += [(0.0, 1.0, 0.25, 0.5)]
    plain.append((0.0, 1.0, 0.25, 0.5))
    assert list(bx) == plain and len(bx) == len(plain)
    for _ in range(500):
        t, s = rng.random(), rng.random()
        w, h = 10 ** rng.uniform(-14, -1), 10 ** rng.uniform(-14, -1)
        r = (t, t + w, s, s + h)
        scan = any(b[0] <= r[0] and r[1] <= b[1] and b[2] <= r[2] and r[3] <= b[3] for b in plain)
        assert bx.containing(*r) == scan


def test_components_are_unions_of_connected_components():
    rng = random.Random(2)
    for _ in range(300):
        rects = []
        for _ in range(rng.randint(1, 50)):
            t, s = rng.random(), rng.random()
            rects.append((t, t + rng.random() * 0.1, s, s + rng.random() * 0.1))
        groups = components(rects)
        assert sorted(r for g in groups for r in g) == sorted(rects)
        gid = {r: k for k, g in enumerate(groups) for r in g}
        for p in rects:
            for q in rects:
                if _meet(p, q):
                    assert gid[p] == gid[q]
        for g in groups:  # no group has a gap on either axis (else it would have been cut there)
            for lo, hi in ((0, 1), (2, 3)):
                ivs = sorted((r[lo], r[hi]) for r in g)
                reach = ivs[0][1]
                for x, y in ivs[1:]:
                    assert x <= reach
                    reach = max(reach, y)
