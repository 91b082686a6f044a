""":func:`flatten`: validation, the working precision, the method, the statistics; the exact vertices and the
error ball of the result on first use (:class:`LazyParts`)."""
from __future__ import annotations

import math
import time

from flint import ctx, fmpq

from ..curve import RationalBezier
from ..errors import InvalidCurveError
from ..kernel.balls import round_to_bits
from ..kernel.numbers import exact_float, to_fmpq
from .criteria import check_criterion
from .error import error_ball
from .methods import FloatChunk, FlattenFailure, Run, SegmentLimit, adaptive, expand, greedy, uniform
from .prepared import prepare
from .result import Flattening

METHODS = ("adaptive", "greedy", "uniform")


def check_eps(eps) -> fmpq:
    """eps as an exact positive rational; InvalidCurveError for <= 0, NaN, infinity or a non-number."""
    if isinstance(eps, float) and math.isnan(eps):
        raise InvalidCurveError("eps must be a positive number, got nan")
    q = to_fmpq(eps, "eps")
    if q <= 0:
        raise InvalidCurveError(f"eps must be > 0, got {eps_text(eps, q)}")
    return q


def eps_text(eps, q: fmpq | None = None) -> str:
    """eps as the user wrote it: the string given, the repr of a float, p/q of a rational."""
    if isinstance(eps, str):
        return eps.strip()
    if isinstance(eps, float):
        return repr(eps)
    if q is None:
        q = to_fmpq(eps, "eps")
    return str(q.p) if q.q == 1 else f"{q.p}/{q.q}"


def _stats() -> dict:
    return {"certified_tests": 0, "estimates": 0, "search_evaluations": 0, "certificate_boxes": 0,
            "certification_backoffs": 0, "splits": 0, "certified_by": {}, "error_refined": 0,
            "error_boxes": 0}


def flatten_curve(curve, eps, method: str = "greedy", criterion: str = "best", *, max_segments=None,
                  progress=None, precheck: bool = True, label: str | None = None) -> Flattening:
    """:func:`certify.flatten`; ``precheck=False`` skips the estimate against ``max_segments`` (the count is
    still checked during the run), ``label``: eps as the user wrote it, for messages."""
    if not isinstance(curve, RationalBezier):
        raise InvalidCurveError(f"curve must be a certify.RationalBezier, got {type(curve).__name__}")
    eps, level, text = _tolerance(eps, label)
    if not isinstance(method, str) or method not in METHODS:
        raise InvalidCurveError(f"unknown method {method!r}; known: {', '.join(METHODS)}")
    criterion = check_criterion(criterion, curve)
    if max_segments is not None and (isinstance(max_segments, bool) or not isinstance(max_segments, int)
                                     or max_segments < 1):
        raise InvalidCurveError(f"max_segments must be a positive integer or None, got {max_segments!r}")
    if curve.degree == 1:  # a segment is its own polyline (positive weights only change the speed along it)
        stats = _stats()
        stats.update(prec=64, seconds=0.0, worst_piece=0, seconds_error=0.0)
        pts = curve.points
        return Flattening((fmpq(0), fmpq(1)), (pts[0], pts[-1]), (fmpq(0), fmpq(0)), eps, method, criterion,
                          stats, None, text)
    prep = prepare(curve, eps)
    c = prep.data.standardising_c
    if c is not None:  # end weights far apart: flatten the same curve in the parameter of its standard form
        inner = flatten_curve(RationalBezier(curve.points, [w * c ** (curve.degree - i) for i, w in
                                                            enumerate(curve.weights)]),
                              eps, method, criterion, max_segments=max_segments,
                              progress=progress, precheck=precheck, label=text)
        inner.stats["reparametrised_c"] = str(c)
        return Flattening(None, None, None, inner.eps, method, criterion, inner.stats,
                          Reparametrised(inner._lazy, c), text)
    start = time.thread_time()
    stats = _stats()
    stats["prec"] = prep.prec
    work = level * prep.scale if prep.data.scale_exponent else level
    _check_resolution(prep, text)
    if max_segments is not None and precheck:
        from .budget import check_budget

        stats["segments_estimate"] = check_budget(prep, method, max_segments, text)
    run = Run(prep, criterion, work, stats)
    run.eps_text, run.limit, run.progress = text, max_segments, progress
    out: list = []
    with ctx.workprec(prep.prec):
        if method == "greedy":
            greedy(run, out)
        elif method == "adaptive":
            adaptive(run, fmpq(0), fmpq(1), prep.hom_arb, prep.hom_float, out)
        else:
            uniform(run, out)
    stats["seconds"] = time.thread_time() - start
    return Flattening(None, None, None, eps, method, criterion, stats, LazyParts(run, out, level), text)


