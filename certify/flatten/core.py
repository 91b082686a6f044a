""":func:`flatten`: validation, the working precision, the method, the error ball, the statistics."""
from __future__ import annotations

import math
import time

from flint import arb, ctx, fmpq

from ..curve import RationalBezier
from ..errors import InvalidCurveError
from ..numbers import to_fmpq
from . import apriori
from .bernstein import split
from .criteria import check_criterion
from .error import error_ball
from .methods import Piece, Run, adaptive, greedy
from .prepared import Prepared
from .result import Flattening, round_to_bits

METHODS = ("adaptive", "greedy", "uniform")


def check_eps(eps) -> fmpq:
    """eps as an exact positive rational; InvalidCurveError for <= 0, NaN, infinity or a non-number."""
    if isinstance(eps, float) and math.isnan(eps):
        raise InvalidCurveError("eps must be a positive number, got nan")
    q = to_fmpq(eps, "eps")
    if q <= 0:
        raise InvalidCurveError(f"eps must be > 0, got {q}")
    return q


def _stats() -> dict:
    return {"certified_tests": 0, "estimates": 0, "search_evaluations": 0, "certificate_boxes": 0,
            "certification_backoffs": 0, "splits": 0, "certified_by": {}, "error_refined": 0,
            "error_boxes": 0}


def flatten_curve(curve, eps, method: str = "greedy", criterion: str = "best") -> Flattening:
    if not isinstance(curve, RationalBezier):
        raise InvalidCurveError(f"curve must be a certify.RationalBezier, got {type(curve).__name__}")
    eps = check_eps(eps)
    if not isinstance(method, str) or method not in METHODS:
        raise InvalidCurveError(f"unknown method {method!r}; known: {', '.join(METHODS)}")
    criterion = check_criterion(criterion, curve)
    level = round_to_bits(eps, up=False)  # certify at a 53-bit dyadic <= eps (see Flattening.error)
    start = time.thread_time()
    stats = _stats()
    prep = Prepared(curve, eps)
    stats["prec"] = prep.prec
    with ctx.workprec(prep.prec):
        prep.arb_lists()
        run = Run(prep, criterion, level, stats)
        pieces: list[Piece] = []
        if curve.degree == 1:
            _segment(run, pieces)
        elif method == "greedy":
            greedy(run, pieces)
        elif method == "adaptive":
            adaptive(run, fmpq(0), fmpq(1), prep.hom_arb, prep.hom_float, pieces)
        else:
            _uniform(run, pieces)
        search_done = time.thread_time()
        lo, hi = error_ball(pieces, prep.polynomial, stats)
    lo, hi = round_to_bits(lo, up=False), round_to_bits(hi, up=True)
    if hi > level:  # impossible unless a certified test is wrong: never return an uncertified polyline
        raise AssertionError(f"internal error: certified bound {hi} exceeds eps {eps}")
    params = [fmpq(0)] + [p.b for p in pieces]
    points = tuple(prep.untranslate(v) for v in [pieces[0].frame.chord.A] + [p.frame.chord.B for p in pieces])
    end = time.thread_time()
    stats["seconds"] = end - start
    stats["seconds_error"] = end - search_done
    return Flattening(tuple(params), points, (lo, hi), eps, method, criterion, stats)


def _segment(run: Run, pieces: list) -> None:
    """Degree 1: the curve is its own segment (positive weights only change the speed along it)."""
    frame = run.frame(run.vertex(fmpq(0)), run.vertex(fmpq(1)), run.prep.hom_arb)
    from .criteria import Verdict

    pieces.append(Piece(fmpq(0), fmpq(1), frame, Verdict(True, fmpq(0), "segment")))


def _uniform(run: Run, pieces: list) -> None:
    """The a priori count, then every piece certified; a piece that fails both the criterion and the true
    deviation test means the a priori count failed: it is split adaptively and counted."""
    from .criteria import test

    prep, stats = run.prep, run.stats
    cnt = apriori.count(prep.curve, run.eps)
    stats["apriori_formula"] = cnt.formula
    stats["apriori_count"] = cnt.k
    stats["apriori_c"] = str(cnt.c)
    # Wang's formula for every degree; the rational counts' steps are proved in the ledger for n = 2..4
    stats["apriori_proved_in_ledger"] = cnt.formula in ("wang", "segment") or prep.n <= 4
    stats["apriori_failures"] = 0
    stats["apriori_needed_true"] = 0
    ts = cnt.params()
    right, right_f = prep.hom_arb, prep.hom_float
    B = run.vertex(ts[0])
    for a, b in zip(ts, ts[1:]):
        A, B = B, run.vertex(b)
        if b == 1:
            hom, hf, rest, rest_f = right, right_f, None, None
        else:
            tau = (b - a) / (1 - a)
            hom, rest = split(right, arb(tau))
            hf, rest_f = split(right_f, float(tau))
        frame = run.frame(A, B, hom)
        est = run.estimate(hf)
        verdict = run.certify(frame, est)
        if not verdict.ok:
            v = test(frame, "true", run.eps)
            stats["certificate_boxes"] += v.boxes
            if v.ok:
                stats["apriori_needed_true"] += 1
                verdict = v
        if verdict.ok:
            pieces.append(Piece(a, b, frame, verdict, est, hf))
        else:
            stats["apriori_failures"] += 1
            adaptive(run, a, b, hom, hf, pieces)
        right, right_f = rest, rest_f
