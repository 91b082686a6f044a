"""The error ball of a flattening: an Arb enclosure of the largest deviation of an arc from its segment.

Every kept piece carries an exact upper bound of its deviation (its certified test; pieces are tested at
min(eps, estimate (1 + 2^-11)) first, so that bound is usually tight). The lower end comes from points of
the curve: the distance of P(t) from the segment at the estimated maximisers, in Arb. Pieces whose upper
bound exceeds the lower end by more than the relative tolerance are then refined with the true deviation
(:func:`.deviation.within` at the level that closes the gap, else :func:`.deviation.enclose`), largest
estimate first. The float estimates of all pieces are computed at once with numpy.
"""
from __future__ import annotations

import math

import numpy as np
from flint import arb, fmpq

from . import estimate as E
from .bernstein import evaluate
from .deviation import enclose, within
from .methods import float_fmpq

RTOL = 2.0 ** -9
SMALL = 24
SAMPLES = np.linspace(0, 1, 17)[1:-1]


def _bernstein_rows(n: int, t: np.ndarray) -> np.ndarray:
    """B_j^n(t) as an array of shape t.shape + (n + 1,)."""
    j = np.arange(n + 1)
    binom = np.array([math.comb(n, i) for i in range(n + 1)], dtype=float)
    t = t[..., None]
    return binom * t ** j * (1 - t) ** (n - j)


def _ends(H: np.ndarray, dim: int, polynomial: bool):
    n = H.shape[2] - 1
    if polynomial:
        return H[:, :dim, 0], H[:, :dim, n]
    return H[:, :dim, 0] / H[:, dim:, 0], H[:, :dim, n] / H[:, dim:, n]


def _deviation_samples(H: np.ndarray, rows: np.ndarray, dim: int, polynomial: bool) -> np.ndarray:
    """Distances from each piece's segment of its points at the shared Bernstein rows (S, n+1): H is
    (k, L, n+1) float lists; returns (k, S)."""
    A, B = _ends(H, dim, polynomial)
    v = B - A
    vv = np.einsum("kd,kd->k", v, v)
    safe = np.where(vv > 0, vv, 1.0)
    vals = np.einsum("kln,sn->kls", H, rows)
    pts = vals[:, :dim] if polynomial else vals[:, :dim] / vals[:, dim:]
    rel = pts - A[:, :, None]
    s = np.clip(np.where(vv[:, None] > 0, np.einsum("kds,kd->ks", rel, v) / safe[:, None], 0.0), 0.0, 1.0)
    diff = rel - s[:, None, :] * v[:, :, None]
    return np.sqrt(np.einsum("kds,kds->ks", diff, diff))


def _deviation_points(H: np.ndarray, rows: np.ndarray, dim: int, polynomial: bool) -> np.ndarray:
    """As :func:`_deviation_samples` with one Bernstein row per piece (k, n+1); returns (k,)."""
    A, B = _ends(H, dim, polynomial)
    v = B - A
    vv = np.einsum("kd,kd->k", v, v)
    safe = np.where(vv > 0, vv, 1.0)
    vals = np.einsum("kln,kn->kl", H, rows)
    pts = vals[:, :dim] if polynomial else vals[:, :dim] / vals[:, dim:]
    rel = pts - A
    s = np.clip(np.where(vv > 0, np.einsum("kd,kd->k", rel, v) / safe, 0.0), 0.0, 1.0)
    diff = rel - s[:, None] * v
    return np.sqrt(np.einsum("kd,kd->k", diff, diff))


SAMPLE_ROWS: dict = {}


def estimates(hom_floats: list, dim: int, polynomial: bool) -> tuple[np.ndarray, np.ndarray]:
    """Float estimates (value, t) of every piece's deviation: 31 samples, then the vertex of the parabola
    through the best sample and its neighbours."""
    k, L, m = len(hom_floats), len(hom_floats[0]), len(hom_floats[0][0])
    H = np.fromiter((x for piece in hom_floats for row in piece for x in row), dtype=float,
                    count=k * L * m).reshape(k, L, m)
    n = H.shape[2] - 1
    rows = SAMPLE_ROWS.setdefault(n, _bernstein_rows(n, SAMPLES))
    d = _deviation_samples(H, rows, dim, polynomial)  # (k, S)
    k = np.clip(np.argmax(d, axis=1), 1, len(SAMPLES) - 2)
    idx = np.arange(len(H))
    a, b, c = d[idx, k - 1], d[idx, k], d[idx, k + 1]
    den = a - 2 * b + c
    step = SAMPLES[1] - SAMPLES[0]
    shift = np.where(den < 0, (a - c) / np.where(den < 0, 2 * den, 1.0), 0.0)
    t = np.clip(SAMPLES[k] + np.clip(shift, -1, 1) * step, 1e-6, 1 - 1e-6)
    dt = _deviation_points(H, _bernstein_rows(n, t), dim, polynomial)
    best = np.max(d, axis=1)
    tbest = SAMPLES[np.argmax(d, axis=1)]
    use = dt > best
    return np.where(use, dt, best), np.where(use, t, tbest)


