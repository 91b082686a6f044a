"""Regions proved to hold exactly one zero of F, and the tests the search makes against them and against the
domain [0, 1]^2 (pure functions; the search phases share them)."""
from __future__ import annotations

from flint import arb

from ..kernel.balls import endpoints, float_down, float_up
from ..kernel.fp import up
from ..kernel.numbers import to_fmpq


def in01(x: arb) -> bool:
    return bool(x.lower() >= 0 and x.upper() <= 1)


def out01(x: arb) -> bool:
    return bool(x.upper() < 0 or x.lower() > 1)


def touching(T: arb, S: arb) -> list:
    """The end points a ball box may touch: ("a", 0) when T reaches t <= 0, and so on."""
    out = []
    if T.lower() <= 0:
        out.append(("a", 0))
    if T.upper() >= 1:
        out.append(("a", 1))
    if S.lower() <= 0:
        out.append(("b", 0))
    if S.upper() >= 1:
        out.append(("b", 1))
    return out


def touching_floats(elo: float, ehi: float, flo: float, fhi: float) -> list:
    """:func:`touching` of the float box [elo, ehi] x [flo, fhi]."""
    out = []
    if elo <= 0.0:
        out.append(("a", 0))
    if ehi >= 1.0:
        out.append(("a", 1))
    if flo <= 0.0:
        out.append(("b", 0))
    if fhi >= 1.0:
        out.append(("b", 1))
    return out


def region(box: tuple, T: arb | None = None, S: arb | None = None, claim=None) -> tuple:
    """A box proved to hold exactly one zero: ``box``, inward floats inside it (empty when the box is below
    float resolution), and what gives its exact ends (:func:`region_ends`): the balls T x S, or a float
    claim as :func:`.floatproof.prove` tests it."""
    return box, T, S, claim


def region_ends(reg: tuple) -> tuple:
    """The exact rational ends (t_lo, t_hi, s_lo, s_hi) of a :func:`region`."""
    _box, T, S, claim = reg
    if claim is None:
        return endpoints(T) + endpoints(S)
    t, s, tlo, thi, slo, shi = claim
    a1, a2 = t - tlo, thi - t
    rt = up(a1 if a1 > a2 else a2)
    a1, a2 = s - slo, shi - s
    rs = up(a1 if a1 > a2 else a2)
    t, s, rt, rs = (to_fmpq(v) for v in (t, s, rt, rs))
    return t - rt, t + rt, s - rs, s + rs


def inside(enc: tuple, box: tuple) -> bool:
    """The float box ``enc`` lies in the float box ``box`` (both (t_lo, t_hi, s_lo, s_hi))."""
    return box[0] <= enc[0] and enc[1] <= box[1] and box[2] <= enc[2] and enc[3] <= box[3]


def disjoint(x: tuple, y: tuple) -> bool:
    """The float boxes x and y ((t_lo, t_hi, s_lo, s_hi)) have no common point."""
    return x[1] < y[0] or y[1] < x[0] or x[3] < y[2] or y[3] < x[2]


def holds(reg: tuple, t: arb, s: arb, enc: tuple | None = None) -> bool:
    """The ball box t x s lies in the region (``enc``: floats around it, if known)."""
    if enc is None:
        enc = (float_down(t), float_up(t), float_down(s), float_up(s))
    if inside(enc, reg[0]):
        return True
    r = region_ends(reg)
    tl, th = endpoints(t)
    if tl < r[0] or th > r[1]:
        return False
    sl, sh = endpoints(s)
    return r[2] <= sl and sh <= r[3]


def point_in(t: arb, s: arb, box: tuple) -> bool:
    """The ball box t x s lies in the float box (t_lo, t_hi, s_lo, s_hi)."""
    return bool(box[0] <= t.lower() and t.upper() <= box[1] and box[2] <= s.lower() and s.upper() <= box[3])