class Reparametrised:
    """The lazy parts of a flattening made in the parameter u of the curve with weights w_i c^(n-i) ...
    mapped back to the curve's parameter t = u / (u + c (1 - u)) (same vertices, same error ball)."""

    __slots__ = ("inner", "c", "segments", "dim")

    def __init__(self, inner, c: fmpq):
        self.inner, self.c = inner, c
        self.segments, self.dim = inner.segments, inner.dim

    def _t(self, u):
        u = fmpq(*u.as_integer_ratio()) if isinstance(u, float) else u
        return u / (u + self.c * (1 - u))

    def params(self) -> list:
        return [self._t(u) for u in self.inner.params()]

    def params_float(self):
        import numpy as np

        return np.array([int(t.p) / int(t.q) for t in self.params()], dtype=float)

    def points(self, params) -> list:
        return self.inner.points(self.inner.params())

    def points_float(self):
        return self.inner.points_float()

    def error_bounds(self) -> tuple:
        return self.inner.error_bounds()


_TOLERANCES: dict = {}


def _tolerance(eps, label):
    """(eps exact, the level certified: a 53-bit dyadic <= eps (see Flattening.error), eps as the user wrote
    it), kept for the last few eps given as a str or a float."""
    key = (type(eps), eps, label) if isinstance(eps, (str, float)) else None
    hit = _TOLERANCES.get(key) if key is not None else None
    if hit is not None:
        return hit
    text = label or (eps_text(eps) if isinstance(eps, (str, float)) else None)
    q = check_eps(eps)
    out = (q, round_to_bits(q, up=False), text or eps_text(q, q))
    if key is not None:
        if len(_TOLERANCES) > 64:
            _TOLERANCES.clear()
        _TOLERANCES[key] = out
    return out


def _check_resolution(prep, text: str) -> None:
    """FlattenFailure, saying why, when eps is below what the search can resolve on this curve."""
    size, e = prep.size, prep.eps
    if size > 0 and e < prep.data.resolution_floor:
        rel = e / exact_float(size)
        digits = (int(rel.q).bit_length() - int(rel.p).bit_length()) * math.log10(2)  # rel ~ 10^-digits
        shown = f"{float(rel):.3g}" if digits < 300 else f"about 1e-{round(digits)}"
        raise FlattenFailure(
            f"eps = {text} is {shown} of the curve's size: below 2^-60 of it the float estimates that steer "
            "the search are rounding noise, so no piece can be placed (and the polyline would need about "
            f"1e{max(9, round(digits / 2))} segments or more); use a larger eps")


class LazyParts:
    """What a :class:`Flattening` computes on first use from the run that certified its pieces: the exact
    parameters and vertices, their float view, the error ball (:func:`.error.error_ball`)."""

    __slots__ = ("run", "out", "level", "segments", "dim")

    def __init__(self, run: Run, out: list, level: fmpq):
        self.run, self.out, self.level = run, out, level
        self.segments = sum(len(x) if isinstance(x, FloatChunk) else 1 for x in out)
        self.dim = run.prep.dim

    def _raw_params(self) -> list:
        """The parameters t_1 .. t_k: exact floats from the float filter, fmpq from the Arb path."""
        ts: list = []
        for item in self.out:
            if isinstance(item, FloatChunk):
                ts.extend(item.bs)
            else:
                ts.append(item.b)
        return ts

    def params(self) -> list:
        out = [fmpq(0)]
        for t in self._raw_params():
            if isinstance(t, float):
                p, q = t.as_integer_ratio()
                out.append(fmpq(p, q))
            else:
                out.append(t)
        return out

    def params_float(self):
        import numpy as np

        return np.array([0.0] + [float(t) for t in self._raw_params()], dtype=float)

    def points(self, params) -> list:
        return self.run.prep.vertices(list(params), translated=False)

    def points_float(self):
        return self.run.prep.vertex_floats([0.0] + self._raw_params())

    def error_bounds(self) -> tuple:
        run, prep, stats = self.run, self.run.prep, self.run.stats
        start = time.thread_time()
        with ctx.workprec(prep.prec):
            pieces = expand(run, self.out)
            lo, hi = error_ball(pieces, prep.polynomial, stats, degree=prep.n, dim=prep.dim, prep=prep)
        if prep.data.scale_exponent:
            lo, hi = lo / prep.scale, hi / prep.scale
        lo, hi = round_to_bits(lo, up=False), round_to_bits(hi, up=True)
        if hi > self.level:  # impossible unless a certified test is wrong: never return an uncertified polyline
            raise AssertionError(f"internal error: certified bound {hi} exceeds eps {self.level}")
        stats["seconds_error"] = time.thread_time() - start
        return lo, hi


__all__ = ["METHODS", "check_eps", "eps_text", "flatten_curve", "FlattenFailure", "SegmentLimit"]
