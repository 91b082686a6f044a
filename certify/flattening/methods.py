"""The three ways of choosing the vertices: ``adaptive``, ``greedy``, ``uniform``.

Every piece a method keeps has passed the certified test of :mod:`.criteria`; the methods differ only in
which parameters they try.

* ``adaptive`` — midpoint subdivision: a piece that fails the test is halved (the classic scheme whose
  termination criterion the paper improves). Parameters are dyadic.
* ``greedy`` — from each vertex, the next one as far along as the criterion allows: a search on the step
  (bracketing, then a secant on log(criterion) against log(step), the criterion growing like the step
  squared) over dyadic steps with BITS + 1 = 11 significant bits, so a step is within 2^-BITS of the
  largest one found to pass. The search reads float estimates where the criterion has one (``optimal``, ``best``,
  ``true``) and the certified test otherwise; the step it settles on is then certified, and shortened by
  grid steps until it is. For the criterion ``best`` the search and the certificates run in the C kernel of
  :mod:`.floatfilter` (same steps, a rigorous float64 test); a vertex it cannot decide comes back to the
  Arb path here.
* ``uniform`` — the a priori count of :mod:`.apriori` (Wang's formula, Zheng-Sederberg, or this project's
  count for rational curves), each piece then certified after the fact; a piece that fails is split by the
  adaptive method and reported in the statistics (the a priori count failed).
"""
from __future__ import annotations

import math

from flint import arb, fmpq

from ..errors import CertifyError
from . import apriori
from . import estimate as E
from . import floatfilter as FF
from ..kernel.bernstein import restrict_lists, split_lists
from ..kernel.fp import float_down, nearest
from ..kernel.numbers import exact_float
from .criteria import Verdict, test
from .frame import Chord, Frame

BITS = 10  # significant bits of a greedy step (relative resolution 2^-BITS)
RES = 2.0 ** -BITS
TIGHT = 2.0 ** -11  # pieces are first certified at min(eps, estimate (1 + TIGHT)) (a tight error ball)
TIGHT_BOXES = 8  # ... with a small budget: an estimate a little low must not cost a long certificate
MIN_WIDTH = fmpq(1, 2 ** 200)


class FlattenFailure(CertifyError):
    """A piece could not be certified (eps too small for the working precision, or a budget ran out)."""


class Piece:
    """A kept piece [a, b]: its frame (Arb; ``frame.chord.A``, ``.B`` are the exact translated vertices),
    its verdict, and the float estimate of its criterion."""

    __slots__ = ("a", "b", "frame", "verdict", "estimate", "hom_float")

    def __init__(self, a, b, frame, verdict, estimate=None, hom_float=None):
        self.a, self.b, self.frame, self.verdict, self.estimate = a, b, frame, verdict, estimate
        self.hom_float = hom_float

    @property
    def B(self) -> tuple:
        """The exact (translated) end vertex P(b)."""
        return self.frame.chord.B


class FloatPiece:
    """A piece certified by the float filter (:mod:`.floatfilter`): parameters, the certified bound
    ``upper_f`` (an exact float), the float estimates of its criterion and of its deviation (``dev``), its
    float lists (row ``index`` of the kernel's array ``lists``). The :attr:`verdict` and the Arb
    :attr:`frame` are built only when asked for (the error ball refines a few pieces)."""

    __slots__ = ("a", "b", "upper_f", "estimate", "dev", "lists", "index", "_frame", "_run", "P")

    def __init__(self, run, a, b, upper_f, estimate, dev, lists, index):
        self._run, self.a, self.b, self.upper_f, self.estimate, self.dev = run, a, b, upper_f, estimate, dev
        self.lists, self.index, self._frame = lists, index, None
        self.P = None  # the exact vertex P(b) (untranslated), filled in by the caller in a batch

    @property
    def hom_float(self):
        return self.lists[self.index]

    @property
    def verdict(self) -> Verdict:
        return Verdict(True, exact_float(self.upper_f), FF.BY)

    @property
    def B(self) -> tuple:
        return self._run.vertex(self.b)

    @property
    def frame(self) -> Frame:
        if self._frame is None:
            run = self._run
            hom = restrict_lists(run.prep.hom_arb, arb(self.a), arb(self.b))
            self._frame = run.frame(run.vertex(self.a), run.vertex(self.b), hom)
        return self._frame


