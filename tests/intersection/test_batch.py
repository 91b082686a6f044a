"""certify.intersection.batch: the batched float search decides a pair only with the answer certify.intersect
gives it (the same balls, bit for bit), the C kernel and the numpy path decide alike, tangencies and shared end
points stay undecided, and a corrupted proof is caught by the comparison with the exact oracle."""
from __future__ import annotations

import random

import numpy as np
import pytest

from certify import RationalBezier, intersect
from certify.intersection import floatproof, floatsearch
from certify.intersection.batch import APART, CROSSINGS, UNDECIDED, decide
from certify.kernel.backend import intersect_kernel
from certify.kernel.balls import state
from certify.oracle import intersect as oracle_intersect

TOL = 2.0 ** -40


def short_cubics(n: int, seed: int, size: float) -> list:
    """n cubics of extent ~2 size near random points of the unit square (float coordinates, exact)."""
    rng = np.random.default_rng(seed)
    centre = rng.random((n, 1, 2)) * 2 * size
    return [RationalBezier(c) for c in centre + rng.uniform(-size, size, (n, 4, 2))]


def adversarial() -> list:
    """Pairs (a, b): near-tangent, tangent, shared end point, crossings at piece borders, nearly parallel."""
    eps = 2.0 ** -30
    quad = RationalBezier([[-1, 1], [0, -1], [1, 1]])  # y = x^2 (x in [-1, 1])
    line = lambda y: RationalBezier([[-1, y], [0, y], [1, y]])  # a segment as a quadratic
    cub = RationalBezier([[0, 0], [1, 2], [2, -1], [3, 1]])
    return [
        ("tangent", quad, line(0)),
        ("near-tangent above", quad, line(eps)),
        ("near-tangent below", quad, line(-eps)),
        ("shared end point", cub, RationalBezier([[3, 1], [4, 0], [3, -2], [5, 3]])),
        ("crossing at t = 1/2", RationalBezier([[0, 0], [1, 1], [2, 1], [3, 0]]),
         RationalBezier([[1.5, -1], [1.4, 0], [1.6, 1], [1.5, 2]])),
        ("crossing at t = 1/4", RationalBezier([[0, 0], [1, 0], [2, 0], [3, 0]]),
         RationalBezier([[0.75, -1], [0.75, 0], [0.75, 1], [0.75, 2]])),
        ("nearly parallel", RationalBezier([[0, 0], [1, 1], [2, 1], [3, 0]]),
         RationalBezier([[0, 1e-3], [1, 1 - 1e-3], [2, 1 + 1e-3], [3, -1e-3]])),
        ("one curve twice", cub, RationalBezier(cub.points)),
    ]


def _states(xs) -> list:
    return sorted((state(x.t), state(x.s), state(x.point[0]), state(x.point[1])) for x in xs)


def _zero_states(zs) -> list:
    return sorted((state(t), state(s), state(p[0]), state(p[1])) for t, s, p in zs)


def check_with_intersect(pairs, status, zeros) -> None:
    """Each decided pair gets intersect's answer, exactly."""
    for k, (a, b) in enumerate(pairs):
        if status[k] == UNDECIDED:
            continue
        res = intersect(a, b, tol=TOL)
        assert res.complete and not res.overlaps
        assert all(x.status == "unique" for x in res.intersections)
        if status[k] == APART:
            assert res.intersections == [] and k not in zeros
        else:
            assert _states(res.intersections) == _zero_states(zeros[k])


def check_with_oracle(pairs, status, zeros) -> None:
    """Independently: an apart pair has no exact common point; a crossings pair has exactly one in each box
    and none outside them."""
    for k, (a, b) in enumerate(pairs):
        if status[k] == UNDECIDED:
            continue
        o = oracle_intersect(a, b)
        assert o.complete and not o.overlaps
        balls = [p.ball(200) for p in o.points]
        found = zeros.get(k, [])
        assert len(balls) == len(found), (k, len(balls), len(found))
        for t, s, _p in found:
            inside = [tb for tb, sb in balls if t.contains(tb) and s.contains(sb)]
            assert len(inside) == 1, (k, t, s)


def _run(pairs, backend=None):
    curves = [c for ab in pairs for c in ab]
    ia, ib = np.arange(0, len(curves), 2), np.arange(1, len(curves), 2)
    return decide(curves, ia, ib, TOL, backend=backend)


