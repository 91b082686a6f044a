"""Tactics of the certificate search (certify/ledger/methods/certificates/): each on a small state where
the search's other families fail, each proof re-checked by the trusted checker, and a mutated proof rejected."""
from __future__ import annotations

import copy
from fractions import Fraction

import pytest

from certify import check as C
from certify.ledger.methods.certificates import search as S
from certify.ledger.methods.certificates.auxsign import positive_roots
from certify.ledger.methods.certificates.binomial import binomial_close
from certify.ledger.methods.certificates.polys import homogeneous_group
from certify.ledger.methods.certificates.squares import square_lp_close


def _case(formula, domain, k=0):
    _, _, _, cases = C.reduce_claim({"kind": "forall", "formula": formula, "domain": domain})
    aux, state, _ = cases[k]
    return aux, state


def _domain(domain):
    """The facts of a domain alone (the negated formula ``0 <= 1``, the last fact, dropped)."""
    aux, state = _case("0 <= 1", domain)
    assert state.facts[-1][1] == {(): Fraction(-1)}
    return aux, C.State(state.facts[:-1], set(state.present))


def _active(state):
    return {i for i, f in enumerate(state.facts) if f[0] == "a"}


def _mutated(proof):
    """The first term coefficient of the (first) psatz step changed."""
    bad = copy.deepcopy(proof)
    step = bad
    while "psatz" not in step:
        step = step.get("then") or step.get("each", [None])[0]
    step["psatz"][0]["c"] = str(C.frac(step["psatz"][0].get("c", "1")) + 1)
    return bad


def _old_families_fail(facts, active, goal):
    """The LP families the search tried before: products of facts (levels 1, 2), Handelman products."""
    view = [f if i in active else ("done",) for i, f in enumerate(facts)]
    lin = [i for i in active if facts[i][0] == "a" and S.degree(facts[i][1]) <= 1]
    nonlin = [i for i in active if facts[i][0] == "a" and facts[i][2] != "=" and S.degree(facts[i][1]) > 1]
    assert S.lp_close(view, 1) is None and S.lp_close(view, 2) is None
    for elevate in (0, 1, 2):
        cols = S.handelman(view, [goal], lin, elevate, mult=[i for i in nonlin if i != goal])
        assert S.lp_try(cols, 5.0) is None


# eq (7) of the paper, case d1 >= d2: the certificate f + 3*d1*(t - 1/2)**2 + 3*t**2*(1-t)*(d1 - d2) = 0
# vanishes on the whole line t = 1/2, d1 = d2 (the SDP's rounding fails there).
EQ7 = ("3*d1*t*(1-t)**2 + 3*d2*t**2*(1-t) <= 3/4*Max(d1, d2)", ["0 <= t", "t <= 1", "d1 >= 0", "d2 >= 0"])


def test_handelman_times_squares_proves_a_bound_whose_zeros_are_a_line():
    aux, state = _case(*EQ7)
    facts, active = state.facts, _active(state)
    goal = len(facts) - 1
    _old_families_fail(facts, active, goal)
    proof = square_lp_close(facts, active, goal)
    assert proof is not None and any("sq" in t for t in proof["psatz"])
    C.prove(proof, state, aux, {})
    with pytest.raises(C.Reject):
        C.prove(_mutated(proof), state, aux, {})


def test_handelman_times_squares_does_not_prove_a_false_bound():
    _, state = _case("3*d1*t*(1-t)**2 + 3*d2*t**2*(1-t) <= 7/10*Max(d1, d2)", EQ7[1])  # false at t = 1/2
    facts = state.facts
    assert square_lp_close(facts, _active(state), len(facts) - 1) is None