class Run:
    """Shared state of one flattening: prepared curve, criterion, tolerance, statistics."""

    def __init__(self, prep, criterion: str, eps: fmpq, stats: dict):
        self.prep, self.criterion, self.eps = prep, criterion, eps
        self.eps_float = float(eps)
        self.stats = stats
        self.estimator = None
        if criterion in ("optimal", "best"):
            self.estimator = E.optimal
        elif criterion == "true":
            self.estimator = E.deviation

    # -- pieces -----------------------------------------------------------------------------------
    def vertex(self, t: fmpq) -> tuple:
        return self.prep.vertex(t)

    def frame(self, A: tuple, B: tuple, hom: list) -> Frame:
        """The piece with homogeneous lists ``hom`` between the exact (translated) vertices A and B (the
        chord frame from the end control points, balls containing A and B)."""
        d = self.prep.dim
        if self.prep.polynomial:
            Aa = tuple(h[0] for h in hom)
            Ba = tuple(h[-1] for h in hom)
        else:
            W = hom[d]
            Aa = tuple(h[0] / W[0] for h in hom[:d])
            Ba = tuple(h[-1] / W[-1] for h in hom[:d])
        return Frame(hom, Chord(A, B, Aa, Ba), self.prep.polynomial)

    def estimate(self, hom_float: list):
        """(value, t) float estimate of the criterion, or None when the criterion has no estimator."""
        if self.estimator is None:
            return None
        self.stats["estimates"] += 1
        return self.estimator(hom_float, self.prep.dim, self.prep.polynomial)

    def certify(self, frame: Frame, est=None) -> Verdict:
        """The certified test at eps; with an estimate, first at the tighter level est (1 + TIGHT) (so the
        bound it returns is close to the piece's value), with split points around the estimated maximiser."""
        self.stats["certified_tests"] += 1
        hint = None
        if est is not None and frame.n >= 2:
            value, t = est
            hint = _hint(t, value, self.eps_float)
            if 0 < value and value * (1 + TIGHT) < self.eps_float:
                v = test(frame, self.criterion, exact_float(value * (1 + TIGHT)), hint, TIGHT_BOXES)
                self.stats["certificate_boxes"] += v.boxes
                if v.ok:
                    self._count(v)
                    return v
        v = test(frame, self.criterion, self.eps, hint)
        self.stats["certificate_boxes"] += v.boxes
        if v.ok:
            self._count(v)
        return v

    def _count(self, v: Verdict) -> None:
        by = self.stats["certified_by"]
        by[v.by] = by.get(v.by, 0) + 1


def _hint(t: float, value: float, eps: float):
    """The split point of the certificates: the estimated maximiser t. Split there, a near-parabolic
    function has every Bernstein coefficient of both halves below its maximum (they are its blossom values
    b_j = M - K t^2 (n-j)(n-j-1)/(n(n-1)) for M - K (x - t)^2), so one split usually decides."""
    if not (0.02 < t < 0.98) or not value > 0:
        return None
    return (arb(t),)


