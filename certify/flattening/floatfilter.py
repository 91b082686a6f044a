"""The float filter of the default flattening (``greedy``, ``best``): the greedy search and a rigorous float64
test of every piece, in C (:mod:`._kernel`), with the Arb path of :mod:`.methods` as the fallback.

The search is that of :func:`.methods.greedy` (the same steps, the same float estimate of ``optimal``); the
piece it settles on, [a, b] with a, b exact floats, is then *certified in float64*: the test below proves
that every point of the arc lies within eps of the segment [P(a), P(b)], or it cannot decide and the vertex
a is handed to the Arb path (search, certificate, back-off), which decides as before. The vertices stay the
exact points P(t_i) (computed in integers at the end, :meth:`.prepared.Prepared.vertices`).

**The test.** Split [a, b] into boxes (at the estimated maximiser, then halving the box with the largest
offset). On each box the arc is a rational Bezier curve whose control points Q_j (the blossom of the
curve at the box ends) have positive weights, so each point X of the box is a convex combination of them
(ledger ``flatten.hull.convex``); with r = X - A, v = B - A, c = r x v, p = r . v, both c and p of X are the
same convex combinations of the c_j, p_j of the control points. Hence |c| <= C := max_j |c_j| and
-O <= p <= |v|^2 + O with O := max(0, -p_j, p_j - |v|^2), over the control points of every box, and then
dist(X, [A, B])^2 <= (C^2 + O^2) / |v|^2 (ledger ``flatten.accept.scalar`` with h = C/|v|, o = O/|v|). The
kernel computes upper bounds of C^2, O and a lower bound of |v|^2 in float64 with the error bounds B1-B7,
forms D >= sqrt((C^2 + O^2) / |v|^2) rounded upward, and accepts when D <= eps (D an exact float, the
piece's certified bound; ledger ``flatten.float.accept``).

**The error bounds** (u = 2^-53, eta = 2^-1074, gamma_k = k u / (1 - k u); Higham, *Accuracy and Stability
of Numerical Algorithms*, 2nd ed., Lemma 3.1 and sect. 3.1; the model fl(x op y) = (x op y)(1 + d) + e,
|d| <= u, |e| <= eta/2, round to nearest, no fused multiply-add):

* **B1 (the control points of a box).** The prepared homogeneous coefficients H_i (translated, weights
  divided by their largest, :mod:`.prepared`) are rounded to nearest once (Python's correctly rounded
  int / int). A blossom value at arguments in [0, 1] is computed by n levels of (1 - t) x + t y, each
  level at most three roundings on every path (1 - t, the product, the sum; the propagation of earlier
  errors through a level is ledger ``flatten.float.convex_step``), so the computed value is
  sum_i H_i beta_i (1 + theta_i), |theta_i| <= gamma_{3n+1} (one more for the input), beta_i >= 0 the
  blossom basis (sum 1): the error is at most gamma_{3n+1} sum_i |H_i| beta_i, plus 2 (n + 1) eta for
  underflow. For the weights sum |W_i| beta_i = W (the exact weight), a *relative* bound; for a coordinate
  |X_i| = W_i |x_i| <= R W_i with R >= max |x_i| (exact), so |X - X~| <= gamma R W. The kernel uses
  gamma_{3n+2} (one spare rounding).
* **B2 (the points Q = X / W).** |X~/W~ - X/W| <= (e_X + |X~/W~| e_W) / (W~ - e_W) (the exact identity
  X/W - X~/W~ = ((X - X~) + (X~/W~)(W~ - W)) / W; ledger ``flatten.float.quotient_error``), plus
  u |fl(X~/W~)| for the division. So every
  coordinate of every control point is known within e_Q ~ (2 gamma_{3n+2} + u) R, independent of the weights.
* **B3 (differences).** r = Q_j - A and v = B - A are one subtraction of two such points: error
  e_Q(box) + e_Q(A) + u |r~| (+ eta), likewise for v.
* **B4 (cross products).** |r~_0 v~_1 - r_0 v_1| <= e_r0 (|v~_1| + e_v1) + |r~_0| e_v1 (ledger
  ``flatten.float.product_error``, summed by ``flatten.float.cross_error``), and two products and a
  difference round by at most (2u + u^2)(|m_1| + |m_2|) <= 3u (|m_1~| + |m_2~|); in space per component, and
  |c|^2 <= sum_k (|c~_k| + e_ck)^2.
* **B5 (dot products).** |p~ - p| <= sum_k (e_rk (|v~_k| + e_vk) + |r~_k| e_vk) + gamma_d sum_k |r~_k v~_k|
  (gamma_d < (d + 1) u), and the overshoot candidates -p, p - |v|^2 from it and the lower bound of |v|^2.
* **B6 (the bound).** D = up(sqrt(up(up(C^2 + up(O^2)) / lo(|v|^2)))), where lo(|v|^2) = sum_k
  (|v~_k| - e_vk)^2 rounded downward.
* **B7 (directed rounding without rounding modes).** For a single operation rounded to nearest,
  |fl(z) - z| <= u |fl(z)| + eta/2, so fl(z) + 2u |fl(z)| + eta >= z and fl(z) - 2u |fl(z)| - eta <= z; a sum
  of k nonnegative error terms computed in float is within gamma_k of its value, covered by the factor
  1 + 2^-40.

The margin is about 10 n u R (R the size of the curve): the filter decides pieces whose deviation is not
within that of eps; closer calls (eps near 1e-13 of the size, or adversarial pieces) go to Arb.
"""
from __future__ import annotations

import math

from ..kernel.backend import MAX_DEGREE, flatten_kernel as _kernel
from ..kernel.fp import float_up, gamma, nearest

BUDGET = 12  # boxes of a float certificate
BY = "float_filter"


def available(prep, criterion: str) -> bool:
    """True when the float filter runs this flattening (the C kernel is built, criterion ``best``, degree 2
    to 16, plane or space; the coefficients must also be finite floats: :attr:`CurveData.ok`)."""
    return _kernel is not None and criterion == "best" and 2 <= prep.n <= MAX_DEGREE and prep.dim in (2, 3)


class CurveData:
    """What the kernel needs of a prepared curve: the float coefficients, R, gamma."""

    def __init__(self, prep):
        self.n, self.dim, self.poly = prep.n, prep.dim, prep.polynomial
        rows = prep.hom_exact
        self.H = [nearest(x) for row in rows for x in row]
        self.ok = all(map(math.isfinite, self.H))
        pts = prep.translated_points
        self.R = float_up(max(abs(x) for p in pts for x in p)) or 2.0 ** -1000
        self.gamma = gamma(3 * self.n + 2)

    def args(self, eps: float, tight: float, bits: int):
        return (self.H, self.n, self.dim, int(self.poly), self.R, self.gamma, eps, tight, BUDGET, bits)


def certify_piece(prep, eps: float, a: float, b: float, hint: float = -1.0, target: float | None = None):
    """The float test of the piece [a, b] alone (for the tests): an exact float >= the piece's deviation from
    its segment when the test proves it <= eps, else None."""
    if _kernel is None:
        raise RuntimeError("the C kernel certify.kernel._cflatten is not built")
    cd = CurveData(prep)
    return _kernel.certify_piece(cd.H, cd.n, cd.dim, int(cd.poly), cd.R, cd.gamma, eps, BUDGET, a, b, hint,
                                 eps if target is None else target)
