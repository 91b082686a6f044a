"""Drawing an arrangement with matplotlib (Agg backend, imported only here): every curve, and a numbered
marker at each intersection that is not a join, numbered as in the `certify arrange` table (unique green,
cluster red, self-intersections as diamonds); joins as small grey dots; overlaps thick purple."""
from __future__ import annotations

from fractions import Fraction

from ..kernel.optional import pyplot


def _samples(curve, k: int):
    xs, ys = [], []
    for i in range(k + 1):
        p = curve.evaluate(Fraction(i, k))
        xs.append(float(p[0]))
        ys.append(float(p[1]))
    return xs, ys


def plot(result, path: str, title: str | None = None, y_down: bool = False) -> None:
    """Write a PNG of the arrangement ``result`` to ``path`` (``y_down``: SVG coordinates, y pointing down)."""
    plt = pyplot("--plot")

    fig, ax = plt.subplots(figsize=(8, 7))
    k = 8 if len(result.curves) > 2000 else 40
    few = len(result.curves) <= 20
    for i, c in enumerate(result.curves):
        xs, ys = _samples(c, k if c.degree > 1 else 1)
        ax.plot(xs, ys, color=f"C{i % 10}" if few else "tab:blue", lw=1.2 if few else 0.8,
                label=f"curve {i}" if few else None)
    for o in result.overlaps:
        c = result.curves[o.a]
        lo, hi = max(0.0, float(o.t_lo.mid())), min(1.0, float(o.t_hi.mid()))
        pts = [c.evaluate(Fraction(lo) + (Fraction(hi) - Fraction(lo)) * Fraction(i, 20)) for i in range(21)]
        ax.plot([float(p[0]) for p in pts], [float(p[1]) for p in pts], color="tab:purple", lw=4, alpha=0.5)
    joins = [x for x in result.intersections if x.join]
    if joins:
        ax.plot([float(x.point[0].mid()) for x in joins], [float(x.point[1].mid()) for x in joins], ".",
                color="0.6", ms=3, label=f"{len(joins)} joins")
    labelled = set()
    for n, x in enumerate(result.crossings, 1):
        px, py = float(x.point[0].mid()), float(x.point[1].mid())
        color = "tab:green" if x.status == "unique" else "tab:red"
        kind = ("self-" if x.a == x.b else "") + x.status
        ax.plot([px], [py], "D" if x.a == x.b else "o", color=color, mfc="none", ms=7,
                label=None if kind in labelled else kind)
        labelled.add(kind)
        ax.annotate(str(n), (px, py), textcoords="offset points", xytext=(4, 4), fontsize=7, color=color)
    ax.set_aspect("equal", adjustable="datalim")
    if y_down:
        ax.invert_yaxis()
    if labelled or joins:
        ax.legend(loc="best", fontsize=8)
    n_x = len(result.crossings)
    ax.set_title((title + ": " if title else "") + f"{len(result.curves)} curves, {n_x} intersection(s), "
                 f"{len(joins)} join(s) — complete={result.complete}", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
