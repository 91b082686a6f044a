"""Writing a flattening: an SVG path, and a picture (matplotlib, imported only when asked for).

SVG coordinates: a vertex coordinate that is a terminating decimal (p/q with q = 2^a 5^b, e.g. every
float and every dyadic parameter's point of a polynomial curve with decimal data) is written exactly;
any other is written rounded to nearest with 17 significant digits (relative error <= 5e-17, enough for
a double to read back the float nearest the exact value). The SVG's y axis points down, so the path is
drawn inside ``<g transform="scale(1 -1)">`` to keep the curve's orientation.
"""
from __future__ import annotations

from fractions import Fraction

from ..kernel.bernstein import basis_matrix
from ..kernel.decimals import decimal_nearest, exact_decimal, terminates
from ..kernel.numbers import fmpq_to_fraction
from ..kernel.optional import pyplot

SVG_DIGITS = 17


def svg_number(x) -> str:
    """The decimal of an exact rational: exact when it terminates, else 17 significant digits (nearest)."""
    q = fmpq_to_fraction(x) if not isinstance(x, Fraction) else x
    return exact_decimal(q) if terminates(q) else decimal_nearest(q, SVG_DIGITS)


def svg(flat, stroke: str = "black") -> str:
    """An SVG document with the polyline of a planar flattening as one path."""
    if flat.dimension != 2:
        raise ValueError("--svg draws planar curves only (this flattening is 3-D)")
    pts = [(fmpq_to_fraction(p[0]), fmpq_to_fraction(p[1])) for p in flat.points]
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    w, h = max(xs) - min(xs), max(ys) - min(ys)
    pad = max(w, h) / 20 or Fraction(1)
    box = [min(xs) - pad, -(max(ys) + pad), w + 2 * pad, h + 2 * pad]
    d = " ".join(("M" if i == 0 else "L") + f" {svg_number(x)} {svg_number(y)}" for i, (x, y) in enumerate(pts))
    view = " ".join(f"{float(v):.9g}" for v in box)  # the frame only, not data
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{view}">\n'
        f"  <!-- certify flatten: {flat.segments} segments, within eps = {flat.eps} of the curve "
        f"(method {flat.method}, criterion {flat.criterion}) -->\n"
        '  <g transform="scale(1 -1)">\n'
        f'    <path d="{d}" fill="none" stroke="{stroke}" stroke-width="1" vector-effect="non-scaling-stroke"/>\n'
        "  </g>\n</svg>\n"
    )


def _curve_samples(curve, a: float = 0.0, b: float = 1.0, k: int = 400):
    import numpy as np

    pts = np.array([[float(c) for c in p] for p in curve.points])
    w = np.array([float(x) for x in curve.weights])
    basis = basis_matrix(curve.degree, np.linspace(a, b, k + 1)) * w
    return (basis @ pts) / basis.sum(axis=1, keepdims=True)


def plot(curve, flat, path: str, title: str | None = None) -> None:
    """A PNG of the curve (blue), the polyline with its vertices (black) and an inset zoomed on the piece
    with the largest deviation (``stats["worst_piece"]``)."""
    plt = pyplot("--plot")
    if flat.dimension != 2:
        raise ValueError("--plot draws planar curves only (this flattening is 3-D)")
    fig, ax = plt.subplots(figsize=(7, 6))
    c = _curve_samples(curve)
    v = flat.to_numpy()
    ax.plot(c[:, 0], c[:, 1], color="tab:blue", lw=1.5, label="curve")
    ax.plot(v[:, 0], v[:, 1], color="black", lw=0.8, marker="o", ms=2.5, label=f"polyline, {flat.segments} segments")
    ax.set_aspect("equal", adjustable="datalim")
    lo, hi = flat.to_dict()["error"]
    ax.set_title(title or f"within eps = {flat.eps} ({flat.method}, {flat.criterion}); error in [{float(lo):.4g}, {float(hi):.4g}]",
                 fontsize=9)
    i = flat.stats.get("worst_piece")
    if i is not None:
        _inset(ax, curve, flat, v, i)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _inset(ax, curve, flat, v, i: int) -> None:
    """The worst piece in the frame of its chord: offset from the chord line against the position along
    it (s = 0 at one vertex, 1 at the other), with the band |offset| <= eps."""
    import numpy as np

    a, b = float(flat.params[i]), float(flat.params[i + 1])
    arc = _curve_samples(curve, a, b, 300)
    p0, p1 = v[i], v[i + 1]
    ax.plot(v[i:i + 2, 0], v[i:i + 2, 1], color="tab:red", lw=2)
    chord = p1 - p0
    length = float(np.hypot(*chord))
    eps = float(flat.eps)
    inset = ax.inset_axes([0.58, 0.04, 0.38, 0.3])
    if length > 0:
        u = chord / length
        rel = arc - p0
        s = rel @ u / length
        off = rel[:, 0] * u[1] - rel[:, 1] * u[0]
        inset.plot(s, off, color="tab:blue", lw=1.2)
        inset.plot([0, 1], [0, 0], color="tab:red", lw=1.5)
        inset.axhline(eps, color="gray", ls="--", lw=0.7)
        inset.axhline(-eps, color="gray", ls="--", lw=0.7)
    inset.tick_params(labelsize=6)
    inset.set_title(f"worst piece #{i} (red): offset from its chord, eps band dashed", fontsize=7)
