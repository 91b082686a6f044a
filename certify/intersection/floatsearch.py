"""The float filter: a breadth-first subdivision of both curves in float64 (numpy, vectorised over the
pieces and pairs of a level) whose *pruning* is rigorous.

Soundness. A piece is the homogeneous control polygon (X_i, Y_i, W_i) of the curve on [t0, t1], computed
by de Casteljau from the curve's floats (:mod:`.floats`). Let u = 2^-53 and gamma_k = k u / (1 - k u)
(Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., Lemma 3.1). Each float of the curve is
within e_0 = u M + 2 eta of the exact value (M the largest magnitude, eta = 2^-1074). One split computes
n rounds of r a + s b with r + s = 1, r, s >= 0: each output has rounding error <= gamma_2 (r|a| + s|b|) +
2 eta <= gamma_2 (M + E) + 2 eta (all exact control values lie in the convex hull, so within M of 0; E the
input error), and carries the input errors with weights r + s = 1. So a piece after g splits has every
entry within e(g) = (e_0 + g n (gamma_2 M + 2 eta)) SAFE of the exact control value while g n <= MAX_LEVELS
(:data:`certify.kernel.fp.MAX_LEVELS`: the compounding (1 + gamma_2)^(g n) stays below SAFE; a deeper
piece decides nothing): one bound per generation, not per number.

For a rational piece the points are x_i = X_i / W_i. With |X_i - X^_i| <= e, |W_i - W^_i| <= e_w and
W_i > e_w (checked; otherwise the piece is not boxed and never pruned),
|x_i - x^_i| <= (e + |x_i| e_w) / (W_i - e_w) + u |x_i|. Call the maximum over the piece ``ex``.
The exact piece lies in the convex hull of its exact points x^_i (positive weights), hence in
* its box [min x_i - ex, max x_i + ex] x [...], rounded outward with ``nextafter``;
* the strip {c(p) in [c_min - err, c_max + err]} across any line: c(p) = vx (p_y - y_0) - vy (p_x - x_0)
  with (x_0, y_0), (vx, vy) any floats (we take the piece's own chord), c_i its float value at x_i and
  err = (|vx| + |vy|) ex + 4 u max_i (|vx| |y_i - y_0| + |vy| |x_i - x_0|) + 2 eta (the float c_i has error
  <= gamma_3 times that sum, plus eta for products that underflow; the exact point moves c by
  <= (|vx| + |vy|) ex).
Two pieces are pruned only when their boxes are disjoint or one piece's points lie beyond the other's
strip by more than the sum of both errors (ledger claims ``intersect.floatsearch.*``). Every computed bound
is a short sum of products of non-negative floats, so its own relative rounding error is below 10 u; each is
multiplied by SAFE = 1 + 2^-40 (and compared with a strict inequality after one more rounding), which makes the
comparisons true of the exact quantities. Without the error terms a pair of curves touching within
rounding (see tests/intersection/test_intersect_fast.py) would be wrongly pruned.

Everything else is a heuristic that only chooses *what to prove*: flatness (a float estimate of the
criterion's height bound, :func:`flat_factor`), Newton seeds, and the tentative Krawczyk boxes
(``claims``). A claim excludes the pairs inside its box from the float search; the caller proves every
claim with Arb (:mod:`.krawczyk`) and searches the box again, rigorously, when the proof fails. Pairs the
floats cannot settle (a piece whose error is no longer small beside its size, weights not certainly
positive, too many live pairs) are returned as ``stubborn`` for the Arb search.

:mod:`certify.kernel._cintersect` (a C extension, when built) runs this same algorithm with the same float
operations in the same order; :func:`search` picks it when available. Both return identical :class:`Outcome` s.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import floatproof
from ..kernel.bernstein import float_binomials, horner, horner_tables, split_batch
from ..kernel.fp import ETA, GAMMA2, MAX_LEVELS, SAFE, U

FLAT = 2.0 ** -6  # a piece is flat (treated as its chord) when height <= FLAT * |chord|
FLOAT_MIN_WIDTH = 2.0 ** -26  # float pieces are not split below this width (where height ~ width^2 ~ u)
MAX_FLOAT_ALIVE = 4096  # live pairs per level before the rest is handed to the Arb search
SPLITS = (1 / 16, 1 / 8, 1 / 4, 1 / 2, 3 / 4, 7 / 8, 15 / 16)
_LOGODDS = [math.log(x / (1 - x)) for x in SPLITS]
_RESOLVE = 64.0  # a piece is resolved in floats while its error * _RESOLVE <= its extent

# criterion codes for the float flatness estimate (see flat_factor)
CRITERION_CODES = {"lane_riesenfeld": 0, "wang_xu": 1, "zhang_wang": 2, "general_n": 1, "optimal": 2,
                   "best": 2}


def flat_factor_polynomial(code: int, n: int) -> float:
    """The constant c with height <= c max_i d_i for a polynomial piece of degree n under the criterion:
    Lane–Riesenfeld (2): 1; Wang–Xu (5) = (7) = general_n: (2^(n-1) - 1) / 2^(n-1); the paper's own
    (12) / (15) / (17) for n = 2 / 3 / 4: 1/2, 3/4, 7/8 (the smallest closed forms, see
    :mod:`.criteria`). Used for the flatness *estimate* only."""
    if n < 2 or code == 0:
        return 1.0
    k = 2.0 ** (n - 1) - 1
    if code == 2 and n in (2, 3, 4):
        return {2: 0.5, 3: 0.75, 4: 0.875}[n]
    return k / (k + 1)


def split_thresholds(n: int) -> list[float]:
    """The split ratio of a rational piece is the dyadic in SPLITS nearest in log-odds to the image of the
    standard form's midpoint, -log(W_n / W_0) / n; this is the number of thresholds exp(-n m_k) (m_k the
    log-odds midpoints of SPLITS) that W_n / W_0 lies below (comparisons only, so exact and portable)."""
    mids = [(_LOGODDS[k] + _LOGODDS[k + 1]) / 2 for k in range(len(SPLITS) - 1)]
    return [math.exp(-n * m) for m in mids]


@dataclass
class Outcome:
    """What the float search found. ``claims``: (t, s, t_lo, t_hi, s_lo, s_hi) tentative Krawczyk boxes
    (seed and box; every pair inside a box was dropped); ``leftovers``: (t0, t1, s0, s1, xlo, xhi, ylo,
    yhi) rectangles at leaf width (may hold intersections; the point box is rigorous); ``stubborn``:
    (t0, t1, s0, s1) rectangles the floats could not settle; ``budget``: the pair budget was exceeded;
    ``proofs``: one entry per claim when proofs were asked for (:func:`.floatproof.prove`: None, or the
    rigorous box of the claim's unique zero and its point balls)."""

    claims: list = field(default_factory=list)
    proofs: list = field(default_factory=list)
    leftovers: list = field(default_factory=list)
    stubborn: list = field(default_factory=list)
    budget: bool = False
    stats: dict = field(default_factory=dict)


class PairData:
    """Both curves' float data at a common scale, and the search parameters. ``X``, ``Y``, ``W`` (numpy
    arrays, W None for a polynomial curve) and ``bern`` (Bernstein tables) are built on first use from
    the curves' :class:`Scaled` data when not given."""

    __slots__ = ("n", "_X", "_Y", "_W", "e0", "ew0", "dxy", "dw", "flat", "thresholds", "_bern", "leaf_w", "cap",
                 "exclude", "specs", "claim_scale", "curves")

    def __init__(self, n, X, Y, W, e0, ew0, dxy, dw, flat, thresholds, bern, leaf_w, cap, exclude, specs=(),
                 claim_scale: float = 1.0, curves=None):
        self.n, self._X, self._Y, self._W = n, X, Y, W  # n: degrees (na, nb)
        self.e0, self.ew0 = e0, ew0  # error bounds of the coefficients (x, y) and (w)
        self.dxy, self.dw = dxy, dw  # per-generation error growth n gamma_2 M
        self.flat = flat  # flat factor per curve (polynomial: the constant; rational: criterion code)
        self.thresholds = thresholds  # split thresholds per curve (rational only)
        self._bern = bern
        self.leaf_w, self.cap = leaf_w, cap
        self.exclude = exclude  # initial exclusion boxes (t_lo, t_hi, s_lo, s_hi)
        self.specs = specs  # the C kernel's view of both curves
        self.claim_scale = claim_scale  # claim boxes start at this fraction of the pieces' widths
        self.curves = curves  # (Scaled, Scaled) when built by pair_data

    def _arrays(self):
        A, B = self.curves[0].arrays(), self.curves[1].arrays()
        self._X, self._Y, self._W = (A[0], B[0]), (A[1], B[1]), (A[2], B[2])

    @property
    def X(self):
        if self._X is None:
            self._arrays()
        return self._X

    @property
    def Y(self):
        if self._Y is None:
            self._arrays()
        return self._Y

    @property
    def W(self):
        if self._W is None:
            self._arrays()
        return self._W

    @property
    def bern(self):
        if self._bern is None:
            self._bern = (self.curves[0].bern, self.curves[1].bern)
        return self._bern


# -------------------------------------------------------------------------------------------------
# pieces and their geometry (vectorised over the pieces of one curve)
# -------------------------------------------------------------------------------------------------

class Pieces:
    __slots__ = ("t0", "t1", "gen", "X", "Y", "W")

    def __init__(self, t0, t1, gen, X, Y, W):
        self.t0, self.t1, self.gen, self.X, self.Y, self.W = t0, t1, gen, X, Y, W

    def take(self, idx):
        return Pieces(self.t0[idx], self.t1[idx], self.gen[idx], self.X[idx], self.Y[idx],
                      None if self.W is None else self.W[idx])


def _err(e0: float, d: float, gen: np.ndarray) -> np.ndarray:
    return (e0 + gen * d) * SAFE


class Geometry:
    """Boxes, chords, strips and flatness of a table of pieces."""

    def __init__(self, P: Pieces, pd: PairData, k: int):
        n = pd.n[k]
        e = _err(pd.e0[k], pd.dxy[k], P.gen)
        with np.errstate(all="ignore"):
            shallow = P.gen * n <= MAX_LEVELS  # deeper pieces: the error bounds do not hold, no decision
            if P.W is None:
                x, y = P.X, P.Y
                ex = np.where(shallow, e, np.inf)
                valid = shallow
            else:
                ew = _err(pd.ew0[k], pd.dw[k], P.gen)
                den = P.W - ew[:, None]
                valid = np.all(den > 0, axis=1) & shallow
                x, y = P.X / P.W, P.Y / P.W
                ax = np.maximum(np.abs(x), np.abs(y))
                exi = (e[:, None] + ax * ew[:, None]) / den + U * ax
                ex = np.max(exi, axis=1) * SAFE + ETA
                ex = np.where(valid, ex, np.inf)
            self.x, self.y, self.ex, self.valid = x, y, ex, valid
            self.xlo = np.nextafter(np.min(x, axis=1) - ex, -np.inf)
            self.xhi = np.nextafter(np.max(x, axis=1) + ex, np.inf)
            self.ylo = np.nextafter(np.min(y, axis=1) - ex, -np.inf)
            self.yhi = np.nextafter(np.max(y, axis=1) + ex, np.inf)
            x0, y0 = x[:, 0], y[:, 0]
            vx, vy = x[:, -1] - x0, y[:, -1] - y0
            self.x0, self.y0, self.vx, self.vy = x0, y0, vx, vy
            self.av = np.abs(vx) + np.abs(vy)
            dx, dy = x - x0[:, None], y - y0[:, None]
            c = vx[:, None] * dy - vy[:, None] * dx
            S = np.abs(vx)[:, None] * np.abs(dy) + np.abs(vy)[:, None] * np.abs(dx)
            self.cmin, self.cmax = np.min(c, axis=1), np.max(c, axis=1)
            self.cerr = (self.av * ex + 4 * U * np.max(S, axis=1) + 2 * ETA) * SAFE
            v2 = vx * vx + vy * vy
            extent = np.maximum(self.xhi - self.xlo, self.yhi - self.ylo)
            self.resolved = valid & (ex * _RESOLVE <= extent) & (P.t1 - P.t0 >= FLOAT_MIN_WIDTH)
            dm = np.max(np.abs(c), axis=1)
            fac = pd.flat[k]
            if isinstance(fac, float):
                factor = fac
            else:  # rational piece: the Wang-Xu factor k/(1+k) (capped at 1) from the piece's weights
                factor = _rational_factor(P.W, n, fac)
            self.flat = valid & (v2 > 0) & (factor * dm <= FLAT * v2)


def _rational_factor(W: np.ndarray, n: int, code: int) -> np.ndarray:
    """Float estimate of the rational criterion's factor: Lane–Riesenfeld 1, otherwise the Wang–Xu
    k/(1+k), k = max(W_0, W_n) max_inner W_i / (W_0 W_n) (2^(n-1) - 1), capped at 1."""
    if code == 0 or n < 2:
        return np.ones(len(W))
    w0, wn = W[:, 0], W[:, -1]
    inner = np.max(W[:, 1:-1], axis=1)
    k = np.maximum(w0, wn) * inner / (w0 * wn) * (2.0 ** (n - 1) - 1)
    return np.minimum(k / (1 + k), 1.0)


# -------------------------------------------------------------------------------------------------
# float Newton (scalar: few candidates; the same operations as the C kernel)
# -------------------------------------------------------------------------------------------------

def _values(tab, t: float):
    (cx, dx), (cy, dy), w = tab
    X, Y, Xd, Yd = horner(cx, t), horner(cy, t), horner(dx, t), horner(dy, t)
    if w is None:
        return X, Y, 1.0, Xd, Yd, 0.0
    return X, Y, horner(w[0], t), Xd, Yd, horner(w[1], t)


def newton(bern, t: float, s: float, wa: float, wb: float):
    """Up to 10 Newton steps on F(t, s) = 0 (:mod:`.system`, homogeneous form) from (t, s): the point, or
    None on a singular Jacobian, non-finite values, linear convergence (a tangency: left to subdivision)
    or no convergence."""
    et, es = 1e-14 + 1e-9 * wa, 1e-14 + 1e-9 * wb
    last = math.inf
    for k in range(10):
        xa, ya, wwa, dxa, dya, dwa = _values(bern[0], t)
        xb, yb, wwb, dxb, dyb, dwb = _values(bern[1], s)
        f0, f1 = xa * wwb - xb * wwa, ya * wwb - yb * wwa
        a, b = dxa * wwb - xb * dwa, xa * dwb - dxb * wwa
        c, d = dya * wwb - yb * dwa, ya * dwb - dyb * wwa
        det = a * d - b * c
        scale = (abs(a) + abs(c)) * (abs(b) + abs(d))
        if not abs(det) > 1e-14 * scale or scale == 0:
            return None
        dt = (d / det) * f0 + (-b / det) * f1
        ds = (-c / det) * f0 + (a / det) * f1
        t, s = t - dt, s - ds
        if not (math.isfinite(t) and math.isfinite(s)):
            return None
        if abs(dt) <= et and abs(ds) <= es:
            return t, s
        size = abs(dt) / wa + abs(ds) / wb
        if k >= 2 and size > 0.25 * last:
            return None
        last = size
    return None


def _jacobian(bern, t: float, s: float):
    xa, ya, wwa, dxa, dya, dwa = _values(bern[0], t)
    xb, yb, wwb, dxb, dyb, dwb = _values(bern[1], s)
    return dxa * wwb - xb * dwa, xa * dwb - dxb * wwa, dya * wwb - yb * dwa, ya * dwb - dyb * wwa


def _contracting(bern, t: float, s: float, rt: float, rs: float) -> bool:
    """Float prediction of the Krawczyk test on [t -+ rt] x [s -+ rs]: with Y = J(t, s)^-1, the scaled
    norm of I - Y J at the four corners is at most 1/4 (not rigorous: it only picks the box to prove)."""
    a, b, c, d = _jacobian(bern, t, s)
    det = a * d - b * c
    if det == 0 or not math.isfinite(det):
        return False
    y00, y01, y10, y11 = d / det, -b / det, -c / det, a / det
    for dt in (-rt, rt):
        for ds in (-rs, rs):
            a, b, c, d = _jacobian(bern, t + dt, s + ds)
            m00, m01 = 1 - (y00 * a + y01 * c), -(y00 * b + y01 * d)
            m10, m11 = -(y10 * a + y11 * c), 1 - (y10 * b + y11 * d)
            qt = abs(m00) + abs(m01) * (rs / rt)
            qs = abs(m10) * (rt / rs) + abs(m11)
            if not (qt <= 0.25 and qs <= 0.25):
                return False
    return True


def claim_radii(bern, t: float, s: float, wa: float, wb: float, scale: float = 1.0) -> tuple[float, float]:
    """Radii of the tentative Krawczyk box around a Newton point: ``scale`` times the pieces' widths
    (capped for rational curves, :func:`_radius`), divided by 4 until :func:`_contracting` predicts
    success (at most 3 times)."""
    rt, rs = _radius(bern[0], t, wa) * scale, _radius(bern[1], s, wb) * scale
    for _ in range(3):
        if _contracting(bern, t, s, rt, rs):
            break
        rt, rs = rt / 4, rs / 4
    return rt, rs


def _radius(tab, t: float, width: float) -> float:
    """Krawczyk box radius: the piece width, capped by a quarter of W/|W'| (rational curves)."""
    w = tab[2]
    if w is None:
        return width
    W, dW = horner(w[0], t), horner(w[1], t)
    if dW != 0 and W > 0:
        return min(width, 0.25 * W / abs(dW))
    return width


# -------------------------------------------------------------------------------------------------
# the search
# -------------------------------------------------------------------------------------------------

def _depth(width: np.ndarray) -> np.ndarray:
    m, e = np.frexp(width)
    return -e + (m == 0.5)


def _split_ratio(P: Pieces, thr) -> np.ndarray:
    if P.W is None:
        return np.full(len(P.t0), 0.5)
    w0, wn = P.W[:, 0], P.W[:, -1]
    with np.errstate(all="ignore"):
        r = wn / w0
    idx = np.zeros(len(P.t0), dtype=np.int64)
    for th in thr:
        idx += r < th
    sig = np.asarray(SPLITS)[idx]
    return np.where((w0 > 0) & (wn > 0), sig, 0.5)


def _children(P: Pieces, thr) -> Pieces:
    """Both children of every piece: rows 2k (left) and 2k + 1 (right)."""
    sig = _split_ratio(P, thr)
    tm = P.t0 + sig * (P.t1 - P.t0)
    parts = []
    for C in (P.X, P.Y) + (() if P.W is None else (P.W,)):
        L, R = split_batch(C, sig)
        parts.append(np.stack([L, R], axis=1).reshape(-1, C.shape[1]))
    t0 = np.stack([P.t0, tm], axis=1).reshape(-1)
    t1 = np.stack([tm, P.t1], axis=1).reshape(-1)
    gen = np.repeat(P.gen + 1, 2)
    return Pieces(t0, t1, gen, parts[0], parts[1], parts[2] if P.W is not None else None)


def _inside(t0, t1, s0, s1, boxes: np.ndarray) -> np.ndarray:
    if len(boxes) == 0:
        return np.zeros(t0.shape, dtype=bool)
    B = boxes
    return np.any((B[None, :, 0] <= t0[:, None]) & (t1[:, None] <= B[None, :, 1])
                  & (B[None, :, 2] <= s0[:, None]) & (s1[:, None] <= B[None, :, 3]), axis=1)


def _strip_prune(ga: Geometry, gb: Geometry, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Pairs (i of a, j of b) whose b-points lie beyond a's strip (both errors accounted)."""
    vx, vy, x0, y0 = ga.vx[i][:, None], ga.vy[i][:, None], ga.x0[i][:, None], ga.y0[i][:, None]
    dx, dy = gb.x[j] - x0, gb.y[j] - y0
    c = vx * dy - vy * dx
    S = np.abs(vx) * np.abs(dy) + np.abs(vy) * np.abs(dx)
    err_b = (ga.av[i] * gb.ex[j] + 4 * U * np.max(S, axis=1) + 2 * ETA) * SAFE
    margin = (ga.cerr[i] + err_b) * SAFE
    lo, hi = np.min(c, axis=1), np.max(c, axis=1)
    with np.errstate(all="ignore"):
        out = ((lo - ga.cmax[i]) > margin) | ((ga.cmin[i] - hi) > margin)
    return out & ga.valid[i] & gb.valid[j]


def _next(P: Pieces, used: np.ndarray, split: np.ndarray, thr):
    """The piece table of the next level: every used piece replaced by its two children when it splits.
    Returns (table, first row of each old piece, number of rows of each old piece)."""
    u = np.unique(used)
    su = split[u]
    keep, cut = u[~su], u[su]
    first = np.zeros(len(P.t0), dtype=np.int64)
    count = np.zeros(len(P.t0), dtype=np.int64)
    first[keep] = np.arange(len(keep))
    count[keep] = 1
    first[cut] = len(keep) + 2 * np.arange(len(cut))
    count[cut] = 2
    A = P.take(keep)
    if len(cut):
        C = _children(P.take(cut), thr)
        W = None if P.W is None else np.concatenate([A.W, C.W])
        A = Pieces(np.concatenate([A.t0, C.t0]), np.concatenate([A.t1, C.t1]), np.concatenate([A.gen, C.gen]),
                   np.concatenate([A.X, C.X]), np.concatenate([A.Y, C.Y]), W)
    return A, first, count, len(cut)


def _combine(i, j, fa, ca, fb, cb):
    """Child pairs of the pairs (i, j), in order: for x in children(i) for y in children(j)."""
    na, nb = ca[i], cb[j]
    cnt = na * nb
    rep = np.repeat(np.arange(len(i)), cnt)
    start = np.cumsum(cnt) - cnt
    o = np.arange(int(cnt.sum())) - start[rep]
    nbr = nb[rep]
    return fa[i[rep]] + o // nbr, fb[j[rep]] + o % nbr


def _claim(pd: PairData, ga: Geometry, gb: Geometry, PA: Pieces, PB: Pieces, i, j, claims: list,
           st: dict) -> bool:
    """For each flat pair (i, j) in order: Newton from the chord intersection; a converged seed near the
    pair and not already inside a claim box becomes a new claim. True when claims were added."""
    added = False
    for p, q in zip(i.tolist(), j.tolist()):
        ax, ay, avx, avy = float(ga.x0[p]), float(ga.y0[p]), float(ga.vx[p]), float(ga.vy[p])
        bx, by, bvx, bvy = float(gb.x0[q]), float(gb.y0[q]), float(gb.vx[q]), float(gb.vy[q])
        det = bvx * avy - avx * bvy
        u = v = 0.5
        if det * det > 1e-24 * ((avx * avx + avy * avy) * (bvx * bvx + bvy * bvy)):
            rx, ry = bx - ax, by - ay
            u = (bvx * ry - bvy * rx) / det
            v = (avx * ry - avy * rx) / det
            u, v = min(max(u, -0.5), 1.5), min(max(v, -0.5), 1.5)
        a0, a1, b0, b1 = float(PA.t0[p]), float(PA.t1[p]), float(PB.t0[q]), float(PB.t1[q])
        wa, wb = a1 - a0, b1 - b0
        st["float_newton"] += 1
        z = newton(pd.bern, a0 + u * wa, b0 + v * wb, wa, wb)
        if z is None:
            continue
        t, s = z
        if not (a0 - wa <= t <= a1 + wa and b0 - wb <= s <= b1 + wb):
            continue
        if any(c[0] <= t <= c[1] and c[2] <= s <= c[3] for c in claims):
            continue  # this zero is already claimed
        rt, rs = claim_radii(pd.bern, t, s, wa, wb, pd.claim_scale)
        claims.append((t - rt, t + rt, s - rs, s + rs, t, s))
        st["float_claims"] += 1
        added = True
    return added


def search_numpy(pd: PairData, prove: bool = False, max_alive: int | None = None) -> Outcome:
    """The float search (numpy); see the module docstring. With ``prove``, every claim is also proved
    in float64 ball arithmetic (:mod:`.floatproof`), as the C kernel does. ``max_alive``: the pair budget
    per level (default :data:`MAX_FLOAT_ALIVE`)."""
    max_alive = MAX_FLOAT_ALIVE if max_alive is None else max_alive
    st = {"float_pairs": 0, "float_pruned_box": 0, "float_pruned_strip": 0, "float_excluded": 0,
          "float_newton": 0, "float_claims": 0, "float_subdivisions": 0, "float_levels": 0}
    out = Outcome(stats=st)
    roots = []
    for k in (0, 1):
        W = None if pd.W[k] is None else pd.W[k][None, :].copy()
        roots.append(Pieces(np.zeros(1), np.ones(1), np.zeros(1), pd.X[k][None, :].copy(),
                            pd.Y[k][None, :].copy(), W))
    PA, PB = roots
    ia, ib = np.zeros(1, dtype=np.int64), np.zeros(1, dtype=np.int64)
    claims = [tuple(c) + (math.nan, math.nan) for c in pd.exclude]
    n_init = len(claims)
    boxes = np.array([c[:4] for c in claims], dtype=float).reshape(-1, 4)
    leaf_w, cap = pd.leaf_w, pd.cap
    while len(ia):
        st["float_levels"] += 1
        st["float_pairs"] += len(ia)
        ga, gb = Geometry(PA, pd, 0), Geometry(PB, pd, 1)
        ta0, ta1, tb0, tb1 = PA.t0[ia], PA.t1[ia], PB.t0[ib], PB.t1[ib]
        alive = ~_inside(ta0, ta1, tb0, tb1, boxes)
        st["float_excluded"] += int(np.count_nonzero(~alive))
        box = ((ga.xhi[ia] < gb.xlo[ib]) | (gb.xhi[ib] < ga.xlo[ia]) | (ga.yhi[ia] < gb.ylo[ib])
               | (gb.yhi[ib] < ga.ylo[ia]))
        st["float_pruned_box"] += int(np.count_nonzero(alive & box))
        alive &= ~box
        k = np.nonzero(alive)[0]
        if len(k):
            strip = _strip_prune(ga, gb, ia[k], ib[k]) | _strip_prune(gb, ga, ib[k], ia[k])
            st["float_pruned_strip"] += int(np.count_nonzero(strip))
            alive[k[strip]] = False
        k = np.nonzero(alive & ga.flat[ia] & gb.flat[ib])[0]
        if len(k) and _claim(pd, ga, gb, PA, PB, ia[k], ib[k], claims, st):
            boxes = np.array([c[:4] for c in claims], dtype=float)
            new = _inside(ta0, ta1, tb0, tb1, boxes)
            st["float_excluded"] += int(np.count_nonzero(alive & new))
            alive &= ~new
        k = np.nonzero(alive)[0]
        if not len(k):
            break
        i, j = ia[k], ib[k]
        stub = ~(ga.resolved[i] & gb.resolved[j])
        for m in np.nonzero(stub)[0]:
            out.stubborn.append((float(PA.t0[i[m]]), float(PA.t1[i[m]]), float(PB.t0[j[m]]),
                                 float(PB.t1[j[m]])))
        i, j = i[~stub], j[~stub]
        wa, wb = PA.t1 - PA.t0, PB.t1 - PB.t0
        spa = (wa > leaf_w) & (_depth(wa) < cap)
        spb = (wb > leaf_w) & (_depth(wb) < cap)
        leaf = ~spa[i] & ~spb[j]
        for m in np.nonzero(leaf)[0]:
            p, q = i[m], j[m]
            out.leftovers.append((float(PA.t0[p]), float(PA.t1[p]), float(PB.t0[q]), float(PB.t1[q]),
                                  float(max(ga.xlo[p], gb.xlo[q])), float(min(ga.xhi[p], gb.xhi[q])),
                                  float(max(ga.ylo[p], gb.ylo[q])), float(min(ga.yhi[p], gb.yhi[q]))))
        i, j = i[~leaf], j[~leaf]
        if not len(i):
            break
        PA, fa, ca, cuts_a = _next(PA, i, spa, pd.thresholds[0])
        PB, fb, cb, cuts_b = _next(PB, j, spb, pd.thresholds[1])
        st["float_subdivisions"] += cuts_a + cuts_b
        ia, ib = _combine(i, j, fa, ca, fb, cb)
        if len(ia) > max_alive:
            out.budget = True
            for p, q in zip(ia, ib):
                out.stubborn.append((float(PA.t0[p]), float(PA.t1[p]), float(PB.t0[q]), float(PB.t1[q])))
            break
    out.claims = [(c[4], c[5], c[0], c[1], c[2], c[3]) for c in claims[n_init:]]
    if prove:
        A, B = ball_curves(pd)
        out.proofs = [floatproof.prove(A, B, _jacobian(pd.bern, c[0], c[1]), c) for c in out.claims]
    return out


def ball_curves(pd: PairData):
    """Both curves as :class:`.floatproof.BallCurve` (the same floats and error bounds as the search)."""
    if pd.curves is not None:
        return pd.curves[0].balls, pd.curves[1].balls
    out = []
    for k in (0, 1):
        W = pd.W[k]
        out.append(floatproof.BallCurve(pd.X[k].tolist(), pd.Y[k].tolist(), None if W is None else W.tolist(),
                                        pd.e0[k], pd.ew0[k]))
    return out


# -------------------------------------------------------------------------------------------------
# setting up a pair, and the entry point
# -------------------------------------------------------------------------------------------------

_THRESHOLDS: dict = {}
_FLAT: dict = {}


def _flat_polynomial(code: int, n: int) -> float:
    got = _FLAT.get((code, n))
    if got is None:
        got = _FLAT[(code, n)] = flat_factor_polynomial(code, n)
    return got


def _thresholds(n: int) -> list:
    got = _THRESHOLDS.get(n)
    if got is None:
        got = _THRESHOLDS[n] = split_thresholds(n)
    return got


class Scaled:
    """One curve's float data at a point exponent, with everything the search needs (cached per curve,
    exponent and criterion: the per-curve work is done once). Lists; numpy arrays and the Bernstein tables
    only on demand (the C kernel computes its tables itself)."""

    __slots__ = ("n", "xl", "yl", "wl", "e0", "ew0", "dxy", "dw", "flat", "thresholds", "spec", "_np", "_bern",
                 "_balls")

    def __init__(self, fc, e: int, crit: str):
        xl, yl, wl, exy, ew = fc.lists(e)
        n = fc.n
        self.n, self.xl, self.yl, self.wl, self.e0, self.ew0 = n, xl, yl, wl, exy, ew
        poly = wl is None
        if e == fc.e and fc.dxy is not None:
            self.dxy, self.dw = fc.dxy, fc.dw  # computed with the floats (floats._fast_data)
        else:
            mxy = max(max(map(abs, xl)), max(map(abs, yl))) + exy
            self.dxy = n * GAMMA2 * mxy * SAFE + 2 * n * ETA
            self.dw = 0.0 if poly else n * GAMMA2 * (max(wl) + ew) * SAFE + 2 * n * ETA
        code = CRITERION_CODES[crit]
        if poly:
            self.flat, self.thresholds = _flat_polynomial(code, n), ()
        else:
            self.flat, self.thresholds = code, _thresholds(n)
        bv, bd = float_binomials(n)
        self.spec = (n, int(poly), -1 if poly else int(self.flat), float(self.flat) if poly else 0.0,
                     self.e0, self.ew0, self.dxy, self.dw, self.thresholds, xl, yl, wl, bv, bd)
        self._np = self._bern = self._balls = None

    def arrays(self) -> tuple:
        if self._np is None:
            self._np = (np.array(self.xl), np.array(self.yl), None if self.wl is None else np.array(self.wl))
        return self._np

    @property
    def bern(self) -> tuple:
        if self._bern is None:
            self._bern = (horner_tables(self.xl), horner_tables(self.yl),
                          None if self.wl is None else horner_tables(self.wl))
        return self._bern

    @property
    def balls(self):
        if self._balls is None:
            self._balls = floatproof.BallCurve(self.xl, self.yl, self.wl, self.e0, self.ew0)
        return self._balls


def scaled(fc, e: int, crit: str) -> Scaled:
    cache = fc.scaled
    key = (e, crit)
    got = cache.get(key)
    if got is None:
        if len(cache) > 8:
            cache.clear()
        got = cache[key] = Scaled(fc, e, crit)
    return got


def pair_data(fa, fb, crit_a: str, crit_b: str, leaf_w: float, cap: int, exclude=(),
              claim_scale: float = 1.0) -> PairData:
    """Both curves at the common point scale 2^-e, e = max(e_a, e_b) (parameters do not change)."""
    e = max(fa.e, fb.e)
    A, B = scaled(fa, e, crit_a), scaled(fb, e, crit_b)
    return PairData((A.n, B.n), None, None, None, (A.e0, B.e0), (A.ew0, B.ew0), (A.dxy, B.dxy), (A.dw, B.dw),
                    (A.flat, B.flat), (A.thresholds, B.thresholds), None, leaf_w, cap, [tuple(b) for b in exclude],
                    (A.spec, B.spec), claim_scale, (A, B))


from ..kernel.backend import MAX_DEGREE as KERNEL_MAX_DEGREE, intersect_kernel as _kernel

#: which implementation :func:`search` uses: "c" when the kernel is built, else "numpy"
BACKEND = "c" if _kernel is not None else "numpy"


def search(pd: PairData, backend: str | None = None, prove: bool = False, max_alive: int | None = None) -> Outcome:
    """Run the float search with ``backend`` ("c", "numpy"; default :data:`BACKEND`); with ``prove``,
    each claim is also proved (``Outcome.proofs``). ``max_alive``: live pairs per level before the rest
    is returned as stubborn (default :data:`MAX_FLOAT_ALIVE`)."""
    max_alive = MAX_FLOAT_ALIVE if max_alive is None else max_alive
    backend = backend or BACKEND
    if backend == "c" and max(pd.n) > KERNEL_MAX_DEGREE:
        backend = "numpy"
    if backend == "c":
        if _kernel is None:
            raise RuntimeError("the C kernel certify.kernel._cintersect is not built")
        return _search_c(pd, prove, max_alive)
    return search_numpy(pd, prove, max_alive)


def _search_c(pd: PairData, prove: bool = False, max_alive: int = MAX_FLOAT_ALIVE) -> Outcome:
    specs = pd.specs
    claims, left, stub, budget, proofs, st = _kernel.search(
        specs[0], specs[1], pd.leaf_w, pd.cap, [list(b) for b in pd.exclude], FLAT, FLOAT_MIN_WIDTH, _RESOLVE, max_alive, pd.claim_scale, prove)
    return Outcome(claims=claims, leftovers=left, stubborn=stub, budget=budget, stats=st, proofs=proofs)
