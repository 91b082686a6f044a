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

Every glyph of the font (components decomposed), both tools interleaved glyph by glyph in the same
process; CPU time per thread. ``--jobs N`` splits the glyphs over N processes (times stay per thread).
Writes a rich table and benchmarks/results/arrange_fonts.json.
Run: python benchmarks/bench_fonts.py [--limit N] [--jobs 2]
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

_FONT = None


def font_path() -> str:
    import matplotlib

    return str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf")


def _font():
    global _FONT
    if _FONT is None:
        from fontTools.ttLib import TTFont

        _FONT = TTFont(font_path())
    return _FONT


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


def run_glyphs(names: list[str]) -> list[dict]:
    font = _font()
    gs = font.getGlyphSet()
    out = []
    for name in names:
        changed, skia_s, reason = skia_verdict(gs, name)
        row = {"glyph": name, "skia_changed": changed, "skia_seconds": skia_s, "skia_reason": reason}
        row.update(certify_verdict(font, name))
        crosses = row["unique"] + row["clusters"] + row["overlaps"] > 0
        row["certify"] = ("contours meet (proved)" if row["unique"] or row["overlaps"] else "contours may touch "
                          "(clusters only)") if crosses else "clean (proved)"
        out.append(row)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--limit", type=int, default=0, help="only the first N glyphs (0: all)")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "arrange_fonts.json"))
    args = ap.parse_args(argv)
    font = _font()
    names = font.getGlyphOrder()
    if args.limit:
        names = names[:args.limit]
    t0 = time.perf_counter()
    if args.jobs > 1:
        chunks = [names[k::args.jobs * 8] for k in range(args.jobs * 8)]
        with ProcessPoolExecutor(args.jobs) as ex:
            rows = [r for part in ex.map(run_glyphs, chunks) for r in part]
    else:
        rows = run_glyphs(names)
    wall = time.perf_counter() - t0
    rows = [r for r in rows if r["curves"]]  # empty glyphs (space, ...) say nothing
    result = {"font": "DejaVu Sans (matplotlib " + __import__("matplotlib").__version__ + ")",
              "glyphs": len(rows), "wall_seconds": wall, "jobs": args.jobs, "summary": summarise(rows),
              # per glyph only where either tool saw something (the rest: clean / unchanged)
              "rows": [r for r in rows if r["skia_changed"] is not False or r["certify"] != "clean (proved)"
                       or r["joins_unproved"]]}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=0) + "\n")
    show(result)


def _q(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(p * len(xs)))] if xs else float("nan")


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
    return {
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
    for tool, key in (("certify.arrange (certified)", "certify_ms"), ("skia-pathops simplify", "skia_ms")):
        d = s[key]
        t.add_row(tool, f"{d['median']:.1f}", f"{d['p90']:.1f}", f"{d['max']:.0f}", f"{d['total_s']:.1f}")
    con.print(t)
    con.print(f"segments per glyph: median {s['segments']['median']}, max {s['segments']['max']}; joins "
              f"{s['joins']} ({s['joins_unproved']} not proved unique); incomplete: {len(s['incomplete'])}; "
              f"wall {result['wall_seconds']:.0f} s with {result['jobs']} process(es)")


if __name__ == "__main__":
    main()
