"""Drawing an arrangement with matplotlib (Agg backend, imported only here): every curve, and a numbered
marker at each intersection that is not a join, numbered as in the `certify arrange` table (unique green,
cluster red, self-intersections as diamonds); joins as small grey dots; overlaps thick purple. The legend
names every kind shown (overlaps too) and sits outside the axes, at the right; labels that would collide
with one already placed move to another side of their marker, or are left out (the title says how many).

``y_down``: the input's y axis points down (SVG), and the plot keeps it so: the drawing as it is seen.
Curves are sampled in float64 (one matrix product per degree); the float picture is a drawing, not a
certificate — the numbers are in the table and the JSON.
"""
from __future__ import annotations

from ..intersection.plot import curve_samples, finish_legend, place_labels, save
from ..kernel.optional import pyplot


def plot(result, path: str, title: str | None = None, y_down: bool = False) -> None:
    """Write a PNG of the arrangement ``result`` to ``path`` (``y_down``: SVG coordinates, y pointing down)."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # matplotlib's overflow warnings near 1e308: drawn anyway
        _plot(result, path, title, y_down)


def _plot(result, path, title, y_down) -> None:
    plt = pyplot("--plot")
    from matplotlib.collections import LineCollection

    fig, ax = plt.subplots(figsize=(9.5, 7))
    k = 8 if len(result.curves) > 2000 else 40
    few = len(result.curves) <= 20
    lines = curve_samples(result.curves, k)
    if few:
        for i, xy in enumerate(lines):
            ax.plot(xy[:, 0], xy[:, 1], color=f"C{i % 10}", lw=1.2, label=f"curve {i}")
    else:
        ax.add_collection(LineCollection(lines, colors="tab:blue", linewidths=0.8, label=f"{len(lines)} curves"))
        ax.autoscale_view()
    for n, o in enumerate(result.overlaps):
        c = result.curves[o.a]
        lo, hi = max(0.0, float(o.t_lo.mid())), min(1.0, float(o.t_hi.mid()))
        xy = curve_samples([c], 20, lo, hi)[0]
        ax.plot(xy[:, 0], xy[:, 1], color="tab:purple", lw=4, alpha=0.5,
                label=f"{len(result.overlaps)} overlap(s)" if n == 0 else None)
    joins = [x for x in result.intersections if x.join]
    if joins:
        ax.plot([float(x.point[0].mid()) for x in joins], [float(x.point[1].mid()) for x in joins], ".",
                color="0.6", ms=3, label=f"{len(joins)} join(s)", ls="none")
    marks: dict = {}
    pts, texts, colors = [], [], []
    for n, x in enumerate(result.crossings, 1):
        px, py = _position(result, x)
        color = "tab:green" if x.status == "unique" else "tab:red"
        kind = ("self-" if x.a == x.b else "") + x.status
        marks.setdefault(kind, ([], [], "D" if x.a == x.b else "o", color))
        marks[kind][0].append(px)
        marks[kind][1].append(py)
        pts.append((px, py))
        texts.append(str(n))
        colors.append(color)
    for kind, (xs, ys, marker, color) in marks.items():
        ax.plot(xs, ys, marker, color=color, mfc="none", ms=7, ls="none", label=f"{len(xs)} {kind}")
    ax.set_aspect("equal", adjustable="datalim")
    if y_down:
        ax.invert_yaxis()
    finish_legend(ax)
    n_x = len(result.crossings)
    head = (title + ": " if title else "") + f"{len(result.curves)} curves, {n_x} intersection(s), " \
        f"{len(joins)} join(s) — complete={result.complete}" + ("   (y down, as in the SVG)" if y_down else "")
    ax.set_title(head, fontsize=9)
    fig.tight_layout()
    shown = place_labels(fig, ax, pts, texts, colors, fontsize=7)
    if shown < n_x:
        ax.set_title(head + f"\nnumbers shown for {shown} of {n_x} (the others would overlap)", fontsize=9)
    save(fig, path, 130)


def _position(result, x) -> tuple[float, float]:
    """Where to draw an intersection: its point enclosure's midpoint, or, when that ball is not finite,
    the curve at the midpoint of its parameter box."""
    if x.point[0].is_finite() and x.point[1].is_finite():
        return float(x.point[0].mid()), float(x.point[1].mid())
    t = min(1.0, max(0.0, float(x.t.mid())))
    xy = curve_samples([result.curves[x.a]], 1, t, t)[0]
    return float(xy[0, 0]), float(xy[0, 1])
