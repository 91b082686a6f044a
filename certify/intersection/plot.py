"""Drawing two curves and the certified result with matplotlib (extra ``[plot]``; Agg backend, no display).

The main panel shows both curves (legend: their file names), every intersection as a numbered marker (the
numbers of the CLI table) with its certified box, and the overlaps. Boxes are usually far too small to see
(1e-30 wide is common), so each group of close intersections also gets an inset zoomed on it: coordinates
there are taken relative to the group's centre in exact arithmetic before they become floats (a float
cannot tell x from x + 1e-37), and the inset's title says the true size of the boxes.
"""
from __future__ import annotations

from fractions import Fraction

from ..kernel.balls import exact_fraction
from ..kernel.numbers import fmpq_to_fraction
from ..kernel.optional import pyplot

MAX_INSETS = 4


def _f(q) -> Fraction:
    return fmpq_to_fraction(q) if hasattr(q, "p") else Fraction(q)


def _ball_mid(x) -> Fraction:
    return exact_fraction(x.mid())


def _samples(curve, k: int = 400, lo=Fraction(0), hi=Fraction(1), origin=(0, 0), scale=Fraction(1)):
    """k+1 points of the curve for u in [lo, hi], as floats of (P(u) - origin) / scale (exact until then)."""
    xs, ys = [], []
    for i in range(k + 1):
        u = lo + (hi - lo) * Fraction(i, k)
        p = curve.evaluate(u)
        xs.append(float((_f(p[0]) - origin[0]) / scale))
        ys.append(float((_f(p[1]) - origin[1]) / scale))
    return xs, ys


def _range(curve, ends: tuple, k: int = 100):
    """Sample points of the curve on the parameter range between the endpoint balls (clipped to [0, 1])."""
    lo = max(Fraction(0), _ball_mid(ends[0]))
    hi = min(Fraction(1), _ball_mid(ends[1]))
    return _samples(curve, k, lo, hi)


