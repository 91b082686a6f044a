"""Ball states (the pickled form of arb balls): ``from_state`` gives back exactly the ball Arb builds from
(mantissa, exponent) — its fast path for 53-bit exact midpoints included — and ``rational_state`` is
``state(arb(x))`` at 53 bits, exact dyadic numerators from the integers alone."""
from __future__ import annotations

from flint import arb, ctx, fmpq
from hypothesis import example, given, strategies as st

from certify.kernel.balls import from_state, rational_state, state

_MANT = st.one_of(st.integers(-2 ** 53 - 3, 2 ** 53 + 3), st.sampled_from([0, 1, -1, 2 ** 53 - 1, -(2 ** 53 - 1)]),
                  st.integers(-2 ** 80, 2 ** 80))
_EXP = st.one_of(st.integers(-1100, 1100), st.sampled_from([-1000, -999, 899, 900, 0]))


def _arb_direct(s):
    m, e, r, f = s
    return arb((m, e)) if r == 0 else arb((m, e), (r, f))


@given(_MANT, _EXP, st.sampled_from([(0, 0), (1, -60), (3, 5)]))
@example(2 ** 53 - 1, -999, (0, 0))
@example(-(2 ** 53 - 1), 899, (0, 0))
@example(6, -1, (0, 0))
def test_from_state_is_the_ball_of_its_mantissa_and_exponent(m, e, rad):
    s = (m, e) + rad
    got, want = from_state(s), _arb_direct(s)
    assert state(got) == state(want)
    assert (got.rad() == 0) == (rad[0] == 0)


@given(st.integers(-2 ** 60, 2 ** 60), st.integers(0, 1200), st.booleans())
@example(2 ** 53, 0, False)
@example(2 ** 53 + 1, 3, False)
@example(0, 5, False)
@example(1, 1, True)
def test_rational_state_is_the_state_of_the_53_bit_ball(p, k, odd):
    x = fmpq(p, 3 ** (k % 7) if odd else 2 ** k)
    with ctx.workprec(53):
        want = state(arb(x))
    assert rational_state(x) == want
    with ctx.workprec(20):  # the working precision of the caller does not matter
        assert rational_state(x) == want