def test_binomial_equation_x_cubed_one_gives_x_equal_one():
    # r = cube root of 1/(W0**3 c**3): W0*c*r = 1, so W1*(1 - W0*c*r) > 0 is impossible
    aux, state = _case("W1*(1 - W0*c*r) <= 0", ["W0 > 0", "W1 > 0", "c > 0", "r >= 0", "Eq(W0**3*c**3*r**3, 1)"])
    facts, active = state.facts, _active(state)
    goal = len(facts) - 1
    _old_families_fail(facts, active, goal)
    proof = binomial_close(facts, active, goal)
    assert proof is not None
    C.prove(proof, state, aux, {})
    with pytest.raises(C.Reject):
        C.prove(_mutated(proof), state, aux, {})


def test_binomial_tactic_does_not_prove_a_false_equality():
    # x**2 = 1 with x = W0*r >= 0 gives x = 1, but nothing bounds W1*(2 - x) below 0
    _, state = _case("W1*(2 - W0*r) <= 0", ["W0 > 0", "W1 > 0", "r >= 0", "Eq(W0**2*r**2, 1)"])
    assert binomial_close(state.facts, _active(state), len(state.facts) - 1) is None


def test_root_auxiliary_is_cut_positive_so_a_denominator_gets_its_sign():
    # r = root(W3/W0, 3) > 0 since W3 > 0; then s + r > 0 for s >= 0
    aux, state = _domain(["0 <= s", "W0 > 0", "W3 > 0", "root(W3/W0, 3) >= 0"])
    facts, active = state.facts, _active(state)
    r = next(v for f in facts if f[0] == "a" for v in C.pvars(f[1]) if v.startswith("_"))
    den = C.poly(f"s + {r}")
    search = S.Search(20, sos=False)
    assert search.sign_of(state, den, active) is None  # no sign without r > 0
    cuts = positive_roots(state, active, [den], S.lp_close)
    assert [c[:2] for c in cuts] == [(r, ">")]
    q, _, by = cuts[0]
    C.prove(by, state.extend([("a", C.pscale(C.poly(q), -1), ">=")]), aux, {})
    with pytest.raises(C.Reject):
        C.prove(_mutated(by), state.extend([("a", C.pscale(C.poly(q), -1), ">=")]), aux, {})
    after = state.extend([("a", C.poly(q), ">")])
    got = search.sign_of(after, den, _active(after))
    assert got is not None and got[0] == 1
    C.prove(got[1], after.extend([("a", C.pscale(den, -1), ">=")]), aux, {})


def test_factor_split_takes_the_sign_that_makes_the_identity():
    # -g = c * m**2 * h with c < 0 and h < 0 on [0, 1]; in this (contradictory) state h >= 0 is provable
    # too, and taking that first sign made the identity's coefficient negative: the last sign is forced.
    h = C.poly("343*t**8 - 1372*t**7 + 2254*t**6 - 1960*t**5 + 889*t**4 - 112*t**3 - 30*t**2 - 12*t - 1")
    m = C.poly("7*t**4 - 14*t**3 + 13*t**2 - 6*t + 1")
    g = C.pscale(C.pmul(C.ppow(m, 2), h), Fraction(-16, 16807))
    aux, base = _domain(["0 <= t", "t <= 1"])
    state = base.extend([("a", C.pscale(g, -1), ">")])
    search = S.Search(20)
    active = {i for i, f in enumerate(state.facts) if f[0] == "a" and C.pvars(f[1]) <= {"t"}}
    assert search.cuts(state, aux, active, [(h, ">=")], 1) is not None  # the wrong sign is provable here
    proof = search.factor_split(state, aux, active, 1)
    assert proof is not None
    C.prove(proof, state, aux, {})


def test_homogeneous_group_is_the_largest_set_of_variables_of_forms():
    polys = [C.poly("t"), C.poly("1 - t"), C.poly("w1"), C.poly("w1**2*t**3 + w2**2 - w1*w2*t")]
    assert homogeneous_group(polys) == {"w1", "w2"}
    assert homogeneous_group([C.poly("1 - t"), C.poly("t + 1")]) == frozenset()