# -- adaptive ---------------------------------------------------------------------------------------------
def adaptive(run: Run, a: fmpq, b: fmpq, hom: list, hom_float: list | None, out: list) -> None:
    """Midpoint subdivision of [a, b] (lists ``hom`` of the piece) until every piece passes; appends the
    kept pieces to ``out`` in order."""
    half = arb(0.5)
    stack = [(a, b, run.vertex(a), run.vertex(b), hom, hom_float)]
    while stack:
        a, b, A, B, hom, hf = stack.pop()
        frame = run.frame(A, B, hom)
        est = run.estimate(hf) if hf is not None else None
        if est is not None and est[0] > run.eps_float * (1 + 1e-9) and frame.n >= 2:
            verdict = None  # the float estimate already fails: split without a certified test
        else:
            verdict = run.certify(frame, est)
        if verdict is not None and verdict.ok:
            out.append(Piece(a, b, frame, verdict, est, hf))
            continue
        if b - a <= MIN_WIDTH:
            raise FlattenFailure(f"could not certify the piece [{a}, {b}] at eps = {run.eps}")
        run.stats["splits"] += 1
        m = (a + b) / 2
        M = run.vertex(m)
        left, right = split_lists(hom, half)
        fl = fr = None
        if hf is not None:
            fl, fr = split_lists(hf, 0.5)
        stack.append((m, b, M, B, right, fr))
        stack.append((a, m, A, M, left, fl))


# -- uniform ----------------------------------------------------------------------------------------------
def uniform(run: Run, pieces: list) -> None:
    """The a priori count, then every piece certified; a piece that fails both the criterion and the true
    deviation test means the a priori count failed: it is split adaptively and counted."""
    prep, stats = run.prep, run.stats
    cnt = apriori.count(prep.curve, run.eps)
    stats["apriori_formula"] = cnt.formula
    stats["apriori_count"] = cnt.k
    stats["apriori_c"] = str(cnt.c)
    stats["apriori_proved_in_ledger"] = cnt.proved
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
            hom, rest = split_lists(right, arb(tau))
            hf, rest_f = split_lists(right_f, float(tau))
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


# -- greedy -----------------------------------------------------------------------------------------------
def _snap(x: float, rem: float) -> float:
    """The dyadic step <= x with BITS + 1 significant bits, exactly a float (``rem`` when x reaches the end;
    ``rem`` is float(1 - a) and stands for the exact rest of the curve)."""
    if x >= rem:
        return rem
    m, e = math.frexp(x)  # x = m 2^e, 1/2 <= m < 1
    return math.ldexp(math.floor(m * 2 ** (BITS + 1)), e - BITS - 1)


def _grid(step: float) -> float:
    """One unit of the step grid at the scale of ``step`` (a power of two)."""
    return math.ldexp(1.0, math.frexp(step)[1] - BITS - 1)


def greedy(run: Run, out: list) -> None:
    """From each vertex, the next one as far along as the criterion allows (see the module docstring).
    With the float filter available (:func:`.floatfilter.available`) the search and the certificates run
    in its C kernel, and a vertex whose piece it cannot certify comes back here, to the Arb path."""
    if FF.available(run.prep, run.criterion):
        cd = FF.CurveData(run.prep)
        if cd.ok:
            return _greedy_float(run, out, cd)
    prep = run.prep
    a = fmpq(0)
    A = run.vertex(a)
    right, right_f = prep.hom_arb, prep.hom_float
    guess, prev = 1.0, None
    while a < 1:
        piece, right, right_f = _greedy_arb_step(run, a, A, right, right_f, guess)
        out.append(piece)
        guess, prev = _next_guess(piece, prev)
        a, A = piece.b, piece.frame.chord.B


def _next_guess(piece, prev):
    d = float(piece.b - piece.a)
    guess = d if prev is None else d * min(2.0, max(0.5, d / prev))  # steps change smoothly
    return guess, d


def _greedy_arb_step(run: Run, a, A, right, right_f, guess):
    """One greedy step from the vertex a (exact P(a) = A; ``right``, ``right_f`` the Arb and float lists
    of [a, 1]) with the certified tests: (piece, lists of the rest)."""
    remaining = 1 - a
    rem = float(remaining)
    step, cached = _search(run, a, A, remaining, rem, right, right_f, guess)
    return _certify_step(run, a, A, step, remaining, rem, right, right_f, cached)


