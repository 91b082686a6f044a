"""Float screens of the narrow phase, vectorised over a whole job: the common cases settled in float64 ball
arithmetic with rigorous rounding, without a Python object per pair.

The curves of a job are held as arrays (:class:`CurveArrays`, a struct of arrays): per curve its degree, whether
it is polynomial, and its control points padded to four as float balls (m, r) that hold the exact rational
coordinates (m the nearest float, r = up(u |m| + eta): one correctly rounded division, the model of
:mod:`certify.kernel.fp`; ledger claim ``intersect.screen.point``; r = 0 for an integer below 2^53, which
or a half-integer, which the float holds exactly). The exact data stays in the curves and
is used by every case a screen does not settle. Ball sums and products are :func:`certify.kernel.fp.badd` /
``bmul`` written for numpy arrays, operation for operation (each numpy ufunc rounds once, to nearest), so
the lemma of ``up`` and the ball claims ``intersect.fp.ball.*`` cover them.

Each screen answers "proved" or "not proved", and a proof gives exactly the answer of the exact path:

* :func:`apart` — two curves (no join between them) whose control-point hulls are separated by a line
  with normal n: every projection n . P_k of one curve's control points is certainly below every
  projection of the other's (ledger ``intersect.screen.separated``). The hulls are then disjoint, so the
  exact separating-axis test of :func:`certify.arrangement.broad.hulls_disjoint` (complete for disjoint
  hulls) returns True as well and the pair has no intersection.
* :func:`monotone` — a polynomial curve of degree 2 or 3 whose hodograph coefficients n (P_{k+1} - P_k) all
  have d . v > 0 for one direction d: d . P is strictly increasing, the curve is injective. The exact path
  (:mod:`.selfx`) then keeps [0, 1] as one good piece (for degree <= 3, D = g E with E of degree <= 1 or
  g = 1, so the Bernstein coefficients of sign(g) E lie in the same half-plane) and reports nothing.
* :func:`no_loop` — a polynomial cubic whose closed form (:mod:`.loop`: the one possible double point's
  parameters sigma -+ sqrt(D) over 2) is proved in float balls to give no self-intersection: D < 0, or the
  double point's parameters not both in (0, 1); the exact closed form then returns no box either.
* :func:`joins_h1` — consecutive polynomial segments of degree <= 3 whose hodograph coefficients *together*
  lie in one open half-plane: the path through the join is injective, so the two segments meet only at the
  join, which :func:`certify.arrangement.pairs.prove_join` proves with h = 1 (no intersect call).

NaN and infinities (coordinates beyond the float range) make every comparison false: not proved.

When the C kernel is built, a job runs :func:`apart`, :func:`monotone` and :func:`joins_h1` as
:class:`SmallScreens`: the same float operations in C (``certify/kernel/c/screen.c``) — for a glyph numpy's cost
per call dominates, and on 28 602 pairs of 10 000 cubics the C loop is 5x faster than numpy's temporaries too;
:class:`CurveArrays` reads its rows there. :func:`hulls_meet` and :func:`no_loop` are numpy only.
"""
from __future__ import annotations

import numpy as np

from ..kernel.fp import ETA, U, UP_C, UP_K, exact_ratio

_QUIET = np.errstate(over="ignore", invalid="ignore")  # NaN and inf are expected (module docstring)
PAD = 4  # control points per curve in the arrays (degree <= 3; higher degrees are never screened)
_INF = np.inf


def up(x):
    """:func:`certify.kernel.fp.up` on arrays."""
    return (x + UP_C) * UP_K


def badd(am, ar, bm, br):
    m = am + bm
    return m, up((ar + br) + U * np.abs(m))


def bsub(am, ar, bm, br):
    m = am - bm
    return m, up((ar + br) + U * np.abs(m))


def bmul_exact(a, bm, br):
    """The ball product of the float a (radius 0) and the ball (bm, br): :func:`certify.kernel.fp.bmul` with
    a.r = 0 (the dropped terms are exact zeros)."""
    m = a * bm
    return m, up(((np.abs(a) * br + 0.0) + 0.0) + (U * np.abs(m) + ETA))


