"""Drawing two curves and the certified result with matplotlib (Agg backend, no display needed)."""
from __future__ import annotations


def _samples(curve, k: int = 400):
    from fractions import Fraction

    xs, ys = [], []
    for i in range(k + 1):
        p = curve.evaluate(Fraction(i, k))
        xs.append(float(p[0]))
        ys.append(float(p[1]))
    return xs, ys


def _range(curve, ends: tuple, k: int = 100):
    """Sample points of the curve on the parameter range between the endpoint balls (clipped to [0, 1])."""
    from fractions import Fraction

    lo = max(0.0, float(ends[0].mid()))
    hi = min(1.0, float(ends[1].mid()))
    xs, ys = [], []
    for i in range(k + 1):
        u = Fraction(lo) + (Fraction(hi) - Fraction(lo)) * Fraction(i, k)
        p = curve.evaluate(u)
        xs.append(float(p[0]))
        ys.append(float(p[1]))
    return xs, ys


def plot(a, b, result, path: str, title: str | None = None) -> None:
    """Write a PNG with curve a (blue), curve b (orange), the point enclosures of unique boxes (green) and
    cluster boxes (red), and the overlaps (thick purple)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    fig, ax = plt.subplots(figsize=(7, 6))
    for curve, color, label in ((a, "tab:blue", "a"), (b, "tab:orange", "b")):
        xs, ys = _samples(curve)
        ax.plot(xs, ys, color=color, label=f"curve {label} (degree {curve.degree})", lw=1.5)
        cx = [float(p[0]) for p in curve.points]
        cy = [float(p[1]) for p in curve.points]
        ax.plot(cx, cy, color=color, lw=0.6, ls=":", marker="o", ms=3, alpha=0.6)
    for ov in result.overlaps:
        xs, ys = _range(a, ov.t_interval())
        ax.plot(xs, ys, color="tab:purple", lw=5, alpha=0.5, label="overlap")
    labelled = set()
    for x in result.intersections:
        px, py = x.point
        x0, x1 = float(px.lower()), float(px.upper())
        y0, y1 = float(py.lower()), float(py.upper())
        color = "tab:green" if x.status == "unique" else "tab:red"
        lab = None if x.status in labelled else x.status
        labelled.add(x.status)
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec=color, lw=1.5))
        ax.plot([(x0 + x1) / 2], [(y0 + y1) / 2], marker="x" if x.status == "unique" else "s", color=color,
                ms=8, mfc="none", ls="none", label=lab)
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best", fontsize=8)
    n_u = sum(1 for x in result.intersections if x.status == "unique")
    n_c = len(result.intersections) - n_u
    ax.set_title(title or f"{n_u} unique, {n_c} cluster, {len(result.overlaps)} overlap(s)"
                 f" — complete={result.complete}")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
