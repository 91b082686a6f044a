""":func:`flatten`: validation, the working precision, the method, the error ball, the statistics."""
from __future__ import annotations

import math
import time

from flint import ctx, fmpq

from ..curve import RationalBezier
from ..errors import InvalidCurveError
from ..kernel.balls import round_to_bits
from ..kernel.numbers import to_fmpq
from .criteria import check_criterion
from .error import error_ball
from .methods import FloatPiece, Piece, Run, adaptive, greedy, uniform
from .prepared import Prepared
from .result import Flattening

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
            uniform(run, pieces)
        search_done = time.thread_time()
        fast = [p for p in pieces if isinstance(p, FloatPiece)]
        for p, v in zip(fast, prep.vertices([p.b for p in fast], translated=False)):
            p.P = v  # the exact vertex, computed in a batch
        lo, hi = error_ball(pieces, prep.polynomial, stats, degree=prep.n, dim=prep.dim, prep=prep)
    lo, hi = round_to_bits(lo, up=False), round_to_bits(hi, up=True)
    if hi > level:  # impossible unless a certified test is wrong: never return an uncertified polyline
        raise AssertionError(f"internal error: certified bound {hi} exceeds eps {eps}")
    params = [fmpq(0)] + [p.b for p in pieces]
    points = tuple([prep.untranslate(prep.vertex(fmpq(0)))] + [p.P if isinstance(p, FloatPiece) else
                                                              prep.untranslate(p.B) for p in pieces])
    end = time.thread_time()
    stats["seconds"] = end - start
    stats["seconds_error"] = end - search_done
    return Flattening(tuple(params), points, (lo, hi), eps, method, criterion, stats)


def _segment(run: Run, pieces: list) -> None:
    """Degree 1: the curve is its own segment (positive weights only change the speed along it)."""
    frame = run.frame(run.vertex(fmpq(0)), run.vertex(fmpq(1)), run.prep.hom_arb)
    from .criteria import Verdict

    pieces.append(Piece(fmpq(0), fmpq(1), frame, Verdict(True, fmpq(0), "segment")))
