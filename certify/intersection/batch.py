"""Many pairs of curves at once: the first float search of :func:`certify.intersect` (with its float64 proofs)
for every pair in one call, each pair decided as "apart", "crossings" or "undecided".

For two polynomial curves of degree 2 or 3 (the pairs :func:`certify.intersect` sends to :class:`.search.Search`
with elimination affordable), :meth:`.seeding.Seeding.first_search` runs the float search at the depth
:func:`settings` gives (2^-12 for the default tol) with the pair budget ``ELIMINATE_FLOAT_ALIVE``, every
claim proved in float64 ball arithmetic (:func:`.floatproof.prove`). When that search leaves no stubborn or
leftover pair and does not hit its budget, and every claim's proof succeeded with its zero's enclosure
either inside (0, 1)^2 and at most ``tol * FLOAT_BOX`` wide or outside [0, 1]^2, the search goes no further:
:meth:`.proved.Proved.take_proof` records each inner zero as the balls of :func:`.proved.float_balls` with the
point of :func:`.proved.float_point` (when the balls lie in the proved region and no two enclosures meet),
and nothing else is done. :func:`decide` makes exactly these tests and returns exactly these balls:

* ``APART`` — every pair of pieces pruned by the rigorous float enclosures (:mod:`.floatsearch`), and every
  claim proved to hold its only zero outside the domain: the curves do not meet; intersect returns nothing.
* ``CROSSINGS`` — the zeros in the domain, each in a box proved to hold exactly it (Krawczyk, :mod:`.floatproof`);
  there are no others (everything else was pruned).
* ``UNDECIDED`` — anything else (tangencies, end points, wide enclosures, failed proofs): for the caller's
  per-pair path.

The C kernel (``batch``, :mod:`certify.kernel._cintersect`) runs the float search and the proofs of all pairs
in one call with the code of its ``search``; without it the same search runs per pair in numpy
(:func:`.floatsearch.search_numpy`, operation for operation the same floats), so both give the same answer.
"""
from __future__ import annotations

import numpy as np
from flint import ctx

from ..kernel.backend import intersect_kernel as _kernel
from .criteria import effective_criterion
from .floats import float_curve
from .floatsearch import FLAT, FLOAT_MIN_WIDTH, _RESOLVE, pair_data, scaled, search as float_search
from .proved import FLOAT_BOX, float_balls, float_point, point_scale
from .regions import disjoint, holds
from .seeding import ELIMINATE_FLOAT_ALIVE, SHALLOW_DEPTH
from .validate import check_max_depth

APART, CROSSINGS, UNDECIDED = 0, 1, 2
CRITERION = "best"  # the default criterion of certify.intersect


def eligible(curve) -> bool:
    """The pairs of such curves are decided here: polynomial, of degree 2 or 3."""
    return 2 <= curve.degree <= 3 and curve.is_polynomial


def settings(tol: float) -> dict:
    """The parameters of the first float search of intersect(a, b, tol=tol) for two eligible curves
    (:class:`.search.Search`, :meth:`.seeding.Seeding.first_search`; elimination is affordable for them)."""
    leaf, cap = check_max_depth(None, tol)
    if min(leaf, cap) > SHALLOW_DEPTH:
        leaf, cap = SHALLOW_DEPTH, SHALLOW_DEPTH
    return {"leaf_w": 2.0 ** -leaf, "cap": cap, "max_alive": ELIMINATE_FLOAT_ALIVE,
            "float_box": tol * FLOAT_BOX, "prec": max(128, check_max_depth(None, tol)[1] + 80), "tol": tol}


def _scaled(curve):
    fc = float_curve(curve)
    return fc, scaled(fc, fc.e, effective_criterion(CRITERION, fc.n))


def classify(out, float_box: float) -> int:
    """The decision on one pair from its float search with proofs (an :class:`.floatsearch.Outcome`), the
    tests :func:`decide` documents (the C kernel's ``batch`` makes the same)."""
    if out.budget or out.stubborn or out.leftovers:
        return UNDECIDED
    inner = False
    for proof in out.proofs:
        if proof is None:
            return UNDECIDED
        elo, ehi, flo, fhi = proof[:4]
        if elo > 0.0 and ehi < 1.0 and flo > 0.0 and fhi < 1.0:
            if ehi - elo > float_box or fhi - flo > float_box:
                return UNDECIDED
            inner = True
        elif not (ehi < 0.0 or elo > 1.0 or fhi < 0.0 or flo > 1.0):
            return UNDECIDED
    return CROSSINGS if inner else APART


