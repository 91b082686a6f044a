"""Flattening beside the uncertified tools (used by bench_flatten.py; not a test).

Peers, each given the same polynomial quadratic or cubic and the same tolerance eps, each returning float
vertices (certify: ``flatten(curve, eps).to_numpy()``, the float vertices rounded from the exact ones):

* ``certify_exact_vertex`` — the same with the kernel's float vertices on their exact path alone (Horner in
  Python integers and int / int for every vertex: certify before the double-double fast path), to measure
  the two in the same run;

* ``kurbo``      — ``kurbopy.BezPath.flatten(eps)`` (the Rust kurbo crate through its PyPI binding);
* ``cairo``      — pycairo: ``copy_path_flat()`` on a recording surface with the user space scaled by 1 / eps
  and ``set_tolerance(1)`` (cairo's tolerance is in device units and its coordinates are 24.8 fixed point,
  so a tolerance below 1/256 of a device unit means nothing to it); a quadratic is given as its exact cubic;
* ``matplotlib`` — path cleaning: ``Path.cleaned(curves=False)`` after scaling by 0.5 / eps (Agg's curve
  approximation works at a fixed 0.5 device-unit tolerance), the vertices scaled back;
* ``wang``       — Wang's formula (k = ceil(sqrt(n(n-1)/8 M / eps)) equal parameter steps), evaluated with
  numpy (the a priori count, as Skia tessellates).

For each run: segments, CPU time per call (the median of repeated calls, process_time, the tools taking
turns in a rotating order), and the largest deviation of the curve from the polyline divided by eps,
sampled: the distance (shapely) of 4 001 curve points (equal parameter steps, numpy, float) from the
polyline. Sampling can only underestimate a deviation.
"""
from __future__ import annotations

import math
from fractions import Fraction
import statistics
import time

import numpy as np

from certify import flatten
from certify.kernel.bernstein import basis_matrix

SAMPLES = np.linspace(0.0, 1.0, 4001)
MIN_SECONDS = 0.004  # each timing repeats a call until this much CPU time has passed


def _control(curve) -> np.ndarray:
    return np.array([[float(x) for x in p] for p in curve.points])


def _cubic(P: np.ndarray) -> np.ndarray:
    if len(P) == 4:
        return P
    return np.array([P[0], P[0] + 2 / 3 * (P[1] - P[0]), P[2] + 2 / 3 * (P[1] - P[2]), P[2]])


def certify_points(curve, eps):
    return flatten(curve, eps).to_numpy()


class _ExactVertices:
    """The C kernel with ``vertices`` on its exact path alone (mode 1: Horner in Python integers and
    Python's int / int for every vertex, as before the double-double fast path)."""

    def __init__(self, kernel):
        self.kernel = kernel

    def vertices(self, rows, ts, n):
        return self.kernel.vertices(rows, ts, n, 1)


def certify_exact_vertex_tool():
    from certify.flattening import prepared

    if prepared._kernel is None:
        return None
    fast, exact = prepared._kernel, _ExactVertices(prepared._kernel)

    def run(curve, eps):
        prepared._kernel = exact
        try:
            return flatten(curve, eps).to_numpy()
        finally:
            prepared._kernel = fast

    return run


def kurbo_tool():
    try:
        import kurbopy as k
    except ImportError:
        return None

    def run(P, eps):
        b = k.BezPath()
        b.move_to(k.Point(*P[0]))
        if len(P) == 3:
            b.quad_to(k.Point(*P[1]), k.Point(*P[2]))
        else:
            b.curve_to(k.Point(*P[1]), k.Point(*P[2]), k.Point(*P[3]))
        return np.array([(q.x, q.y) for q in b.flatten(eps)])

    return run


def cairo_tool():
    try:
        import cairo
    except ImportError:
        return None
    surface = cairo.RecordingSurface(cairo.CONTENT_COLOR_ALPHA, None)

    def run(P, eps):
        ctx = cairo.Context(surface)
        ctx.scale(1 / eps, 1 / eps)
        ctx.set_tolerance(1.0)
        C = _cubic(P)
        ctx.move_to(*C[0])
        ctx.curve_to(*C[1], *C[2], *C[3])
        return np.array([pt for kind, pt in ctx.copy_path_flat() if kind != cairo.PATH_CLOSE_PATH])

    return run


def matplotlib_tool():
    try:
        from matplotlib.path import Path
        from matplotlib.transforms import Affine2D
    except ImportError:
        return None

    def run(P, eps):
        codes = [Path.MOVETO] + [Path.CURVE3 if len(P) == 3 else Path.CURVE4] * (len(P) - 1)
        s = 0.5 / eps
        c = Path(P, codes).cleaned(transform=Affine2D().scale(s), curves=False, simplify=False)
        v = c.vertices[c.codes != Path.STOP]
        return v / s

    return run


