"""`certify arrange INPUT`: every certified intersection among many curves (a drawing, a font's glyphs)."""
from __future__ import annotations

import argparse
import json
import sys

from ..errors import CertifyError, InvalidCurveError

HELP = """\
Find every intersection among a set of planar rational Bezier curves, each certified: crossings and
touchings of two curves, self-intersections of one curve (a loop's double point; a cusp as a cluster),
coincident stretches (overlaps), and the joins of consecutive segments of a path or glyph contour.

  unique   the box PROVABLY holds exactly one intersection (Krawczyk test, or for a join an exact proof
           that the shared end point is the only meeting point of the two segments near it)
  cluster  the box (about tol wide) may hold one or more (tangency, near-tangency, a cusp), none outside it
  join     the shared end point of consecutive segments of one contour (exactly equal end points, t = 1 on
           one segment and s = 0 on the next, or the closing join of a closed contour); every other
           intersection has join = false: in a font, a glyph whose contours cross has non-join records.
"complete: true" means every common point of two curves, and every self-intersection, lies in a returned
box or overlap: only curves whose certified bounding boxes meet are compared (broad phase), and each pair
is solved by `certify intersect`'s certified subdivision.

INPUT: a .json file {"curves": [curve, ...]} (each curve {"points": [[x, y], ...], "weights": [...]},
numbers exact: 0.1 is 1/10) — curve i is path i, segment 0; an .svg drawing; a font (.ttf/.otf) with
--text; "-" reads JSON (or SVG) from stdin. Curves are numbered 0, 1, ... in document order (path, then
segment).

examples:
  certify arrange drawing.svg
  certify arrange DejaVuSans.ttf --text "Hello" --json
  certify arrange curves.json --jobs 2 --plot out.png
  certify arrange curves.json --scheduler tcp://10.0.0.5:8786     (pip install "certify[dask]")

--json prints exactly {"curves": [{"id", "path", "segment", "degree"}], "intersections": [{"a", "b", "t", "s",
"point": [x, y], "status": "unique"|"cluster", "join": bool}], "overlaps": [{"a", "b", "t", "s"}],
"complete": bool, "stats": {...}} with a <= b (a = b: self-intersection, t before s), t on curve a, s on
curve b, and every interval ["lo", "hi"] decimal strings rounded outward (rigorous bounds).

exit codes: 0 ok; 2 bad input (one line on stderr)."""


