"""`certify arrange INPUT`: every certified intersection among many curves (a drawing, a font's glyphs)."""
from __future__ import annotations

import argparse

from ..errors import CertifyError
from .inputs import parse_tol
from .output import Output, ball_text, context, note, progress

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
  certify arrange curves.json --scheduler tcp://10.0.0.5:8786     (needs Dask: pip install distributed)

--json prints exactly {"curves": [{"id", "path", "segment", "degree"}], "intersections": [{"a", "b", "t", "s",
"point": [x, y], "status": "unique"|"cluster", "join": bool}], "overlaps": [{"a", "b", "t", "s"}],
"complete": bool, "stats": {...}} with a <= b (a = b: self-intersection, t before s), t on curve a, s on
curve b, and every interval ["lo", "hi"] decimal strings rounded outward (rigorous bounds).

output: a table on a terminal; otherwise (a file, a pipe) plain columns that never cut a number; one line
when there is no intersection; progress on stderr for a long run (a bar on a terminal, else a line every
ten seconds). --plot keeps the input's orientation: an SVG drawing with y pointing down, as it is seen.

a run that reaches --max-crossings stops, says so in one line on stderr and prints what it found
("complete": false, "reason" in --json).

exit codes: 0 ok (also when stopped at --max-crossings); 2 bad input (one line on stderr, naming the file); 130 interrupted (Ctrl-C)."""

MAX_CROSSINGS = 1_000_000


def add_parser(sub) -> None:
    from . import SUBCOMMANDS
    from .inputs import INPUT_HELP, add_input_options

    p = sub.add_parser(
        "arrange",
        help=SUBCOMMANDS["arrange"],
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
    p.add_argument("--max-crossings", type=int, default=MAX_CROSSINGS, metavar="N",
                   help=f"stop after N intersections other than joins and print what was found, marked "
                        f"incomplete (default {MAX_CROSSINGS:,})")
    p.set_defaults(run=run)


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
            from ..kernel.optional import missing

            raise missing("--scheduler", "dask") from None
        try:
            client = Client(args.scheduler, timeout="10s")
        except (OSError, TimeoutError) as exc:
            raise CertifyError(f"cannot reach the Dask scheduler at {args.scheduler}: {exc}") from None
        return client.get_executor(), client.close
    if args.jobs > 1:
        from concurrent.futures import ProcessPoolExecutor

        ex = ProcessPoolExecutor(args.jobs)
        return ex, lambda: ex.shutdown(wait=False, cancel_futures=True)
    return None, lambda: None


def run(args) -> int:
    from ..arrangement import arrange

    tol = parse_tol(args.tol)
    _check_executor_args(args)
    source = read_source(args.input, args)
    if args.max_crossings < 0:
        raise CertifyError("--max-crossings must be >= 0")
    if args.plot:
        from ..kernel.optional import pyplot

        pyplot("--plot")  # before the work: MissingDependency when matplotlib is not installed
    executor, close = _executor(args)
    try:
        with context(source.name), progress("arrange", f"{source.name}: pairs", enabled=not args.json) as update:
            result = arrange(source.data, tol=tol, executor=executor, max_crossings=args.max_crossings,
                             progress=lambda done, total: update(done, total))
    finally:
        close()
    if result.reason is not None:
        note("arrange", f"{result.reason}; the {len(result.crossings)} found are listed (certified), "
             "raise --max-crossings to find the rest")
    result.stats["jobs"] = args.jobs
    if args.scheduler:
        result.stats["scheduler"] = args.scheduler
    with context(source.name):
        if args.plot:
            from ..arrangement.plot import plot

            plot(result, args.plot, title=source.name, y_down=getattr(source.data, "kind", None) == "svg")
        doc = result.to_dict() if args.json else None
    out = Output()
    if args.json:
        out.json(doc)
    else:
        _table(result, args, source, out)
    return 0


def _short(x) -> str:
    """Midpoint to 10 digits, the radius only when it shows at that precision (--json is rigorous)."""
    if x.is_finite() and x.rad() < abs(x.mid()).max(1) * 1e-11:
        return ball_text(x.mid(), 10)
    return ball_text(x, 10)


def _name(result, i: int, with_labels: bool) -> str:
    if not with_labels:
        return str(i)
    path, segment = result.labels[i]
    return f"{i} ({path}:{segment})"


def _table(result, args, source, out) -> None:
    rows = [x for x in result.intersections if args.all or not x.join]
    labels = any(lab != (i, 0) for i, lab in enumerate(result.labels))
    heads = ("a (path:seg)" if labels else "a", "b (path:seg)" if labels else "b", "status", "t on a",
             "s on b", "x", "y")
    table = []
    for k, x in enumerate(rows, 1):
        style = "green" if x.status == "unique" else "red"
        kind = " join" if x.join else (" self" if x.a == x.b else "")
        table.append([str(k), _name(result, x.a, labels), _name(result, x.b, labels), (x.status + kind, style),
                      _short(x.t), _short(x.s), _short(x.point[0]), _short(x.point[1])])
    out.table(f"intersections among the {len(result.curves)} curves of {source.name}",
              [("#", "right")] + [(h, "left") for h in heads], table,
              empty="no intersections" + ("" if args.all else " other than joins"))
    for o in result.overlaps:
        d = o.to_dict()
        out.line(("overlap", "magenta"), f" curve {_name(result, o.a, labels)} t in [{d['t'][0]}, {d['t'][1]}] "
                 f"and curve {_name(result, o.b, labels)} s in [{d['s'][0]}, {d['s'][1]}] (same point set)")
    st = result.stats
    joins = result.joins
    out.line("complete: ", (str(result.complete).lower(), "bold"),
             f"   {len(result.crossings)} intersection(s), "
             f"{len(joins)} join(s) ({sum(1 for j in joins if j.status == 'unique')} proved unique)   "
             f"pairs compared {st['candidate_pairs']} of {st['all_pairs']}   intersect calls {st['intersect_calls']}   "
             f"{st['seconds']:.2f} s")
    if args.plot:
        out.line(f"plot written to {args.plot}")