@pytest.mark.slow  # about 2.5 s of SDP
def test_sos_with_forms_in_the_homogeneous_variables_proves_a_cauchy_step():
    # the square-root step of the corrected (18): B**2*(14*w1**2 + 21*w2**2 + 14*w3**2) >= a**2
    b = "2*t**4 - 4*t**3 + 6*t**2 - 4*t + 1"
    a = "4*t**4*w1 - 6*t**4*w2 + 4*t**4*w3 - 12*t**3*w1 + 12*t**3*w2 - 4*t**3*w3 + 12*t**2*w1 - 6*t**2*w2 - 4*t*w1"
    aux, state = _case(f"({a})**2 <= ({b})**2*(14*w1**2 + 21*w2**2 + 14*w3**2)",
                       ["0 <= t", "t <= 1", "w1 > 0", "w2 > 0", "w3 > 0"])
    view = list(state.facts)
    assert S.sos_close(view, 20, group=frozenset()) is None  # full bases only
    proof = S.sos_close(view, 20)
    assert proof is not None
    C.prove(proof, state, aux, {})
    with pytest.raises(C.Reject):
        C.prove(_mutated(proof), state, aux, {})


def test_handelman_over_the_box_sides_reaches_the_degree_all_linear_facts_do_not():
    # N <= M*X of the general-n bound, n = 5, case w1*d1 the largest: the products t**i*(1-t)**(5-i) times
    # (w1*d1 - wi*di); with the eight sign facts of w and d as well the products stop at the column limit.
    n = ("5*t*(1-t)**4*w1*d1 + 10*t**2*(1-t)**3*w2*d2 + 10*t**3*(1-t)**2*w3*d3 + 5*t**4*(1-t)*w4*d4")
    dom = ["0 <= t", "t <= 1"] + [f"w{i} > 0" for i in range(1, 5)] + [f"d{i} >= 0" for i in range(1, 5)]
    dom += [f"w1*d1 >= w{i}*d{i}" for i in range(2, 5)]
    aux, state = _case(f"{n} <= w1*d1*(1 - t**5 - (1-t)**5)", dom)
    facts, active = state.facts, _active(state)
    goal = len(facts) - 1
    lin = [i for i in active if S.degree(facts[i][1]) <= 1]
    nonlin = [i for i in active if S.degree(facts[i][1]) > 1 and i != goal]
    assert S.lp_try(S.handelman(facts, [goal], lin, 0, mult=nonlin), 5.0) is None
    box = S.box_linear(facts, active)
    assert sorted(C.pvars(facts[i][1]) for i in box) == [{"t"}, {"t"}]
    proof = S.lp_try(S.handelman(facts, [goal], box, 0, mult=nonlin), 5.0)
    assert proof is not None
    C.prove(proof, state, aux, {})
    with pytest.raises(C.Reject):
        C.prove(_mutated(proof), state, aux, {})


def test_denominator_sign_by_polya_elevation_on_the_box():
    # (1-t)**3 + 3*w1*t*(1-t)**2 + 3*w1*t**2*(1-t) + t**3 > 0: its Bernstein coefficients in t are 0 in the
    # middle at degree 3 (no strict Handelman term); elevated twice more they are all positive
    aux, state = _domain(["0 <= t", "t <= 1", "w1 > 0"])
    t, u, w1 = C.pvar("t"), C.poly("1 - t"), C.pvar("w1")
    den = C.padd(C.padd(C.ppow(u, 3), C.ppow(t, 3)),
                 C.pscale(C.pmul(C.pmul(w1, C.pmul(t, u)), C.padd(t, u)), 3))
    s2 = state.extend([("a", C.pscale(den, -1), ">=")])
    k = len(s2.facts) - 1
    lin = [i for i in _active(state) if S.degree(state.facts[i][1]) <= 1]
    assert S.lp_try(S.handelman(s2.facts, [k], lin, 1), 5.0) is None  # the elevation sign_of had
    got = S.Search(20, sos=False).sign_of(state, den, _active(state))
    assert got is not None and got[0] == 1
    C.prove(got[1], s2, aux, {})
    with pytest.raises(C.Reject):
        C.prove(_mutated(got[1]), s2, aux, {})