def add_parser(sub) -> None:
    from .inputs import INPUT_HELP, add_input_options

    p = sub.add_parser(
        "arrange",
        help="every certified intersection among many curves (SVG, font glyphs, JSON), on one core or a cluster",
        description=HELP + "\n\n" + INPUT_HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("input", metavar="INPUT", help="curves: .json, .svg, a font with --text, or - for stdin")
    add_input_options(p, several=True)
    p.add_argument("--json", action="store_true", help="print machine-readable JSON (intervals as [\"lo\", \"hi\"])")
    p.add_argument("--jobs", type=int, default=1, metavar="N",
                   help="run the narrow phase in N local processes (default 1: in this process)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="run the narrow phase on a Dask distributed cluster (scheduler address, e.g. tcp://host:8786)")
    p.add_argument("--plot", metavar="OUT.png", help="draw the curves with numbered markers at the intersections")
    p.add_argument("--tol", default=str(2.0 ** -40), metavar="X",
                   help="parameter width of the smallest boxes, in (0, 1) (default 2^-40)")
    p.add_argument("--all", action="store_true", help="list the joins in the table too (they are always in --json)")
    p.set_defaults(run=run)


def _tol(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise InvalidCurveError(f"--tol must be a number, got {text!r}") from None


class Source:
    """What INPUT holds: ``data`` the reader's Drawing (curves with their joins and (path, segment) labels),
    ``name`` a label for tables and plots."""

    def __init__(self, name: str, data):
        self.name, self.data = name, data

    @property
    def count(self) -> int:
        return len(self.data)


def read_source(path: str, args) -> Source:
    """INPUT through the shared reader of every command (:mod:`certify.cli.inputs`)."""
    from .inputs import read_input

    drawing = read_input(path, args)
    return Source(drawing.source or path, drawing)


def _check_executor_args(args) -> None:
    if args.jobs < 1:
        raise CertifyError("--jobs must be >= 1")
    if args.scheduler and args.jobs > 1:
        raise CertifyError("give --jobs or --scheduler, not both")


def _executor(args):
    """(executor or None, closer)."""
    if args.scheduler:
        try:
            from distributed import Client
        except ImportError:
            raise CertifyError('--scheduler needs Dask distributed: pip install "certify[dask]"') from None
        try:
            client = Client(args.scheduler, timeout="10s")
        except (OSError, TimeoutError) as exc:
            raise CertifyError(f"cannot reach the Dask scheduler at {args.scheduler}: {exc}") from None
        return client.get_executor(), client.close
    if args.jobs > 1:
        from concurrent.futures import ProcessPoolExecutor

        ex = ProcessPoolExecutor(args.jobs)
        return ex, ex.shutdown
    return None, lambda: None


def run(args) -> int:
    from ..arrangement import arrange

    tol = _tol(args.tol)
    _check_executor_args(args)
    source = read_source(args.input, args)
    executor, close = _executor(args)
    try:
        show = not args.json and sys.stderr.isatty() and source.count > 50
        if show:
            from rich.console import Console
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

            with Progress(TextColumn("arrange"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                          console=Console(stderr=True), transient=True) as prog:
                task = prog.add_task("", total=None)
                result = arrange(source.data, tol=tol, executor=executor,
                                 progress=lambda done, total: prog.update(task, completed=done, total=total))
        else:
            result = arrange(source.data, tol=tol, executor=executor)
    finally:
        close()
    result.stats["jobs"] = args.jobs
    if args.scheduler:
        result.stats["scheduler"] = args.scheduler
    if args.plot:
        from ..arrangement.plot import plot

        plot(result, args.plot, title=source.name, y_down=str(source.name).lower().endswith(".svg"))
    if args.json:
        print(json.dumps(result.to_dict(), indent=2))
    else:
        _table(result, args, source)
    return 0


def _short(x) -> str:
    """Midpoint to 10 digits, the radius only when it shows at that precision (--json is rigorous)."""
    mid, rad = float(x.mid()), float(x.rad())
    return f"{mid:.10g}" if rad < 1e-11 * max(1.0, abs(mid)) else f"{mid:.10g}±{rad:.0e}"


def _name(result, i: int, with_labels: bool) -> str:
    if not with_labels:
        return str(i)
    path, segment = result.labels[i]
    return f"{i} ({path}:{segment})"


def _table(result, args, source) -> None:
    from rich.console import Console
    from rich.table import Table

    console = Console()
    rows = [x for x in result.intersections if args.all or not x.join]
    labels = any(lab != (i, 0) for i, lab in enumerate(result.labels))
    table = Table(title=f"intersections among the {len(result.curves)} curves of {source.name}")
    heads = ("#", "a (path:seg)" if labels else "a", "b (path:seg)" if labels else "b", "status", "t on a",
             "s on b", "x", "y")
    for col in heads:
        table.add_column(col, justify="right" if col == "#" else "left")
    for k, x in enumerate(rows, 1):
        style = "green" if x.status == "unique" else "red"
        kind = " join" if x.join else (" self" if x.a == x.b else "")
        table.add_row(str(k), _name(result, x.a, labels), _name(result, x.b, labels),
                      f"[{style}]{x.status}[/{style}]{kind}", _short(x.t), _short(x.s), _short(x.point[0]),
                      _short(x.point[1]))
    if rows:
        console.print(table)
    else:
        console.print("no intersections" + ("" if args.all else " other than joins"))
    for o in result.overlaps:
        d = o.to_dict()
        console.print(f"[magenta]overlap[/magenta] curve {_name(result, o.a, labels)} t in [{d['t'][0]}, "
                      f"{d['t'][1]}] and curve {_name(result, o.b, labels)} s in [{d['s'][0]}, {d['s'][1]}] "
                      "(same point set)")
    st = result.stats
    joins = result.joins
    console.print(
        f"complete: [bold]{str(result.complete).lower()}[/bold]   {len(result.crossings)} intersection(s), "
        f"{len(joins)} join(s) ({sum(1 for j in joins if j.status == 'unique')} proved unique)   "
        f"pairs compared {st['candidate_pairs']} of {st['all_pairs']}   intersect calls {st['intersect_calls']}   "
        f"{st['seconds']:.2f} s")
    if args.plot:
        console.print(f"plot written to {args.plot}")
