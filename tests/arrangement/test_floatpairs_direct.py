"""The records of float-proved crossings built straight from the proof floats
(certify.arrangement.floatpairs.direct_records) are exactly the records of the Arb path they replace (the balls
of certify.intersection.batch.zeros_of mapped by FloatPairs._records), and the float balls they rest on
(certify.kernel.balls.float_state) hold the float interval and rebuild exactly."""
from __future__ import annotations

import random
from fractions import Fraction

import numpy as np
from flint import ctx
from hypothesis import given, settings, strategies as st

from certify import RationalBezier
from certify.arrangement.broad import brute_pairs, control_box
from certify.arrangement.floatpairs import FloatPairs, direct_records
from certify.intersection.batch import CROSSINGS, decide_floats, zeros_of
from certify.kernel.balls import endpoints, float_state, from_state, stable, state

TOL = 2.0 ** -40


def _fraction(q) -> Fraction:
    return Fraction(int(q.p), int(q.q))


@settings(max_examples=120, deadline=None)
@given(st.floats(allow_nan=False, allow_infinity=False, width=64),
       st.floats(min_value=0.0, allow_nan=False, allow_infinity=False, width=64))
def test_float_state_holds_the_interval_and_rebuilds_exactly(m, r):
    s = float_state(m, r)
    x = from_state(s)
    assert state(x) == s and stable(x) is x
    lo, hi = map(_fraction, endpoints(x))
    assert (lo + hi) / 2 == Fraction(m)
    assert lo <= Fraction(m) - Fraction(r) and Fraction(m) + Fraction(r) <= hi
    assert (hi - lo) / 2 <= Fraction(r) * (1 + Fraction(1, 2 ** 28))


def _curves() -> list:
    rng = np.random.default_rng(8)
    rnd = random.Random(8)
    n = 120
    ctrl = rng.random((n, 1, 2)) + rng.uniform(-0.08, 0.08, (n, 4, 2))
    curves = [RationalBezier(c) for c in ctrl]
    curves += [RationalBezier(c[:3]) for c in ctrl[:40]]  # quadratics
    curves += [RationalBezier([[Fraction(f"{v:.6f}") for v in p] for p in c]) for c in ctrl[:30]]  # inexact data
    curves += [RationalBezier(c * 1e9) for c in ctrl[:80]]
    rnd.shuffle(curves)
    return curves


def test_direct_records_are_the_arb_path_s_records():
    curves = _curves()
    pairs = np.array(brute_pairs([control_box(c) for c in curves]), dtype=np.int64)
    fp = FloatPairs(curves, TOL)
    ok = fp.eligible()[pairs[:, 0]] & fp.eligible()[pairs[:, 1]]
    ia, ib = pairs[ok, 0], pairs[ok, 1]
    status, found, es, direct = decide_floats(curves, ia, ib, TOL)
    n_direct = scaled = n_c = 0
    with ctx.workprec(53):
        for k in np.flatnonzero(status == CROSSINGS).tolist():
            i, j, (claims, proofs), e = int(ia[k]), int(ib[k]), found[k], int(es[k])
            zeros = zeros_of(claims, proofs, e, TOL)
            old = None if zeros is None else fp._records(i, j, zeros)
            got = direct_records(i, j, claims, proofs, e, TOL)
            if e != 0:
                scaled += 1
                assert got is None  # the point is scaled in Arb: left to the Arb path
            elif got is not None:
                n_direct += 1
                assert got == old, (i, j)
            if k in direct:  # the C kernel's states: the same
                want = None if got is None else [r[2:6] for r in got]
                assert (direct[k] if e == 0 else None) == want, (i, j)
                n_c += 1
    assert n_direct >= 40 and scaled >= 3, (n_direct, scaled)
    assert n_c == 0 or n_c >= n_direct  # the C kernel's states compared for every pair when it is built


_BALLS = st.tuples(st.integers(-2 ** 60, 2 ** 60) | st.sampled_from([1, 3, 6]), st.integers(-1100, 60) | st.just(-2),
                   st.integers(0, 2 ** 30) | st.sampled_from([0, 1, 5]), st.integers(-1100, 60) | st.just(-4))


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(_BALLS, _BALLS), min_size=2, max_size=8))
def test_records_of_one_pair_sort_as_by_their_exact_key(balls):
    """arrange's integer sort key of the records of one pair of curves gives the order of result.state_key
    (exact rationals), ties kept in place."""
    from certify.arrangement import _sorted_run
    from certify.arrangement.result import state_key

    run = [(3, 5, t, s, (1, 0, 0, 0), (1, 0, 0, 0), "unique", False) for t, s in balls]
    run += run[:1]  # a tie
    assert _sorted_run(run) == sorted(run, key=state_key)
