"""A piece of the curve in the frame of its chord, as Arb balls.

A piece is the curve restricted to [a, b], given by the Bernstein coefficient lists of its homogeneous
coordinates (X_1, ..., X_d, W) = (w_j Q_j, w_j), j = 0..n (Q_j its control points, w_j > 0 its weights). Its
*segment* runs from A = P(a) to B = P(b), the exact vertices of the polyline; v = B - A.

In the chord frame every control point is described by two quantities, both linear in the homogeneous
coordinates (so de Casteljau may be run on them directly):

* ``c_j = (X_j - w_j A) x v`` — w_j |v| times the (signed, in 2-D) offset of Q_j from the chord line; in
  3-D the cross product is a vector of length w_j |v| d_j;
* ``p_j = (X_j - w_j A) . v`` — w_j |v|^2 times the position s_j of the projection of Q_j on the chord
  (s = 0 at A, s = 1 at B).

Hence d_j = |c_j| / (w_j |v|) (the distances (2) of the paper) and s_j = p_j / (w_j |v|^2). The first and
last control points are A and B themselves: c_0 = c_n = 0, p_0 = 0, p_n = w_n |v|^2 exactly.
"""
from __future__ import annotations

from flint import arb

from ..bounds import CurveData, piece_data


class Chord:
    """The segment from A to B: the exact translated vertices (tuples of fmpq) and the Arb constants of the
    chord frame, computed from balls ``Aa``, ``Ba`` containing them (the end control points of the piece:
    cheaper than arithmetic on the vertices' large denominators). ``degenerate``: A == B exactly."""

    __slots__ = ("A", "B", "dim", "degenerate", "va", "Aa", "kappa", "adotv", "vva", "inv_len")

    def __init__(self, A: tuple, B: tuple, Aa: tuple | None = None, Ba: tuple | None = None):
        self.A, self.B, self.dim = A, B, len(A)
        self.degenerate = A == B
        if Aa is None:
            Aa = tuple(arb(x) for x in A)
        if Ba is None:
            Ba = tuple(arb(x) for x in B)
        va = tuple(b - a for a, b in zip(Aa, Ba))
        self.Aa, self.va = Aa, va
        if self.dim == 2:
            self.kappa = Aa[0] * va[1] - Aa[1] * va[0]
            self.adotv = Aa[0] * va[0] + Aa[1] * va[1]
            self.vva = va[0] * va[0] + va[1] * va[1]
        else:
            self.kappa = _cross(Aa, va)
            self.adotv = Aa[0] * va[0] + Aa[1] * va[1] + Aa[2] * va[2]
            self.vva = va[0] * va[0] + va[1] * va[1] + va[2] * va[2]
        self.inv_len = None if self.degenerate else self.vva.rsqrt()


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