def groups(points: list[tuple[float, float]], radius: float) -> list[list[int]]:
    """Single-linkage groups of the points (indices), two points joined when closer than ``radius``."""
    parent = list(range(len(points)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i in range(len(points)):
        for j in range(i):
            if abs(points[i][0] - points[j][0]) <= radius and abs(points[i][1] - points[j][1]) <= radius:
                parent[find(i)] = find(j)
    out: dict = {}
    for i in range(len(points)):
        out.setdefault(find(i), []).append(i)
    return sorted(out.values(), key=lambda g: g[0])


def plot(a, b, result, path: str, title: str | None = None, names: tuple[str, str] = ("a", "b")) -> None:
    """Write a PNG: curve a (blue) and b (orange) labelled by ``names``, the point enclosures of unique boxes
    (green) and cluster boxes (red) numbered 1, 2, ... as in the CLI table, the overlaps (thick purple), and
    up to four insets zoomed on groups of close intersections."""
    from flint import ctx

    with ctx.workprec(1024):  # box endpoints exactly as the result holds them (~1e-38 wide needs > 53 bits)
        _plot(a, b, result, path, title, names)


def _plot(a, b, result, path, title, names) -> None:
    plt = pyplot()
    from matplotlib.patches import Rectangle

    xs_all, ys_all = [], []
    sampled = []
    for curve in (a, b):
        xs, ys = _samples(curve)
        sampled.append((xs, ys))
        xs_all += xs
        ys_all += ys
    extent = max(max(xs_all) - min(xs_all), max(ys_all) - min(ys_all)) or 1.0
    inter = list(result.intersections)
    centres = [(float(x.point[0].mid()), float(x.point[1].mid())) for x in inter]
    grouped = groups(centres, 0.03 * extent) if inter else []
    n_insets = min(MAX_INSETS, len(grouped))
    fig = plt.figure(figsize=(7 + (3.2 if n_insets else 0) * (1 + (n_insets > 2)), 6.4))
    cols = 2 + (n_insets > 0) * (1 + (n_insets > 2))
    gs = fig.add_gridspec(2, cols, width_ratios=[1.1, 1.1] + [0.9] * (cols - 2))
    ax = fig.add_subplot(gs[:, :2])
    colours = ("tab:blue", "tab:orange")
    for (xs, ys), curve, color, label in zip(sampled, (a, b), colours, names):
        ax.plot(xs, ys, color=color, label=f"{label} (degree {curve.degree})", lw=1.5)
        ax.plot([float(p[0]) for p in curve.points], [float(p[1]) for p in curve.points], color=color, lw=0.6,
                ls=":", marker="o", ms=3, alpha=0.6)
    for ov in result.overlaps:
        xs, ys = _range(a, ov.t_interval())
        ax.plot(xs, ys, color="tab:purple", lw=5, alpha=0.5, label="overlap")
    labelled = set()
    for k, x in enumerate(inter, 1):
        px, py = x.point
        x0, x1, y0, y1 = float(px.lower()), float(px.upper()), float(py.lower()), float(py.upper())
        color = "tab:green" if x.status == "unique" else "tab:red"
        lab = None if x.status in labelled else x.status
        labelled.add(x.status)
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec=color, lw=1.5))
        ax.plot([(x0 + x1) / 2], [(y0 + y1) / 2], marker="x" if x.status == "unique" else "s", color=color,
                ms=8, mfc="none", ls="none", label=lab)
        ax.annotate(str(k), ((x0 + x1) / 2, (y0 + y1) / 2), xytext=(5, 5), textcoords="offset points",
                    fontsize=9, color=color, weight="bold")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best", fontsize=8)
    n_u = sum(1 for x in inter if x.status == "unique")
    ax.set_title(title or f"{n_u} unique, {len(inter) - n_u} cluster, {len(result.overlaps)} overlap(s)"
                 f" — complete={result.complete}", fontsize=10)
    slots = [(0, 2), (1, 2), (0, 3), (1, 3)]
    for g, (row, col) in zip(grouped[:n_insets], slots):
        _inset(fig.add_subplot(gs[row, col]), a, b, [inter[i] for i in g], [i + 1 for i in g], colours)
    if len(grouped) > n_insets:
        fig.text(0.99, 0.01, f"insets: {n_insets} of {len(grouped)} groups", ha="right", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _inset(ax, a, b, items, numbers, colours) -> None:
    """A panel zoomed on a group of intersections, in coordinates relative to its centre (exact until then)."""
    from matplotlib.patches import Rectangle

    lo = [min(_ball_mid(x.point[k].lower()) for x in items) for k in (0, 1)]
    hi = [max(_ball_mid(x.point[k].upper()) for x in items) for k in (0, 1)]
    origin = ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2)
    size = max(hi[0] - lo[0], hi[1] - lo[1])
    widest = max(max(_ball_mid(x.point[0].upper()) - _ball_mid(x.point[0].lower()),
                     _ball_mid(x.point[1].upper()) - _ball_mid(x.point[1].lower())) for x in items)
    scale = _power_of_ten(size * 2 if size > 0 else Fraction(1, 10 ** 40))
    for curve, color, param in ((a, colours[0], "t"), (b, colours[1], "s")):
        for x in items:  # the curve near each intersection: parameters around the box, exactly
            u = _ball_mid(getattr(x, param))
            du = _parameter_window(curve, u, scale)
            xs, ys = _samples(curve, 60, max(Fraction(0), u - du), min(Fraction(1), u + du), origin, scale)
            ax.plot(xs, ys, color=color, lw=1.2)
    for x, k in zip(items, numbers):
        x0, x1 = (float((_ball_mid(e) - origin[0]) / scale) for e in (x.point[0].lower(), x.point[0].upper()))
        y0, y1 = (float((_ball_mid(e) - origin[1]) / scale) for e in (x.point[1].lower(), x.point[1].upper()))
        color = "tab:green" if x.status == "unique" else "tab:red"
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec=color, lw=1.2))
        ax.plot([(x0 + x1) / 2], [(y0 + y1) / 2], marker="x" if x.status == "unique" else "s", color=color,
                mfc="none", ms=7)
        ax.annotate(str(k), ((x0 + x1) / 2, (y0 + y1) / 2), xytext=(4, 4), textcoords="offset points",
                    fontsize=8, color=color, weight="bold")
    ax.set_xlim(-1, 1)
    ax.set_ylim(-1, 1)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=6)
    ax.set_xlabel(f"(x - x0) / {float(scale):.0e}", fontsize=7)
    ax.set_ylabel(f"(y - y0) / {float(scale):.0e}", fontsize=7)
    label = ", ".join(f"#{k}" for k in numbers)
    ax.set_title(f"{label}: box {float(widest):.2g} wide" + (f", group {float(size):.2g}" if len(items) > 1 else ""),
                 fontsize=8)


def _power_of_ten(q: Fraction) -> Fraction:
    """The smallest power of ten >= q (q > 0)."""
    e = 0
    while Fraction(10) ** e < q:
        e += 1
    while Fraction(10) ** (e - 1) >= q:
        e -= 1
    return Fraction(10) ** e


def _parameter_window(curve, u: Fraction, scale: Fraction) -> Fraction:
    """A parameter half-width in which the curve moves about ``scale`` from P(u) (from a secant, exactly)."""
    h = Fraction(1, 2 ** 20)
    lo, hi = max(Fraction(0), u - h), min(Fraction(1), u + h)
    p, q = curve.evaluate(lo), curve.evaluate(hi)
    dist = max(abs(_f(p[0]) - _f(q[0])), abs(_f(p[1]) - _f(q[1])))
    speed = dist / (hi - lo) if dist > 0 else Fraction(1)
    return min(Fraction(1), scale / speed * 2)