def bmul(am, ar, bm, br):
    """:func:`certify.kernel.fp.bmul` on arrays."""
    m = am * bm
    return m, up(((np.abs(am) * br + ar * np.abs(bm)) + ar * br) + (U * np.abs(m) + ETA))


def ball_lo(m, r):
    return np.nextafter(m - r, -_INF)


def ball_hi(m, r):
    return np.nextafter(m + r, _INF)


def _nearest(n: int, d: int) -> float:
    """The float nearest to n / d (Python's int / int rounds correctly), NaN beyond the float range."""
    try:
        return n / d
    except OverflowError:
        return np.nan


_BIG = 2 ** 900


class CurveArrays:
    """The curves of a job as arrays: ``deg`` (int), ``poly`` (polynomial), ``ok`` (degree <= 3, so the
    screens apply), ``xm, xr, ym, yr`` of shape (n, PAD): control-point balls, the last point repeated
    (the hull is unchanged); radius 0 where the coordinate is an integer of at most 53 bits over a power of
    two (up to 2^900: the float is exact). ``exact``: every coordinate of the curve is such a number (then
    the min / max of its rows are its control box, the same floats as
    :func:`certify.arrangement.broad.control_box`). The rows are read in C when it is built
    (``kernel=False``: in Python), the same floats."""

    @_QUIET
    def __init__(self, curves, kernel=None):
        n = len(curves)
        self.n = n
        if kernel is None:
            from ..kernel.backend import screen_kernel as kernel
        if kernel:  # the same arrays in C (kernel/c/screen.c; points outside its fast path through _point)
            deg, poly, exact, xm, xr, ym, yr, ends = kernel.rows(curves, _point)
            self._ends = ends
            self.deg = np.frombuffer(deg, dtype=np.int64)
            self.ok = self.deg <= PAD - 1
            self.poly, self.exact = np.frombuffer(poly, dtype=bool), np.frombuffer(exact, dtype=bool)
            self.xm, self.xr, self.ym, self.yr = (np.frombuffer(a, dtype=float).reshape(n, PAD)
                                                  for a in (xm, xr, ym, yr))
            return
        self._ends = None
        deg, poly, exact, rows = [], [], [], []
        seen: dict = {}  # the points of consecutive segments are often one object: converted once
        for c in curves:
            pts = c.points
            m = len(pts)
            deg.append(m - 1)
            if m > PAD:
                poly.append(False)
                exact.append(False)
                rows.append(_NAN_ROW)
                continue
            ws = c.weights
            w0 = ws[0]
            poly.append(ws.count(w0) == len(ws))  # count: identity, then ==
            vals, ex = _coordinates(pts, seen)
            exact.append(ex)
            last = vals[-2:]
            rows.append(vals + last * (PAD - m))
        self._arrays(np.array(deg, dtype=np.int64), np.array(poly, dtype=bool), np.array(exact, dtype=bool),
                     np.array(rows, dtype=float))

    def end_states(self) -> list | None:
        """Per curve, for an exact one, the ball states (:func:`certify.kernel.balls.state`, 53 bits: exact)
        of x0, y0, xn, yn, else None; None when the rows were read in Python."""
        if self._ends is None:
            return None
        if not isinstance(self._ends, list):
            flat = np.frombuffer(self._ends, dtype=np.int64).tolist()
            self._ends = [((flat[k], flat[k + 1], 0, 0), (flat[k + 2], flat[k + 3], 0, 0),
                           (flat[k + 4], flat[k + 5], 0, 0), (flat[k + 6], flat[k + 7], 0, 0)) if ex else None
                          for k, ex in zip(range(0, 8 * self.n, 8), self.exact.tolist())]
        return self._ends

    def _arrays(self, deg, poly, exact, rows) -> None:
        n = self.n
        self.deg = deg
        self.ok = self.deg <= PAD - 1
        self.poly = poly
        self.exact = exact
        flat = rows.reshape(n, PAD, 2)
        xs, ys = flat[:, :, 0], flat[:, :, 1]
        self.xm, self.ym = np.ascontiguousarray(xs), np.ascontiguousarray(ys)
        ex = self.exact[:, None]
        self.xr = np.where(ex, 0.0, up(U * np.abs(self.xm) + ETA))
        self.yr = np.where(ex, 0.0, up(U * np.abs(self.ym) + ETA))


