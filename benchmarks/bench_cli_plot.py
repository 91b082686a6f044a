"""Benchmark of `certify arrange --plot` against `certify arrange --json` (not a test).

The target (issue 17): ``--plot`` within 2x of ``--json`` for the same input. Each command runs in this
process through ``certify.cli.main`` (stdout to /dev/null, the PNG to a temporary folder), the two
interleaved, CPU time of the process (``time.process_time``: robust to the load of a shared machine),
median and p90 over the repeats, after one warm-up run of each (imports of matplotlib and rich).

Inputs: the glyphs of a pangram in DejaVu Sans (shipped with matplotlib: contours, joins, few crossings),
an SVG drawing shipped with matplotlib (mpl-data/images), and N random cubics in a 1000 x 1000 box (many
crossings: the case where labels and the legend cost most; 200 cubics, ~16 000 crossings, is the case of
issue 17 that took 54 s with --plot against 9 s with --json; it runs at most twice, without a warm-up).
Writes a table and benchmarks/results/cli_plot.json.  Run: python benchmarks/bench_cli_plot.py [--quick]
"""
from __future__ import annotations

import argparse
import contextlib
import json
import os
import platform
import random
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PANGRAM = "Sphinx of black quartz"


def random_cubics(n: int, seed: int) -> dict:
    rnd = random.Random(seed)
    return {"curves": [{"points": [[rnd.randint(0, 1000), rnd.randint(0, 1000)] for _ in range(4)]} for _ in range(n)]}


def inputs(quick: bool, tmp: Path) -> list[tuple[str, list[str]]]:
    import matplotlib

    data = Path(matplotlib.get_data_path())
    font = data / "fonts" / "ttf" / "DejaVuSans.ttf"
    svg = data / "images" / "home.svg"
    out = [(f"font: {PANGRAM!r}", [str(font), "--text", PANGRAM]), (f"svg: {svg.name}", [str(svg)])]
    for n in ((20,) if quick else (20, 60, 200)):
        p = tmp / f"cubics{n}.json"
        p.write_text(json.dumps(random_cubics(n, 1)))
        out.append((f"{n} random cubics", [str(p)]))
    return out


def cpu(argv: list[str]) -> float:
    from certify.cli import main

    with open(os.devnull, "w") as null, contextlib.redirect_stdout(null), contextlib.redirect_stderr(null):
        t0 = time.process_time()
        code = main(argv)
        t = time.process_time() - t0
    assert code == 0, (argv, code)
    return t


def p90(xs: list[float]) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(0.9 * (len(xs) - 1))))]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer inputs and repeats")
    ap.add_argument("--repeats", type=int, default=None)
    args = ap.parse_args()
    repeats = args.repeats or (3 if args.quick else 7)
    rows = []
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        for label, base in inputs(args.quick, tmp):
            png = str(tmp / "out.png")
            if "200 random" not in label:
                cpu(["arrange", *base, "--json"])  # warm-up: imports, caches
                cpu(["arrange", *base, "--plot", png])
            js, pl = [], []
            big = "200 random" in label  # ~20 s a run: fewer repeats
            for _ in range(min(repeats, 2) if big else repeats):
                js.append(cpu(["arrange", *base, "--json"]))
                pl.append(cpu(["arrange", *base, "--plot", png]))
            from certify.cli.inputs import read_input

            ns = argparse.Namespace(text=base[2] if len(base) > 2 else None, glyphs=None, svg_error=None)
            drawing = read_input(base[0], ns)
            import certify

            crossings = len(certify.arrange(drawing).crossings)
            rows.append({"input": label, "curves": len(drawing), "crossings": crossings,
                         "json_median_s": statistics.median(js), "json_p90_s": p90(js),
                         "plot_median_s": statistics.median(pl), "plot_p90_s": p90(pl),
                         "ratio_median": statistics.median(pl) / statistics.median(js),
                         "plot_extra_median_s": statistics.median(p - j for p, j in zip(pl, js))})
    from rich.console import Console
    from rich.table import Table

    table = Table(title=f"certify arrange --plot vs --json, CPU s, median (p90) of {repeats}")
    for col in ("input", "curves", "crossings", "--json", "--plot", "plot - json", "plot / json"):
        table.add_column(col, justify="left" if col == "input" else "right")
    for r in rows:
        table.add_row(r["input"], str(r["curves"]), str(r["crossings"]),
                      f"{r['json_median_s']:.2f} ({r['json_p90_s']:.2f})",
                      f"{r['plot_median_s']:.2f} ({r['plot_p90_s']:.2f})", f"{r['plot_extra_median_s']:.2f}",
                      f"{r['ratio_median']:.2f}")
    Console(width=120).print(table)
    out = {"python": platform.python_version(), "machine": platform.machine(), "repeats": repeats,
           "quick": args.quick, "target": "plot / json <= 2", "rows": rows}
    (ROOT / "benchmarks" / "results" / "cli_plot.json").write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    main()
