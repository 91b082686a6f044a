"""Float estimates of the deviation of many pieces at once, with numpy (steering only: the error ball's
bounds are certified in :mod:`.error`): 15 samples per piece, then the vertex of the parabola through the
best sample and its neighbours."""
from __future__ import annotations

import numpy as np

from ..kernel.bernstein import basis_matrix

SAMPLES = np.linspace(0, 1, 17)[1:-1]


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
    H = np.array(hom_floats, dtype=float)  # (k, L, n + 1), from lists or arrays
    n = H.shape[2] - 1
    rows = SAMPLE_ROWS.setdefault(n, basis_matrix(n, SAMPLES))
    d = _deviation_samples(H, rows, dim, polynomial)  # (k, S)
    k = np.clip(np.argmax(d, axis=1), 1, len(SAMPLES) - 2)
    idx = np.arange(len(H))
    a, b, c = d[idx, k - 1], d[idx, k], d[idx, k + 1]
    den = a - 2 * b + c
    step = SAMPLES[1] - SAMPLES[0]
    shift = np.where(den < 0, (a - c) / np.where(den < 0, 2 * den, 1.0), 0.0)
    t = np.clip(SAMPLES[k] + np.clip(shift, -1, 1) * step, 1e-6, 1 - 1e-6)
    dt = _deviation_points(H, basis_matrix(n, t), dim, polynomial)
    best = np.max(d, axis=1)
    tbest = SAMPLES[np.argmax(d, axis=1)]
    use = dt > best
    return np.where(use, dt, best), np.where(use, t, tbest)