_NAN_ROW = [np.nan] * (2 * PAD)
_HALF_EXACT = float(2 ** 52)


def _coordinates(pts, seen: dict) -> tuple[list, bool]:
    """The coordinates x0, y0, x1, y1, ... of the control points as the nearest floats, and whether every
    one is a float exactly (an integer of at most 53 bits over a power of two up to 2^900), point by point
    (``seen``: id(point) -> (point, x, y, exact), points already converted)."""
    vals = []
    exact = True
    for p in pts:
        got = seen.get(id(p))
        if got is None or got[0] is not p:
            got = seen[id(p)] = (p,) + _point(p)
        vals.append(got[1])
        vals.append(got[2])
        exact = exact and got[3]
    return vals, exact


def _point(p) -> tuple:
    """(x, y, exact) of one point. Integers and halves below 2^52 in size (font outlines) are recognised
    from their denominators (rounding is monotone, so a number of size >= 2^52 never gives a float below
    2^52)."""
    x, y = p
    dx, dy = x.q, y.q
    if (dx == 1 or dx == 2) and (dy == 1 or dy == 2):
        try:
            fx, fy = float(x), float(y)  # python-flint: int / int, correctly rounded
        except OverflowError:
            fx = None
        if fx is not None and abs(fx) < _HALF_EXACT and abs(fy) < _HALF_EXACT:
            return fx, fy, True
    row = [(int(v.p), int(v.q)) for v in p]
    ok = all(exact_ratio(n, d, _BIG) for n, d in row)
    if ok:  # exact: a 53-bit integer over a power of two
        return row[0][0] / row[0][1], row[1][0] / row[1][1], True
    return _nearest(*row[0]), _nearest(*row[1]), False


def _project(nx, ny, xm, xr, ym, yr):
    """Balls of n . P for float directions n (shape (..., 1)) and point balls (shape (..., PAD))."""
    px, pr = bmul_exact(nx, xm, xr)
    qx, qr = bmul_exact(ny, ym, yr)
    return badd(px, pr, qx, qr)


