"""Drawing two curves and the certified result with matplotlib (extra ``[plot]``; Agg backend, no display).

The main panel shows both curves (legend: their file names), every intersection as a numbered marker (the
numbers of the CLI table) with its certified box, and the overlaps. Boxes are usually far too small to see
(1e-30 wide is common), so each group of close intersections also gets an inset zoomed on it: coordinates
there are taken relative to the group's centre in exact arithmetic before they become floats (a float
cannot tell x from x + 1e-37), and the inset's title says the true size of the boxes.

Conventions shared with the arrangement plot (:mod:`certify.arrangement.plot` uses these helpers): the
legend lists every kind drawn (overlaps too) at one fixed place, outside the axes at the right
(:func:`finish_legend`); numbers are placed so that they do not collide (:func:`place_labels`); ``y_down``
keeps an SVG's own orientation (y pointing down), font and JSON input have y up. An intersection whose
point enclosure is not finite (weights near 1e300) is drawn at the curve's point for the middle of its
parameter box, without a box.
"""
from __future__ import annotations

from fractions import Fraction

from ..errors import InvalidCurveError
from ..kernel.balls import exact_fraction
from ..kernel.numbers import fmpq_to_fraction
from ..kernel.optional import pyplot

MAX_INSETS = 4
#: at most this many numbers are placed on one plot (text is the slow part of matplotlib)
MAX_LABELS = 300
#: the largest coordinate a plot shows (float64 reaches 1.8e308; matplotlib's axis arithmetic needs room)
PLOT_RANGE = 1e306


def curve_samples(curves, k: int, lo: float = 0.0, hi: float = 1.0) -> list:
    """(k+1) x 2 float arrays of the points of each curve at k+1 equally spaced parameters in [lo, hi]
    (float64, one matrix product per degree: a picture, not a certificate). Raises InvalidCurveError when a
    point is beyond :data:`PLOT_RANGE`, which no plot can show."""
    import numpy as np

    from ..kernel.bernstein import basis_matrix

    ts = np.linspace(lo, hi, k + 1)
    out = [None] * len(curves)
    by_degree: dict = {}
    for i, c in enumerate(curves):
        by_degree.setdefault(c.degree, []).append(i)
    for n, ids in by_degree.items():
        basis = basis_matrix(n, ts)
        hom = np.array([_float_homogeneous(curves[i], i) for i in ids])  # (m, n+1, 3): x w, y w, w
        vals = np.einsum("ki,mij->mkj", basis, hom)
        for j, i in enumerate(ids):
            out[i] = vals[j, :, :2] / vals[j, :, 2:3]
    top = max((float(np.max(np.abs(xy))) for xy in out), default=0.0)
    if not top <= PLOT_RANGE:
        raise InvalidCurveError(f"--plot draws curves whose points stay within +-{PLOT_RANGE:.0e} (the float "
                                f"range, with room for matplotlib's axes); this drawing reaches {top:.3g}")
    return out


def _float_homogeneous(curve, index: int) -> list:
    """[(x w, y w, w)] in floats, the weights scaled exactly by the largest first (1e300 stays finite)."""
    top = max(curve.weights)
    try:
        rows = []
        for p, w in zip(curve.points, curve.weights):
            ws = float(w / top)
            rows.append((float(p[0]) * ws, float(p[1]) * ws, ws))
    except OverflowError:
        raise InvalidCurveError(f"--plot draws curves whose points stay within +-{PLOT_RANGE:.0e} (the float "
                                f"range, with room for matplotlib's axes); curve {index} has larger ones") from None
    return rows


def save(fig, path: str, dpi: int) -> None:
    """Write the figure and close it."""
    import matplotlib.pyplot as plt

    fig.savefig(path, dpi=dpi)
    plt.close(fig)