def test_handelman_over_the_box_sides_with_products_of_three_other_facts():
    # the shape of the p. 13 bound's numerator: w1*d1*(w2 - w1) times products of the box's sides
    aux, state = _case("w1*d1*(w2 - w1)*t*(1-t)**2 + d1*w2*t**3 >= 0",
                       ["0 <= t", "t <= 1", "w1 > 0", "w1 <= w2", "d1 >= 0"])
    facts, active = state.facts, _active(state)
    goal = len(facts) - 1
    box = S.box_linear(facts, active)
    other = [i for i in active if S.degree(facts[i][1]) == 1 and i not in box]
    assert S.lp_try(S.handelman(facts, [goal], box, 1, mult=other, depth=2), 5.0) is None
    proof = S.lp_try(S.handelman(facts, [goal], box, 1, mult=other, depth=3), 5.0)
    assert proof is not None
    C.prove(proof, state, aux, {})
    with pytest.raises(C.Reject):
        C.prove(_mutated(proof), state, aux, {})


# sqrt(t**2/(1 + w*t)**2): the auxiliary r has r**2*(1 + w*t)**2 - t**2 = 0, a square root of a quotient
ROOT_OF_QUOTIENT = ("sqrt(t**2/(1 + w*t)**2) <= t", ["0 <= t", "t <= 1", "w > 0"])


def test_root_denominators_are_what_root_facts_needs_to_see_a_root_of_a_quotient():
    _, state = _case(*ROOT_OF_QUOTIENT)
    d = C.poly("t*w + 1")
    assert S.root_denominators(state.facts, _active(state)) == [d]
    assert S.root_facts(state.facts) == {}  # without D > 0 the quotient's root is not seen
    st = state.extend([("a", d, ">")])
    (rec,) = S.root_facts(st.facts).values()
    assert rec.D == d and rec.iD == len(state.facts)
    assert S.root_denominators(st.facts, _active(st)) == []


@pytest.mark.slow
def test_root_denominator_is_cut_positive_so_the_root_tactic_proves_the_bound():
    aux, state = _case(*ROOT_OF_QUOTIENT)
    search = S.Search(10.0)
    cuts, st, act = search.normalize(state, _active(state))
    assert ("t*w + 1", ">") in [c[:2] for c in cuts]
    proof = search.root_refute(st, aux, act, 0)
    assert proof is not None
    proof = S.nest(cuts, proof)
    C.prove(proof, state, aux, {})
    with pytest.raises(C.Reject):
        C.prove(_mutated(proof), state, aux, {})


@pytest.mark.slow
def test_root_denominator_cut_does_not_prove_a_false_bound():
    # sqrt(t**2/(1 + w*t)**2) = t/(1 + w*t) > t/2 at t = 1, w = 1/2: false
    aux, state = _case("sqrt(t**2/(1 + w*t)**2) <= t/2", ROOT_OF_QUOTIENT[1])
    search = S.Search(3.0)
    try:
        _, st, act = search.normalize(state, _active(state))
        assert S.root_facts(st.facts)
        got = search.root_refute(st, aux, act, 0)
    except S.OutOfTime:
        got = None
    assert got is None


def test_square_of_a_positive_root_denominator_gets_its_sign_from_it():
    _, state = _case(*ROOT_OF_QUOTIENT)
    q = C.poly("t*w + 1")
    k = len(state.facts)
    st = state.extend([("a", q, ">")])
    g = C.pscale(C.pmul(q, q), Fraction(3))
    sign, proof = S._square_sign(st, g, {S.canon(C.pmul(q, q)): (q, k)})
    assert sign == 1
    C.prove(proof, st.extend([("a", C.pscale(g, -1), ">=")]), {}, {})
    assert S._square_sign(st, C.pscale(g, -1), {S.canon(C.pmul(q, q)): (q, k)}) is None  # -3*q**2 < 0