def wang_tool():
    def run(P, eps):
        n = len(P) - 1
        m = max(math.hypot(*(P[i + 2] - 2 * P[i + 1] + P[i])) for i in range(n - 1))
        k = max(1, math.ceil(math.sqrt(n * (n - 1) / 8 * m / eps)))
        return basis_matrix(n, np.linspace(0.0, 1.0, k + 1)) @ P

    return run


def tools() -> dict:
    out = {"certify": None}
    for name, make in (("certify_exact_vertex", certify_exact_vertex_tool), ("kurbo", kurbo_tool), ("cairo", cairo_tool), ("matplotlib", matplotlib_tool),
                       ("wang", wang_tool)):
        t = make()
        if t is not None:
            out[name] = t
    return out


def deviation(P: np.ndarray, poly: np.ndarray) -> float:
    """The largest distance of the sampled curve from the polyline."""
    import shapely

    curve = basis_matrix(len(P) - 1, SAMPLES) @ P
    line = shapely.LineString(poly)
    return float(np.max(shapely.distance(line, shapely.points(curve))))


def _time(call) -> tuple[float, object]:
    """(CPU seconds per call, the last result): repeated until MIN_SECONDS have passed."""
    n, start = 0, time.process_time()
    while True:
        out = call()
        n += 1
        elapsed = time.process_time() - start
        if elapsed >= MIN_SECONDS:
            return elapsed / n, out


def run_peers(items, eps_list, progress) -> list:
    """One row per (curve, eps): for each tool its segments, seconds per call and deviation / eps."""
    available = tools()
    names = list(available)
    rows = []
    turn = 0
    for family, label, curve, size in items:
        P = _control(curve)
        for rel in eps_list:
            eps = float(rel) * float(size)
            row = {"family": family, "curve": label, "degree": curve.degree, "eps_rel": str(rel), "eps": eps}
            order = names[turn % len(names):] + names[:turn % len(names)]
            turn += 1
            for name in order:
                if name == "certify":
                    sec, pts = _time(lambda: certify_points(curve, eps))
                elif name == "certify_exact_vertex":
                    sec, pts = _time(lambda: available[name](curve, eps))
                else:
                    fn = available[name]
                    sec, pts = _time(lambda: fn(P, eps))
                dev = deviation(P, pts)
                row[name] = {"segments": len(pts) - 1, "seconds": sec, "dev_over_eps": dev / eps}
            rows.append(row)
            progress()
    return rows


def summarise_peers(rows: list) -> dict:
    names = [k for k in rows[0] if isinstance(rows[0][k], dict)] if rows else []
    out = {}
    for name in names:
        rs = [r[name] for r in rows]
        small = [r[name] for r in rows if Fraction(r["eps_rel"]) <= Fraction(1, 10 ** 4)]
        segs = [x["segments"] for x in rs]
        secs = [x["seconds"] for x in rs]
        # per-call cost = fixed + per-segment * segments (least squares over the runs)
        a, b = np.polyfit(np.array(segs, dtype=float), np.array(secs), 1)[::-1] if len(rs) > 1 else (secs[0], 0)
        over = [x["dev_over_eps"] for x in rs]
        out[name] = {
            "runs": len(rs), "segments": sum(segs),
            "us_per_call_median": statistics.median(secs) * 1e6,
            "us_per_call_p90": sorted(secs)[int(0.9 * (len(secs) - 1))] * 1e6,
            "us_per_segment": sum(secs) / max(1, sum(segs)) * 1e6,
            "us_per_segment_small_eps": (sum(x["seconds"] for x in small) / max(1, sum(x["segments"] for x in small))
                                         * 1e6) if small else None,
            "us_fixed_fit": a * 1e6, "us_per_segment_fit": b * 1e6,
            "max_dev_over_eps": max(over), "runs_over_eps": sum(1 for x in over if x > 1.0),
            "segments_over_certify": sum(segs) / max(1, sum(r["certify"]["segments"] for r in rows)),
        }
    return out


def print_peers(summary: dict, con) -> None:
    from rich.table import Table

    t = Table(title="flattening vs uncertified tools (polynomial quadratics and cubics; CPU time, interleaved)")
    for col in ("tool", "runs", "segments / certify", "us per call (median, p90)", "us per segment",
                "at eps <= 1e-4", "fit: fixed + per segment", "max deviation / eps", "runs over eps"):
        t.add_column(col, justify="left" if col == "tool" else "right")
    for name, s in summary.items():
        t.add_row(name, str(s["runs"]), f"{s['segments_over_certify']:.2f}",
                  f"{s['us_per_call_median']:.1f} ({s['us_per_call_p90']:.1f})", f"{s['us_per_segment']:.2f}",
                  "-" if s["us_per_segment_small_eps"] is None else f"{s['us_per_segment_small_eps']:.2f}",
                  f"{s['us_fixed_fit']:.1f} + {s['us_per_segment_fit']:.2f} k", f"{s['max_dev_over_eps']:.3f}",
                  str(s["runs_over_eps"]))
    con.print(t)
