"""Shared helpers for the intersection tests and benchmark: peer fixtures, expected values, and the
checker that compares an intersector result with exact truth (the oracle or the fixture data).

Naming: the peer fixtures say B1(s_k) = B2(t_k) (s on curve1, t on curve2). Our API says
intersect(a, b) gives .t on a and .s on b. So fixture ``curve1_params`` are our ``.t`` and
``curve2_params`` our ``.s``.
"""
from __future__ import annotations

import json
import random
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

from flint import arb, ctx, fmpq, fmpq_poly

from certify.curve import RationalBezier
from certify.io import curve_from_dict
from certify.oracle import AlgebraicReal, OracleResult, real_roots_in_unit_interval

#: the peer fixtures, vendored with their licence and notice (tests/data/peers/bezier/NOTICE.md)
PEER_DIR = Path(__file__).resolve().parent / "data" / "peers" / "bezier"

#: tolerance for fixture values that are only "the double nearest to an irrational value" (no minimal
#: polynomial given): a ball of this radius around the double. 2^-40 is far above a few ULPs near [0, 1]
#: and far below any distance between two distinct fixture intersections.
DOUBLE_TOL = 2.0 ** -40

#: a reported overlap range may exceed the true range by this much (it is an outward enclosure of
#: algebraic endpoints; the intersector encloses them to about 1e-9, even rational ones: seen 1.2e-9 on
#: CUBIC vs its right part). Anything wider is a false overlap claim.
OVERLAP_SLACK = fmpq(1, 2 ** 28)


def load_peer():
    curves_raw = json.loads((PEER_DIR / "curves.json").read_text(), parse_float=str)
    cases = json.loads((PEER_DIR / "curve_intersections.json").read_text(), parse_float=str)
    curves = {k: curve_from_dict({"control_points": v["control_points"]}) for k, v in curves_raw.items()}
    return curves, cases


def parse_number(x) -> fmpq | float:
    """Exact fmpq for ints, "p/q" and hex strings (hex is exact, but see :func:`expected_value`)."""
    if isinstance(x, int):
        return fmpq(x)
    if isinstance(x, str):
        if "x" in x.lower():
            f = Fraction(float.fromhex(x))
            return fmpq(f.numerator, f.denominator)
        f = Fraction(x)
        return fmpq(f.numerator, f.denominator)
    raise TypeError(x)


def is_hex(x) -> bool:
    return isinstance(x, str) and "x" in x.lower()


@dataclass
class Expected:
    """An expected parameter value: exact (``alg``: AlgebraicReal) or a tolerance ball (``approx``)."""

    raw: object
    alg: AlgebraicReal | None = None
    approx: fmpq | None = None  # the double, exactly
    source: str = ""

    def ball(self, bits: int = 200) -> arb:
        if self.alg is not None:
            return self.alg.ball(bits)
        with ctx.workprec(max(ctx.prec, bits + 30)):
            return arb(self.approx) + arb(0, DOUBLE_TOL)

    @property
    def exact(self) -> bool:
        return self.alg is not None

    def __float__(self) -> float:
        return float(self.alg) if self.alg is not None else float(Fraction(int(self.approx.p), int(self.approx.q)))


def expected_value(raw, poly=None) -> Expected:
    """Exact where the fixture allows: integers / "p/q" exactly; a hex double with a minimal polynomial
    -> the root of that polynomial in [0, 1] nearest to the double (isolated exactly); a bare hex double
    -> a tolerance ball of radius DOUBLE_TOL (the fixture only gives the nearest double)."""
    v = parse_number(raw)
    if not is_hex(raw):
        return Expected(raw, alg=AlgebraicReal.rational(v), source="rational")
    if poly is None:
        return Expected(raw, approx=v, source="double±tol")
    p = fmpq_poly([fmpq(int(c)) for c in poly])
    roots = [r for r, _m in real_roots_in_unit_interval(p)]
    x = float(Fraction(int(v.p), int(v.q)))
    near = [r for r in roots if abs(float(r) - x) < 1e-9]
    if len(near) != 1:
        raise AssertionError(f"fixture value {raw}: {len(near)} roots of {poly} near it")
    return Expected(raw, alg=near[0], source="minimal polynomial")


#: cases whose minimal polynomials describe an *idealised* curve, not the given data: in case 46 curve
#: 64 has a hex control point that only approximates the algebraic value making the curves tangent, so
#: the exact intersections of the data differ from the polynomials' roots (by ~1e-16, and the tangency
#: splits into two crossings ~1.4e-9 apart: see test_intersect_oracle). Their values are used as doubles.
IDEALISED_POLY_CASES = {46}


