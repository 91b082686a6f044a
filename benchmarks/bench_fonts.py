"""Font corpus benchmark (not a test): which glyphs of DejaVu Sans have contours that cross, by certify's
certified arrangement and by skia-pathops, the way font QA tools decide it.

Peer: fontTools' ``ttLib.removeOverlaps`` (used by fontmake/ufo2ft and Google Fonts' tooling to remove
overlaps) draws a glyph into a ``pathops.Path``, simplifies it (``pathops.simplify``, keeping the
orientation) and treats the glyph as overlapping when the simplified contour set differs from the
original one (``{tuple(c) for c in path.contours}`` compared). That is mirrored here, per glyph.

Ours: ``certify.arrange`` on the glyph's segments with its contours; the glyph's contours meet (cross or
touch) when the arrangement has any record that is not a join (a unique box: a proved crossing or contact;
a cluster: a tangency that may be one or more contacts) or any overlap. "clean" is a proof that the
contours meet only at their joins.

Second peer: shapely on flattened outlines (each segment as 8 chords, float64), the contours of a glyph
meet when two of their polylines intersect (STRtree query, predicate "intersects") or one is not simple
(is_simple): the uncertified GIS way.

Every glyph of the font (components decomposed), the three tools interleaved glyph by glyph in the same
process; CPU time per thread. Two fonts shipped by matplotlib: DejaVu Sans and STIXGeneral (``--fonts``).
The glyphs on which the verdicts disagree are listed (``disagree`` in the JSON). ``--jobs N`` splits the
glyphs over N processes (times stay per thread).
Writes a rich table and benchmarks/results/arrange_fonts.json (DejaVu Sans at the top level, the other fonts
under ``other_fonts``). Run: python benchmarks/bench_fonts.py [--limit N] [--jobs 2] [--fonts DejaVuSans]
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

_FONTS: dict = {}
FONTS = ("DejaVuSans", "STIXGeneral")


def font_path(name: str = "DejaVuSans") -> str:
    import matplotlib

    return str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / f"{name}.ttf")


def _font(name: str = "DejaVuSans"):
    if name not in _FONTS:
        from fontTools.ttLib import TTFont

        _FONTS[name] = TTFont(font_path(name))
    return _FONTS[name]


CHORDS = 8


def shapely_verdict(glyphset, name: str) -> tuple:
    """(contours meet by shapely on 8-chord polylines, CPU seconds)."""
    import numpy as np
    import shapely
    from fontTools.pens.basePen import BasePen

    t0 = time.thread_time()
    u = np.linspace(0.0, 1.0, CHORDS + 1)[1:, None]

    class FlatPen(BasePen):
        def __init__(self):
            super().__init__(glyphset)
            self.contours, self.cur = [], None

        def _moveTo(self, p):
            self.cur = [p]

        def _lineTo(self, p):
            self.cur.append(p)

        def _qCurveToOne(self, p1, p2):
            p0 = np.array(self.cur[-1], dtype=float)
            pts = (1 - u) ** 2 * p0 + 2 * u * (1 - u) * np.array(p1, dtype=float) + u ** 2 * np.array(p2, dtype=float)
            self.cur.extend(map(tuple, pts))

        def _curveToOne(self, p1, p2, p3):
            p0 = np.array(self.cur[-1], dtype=float)
            pts = ((1 - u) ** 3 * p0 + 3 * u * (1 - u) ** 2 * np.array(p1, dtype=float)
                   + 3 * u ** 2 * (1 - u) * np.array(p2, dtype=float) + u ** 3 * np.array(p3, dtype=float))
            self.cur.extend(map(tuple, pts))

        def _closePath(self):
            if self.cur and self.cur[-1] != self.cur[0]:
                self.cur.append(self.cur[0])
            self._end()

        def _endPath(self):
            self._end()

        def _end(self):
            if self.cur and len(set(self.cur)) > 1:
                self.contours.append(self.cur)
            self.cur = None

    pen = FlatPen()
    glyphset[name].draw(pen)
    lines = np.array([shapely.linestrings(np.asarray(c, dtype=float)) for c in pen.contours], dtype=object)
    meet = False
    if len(lines):
        meet = not bool(shapely.is_simple(lines).all())
        if not meet and len(lines) > 1:
            a, b = shapely.STRtree(lines).query(lines, predicate="intersects")
            meet = bool((a < b).any())
    return meet, time.thread_time() - t0


def skia_verdict(glyphset, name: str) -> tuple:
    """(contour set changed by pathops.simplify (None if skia raised), CPU seconds, why it changed: a
    contour without segments dropped, or contours rewritten)."""
    import pathops

    t0 = time.thread_time()
    path = pathops.Path()
    glyphset[name].draw(path.getPen(glyphSet=glyphset))
    reason = None
    try:
        simple = pathops.simplify(path, clockwise=path.clockwise)
        before, after = {tuple(c) for c in path.contours}, {tuple(c) for c in simple.contours}
        changed = before != after
        if changed:  # why (for the report; not timed as part of the test)
            proper = [c for c in path.contours if any(v.name in ("LINE", "QUAD", "CUBIC") for v, _ in c)]
            n_after = len(list(simple.contours))
            if {tuple(c) for c in proper} == after:
                reason = "a point contour dropped"
            elif n_after != len(proper):
                reason = "contours merged or removed"
            else:
                reason = "same contours, segments split or moved"
    except pathops.PathOpsError:
        changed = None
    return changed, time.thread_time() - t0, reason


def certify_verdict(font, name: str) -> dict:
    """certify's verdict on one glyph: read (certify.io.read_glyphs when installed, else the fontTools pen
    of glyphs.py) and arrange, timed together."""
    import certify.io
    from certify import arrange

    t0 = time.thread_time()
    if hasattr(certify.io, "read_glyphs"):
        drawing = certify.io.read_glyphs(font, glyphs=[name])
        curves = drawing.curves
        contours = None
        res = arrange(drawing)
    else:
        from glyphs import glyph_curves

        curves, contours = glyph_curves(font, name)
        res = arrange(curves, contours=contours)
    dt = time.thread_time() - t0
    n_contours = len({it.path for it in drawing.items}) if contours is None else len(contours)
    non_join = res.crossings
    return {
        "curves": len(curves), "contours": n_contours, "seconds": dt,
        "unique": sum(1 for x in non_join if x.status == "unique"),
        "clusters": sum(1 for x in non_join if x.status == "cluster"),
        "overlaps": len(res.overlaps),
        "joins": len(res.joins), "joins_unproved": sum(1 for j in res.joins if j.status != "unique"),
        "complete": res.complete, "pairs": res.stats["candidate_pairs"], "intersect_calls": res.stats["intersect_calls"],
    }


def run_glyphs(job) -> list[dict]:
    """(font name, glyph names) -> one row per glyph; the three tools one after the other on each glyph."""
    font_name, names = job
    font = _font(font_name)
    gs = font.getGlyphSet()
    out = []
    for name in names:
        changed, skia_s, reason = skia_verdict(gs, name)
        meet, shapely_s = shapely_verdict(gs, name)
        row = {"glyph": name, "skia_changed": changed, "skia_seconds": skia_s, "skia_reason": reason,
               "shapely_meet": meet, "shapely_seconds": shapely_s}
        row.update(certify_verdict(font, name))
        crosses = row["unique"] + row["clusters"] + row["overlaps"] > 0
        row["certify"] = ("contours meet (proved)" if row["unique"] or row["overlaps"] else "contours may touch "
                          "(clusters only)") if crosses else "clean (proved)"
        out.append(row)
    return out


def run_font(font_name: str, limit: int, jobs: int) -> dict:
    import matplotlib

    font = _font(font_name)
    names = font.getGlyphOrder()
    if limit:
        names = names[:limit]
    print(f"{font_name}: {len(names)} glyphs ...", file=sys.stderr)
    t0 = time.perf_counter()
    if jobs > 1:
        chunks = [(font_name, names[k::jobs * 8]) for k in range(jobs * 8)]
        with ProcessPoolExecutor(jobs) as ex:
            rows = [r for part in ex.map(run_glyphs, chunks) for r in part]
    else:
        rows = run_glyphs((font_name, names))
    wall = time.perf_counter() - t0
    rows = [r for r in rows if r["curves"]]  # empty glyphs (space, ...) say nothing
    return {"font": f"{font_name} (matplotlib {matplotlib.__version__})", "glyphs": len(rows), "wall_seconds": wall,
            "jobs": jobs, "summary": summarise(rows),
            # per glyph only where a tool saw something (the rest: clean / unchanged)
            "rows": [r for r in rows if r["skia_changed"] is not False or r["certify"] != "clean (proved)"
                     or r["joins_unproved"] or r["shapely_meet"]]}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--limit", type=int, default=0, help="only the first N glyphs of each font (0: all)")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--fonts", default=",".join(FONTS), help="fonts shipped by matplotlib, comma-separated")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "arrange_fonts.json"))
    args = ap.parse_args(argv)
    fonts = args.fonts.split(",")
    results = [run_font(f, args.limit, args.jobs) for f in fonts]
    result = dict(results[0])
    result["other_fonts"] = results[1:]
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=0) + "\n")
    for r in results:
        show(r)


def _q(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(p * len(xs)))] if xs else float("nan")


def _row(rows, glyph, _cache={}):
    key = id(rows)
    if _cache.get("key") != key:
        _cache.clear()
        _cache["key"] = key
        _cache["rows"] = {r["glyph"]: r for r in rows}
    return _cache["rows"][glyph]


def summarise(rows: list[dict]) -> dict:
    matrix: dict = {}
    for r in rows:
        skia = "changed" if r["skia_changed"] else ("error" if r["skia_changed"] is None else "unchanged")
        if r["skia_reason"]:
            skia += f" ({r['skia_reason']})"
        key = f"certify {r['certify']} / skia {skia}"
        matrix.setdefault(key, []).append(r["glyph"])
    ct = [r["seconds"] for r in rows]
    st = [r["skia_seconds"] for r in rows]
    sh = [r["shapely_seconds"] for r in rows]
    ratios = [r["seconds"] / r["skia_seconds"] for r in rows if r["skia_seconds"] > 0]
    meets = {r["glyph"]: r["certify"] != "clean (proved)" for r in rows}
    return {
        "shapely_ms": {"median": statistics.median(sh) * 1e3, "p90": _q(sh, 0.9) * 1e3, "max": max(sh) * 1e3,
                       "total_s": sum(sh)},
        "certify_over_skia": {"median_of_medians": statistics.median(ct) / statistics.median(st),
                              "median_per_glyph": statistics.median(ratios) if ratios else None},
        "disagree": {
            "certify_meet_shapely_clean": [g for g, m in meets.items() if m and not _row(rows, g)["shapely_meet"]][:60],
            "certify_clean_shapely_meet": [g for g, m in meets.items() if not m and _row(rows, g)["shapely_meet"]][:60],
            "certify_meet_skia_unchanged": [g for g, m in meets.items() if m and _row(rows, g)["skia_changed"] is False][:60],
            "counts": {
                "certify_meet_shapely_clean": sum(1 for g, m in meets.items() if m and not _row(rows, g)["shapely_meet"]),
                "certify_clean_shapely_meet": sum(1 for g, m in meets.items() if not m and _row(rows, g)["shapely_meet"]),
                "certify_meet_skia_unchanged": sum(1 for g, m in meets.items()
                                                   if m and _row(rows, g)["skia_changed"] is False),
                "certify_clean_skia_changed": sum(1 for g, m in meets.items() if not m and _row(rows, g)["skia_changed"]),
            },
        },
        "matrix": {k: {"count": len(v), "glyphs": v[:40]} for k, v in sorted(matrix.items())},
        "certify_ms": {"median": statistics.median(ct) * 1e3, "p90": _q(ct, 0.9) * 1e3, "max": max(ct) * 1e3,
                       "total_s": sum(ct)},
        "skia_ms": {"median": statistics.median(st) * 1e3, "p90": _q(st, 0.9) * 1e3, "max": max(st) * 1e3,
                    "total_s": sum(st)},
        "segments": {"median": statistics.median(r["curves"] for r in rows), "max": max(r["curves"] for r in rows)},
        "incomplete": [r["glyph"] for r in rows if not r["complete"]],
        "joins_unproved": sum(r["joins_unproved"] for r in rows),
        "joins": sum(r["joins"] for r in rows),
    }


def show(result):
    from rich.console import Console
    from rich.table import Table

    s = result["summary"]
    con = Console()
    t = Table(title=f"{result['font']}: {result['glyphs']} glyphs with outlines — do contours cross?")
    t.add_column("certify.arrange / skia-pathops (fontTools removeOverlaps test)")
    t.add_column("glyphs", justify="right")
    t.add_column("examples")
    for k, v in s["matrix"].items():
        t.add_row(k, str(v["count"]), ", ".join(v["glyphs"][:8]))
    con.print(t)
    t = Table(title="CPU time per glyph (ms, per thread)")
    for col in ("tool", "median", "p90", "max", "total s"):
        t.add_column(col, justify="right" if col != "tool" else "left")
    for tool, key in (("certify.arrange (certified)", "certify_ms"), ("skia-pathops simplify", "skia_ms"),
                      ("shapely, 8 chords a segment", "shapely_ms")):
        if key not in s:
            continue
        d = s[key]
        t.add_row(tool, f"{d['median']:.1f}", f"{d['p90']:.1f}", f"{d['max']:.0f}", f"{d['total_s']:.1f}")
    con.print(t)
    if "disagree" in s:
        c = s["disagree"]["counts"]
        con.print(f"certify / skia median per-glyph CPU ratio {s['certify_over_skia']['median_per_glyph']:.1f}x; "
                  f"disagreements: certify meets & shapely clean {c['certify_meet_shapely_clean']}, certify clean & "
                  f"shapely meets {c['certify_clean_shapely_meet']}, certify meets & skia unchanged "
                  f"{c['certify_meet_skia_unchanged']}, certify clean & skia changed {c['certify_clean_skia_changed']}")
    con.print(f"segments per glyph: median {s['segments']['median']}, max {s['segments']['max']}; joins "
              f"{s['joins']} ({s['joins_unproved']} not proved unique); incomplete: {len(s['incomplete'])}; "
              f"wall {result['wall_seconds']:.0f} s with {result['jobs']} process(es)")


if __name__ == "__main__":
    main()