def _random_pairs(n: int, seed: int, size: float) -> list:
    cs = short_cubics(n, seed, size)
    rnd = random.Random(seed)
    return [(cs[i], cs[j]) for i, j in (sorted(rnd.sample(range(n), 2)) for _ in range(n))]


def test_random_pairs_get_intersect_s_answer():
    pairs = _random_pairs(60, 1, 0.05)
    status, zeros = _run(pairs)
    assert (status == APART).sum() > 5 and (status == CROSSINGS).sum() > 0
    check_with_intersect(pairs, status, zeros)


def test_adversarial_pairs():
    named = adversarial()
    pairs = [(a, b) for _n, a, b in named]
    status, zeros = _run(pairs)
    got = dict(zip((n for n, _a, _b in named), status.tolist()))
    # tangencies, an end point on the boundary, one curve twice: only the per-pair path decides them
    for name in ("tangent", "shared end point", "one curve twice"):
        assert got[name] == UNDECIDED, name
    assert got["near-tangent below"] in (APART, UNDECIDED)  # y = x^2 above y = -eps: no common point
    assert got["near-tangent above"] in (CROSSINGS, UNDECIDED)  # two crossings 2^-15 apart
    assert got["crossing at t = 1/2"] == CROSSINGS and got["crossing at t = 1/4"] == CROSSINGS
    check_with_intersect(pairs, status, zeros)
    check_with_oracle(pairs, status, zeros)


@pytest.mark.skipif(intersect_kernel is None, reason="the C kernel is not built")
def test_the_c_kernel_and_numpy_decide_alike():
    pairs = _random_pairs(80, 2, 0.05) + [(a, b) for _n, a, b in adversarial()]
    s1, z1 = _run(pairs)
    s2, z2 = _run(pairs, backend="numpy")
    assert s1.tolist() == s2.tolist()
    assert sorted(z1) == sorted(z2)
    assert all(_zero_states(z1[k]) == _zero_states(z2[k]) for k in z1)


def _oracle_pairs() -> list:
    """Random pairs, those with crossings first (the oracle costs a few ms a pair)."""
    pairs = _random_pairs(60, 1, 0.05)
    status, _ = _run(pairs)
    order = np.argsort(status != CROSSINGS, kind="stable")
    return [pairs[k] for k in order[:16].tolist()]


def test_oracle_agrees_on_random_pairs():
    pairs = _oracle_pairs()
    status, zeros = _run(pairs, backend="numpy")
    assert (status == CROSSINGS).sum() >= 8 and (status == APART).sum() >= 2
    check_with_oracle(pairs, status, zeros)


def _pointlike(op):
    def f(a, b):
        m, _r = op(a, b)
        return m, 0.0
    return f


def test_a_corrupted_proof_is_caught(monkeypatch):
    """Ball arithmetic without its error terms (coefficients exact, every radius 0) 'proves' boxes of a few ulps
    around the float Newton point, which miss the exact crossing: the oracle comparison fails."""
    pairs = _oracle_pairs()
    for name in ("badd", "bsub", "bmul"):
        monkeypatch.setattr(floatproof, name, _pointlike(getattr(floatproof, name)))
    monkeypatch.setattr(floatsearch, "ball_curves",
                        lambda pd: [floatproof.BallCurve(c.xl, c.yl, c.wl, 0.0, 0.0) for c in pd.curves])
    status, zeros = _run(pairs, backend="numpy")
    assert (status == CROSSINGS).sum() > 0
    with pytest.raises(AssertionError):
        check_with_oracle(pairs, status, zeros)


def test_tightening_on_curves_moved_apart_is_caught(monkeypatch):
    """The tightening steps move both curves by one vector (F unchanged). Without the jump step (so that the
    tightening starts from the claim's wide enclosure) the boxes still hold the exact crossings; moving only one
    curve (by 1e-13: F's zero moves, still inside the enclosure) makes them miss the crossings: the oracle
    comparison fails."""
    pairs = _oracle_pairs()
    monkeypatch.setattr(floatproof, "JUMP", 1.0)
    status, zeros = _run(pairs, backend="numpy")
    assert (status == CROSSINGS).sum() >= 8
    check_with_oracle(pairs, status, zeros)
    monkeypatch.setattr(floatproof, "_near", lambda A, B, t: (A.moved(1e-13, 0.0), B))
    status, zeros = _run(pairs, backend="numpy")
    assert (status == CROSSINGS).sum() > 0
    with pytest.raises(AssertionError):
        check_with_oracle(pairs, status, zeros)