def _float_lists(hom: list) -> list:
    return [[float(x.mid()) for x in row] for row in hom]


def _lower_at(frame, t: float) -> arb:
    """A ball containing dist(P(t), segment)^2 at the local parameter t of the piece (a curve point)."""
    tb = arb(t)
    vals = [evaluate(row, tb) for row in frame.hom]
    ch = frame.chord
    point = vals if frame.w is None else [x / vals[-1] for x in vals[:-1]]
    rel = [x - a for x, a in zip(point, ch.Aa)]
    if ch.degenerate:
        return sum((x * x for x in rel), arb(0))
    v = ch.va
    s = sum((x * y for x, y in zip(rel, v)), arb(0)) / ch.vva
    clamp = s.max(arb(0)).min(arb(1))
    return sum(((x - clamp * y) * (x - clamp * y) for x, y in zip(rel, v)), arb(0))


def error_ball(pieces: list, polynomial: bool, stats: dict, rtol: float = RTOL) -> tuple[fmpq, fmpq]:
    """Exact (lo, hi) with lo <= max over the pieces of their deviation <= hi."""
    if all(p.frame.n == 1 for p in pieces):
        stats["worst_piece"] = 0
        return fmpq(0), fmpq(0)
    dim = pieces[0].frame.dim
    floats = [p.hom_float if p.hom_float is not None else _float_lists(p.frame.hom) for p in pieces]
    if len(pieces) <= SMALL:  # numpy's fixed cost exceeds the per-piece Python estimates
        pairs = [E.deviation(h, dim, polynomial) for h in floats]
        value = np.array([v for v, _ in pairs])
        where = np.array([t for _, t in pairs])
    else:
        value, where = estimates(floats, dim, polynomial)
    order = np.argsort(-value)
    stats["worst_piece"] = int(order[0])
    lower = arb(0)
    for i in order[:3]:
        lower = lower.max(_lower_at(pieces[i].frame, float(where[i])).lower())
    lo = lower.sqrt().lower() if lower > 0 else arb(0)
    uppers = [p.verdict.upper for p in pieces]
    goal = _exact_lower(lo) * float_fmpq(1 + rtol)
    goal_f = float(goal)
    for i in order:
        if float(uppers[i]) < goal_f * (1 - 1e-12) or uppers[i] <= goal:
            continue
        stats["error_refined"] += 1
        frame = pieces[i].frame
        if value[i] < float(goal) * (1 - 4 * rtol):
            ok, boxes = within(frame, arb(goal), _hint(where[i]), max_boxes=48)
            stats["error_boxes"] += boxes
            if ok:
                uppers[i] = goal
                continue
        ball, boxes = enclose(frame, rtol, floor=arb(goal))
        stats["error_boxes"] += boxes
        if not ball.is_finite():
            continue
        if ball.lower() > lo:
            lo = ball.lower()
            goal = _exact_lower(lo) * float_fmpq(1 + rtol)
            goal_f = float(goal)
        up = _exact_upper(ball)
        if up < uppers[i]:
            uppers[i] = up
    top = max(range(len(uppers)), key=lambda i: float(uppers[i]))
    hi = uppers[top]
    for u in uppers:  # exact among the float ties
        if float(u) >= float(hi) * (1 - 1e-12) and u > hi:
            hi = u
    return _exact_lower(lo), hi


def _hint(t: float):
    return (arb(float(t)),) if 0.02 < t < 0.98 else None


def _exact_lower(x: arb) -> fmpq:
    man, exp = x.lower().man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man * 2 ** exp) if exp >= 0 else fmpq(man, 2 ** -exp)


def _exact_upper(x: arb) -> fmpq:
    man, exp = x.upper().man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man * 2 ** exp) if exp >= 0 else fmpq(man, 2 ** -exp)