def test_bernstein_subdivision_stops_at_the_deadline_and_remembers_failures():
    # t**2 - t + 1/8 >= 0 holds near t = 0 and t = 1: no subdivision refutes it
    _, state = _case("t**2 - t + 1/8 < 0", ["0 <= t", "t <= 1"])
    facts, active = state.facts, _active(state)
    with pytest.raises(S.OutOfTime):
        S.bernstein_close(facts, active, deadline=0.0)
    failed: set = set()
    assert S.bernstein_close(facts, active, max_boxes=16, failed=failed) is None
    assert len(failed) == 1
    with pytest.raises(S.OutOfTime):  # a remembered failure is not subdivided again, the others are
        S.bernstein_close(facts, active, max_boxes=32, deadline=0.0, failed=failed)
    assert S.bernstein_close(facts, active, max_boxes=16, deadline=0.0, failed=failed) is None


# a lemma chain's last step: y <= X*d*w and X <= 1/2 (X = t/(1 + t)) give y <= d*w/2 by
# d*w*(1/2 - X) + (X*d*w - y) + (y - d*w/2) = 0: over the common denominator, three facts times (1 + t)**k
CHAIN = ["0 <= t", "t <= 1", "d >= 0", "w >= 0", "y <= t/(1 + t)*d*w", "t/(1 + t) <= 1/2"]


def _normalized(formula, domain):
    aux, state = _case(formula, domain)
    cuts, st, act = S.Search(10.0).normalize(state, _active(state))
    return aux, state, cuts, st, act


def test_chain_close_combines_the_facts_as_rational_functions():
    from certify.ledger.methods.certificates.chain import chain_close

    aux, state, cuts, st, act = _normalized("y <= d*w/2", CHAIN)
    view = [f if i in act else ("done",) for i, f in enumerate(st.facts)]
    assert S.lp_close(view, 1) is None and S.lp_close(view, 2) is None  # the products tried before it
    proof = chain_close(st.facts, act)
    assert proof is not None
    proof = S.nest(cuts, proof)
    C.prove(proof, state, aux, {})
    with pytest.raises(C.Reject):
        C.prove(_mutated(proof), state, aux, {})


def test_chain_close_does_not_prove_a_false_chain():
    from certify.ledger.methods.certificates.chain import chain_close

    _, _, _, st, act = _normalized("y <= d*w/3", CHAIN)  # false at t = 1, d = w = 1, y = 1/2
    assert chain_close(st.facts, act) is None


def test_sign_of_ignores_repeated_linear_facts_and_reuses_its_answer():
    # a lemma's instantiation repeats the domain's facts: the sign proof and its cache key stay the same
    _, state = _domain(["0 <= t", "t <= 1", "w > 0"])
    facts = state.facts
    lin = S.distinct_linear(facts, _active(state))
    again = state.extend([facts[i] for i in lin] + [("a", C.pscale(facts[lin[0]][1], 2), facts[lin[0]][2])])
    assert S.distinct_linear(again.facts, _active(again)) == lin
    neg = state.extend([("a", C.pscale(facts[lin[0]][1], -1), ">=")])  # -p >= 0 is not p >= 0
    assert len(S.distinct_linear(neg.facts, _active(neg))) == len(lin) + 1
    search = S.Search(10.0)
    d = C.poly("t**2 - t + 1 + t*w")
    first = search.sign_of(state, d, _active(state))
    second = search.sign_of(again, d, _active(again))
    assert first is not None and second is not None and len(search.signs) == 1
    for st, (sign, proof) in ((state, first), (again, second)):
        assert sign == 1
        C.prove(proof, st.extend([("a", C.pscale(d, -1), ">=")]), {}, {})