def finish_legend(ax, fontsize: int = 8, below: bool = False) -> None:
    """The legend at a fixed place outside the axes: at the top right, or centred below them (``below``,
    when the right holds insets) — never matplotlib's "best", which is slow with many lines and moves
    from plot to plot."""
    handles, labels = ax.get_legend_handles_labels()
    if not handles:
        return
    if below:
        ax.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, -0.07), borderaxespad=0.0,
                  fontsize=fontsize, ncol=2)
    else:
        ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                  fontsize=fontsize)


def place_labels(fig, ax, points, texts, colors, fontsize: int = 8, limit: int = MAX_LABELS) -> int:
    """Annotate each point with its text where the text collides with no label placed before it nor with a
    marker (a few sides of the marker are tried, in display coordinates); the others are left out. Returns
    how many were placed."""
    import numpy as np

    if not points:
        return 0
    fig.tight_layout()
    ax.apply_aspect()
    disp = ax.transData.transform(np.asarray(points, dtype=float))
    px = fig.dpi / 72.0
    h = 1.25 * fontsize * px
    cell = 2 * h
    grid: dict = {}

    def boxes_near(b):
        x0, y0, x1, y1 = b
        for gx in range(int(x0 // cell) - 1, int(x1 // cell) + 2):
            for gy in range(int(y0 // cell) - 1, int(y1 // cell) + 2):
                yield from grid.get((gx, gy), ())

    def add(b):
        grid.setdefault((int(b[0] // cell), int(b[1] // cell)), []).append(b)

    def free(b):
        return all(b[2] <= o[0] or o[2] <= b[0] or b[3] <= o[1] or o[3] <= b[1] for o in boxes_near(b))

    r = 3.5 * px  # a marker's half size
    if len(disp) <= limit:  # labels keep off the markers too (with more markers than labels: off each other)
        for x, y in disp:
            if np.isfinite(x) and np.isfinite(y):
                add((x - r, y - r, x + r, y + r))
    placed = 0
    inverse = ax.transData.inverted()
    for (x, y), text, color in zip(disp, texts, colors):
        if placed >= limit:
            break
        if not (np.isfinite(x) and np.isfinite(y)):
            continue
        w = 0.62 * fontsize * px * len(text)
        for dx, dy in ((r, r), (r, -r - h), (-r - w, r), (-r - w, -r - h)):
            b = (x + dx, y + dy, x + dx + w, y + dy + h)
            if free(b):
                add(b)
                ax.annotate(text, inverse.transform((x, y)), xytext=(dx / px, dy / px),
                            textcoords="offset points", ha="left", va="bottom", fontsize=fontsize, color=color,
                            weight="bold", annotation_clip=False)
                placed += 1
                break
    return placed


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


def plot(a, b, result, path: str, title: str | None = None, names: tuple[str, str] = ("a", "b"),
         y_down: bool = False) -> None:
    """Write a PNG: curve a (blue) and b (orange) labelled by ``names``, the point enclosures of unique boxes
    (green) and cluster boxes (red) numbered 1, 2, ... as in the CLI table, the overlaps (thick purple), and
    up to four insets zoomed on groups of close intersections. ``y_down``: SVG input, y pointing down."""
    import warnings

    from flint import ctx

    with ctx.workprec(1024), warnings.catch_warnings():  # box ends exactly as the result holds them (~1e-38 wide)
        warnings.simplefilter("ignore", RuntimeWarning)  # matplotlib's overflow warnings near 1e308: drawn anyway
        _plot(a, b, result, path, title, names, y_down)


def _finite(x) -> bool:
    return x.point[0].is_finite() and x.point[1].is_finite()


def _centre(a, x) -> tuple[float, float]:
    """The midpoint of the point enclosure, or (not finite) the point of a at the middle of the t box."""
    if _finite(x):
        return float(x.point[0].mid()), float(x.point[1].mid())
    t = min(Fraction(1), max(Fraction(0), exact_fraction(x.t.mid()))) if x.t.is_finite() else Fraction(1, 2)
    p = a.evaluate(t)
    return float(_f(p[0])), float(_f(p[1]))


def _plot(a, b, result, path, title, names, y_down) -> None:
    plt = pyplot()
    from matplotlib.patches import Rectangle

    xs_all, ys_all = [], []
    sampled = []
    for xy in curve_samples((a, b), 400):
        xs, ys = list(xy[:, 0]), list(xy[:, 1])
        sampled.append((xs, ys))
        xs_all += xs
        ys_all += ys
    extent = max(max(xs_all) - min(xs_all), max(ys_all) - min(ys_all)) or 1.0
    inter = list(result.intersections)
    centres = [_centre(a, x) for x in inter]
    boxed = [x for x in inter if _finite(x)]
    grouped = groups([_centre(a, x) for x in boxed], 0.03 * extent) if boxed else []
    n_insets = min(MAX_INSETS, len(grouped))
    fig = plt.figure(figsize=(7 + (3.2 if n_insets else 0) * (1 + (n_insets > 2)), 7.2))
    cols = 2 + (n_insets > 0) * (1 + (n_insets > 2))
    gs = fig.add_gridspec(2, cols, width_ratios=[1.1, 1.1] + [0.9] * (cols - 2))
    ax = fig.add_subplot(gs[:, :2])
    colours = ("tab:blue", "tab:orange")
    for (xs, ys), curve, color, label in zip(sampled, (a, b), colours, names):
        ax.plot(xs, ys, color=color, label=f"{label} (degree {curve.degree})", lw=1.5)
        far = int(PLOT_RANGE)
        ctrl = [p for p in curve.points if abs(p[0]) <= far and abs(p[1]) <= far]  # far ones off the picture
        ax.plot([float(p[0]) for p in ctrl], [float(p[1]) for p in ctrl], color=color, lw=0.6,
                ls=":", marker="o", ms=3, alpha=0.6)
    for n, ov in enumerate(result.overlaps):
        xs, ys = _range(a, ov.t_interval())
        ax.plot(xs, ys, color="tab:purple", lw=5, alpha=0.5,
                label=f"{len(result.overlaps)} overlap(s)" if n == 0 else None)
    counts = {s: sum(1 for x in inter if x.status == s) for s in ("unique", "cluster")}
    labelled = set()
    colors = []
    for k, x in enumerate(inter, 1):
        color = "tab:green" if x.status == "unique" else "tab:red"
        colors.append(color)
        lab = None if x.status in labelled else f"{counts[x.status]} {x.status}"
        labelled.add(x.status)
        cx, cy = centres[k - 1]
        if _finite(x):
            px, py = x.point
            x0, x1, y0, y1 = float(px.lower()), float(px.upper()), float(py.lower()), float(py.upper())
            ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec=color, lw=1.5))
        ax.plot([cx], [cy], marker="x" if x.status == "unique" else "s", color=color,
                ms=8, mfc="none", ls="none", label=lab)
    ax.set_aspect("equal", adjustable="datalim")
    if y_down:
        ax.invert_yaxis()
    finish_legend(ax, below=True)
    n_u = counts["unique"]
    ax.set_title(title or f"{n_u} unique, {len(inter) - n_u} cluster, {len(result.overlaps)} overlap(s)"
                 f" — complete={result.complete}" + ("   (y down, as in the SVG)" if y_down else ""), fontsize=10)
    slots = [(0, 2), (1, 2), (0, 3), (1, 3)]
    index = {id(x): i for i, x in enumerate(inter)}
    for g, (row, col) in zip(grouped[:n_insets], slots):
        items = [boxed[i] for i in g]
        _inset(fig.add_subplot(gs[row, col]), a, b, items, [index[id(x)] + 1 for x in items], colours, y_down)
    if len(grouped) > n_insets:
        fig.text(0.99, 0.01, f"insets: {n_insets} of {len(grouped)} groups", ha="right", fontsize=7)
    place_labels(fig, ax, centres, [str(k) for k in range(1, len(inter) + 1)], colors, fontsize=9)
    save(fig, path, 120)


def _inset(ax, a, b, items, numbers, colours, y_down: bool = False) -> None:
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
    ax.set_ylim((1, -1) if y_down else (-1, 1))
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