def _search_all(data: list, ia, ib, st: dict, backend: str | None) -> tuple:
    """(status per pair, {k: (claims, proofs)} of the CROSSINGS pairs, {k: direct states} where the C kernel
    computed them: ``arrangement.floatpairs.direct_records`` without the curve numbers) from the float
    searches."""
    if backend != "numpy" and _kernel is not None:
        specs = [sc.spec for _fc, sc in data]
        status, found = _kernel.batch(specs, np.ascontiguousarray(ia, dtype=np.int64),
                                      np.ascontiguousarray(ib, dtype=np.int64), st["leaf_w"], st["cap"], FLAT,
                                      FLOAT_MIN_WIDTH, _RESOLVE, st["max_alive"], 1.0, st["float_box"], st["tol"])
        return (np.frombuffer(status, dtype=np.uint8).copy(), {k: (c, p) for k, c, p, _ in found},
                {k: d for k, _, _, d in found})
    status = np.empty(len(ia), dtype=np.uint8)
    found = {}
    for k, (i, j) in enumerate(zip(ia.tolist(), ib.tolist())):
        fa, fb = data[i][0], data[j][0]
        crit_a, crit_b = effective_criterion(CRITERION, fa.n), effective_criterion(CRITERION, fb.n)
        pd = pair_data(fa, fb, crit_a, crit_b, st["leaf_w"], st["cap"])
        out = float_search(pd, "numpy", prove=True, max_alive=st["max_alive"])
        status[k] = classify(out, st["float_box"])
        if status[k] == CROSSINGS:
            found[k] = (out.claims, out.proofs)
    return status, found, {}


def _zeros(claims, proofs, scale) -> list | None:
    """The (t, s, point) balls take_proof records for the claims of a CROSSINGS pair; None when it would do
    more (a ball box leaving its proved region, two enclosures that meet)."""
    got = []
    for claim, proof in zip(claims, proofs):
        elo, ehi, flo, fhi = proof[:4]
        if not (elo > 0.0 and ehi < 1.0 and flo > 0.0 and fhi < 1.0):
            continue  # its zero lies outside the domain
        kt, ks, outer = float_balls(proof)
        if not holds((claim[2:], None, None, claim), kt, ks, outer):
            return None
        if not all(disjoint(outer, o) for _t, _s, _p, o in got):
            return None
        got.append((kt, ks, float_point(proof, scale), outer))
    return [g[:3] for g in got]


def decide_floats(curves: list, ia, ib, tol: float, backend: str | None = None) -> tuple:
    """The float part of :func:`decide`: (status, found, exponents, direct) — status[k] APART, CROSSINGS (before
    the balls are built) or UNDECIDED; found[k] = (claims, proofs) of a CROSSINGS pair; exponents[k] the pair's
    point exponent (points of the float data are the curves' scaled by 2^-e); direct[k], where the C kernel
    gives it, the record states of ``arrangement.floatpairs.direct_records`` (without the curve numbers) or
    None."""
    ia, ib = np.asarray(ia, dtype=np.int64), np.asarray(ib, dtype=np.int64)
    st = settings(tol)
    data = [_scaled(c) for c in curves]
    es = np.array([fc.e for fc, _ in data], dtype=np.int64)
    same = es[ia] == es[ib]  # one point exponent (else intersect rescales: left to it)
    status = np.full(len(ia), UNDECIDED, dtype=np.uint8)
    found: dict = {}
    direct: dict = {}
    k_same = np.flatnonzero(same)
    if not len(k_same):
        return status, found, es[ia], direct
    got, raw, states = _search_all(data, ia[k_same], ib[k_same], st, backend)
    status[k_same] = got
    for k, v in raw.items():
        found[int(k_same[k])] = v
    for k, v in states.items():
        direct[int(k_same[k])] = v
    return status, found, es[ia], direct


def zeros_of(claims, proofs, e: int, tol: float) -> list | None:
    """The (t, s, point) balls of a CROSSINGS pair's zeros, as intersect(a, b, tol=tol) returns them, or None
    where it would do more (:func:`_zeros`)."""
    with ctx.workprec(settings(tol)["prec"]):
        return _zeros(claims, proofs, point_scale(e))


def decide(curves: list, ia, ib, tol: float, backend: str | None = None) -> tuple[np.ndarray, dict]:
    """For each pair (curves[ia[k]], curves[ib[k]]) of eligible curves (:func:`eligible`; ``tol`` checked as
    intersect checks it): (status, zeros) — status[k] one of APART, CROSSINGS, UNDECIDED (module docstring),
    zeros[k] for a CROSSINGS pair the list of (t, s, point) balls of its zeros, as intersect(a, b, tol=tol)
    returns them. ``backend``: "numpy" for the Python path (default: the C kernel when built)."""
    status, found, es, _ = decide_floats(curves, ia, ib, tol, backend)
    zeros: dict = {}
    for k, (claims, proofs) in found.items():
        z = zeros_of(claims, proofs, int(es[k]), tol)
        if z is None:
            status[k] = UNDECIDED
        else:
            zeros[k] = z
    return status, zeros