def expected_pairs(case) -> list[tuple[Expected, Expected]]:
    p1, p2 = case["curve1_params"], case["curve2_params"]
    q1 = case.get("curve1_polys") or [None] * len(p1)
    q2 = case.get("curve2_polys") or [None] * len(p2)
    if case["id"] in IDEALISED_POLY_CASES:
        q1, q2 = [None] * len(p1), [None] * len(p2)
    return [(expected_value(a, pa), expected_value(b, pb)) for a, b, pa, pb in zip(p1, p2, q1, q2)]


# ---------------------------------------------------------------------------------------------------
# ball utilities
# ---------------------------------------------------------------------------------------------------

def contains(box: arb, x: arb) -> bool:
    return bool(box.contains(x))


def disjoint(box: arb, x: arb) -> bool:
    return not box.overlaps(x)


def width(x: arb) -> float:
    return float(2 * x.rad())


def _lohi(x: arb) -> tuple[fmpq, fmpq]:
    from certify.kernel.balls import endpoints as arb_endpoints

    return arb_endpoints(x)


def point_in_box(point_ball_fn, tbox: arb, sbox: arb, max_bits: int = 2000) -> bool | None:
    """True if the exact point (given by a refinable ball function bits -> (t, s)) lies in the box,
    False if it lies outside, None if undecidable at max_bits (the point is on the box boundary)."""
    bits = 100
    while bits <= max_bits:
        with ctx.workprec(bits + 40):
            tb, sb = point_ball_fn(bits)
            if tbox.contains(tb) and sbox.contains(sb):
                return True
            if not tbox.overlaps(tb) or not sbox.overlaps(sb):
                return False
        bits *= 2
    return None


def covered(lo: fmpq, hi: fmpq, intervals: list[tuple[fmpq, fmpq]]) -> bool:
    """[lo, hi] is inside the union of the closed intervals."""
    cur = lo
    for a, b in sorted(intervals):
        if a > cur:
            break
        if b > cur:
            cur = b
        if cur >= hi:
            return True
    return cur >= hi


# ---------------------------------------------------------------------------------------------------
# checking an intersector result
# ---------------------------------------------------------------------------------------------------

@dataclass
class Truth:
    """Exact truth for one pair: points as refinable ball functions with flags, and overlaps."""

    points: list  # list of (label, ball_fn(bits)->(t, s), transversal: bool|None, on_overlap: bool)
    overlaps: list  # list of (t_lo, t_hi, s_lo, s_hi) fmpq
    exact: bool = True  # False when some points are only tolerance balls (then containment -> overlap)


def truth_from_oracle(o: OracleResult) -> Truth:
    pts = [(repr(p), p.ball, p.transversal, p.on_overlap) for p in o.points]
    ovs = [(v.t_lo, v.t_hi, v.s_lo, v.s_hi) for v in o.overlaps]
    return Truth(pts, ovs)


def truth_from_fixture(case) -> Truth:
    pts = []
    exact = True
    for k, (et, es) in enumerate(expected_pairs(case)):
        exact = exact and et.exact and es.exact

        def fn(bits, et=et, es=es):
            return et.ball(bits), es.ball(bits)

        # transversality is not in the fixture (a "tangent" case may also have transversal crossings,
        # e.g. case 47): it is checked against the oracle, not here
        pts.append((f"case {case['id']} #{k} (t={float(et):.17g} [{et.source}], s={float(es):.17g} [{es.source}])", fn,
                    None, False))
    return Truth(pts, [], exact)