def _greedy_float(run: Run, out: list, cd) -> None:
    """The greedy method through the float filter; vertices the filter hands back go to the Arb path."""
    import numpy as np

    prep, stats = run.prep, run.stats
    args = cd.args(float_down(run.eps), TIGHT, BITS)
    shape = (cd.dim + (0 if cd.poly else 1), cd.n + 1)
    by = stats["certified_by"]
    a = fmpq(0)
    guess, prev = 1.0, None
    while a < 1:
        af = nearest(a)
        if exact_float(af) == a:  # the kernel works on float parameters
            (status, a_end, guess, p_end, bs, us, es, ts, dv, dt, hb, evals, boxes, backoffs) = _kernel_call(
                args, af, guess, -1.0 if prev is None else prev)
            prev = None if p_end < 0 else p_end
            k = len(bs)
            stats["estimates"] += evals
            stats["search_evaluations"] += evals
            stats["certified_tests"] += k
            stats["certificate_boxes"] += boxes
            stats["certification_backoffs"] += backoffs
            stats["float_filter_pieces"] = stats.get("float_filter_pieces", 0) + k
            if k:
                by[FF.BY] = by.get(FF.BY, 0) + k
                H = np.frombuffer(hb, dtype=float).reshape((k,) + shape)
                lo = a
                for i in range(k):
                    p, q = bs[i].as_integer_ratio()
                    b = fmpq(p, q)
                    out.append(FloatPiece(run, lo, b, us[i], (es[i], ts[i]), (dv[i], dt[i]), H, i))
                    lo = b
                a = lo
            if status == 0:
                break
        stats["float_filter_deferred"] = stats.get("float_filter_deferred", 0) + 1
        right, right_f = prep.hom_arb, prep.hom_float
        if a > 0:
            right = split_lists(right, arb(a))[1]
            right_f = split_lists(right_f, float(a))[1]
        piece, _, _ = _greedy_arb_step(run, a, run.vertex(a), right, right_f, guess)
        out.append(piece)
        guess, prev = _next_guess(piece, prev)
        a = piece.b


def _kernel_call(args, a: float, guess: float, prev: float):
    return FF._kernel.greedy(*args, a, guess, prev, 1 << 40)


def _exact_step(step: float, rem: float, remaining: fmpq) -> fmpq:
    if step >= rem:
        return remaining
    p, q = step.as_integer_ratio()
    return fmpq(p, q)


def _split_arb(right, step, rem, remaining):
    """(left, rest) of the exact split of the remaining curve at the step (Arb balls)."""
    if step >= rem:
        return right, None
    return split_lists(right, arb(_exact_step(step, rem, remaining) / remaining))


def _evaluate(run: Run, a, A, step, remaining, rem, right, right_f):
    """The criterion on [a, a + step]: (ratio value / eps, passes, cached data): the float estimate when the
    criterion has one (cached as (estimate, (float left lists, float rest))), else the certified test
    (cached as (frame, verdict, rest))."""
    if run.estimator is not None:
        parts = (right_f, None) if step >= rem else split_lists(right_f, step / rem)
        est = run.estimate(parts[0])
        return est[0] / run.eps_float, est[0] <= run.eps_float, (est, parts)
    hom, rest = _split_arb(right, step, rem, remaining)
    frame = run.frame(A, run.vertex(a + _exact_step(step, rem, remaining)), hom)
    verdict = run.certify(frame)
    value = verdict.upper
    if verdict.ok:
        return (float(value) / run.eps_float if value is not None else 0.0), True, (frame, verdict, rest)
    ratio = float(value) / run.eps_float if value is not None else math.inf
    return max(ratio, 1.0 + RES), False, None