@_QUIET
def apart(ca: CurveArrays, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """For each pair (i[k], j[k]) of curves of degree <= 3: True when their control-point hulls are proved
    disjoint (see the module docstring). Axes tried: the normals of the closed control polygons of both
    curves and the direction joining their centroids."""
    xa, ra, ya, sa = ca.xm[i], ca.xr[i], ca.ym[i], ca.yr[i]
    xb, rb, yb, sb = ca.xm[j], ca.xr[j], ca.ym[j], ca.yr[j]
    axes = []
    for xm, ym in ((xa, ya), (xb, yb)):
        ex = np.roll(xm, -1, axis=1) - xm
        ey = np.roll(ym, -1, axis=1) - ym
        axes.append((-ey, ex))  # normals of the edges k -> k+1 (and the closing edge)
    cx = xb.mean(axis=1, keepdims=True) - xa.mean(axis=1, keepdims=True)
    cy = yb.mean(axis=1, keepdims=True) - ya.mean(axis=1, keepdims=True)
    nx = np.concatenate([axes[0][0], axes[1][0], cx], axis=1)  # (P, 2 PAD + 1)
    ny = np.concatenate([axes[0][1], axes[1][1], cy], axis=1)
    nx, ny = nx[:, :, None], ny[:, :, None]
    pm, pr = _project(nx, ny, xa[:, None, :], ra[:, None, :], ya[:, None, :], sa[:, None, :])
    qm, qr = _project(nx, ny, xb[:, None, :], rb[:, None, :], yb[:, None, :], sb[:, None, :])
    a_lo, a_hi = ball_lo(pm, pr).min(axis=2), ball_hi(pm, pr).max(axis=2)
    b_lo, b_hi = ball_lo(qm, qr).min(axis=2), ball_hi(qm, qr).max(axis=2)
    sep = (a_hi < b_lo) | (b_hi < a_lo)
    return sep.any(axis=1) & ca.ok[i] & ca.ok[j]


_SEGMENTS = [(k, l) for k in range(PAD) for l in range(k + 1, PAD)]  # every segment joining two control points


def _orient(p, q, r):
    """Balls of the orientation (q - p) x (r - p) of point balls p, q, r (each (xm, xr, ym, yr))."""
    ux, uxr = bsub(q[0], q[1], p[0], p[1])
    uy, uyr = bsub(q[2], q[3], p[2], p[3])
    vx, vxr = bsub(r[0], r[1], p[0], p[1])
    vy, vyr = bsub(r[2], r[3], p[2], p[3])
    am, ar = bmul(ux, uxr, vy, vyr)
    bm, br = bmul(uy, uyr, vx, vxr)
    return bsub(am, ar, bm, br)


def _opposite(o1, o2):
    lo1, hi1, lo2, hi2 = ball_lo(*o1), ball_hi(*o1), ball_lo(*o2), ball_hi(*o2)
    return ((lo1 > 0) & (hi2 < 0)) | ((hi1 < 0) & (lo2 > 0))


@_QUIET
def hulls_meet(ca: CurveArrays, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """For each pair (i[k], j[k]): True when their control-point hulls are proved to share a point: a segment
    joining two control points of one curve properly crosses one joining two of the other's (the four
    orientations have certain, pairwise opposite signs; ledger ``intersect.screen.crossing``). Then the
    exact :func:`certify.arrangement.broad.hulls_disjoint` is False and need not run."""
    if len(i) == 0:
        return np.zeros(0, dtype=bool)
    ks = np.array([k for k, _ in _SEGMENTS])
    ls = np.array([l for _, l in _SEGMENTS])

    a1 = tuple(arr[i][:, ks][:, :, None] for arr in (ca.xm, ca.xr, ca.ym, ca.yr))  # (P, S, 1)
    a2 = tuple(arr[i][:, ls][:, :, None] for arr in (ca.xm, ca.xr, ca.ym, ca.yr))
    b1 = tuple(arr[j][:, ks][:, None, :] for arr in (ca.xm, ca.xr, ca.ym, ca.yr))  # (P, 1, S)
    b2 = tuple(arr[j][:, ls][:, None, :] for arr in (ca.xm, ca.xr, ca.ym, ca.yr))
    cross = _opposite(_orient(a1, a2, b1), _orient(a1, a2, b2)) & _opposite(_orient(b1, b2, a1),
                                                                            _orient(b1, b2, a2))
    out = cross.reshape(len(i), -1).any(axis=1)
    return out & ca.ok[i] & ca.ok[j]


def _hodograph(ca: CurveArrays, idx: np.ndarray):
    """Balls of P_{k+1} - P_k (k < PAD - 1) and a mask of the real ones (k < degree)."""
    xm, xr, ym, yr = ca.xm[idx], ca.xr[idx], ca.ym[idx], ca.yr[idx]
    vx, vxr = bsub(xm[:, 1:], xr[:, 1:], xm[:, :-1], xr[:, :-1])
    vy, vyr = bsub(ym[:, 1:], yr[:, 1:], ym[:, :-1], yr[:, :-1])
    real = np.arange(PAD - 1)[None, :] < ca.deg[idx][:, None]
    return vx, vxr, vy, vyr, real


def _half_plane(vx, vxr, vy, vyr, real) -> np.ndarray:
    """Rows whose real vectors all have lo(d . v) > 0 for one of two float directions d: the sum of the
    unit vectors, or the sum of the vectors."""
    with np.errstate(invalid="ignore", divide="ignore"):
        norm = np.hypot(vx, vy)
        ux = np.where(real, vx / norm, 0.0).sum(axis=1, keepdims=True)
        uy = np.where(real, vy / norm, 0.0).sum(axis=1, keepdims=True)
    sx = np.where(real, vx, 0.0).sum(axis=1, keepdims=True)
    sy = np.where(real, vy, 0.0).sum(axis=1, keepdims=True)
    out = np.zeros(len(vx), dtype=bool)
    for dx, dy in ((ux, uy), (sx, sy)):
        m, r = _project(dx, dy, vx, vxr, vy, vyr)
        pos = (ball_lo(m, r) > 0) | ~real
        out |= pos.all(axis=1)
    return out


@_QUIET
def monotone(ca: CurveArrays, idx: np.ndarray) -> np.ndarray:
    """For each curve idx[k]: True when it is polynomial of degree 2 or 3 and proved injective (module
    docstring): its self-intersection task has no answer."""
    if len(idx) == 0:
        return np.zeros(0, dtype=bool)
    vx, vxr, vy, vyr, real = _hodograph(ca, idx)
    d = ca.deg[idx]
    return _half_plane(vx, vxr, vy, vyr, real) & ca.poly[idx] & (d >= 2) & (d <= PAD - 1)


def _sign(b) -> np.ndarray:
    """+1 / -1 where the ball b certainly lies above / below 0, else 0."""
    return (ball_lo(*b) > 0).astype(np.int8) - (ball_hi(*b) < 0).astype(np.int8)


@_QUIET
def no_loop(ca: CurveArrays, idx: np.ndarray) -> np.ndarray:
    """For each curve idx[k]: True when it is a polynomial cubic whose closed form (:mod:`.loop`) is proved to
    say "no self-intersection" in float balls: :func:`.loop.cubic_loop` returns [] for it.

    With the power form B = a t^3 + b t^2 + c t + d and the lemma's sigma, pi, D (loop.py (3)), for
    a x b != 0 the signs of D, pi, sigma, 2 - sigma and q = 1 - sigma + pi are those of the polynomials
    D (a x b)^2 |a|^2 = -3 (a x c)^2 |a|^2 + 4 (a . b)(a x c)(a x b) - 4 (a . c)(a x b)^2,
    pi (a x b)^2 |a|^2 = (a x c)^2 |a|^2 - (a . b)(a x c)(a x b) + (a . c)(a x b)^2,
    sigma (a x b)^2 = -(a x c)(a x b),  (2 - sigma) (a x b)^2 = 2 (a x b)^2 + (a x c)(a x b),
    q (a x b)^2 |a|^2 = (a x b)^2 |a|^2 + (a x c)(a x b) |a|^2 + pi (a x b)^2 |a|^2,
    evaluated in ball arithmetic from the coordinate balls. Proved: a x b != 0 and either D < 0, or D > 0,
    pi != 0, q != 0 and one of pi, sigma, 2 - sigma, q < 0 — the cases where cubic_loop returns []."""
    if len(idx) == 0:
        return np.zeros(0, dtype=bool)
    P = [(ca.xm[idx, k], ca.xr[idx, k], ca.ym[idx, k], ca.yr[idx, k]) for k in range(PAD)]

    def coords(f):  # a 2-vector of balls from f(u0, u1, u2, u3) applied to each coordinate
        return tuple(f(*[(p[2 * c], p[2 * c + 1]) for p in P]) for c in (0, 1))

    def add(u, v):
        return badd(*u, *v)

    def sub(u, v):
        return bsub(*u, *v)

    def mul(u, v):
        return bmul(*u, *v)

    def times(k, u):
        return bmul_exact(k, *u)

    a = coords(lambda p0, p1, p2, p3: add(sub(p3, p0), times(3.0, sub(p1, p2))))
    b = coords(lambda p0, p1, p2, p3: times(3.0, add(sub(p0, p1), sub(p2, p1))))
    c = coords(lambda p0, p1, p2, p3: times(3.0, sub(p1, p0)))

    def cross(u, v):
        return sub(mul(u[0], v[1]), mul(u[1], v[0]))

    def dot(u, v):
        return add(mul(u[0], v[0]), mul(u[1], v[1]))

    ab, ac, aa, adb, adc = cross(a, b), cross(a, c), dot(a, a), dot(a, b), dot(a, c)
    ab2, acab, ac2aa = mul(ab, ab), mul(ac, ab), mul(mul(ac, ac), aa)
    d_n = sub(add(times(-3.0, ac2aa), times(4.0, mul(adb, acab))), times(4.0, mul(adc, ab2)))
    pi_n = add(sub(ac2aa, mul(adb, acab)), mul(adc, ab2))
    sigma_n = (-acab[0], acab[1])
    two_n = add(times(2.0, ab2), acab)
    q_n = add(add(mul(ab2, aa), mul(acab, aa)), pi_n)
    sd, sp, sq = _sign(d_n), _sign(pi_n), _sign(q_n)
    outside = (sp < 0) | (_sign(sigma_n) < 0) | (_sign(two_n) < 0) | (sq < 0)
    proved = (_sign(ab) != 0) & ((sd < 0) | ((sd > 0) & (sp != 0) & (sq != 0) & outside))
    return proved & ca.poly[idx] & (ca.deg[idx] == 3)


@_QUIET
def joins_h1(ca: CurveArrays, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """For each pair of joined curves (i[k], j[k]): True when both are polynomial of degree <= 3 and their
    hodograph coefficients together lie in one open half-plane, proved (module docstring)."""
    if len(i) == 0:
        return np.zeros(0, dtype=bool)
    a = _hodograph(ca, i)
    b = _hodograph(ca, j)
    both = [np.concatenate([u, v], axis=1) for u, v in zip(a, b)]
    return _half_plane(*both) & ca.poly[i] & ca.poly[j] & ca.ok[i] & ca.ok[j]


# -- the same screens in C ---------------------------------------------------------------------------------
# A small job (a glyph) pays for numpy's per-call cost, a large one for its temporaries: ``certify/kernel/c/screen.c``
# answers exactly what the array screens above answer, with the same float operations in the same order on
# the same floats (C doubles round to nearest like numpy's float64 ufuncs, no fused multiply-add; sums left
# to right, as numpy's reductions over a row of at most 8; hypot from the C library, which numpy's is), and
# a NaN wherever numpy has one makes the same comparison false. Tests check it against the array screens,
# also on NaN, infinite and subnormal data. Without the compiled kernel, jobs use the array screens.


class SmallScreens:
    """:func:`apart`, :func:`monotone` and :func:`joins_h1` in C, for a glyph or a whole job; each
    returns a list of bools equal to the array screen's answer. ``kernel``: the compiled module (default:
    :data:`certify.kernel.backend.screen_kernel`, which must be built: see :meth:`available`)."""

    def __init__(self, ca: CurveArrays, kernel=None):
        if kernel is None:
            from ..kernel.backend import screen_kernel as kernel
        if kernel is None:
            raise RuntimeError("the C screens are not built (certify.kernel._cscreen)")
        self.ca, self.kernel = ca, kernel
        c = np.ascontiguousarray
        self._c = (c(ca.xm), c(ca.xr), c(ca.ym), c(ca.yr), c(ca.deg, dtype=np.int64), c(ca.poly, dtype=bool),
                   c(ca.ok, dtype=bool), ca.n)

    @staticmethod
    def available() -> bool:
        from ..kernel.backend import screen_kernel

        return screen_kernel is not None

    def monotone(self, idx) -> list:
        return self.kernel.monotone(self._c, idx)

    def joins_h1(self, ii, jj) -> list:
        return self.kernel.joins_h1(self._c, ii, jj)

    def apart(self, ii, jj) -> list:
        return self.kernel.apart(self._c, ii, jj)