def check_result(res, truth: Truth, tol: float, *, name: str = "", require_complete: bool = True,
                 check_overlaps: bool = True) -> list[str]:
    """Every failure, as text. An empty list means: complete, no truth point missed, every `unique` box
    holds exactly one truth point and it is transversal, every cluster has width <= tol, and every
    reported overlap is a true overlap (within tol) and every true overlap is covered."""
    fails = []
    boxes = list(res.intersections)
    ovs = list(res.overlaps)
    if require_complete and not res.complete:
        fails.append(f"{name}: complete is False")
    tolq = fmpq(Fraction(tol).numerator, Fraction(tol).denominator)
    slack = max(tolq, OVERLAP_SLACK)
    # overlaps: true overlaps must be covered by reported overlaps + boxes (in t and in s)
    ov_t = [_lohi(o.t) for o in ovs]
    ov_s = [_lohi(o.s) for o in ovs]
    box_t = [_lohi(b.t) for b in boxes]
    box_s = [_lohi(b.s) for b in boxes]
    for (tl, th, sl, sh) in truth.overlaps:
        if th > tl and not (covered(tl, th, ov_t + box_t) and covered(sl, sh, ov_s + box_s)):
            fails.append(f"{name}: true overlap t in [{tl}, {th}], s in [{sl}, {sh}] not covered by overlaps "
                         f"{[(str(a), str(b)) for a, b in ov_t]}")
    if check_overlaps:
        for o, (ol, oh), (sl2, sh2) in zip(ovs, ov_t, ov_s):
            ok = False
            for (tl, th, sl, sh) in truth.overlaps:
                if ol >= tl - slack and oh <= th + slack and sl2 >= sl - slack and sh2 <= sh + slack:
                    ok = True
            if not ok:
                # a degenerate overlap (width <= tol) around a touching point is acceptable
                if oh - ol <= tolq and sh2 - sl2 <= tolq and any(
                        point_in_box(fn, o.t, o.s) for (_l, fn, _tr, _ov) in truth.points):
                    ok = True
            if not ok:
                fails.append(f"{name}: reported overlap t={o.t} s={o.s} is not a true overlap")
    # each truth point: inside some box or overlap
    for label, fn, _tr, _on in truth.points:
        found = False
        undecided = False
        for b in boxes:
            r = _in_box(fn, b.t, b.s, truth.exact)
            if r:
                found = True
                break
            if r is None:
                undecided = True
        if not found:
            for o in ovs:
                r = _in_box(fn, o.t, o.s, truth.exact)
                if r:
                    found = True
                    break
        if not found:
            fails.append(f"{name}: MISSED intersection {label}" + (" (on a box boundary)" if undecided else ""))
    # unique boxes: exactly one truth point, transversal (not on an overlap)
    for b in boxes:
        if b.status == "unique":
            inside = [(label, tr, on) for (label, fn, tr, on) in truth.points if _in_box(fn, b.t, b.s, truth.exact)]
            if len(inside) != 1:
                fails.append(f"{name}: FALSE unique box t={b.t} s={b.s}: holds {len(inside)} true intersections")
            elif inside[0][1] is False or inside[0][2]:
                fails.append(f"{name}: FALSE unique box t={b.t} s={b.s}: its intersection {inside[0][0]} is not "
                             f"transversal")
        elif b.status == "cluster":
            wt, ws = width(b.t), width(b.s)
            if wt > tol * (1 + 1e-9) or ws > tol * (1 + 1e-9):
                fails.append(f"{name}: cluster box wider than tol={tol}: t width {wt:.3g}, s width {ws:.3g}")
        else:
            fails.append(f"{name}: unknown status {b.status!r}")
    return fails


def _in_box(fn, tbox, sbox, exact: bool):
    """Containment for exact truth; a coordinate known only as a tolerance ball (a fixture double) counts
    as inside when its ball meets the box (the true value is within the ball, so a box missing the whole
    ball certainly misses it)."""
    if exact:
        return point_in_box(fn, tbox, sbox)
    tb, sb = fn(200)
    half = arb(DOUBLE_TOL) / 2

    def ok(box, x):
        return bool(box.overlaps(x)) if x.rad() >= half else bool(box.contains(x))

    return ok(tbox, tb) and ok(sbox, sb)


# ---------------------------------------------------------------------------------------------------
# random corpus
# ---------------------------------------------------------------------------------------------------

def _rand_q(rng: random.Random, den: int = 64) -> fmpq:
    return fmpq(rng.randint(0, den), den)


def random_weight(rng: random.Random) -> fmpq:
    """A rational weight log-uniform in [1e-3, 1e3], with a small denominator."""
    e = rng.uniform(-3, 3)
    x = 10 ** e
    f = Fraction(x).limit_denominator(1000 if x < 1 else 8)
    if f <= 0:
        f = Fraction(1, 1000)
    return fmpq(f.numerator, f.denominator)


def random_curve(rng: random.Random, degree: int, rational: bool = True) -> RationalBezier:
    pts = [(_rand_q(rng), _rand_q(rng)) for _ in range(degree + 1)]
    ws = [random_weight(rng) for _ in range(degree + 1)] if rational else None
    return RationalBezier(pts, ws)


def random_pairs(n: int, seed: int = 20261212, rational: bool = True):
    """n seeded pairs of degrees 1-5, weights log-uniform in [1e-3, 1e3]. Every other pair is biased to
    cross (a runs from x = 0 to x = 1, b from y = 0 to y = 1), the rest are unconstrained."""
    rng = random.Random(seed)
    out = []
    for k in range(n):
        da, db = rng.randint(1, 5), rng.randint(1, 5)
        a, b = random_curve(rng, da, rational), random_curve(rng, db, rational)
        if k % 2 == 0:
            pa = list(a.points)
            pa[0], pa[-1] = (fmpq(0), pa[0][1]), (fmpq(1), pa[-1][1])
            pb = list(b.points)
            pb[0], pb[-1] = (pb[0][0], fmpq(0)), (pb[-1][0], fmpq(1))
            a, b = RationalBezier(pa, a.weights), RationalBezier(pb, b.weights)
        out.append((a, b))
    return out