class Frame:
    """A piece in the frame of its chord (see the module docstring).

    ``w``: the weight list (None for a polynomial curve: all weights 1); ``c``: per control point the ball
    c_j (2-D) or the 3-tuple of balls (3-D); ``p``: the balls p_j. For a degenerate chord (A == B) ``c`` and
    ``p`` are None and ``r`` holds the offsets X_j - w_j A (d-tuples), so that |Q_j - A| = |r_j| / w_j.
    ``hom``: the homogeneous coefficient lists the frame was made from.
    """

    __slots__ = ("n", "dim", "chord", "w", "c", "p", "r", "hom", "_d", "_in_range", "_data")

    def __init__(self, hom: list, chord: Chord, polynomial: bool):
        self.hom, self.chord = hom, chord
        self.dim = chord.dim
        self.n = len(hom[0]) - 1
        self.w = None if polynomial else hom[-1]
        self._d = self._in_range = self._data = None
        n, ch = self.n, chord
        W = self.w
        self.c = self.p = self.r = None
        if ch.degenerate:
            A = ch.Aa
            self.r = [tuple(hom[k][j] - (A[k] if W is None else W[j] * A[k]) for k in range(self.dim))
                      for j in range(n + 1)]
            return
        zero = arb(0)
        v, kap, ad = ch.va, ch.kappa, ch.adotv
        if self.dim == 2:
            X, Y = hom[0], hom[1]
            c = [zero]
            p = [zero]
            for j in range(1, n):
                x, y = X[j], Y[j]
                if W is None:
                    c.append(x * v[1] - y * v[0] - kap)
                    p.append(x * v[0] + y * v[1] - ad)
                else:
                    wj = W[j]
                    c.append(x * v[1] - y * v[0] - wj * kap)
                    p.append(x * v[0] + y * v[1] - wj * ad)
            c.append(zero)
        else:
            X, Y, Z = hom[0], hom[1], hom[2]
            c = [(zero, zero, zero)]
            p = [zero]
            for j in range(1, n):
                x, y, z = X[j], Y[j], Z[j]
                wj = 1 if W is None else W[j]
                c.append((y * v[2] - z * v[1] - wj * kap[0], z * v[0] - x * v[2] - wj * kap[1],
                          x * v[1] - y * v[0] - wj * kap[2]))
                p.append(x * v[0] + y * v[1] + z * v[2] - wj * ad)
            c.append((zero, zero, zero))
        p.append(ch.vva if W is None else W[n] * ch.vva)
        self.c, self.p = c, p

    # -- the quantities of the paper ------------------------------------------------------------------
    def weight(self, j: int):
        return 1 if self.w is None else self.w[j]

    def offsets(self) -> list:
        """|c_j| = w_j |v| d_j for j = 0..n (balls)."""
        if self.dim == 2:
            return [abs(x) for x in self.c]
        return [(x * x + y * y + z * z).nonnegative_part().sqrt() for x, y, z in self.c]

    def distances(self) -> list:
        """Exact upper bounds of d_j, the distances (2) of the control points to the chord line (as exact
        balls)."""
        if self._d is None:
            inv = self.chord.inv_len
            offs = self.offsets()
            # each d_j as the exact point at the upper end of its ball: every bound of the paper is
            # nondecreasing in each d_i, so this is sound, and it keeps the bounds' d ** 2 finite
            # (python-flint's x ** 2 is NaN on a ball that straddles 0, e.g. a point on the chord line)
            if self.w is None:
                self._d = [arb((o * inv).upper()) for o in offs]
            else:
                self._d = [arb((o * inv / w).upper()) for o, w in zip(offs, self.w)]
            self._d[0] = self._d[-1] = arb(0)
        return self._d

    def in_range(self) -> bool:
        """True when every control point certainly projects into the segment (0 <= s_j <= 1): then, by the
        convex hull property, so does every point of the piece."""
        if self._in_range is None:
            vv = self.chord.vva
            ok = True
            for j in range(1, self.n):
                pj = self.p[j]
                top = vv if self.w is None else self.w[j] * vv
                if not (pj >= 0 and pj <= top):
                    ok = False
                    break
            self._in_range = ok
        return self._in_range

    def overshoot(self) -> arb:
        """A ball whose upper end bounds how far the projection of any point of the piece on the chord line
        falls outside the segment (0 when :meth:`in_range`): the largest max(0, -s_j, s_j - 1) |v| over the
        control points (the projection of the piece lies in the hull of theirs)."""
        if self.in_range():
            return arb(0)
        vv, inv = self.chord.vva, self.chord.inv_len
        out = arb(0)
        for j in range(1, self.n):
            wj = self.weight(j)
            beyond = (-self.p[j]).max(self.p[j] - wj * vv)  # |v|^2 w_j times the excess, when positive
            out = out.max(beyond * inv / wj)
        return out

    def hull_radius(self) -> arb:
        """For a degenerate chord (A == B): a ball whose upper end bounds max_j |Q_j - A|, hence the distance of
        every point of the piece from the point A (convex hull)."""
        out = arb(0)
        for j, r in enumerate(self.r):
            out = out.max(sum((x * x for x in r), arb(0)).nonnegative_part().sqrt() / self.weight(j))
        return out

    def curve_data(self) -> CurveData:
        """The piece's data in the form :mod:`certify.bounds` evaluates its bounds on (balls; for a polynomial
        piece the weights are exactly 1)."""
        if self._data is None:
            self._data = piece_data(self.n, self.distances(), self.w)
        return self._data