def _search(run: Run, a, A, remaining, rem, right, right_f, guess: float):
    """The largest dyadic step the criterion passes, located by the model criterion ~ C step^2 from the
    last evaluation (a log-log secant once the frontier is bracketed); stops when the model puts the
    frontier within one grid unit above a passing step. Returns (step, cached evaluation)."""
    lo = hi = None  # (step, ratio, cached)
    step = _snap(min(guess, rem), rem)
    for _ in range(64):
        ratio, ok, cached = _evaluate(run, a, A, step, remaining, rem, right, right_f)
        run.stats["search_evaluations"] += 1
        if ok:
            if lo is None or step > lo[0]:
                lo = (step, ratio, cached)
            if step >= rem:
                break
        elif hi is None or step < hi[0]:
            hi = (step, ratio, cached)
        if lo is not None and hi is not None and hi[0] - lo[0] <= _grid(lo[0]):
            break
        new = _snap(_next_step(step, ratio, lo, hi), rem)
        if ok and new <= step + _grid(step):
            break  # the model puts the frontier within a grid unit: this step is as far as it goes
        if lo is not None and new <= lo[0]:
            new = lo[0] + _grid(lo[0])
        if hi is not None and new >= hi[0]:
            new = hi[0] - _grid(hi[0])
            if lo is not None and new <= lo[0]:
                break
        if not new > 0:
            break
        step = new
    if lo is None:
        return _snap(hi[0] / 2, rem), None
    return lo[0], lo[2]


def _next_step(s: float, r: float, lo, hi) -> float:
    """The step where the criterion is predicted to reach eps, a half grid unit inside: from the last
    evaluation (step s, ratio r) by criterion ~ step^2 (growth and shrinkage capped at 4x, 16x), or by the
    log-log secant between the ends of the bracket when both are known and the model would leave it."""
    if r <= 1e-12:
        x = 4 * s
    elif not math.isfinite(r):
        x = s / 16
    else:
        x = s * min(4.0, max(1 / 16, r ** -0.5))
    if lo is not None and hi is not None:
        s0, r0, s1, r1 = lo[0], lo[1], hi[0], hi[1]
        if not s0 < x < s1:
            if r0 > 0 and math.isfinite(r1) and r1 > r0:
                slope = math.log(r1 / r0) / math.log(s1 / s0)
                x = s0 * math.exp(-math.log(r0) / slope)
            if not s0 < x < s1:
                x = (s0 + s1) / 2
    return x * (1 - RES / 2)


def _certify_step(run: Run, a, A, step, remaining, rem, right, right_f, cached):
    """Certify [a, a + step], shortening the step by grid units (doubling) until it passes."""
    back = 0
    while True:
        exact = _exact_step(step, rem, remaining)
        b = a + exact
        if cached is not None and run.estimator is None:
            frame, verdict, rest = cached
            est = None
        else:
            hom, rest = _split_arb(right, step, rem, remaining)
            frame = run.frame(A, run.vertex(b), hom)
            est = cached[0] if cached is not None else None
            verdict = run.certify(frame, est)
        if verdict.ok:
            if cached is not None and run.estimator is not None:
                left_f, rest_f = cached[1]
            elif step >= rem:
                left_f, rest_f = right_f, None
            else:
                left_f, rest_f = split_lists(right_f, step / rem)
            piece = Piece(a, b, frame, verdict, est)
            piece.hom_float = left_f
            return piece, rest, rest_f
        run.stats["certification_backoffs"] += 1
        if step >= rem:
            step = _snap(rem * (1 - RES), rem)
        else:
            unit = _grid(step) * 2 ** back
            back += 1
            step = step - unit if step > unit else step / 2
        if step <= 2.0 ** -200:
            raise FlattenFailure(f"could not certify a piece from t = {a} at eps = {run.eps}")
        if run.estimator is not None:
            parts = (right_f, None) if step >= rem else split_lists(right_f, step / rem)
            cached = (run.estimate(parts[0]), parts)
        else:
            cached = None
