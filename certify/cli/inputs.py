"""How every `certify` command reads curves: one place for .json, .svg, fonts (with --text) and `-` (stdin).

A command adds the options with :func:`add_input_options` and reads with :func:`read_input` (a
:class:`certify.io.Drawing`) or :func:`read_one` (exactly one curve, chosen by ``--curve ID`` when the file
holds several). Approximations of irrational SVG data are announced on stderr, never silent.
"""
from __future__ import annotations

import sys

from ..errors import CertifyError, InvalidCurveError

INPUT_HELP = """\
inputs: a curve file .json ({"points": [[x, y], ...], "weights": [...]}, or {"curves": [curve, ...]}),
an SVG drawing .svg (paths, shapes, arcs, transforms; numbers read as exact decimals), a font .ttf/.otf
(with --text or --glyphs), or - for standard input (JSON or SVG, told apart by its first character;
fonts too). A file with several curves numbers them 0, 1, ... in document order (path, then segment);
FILE#ID picks curve ID of it."""


def add_input_options(p, *, several: bool = False) -> None:
    """--text, --glyphs, --tolerance (and --curve unless the command takes every curve)."""
    p.add_argument("--text", metavar="STRING", help="for a font: the glyphs of this text (laid out by advance widths)")
    p.add_argument("--glyphs", nargs="+", metavar="NAME", help="for a font: these glyph names")
    p.add_argument("--tolerance", default=None, metavar="X",
                   help="for SVG data that cannot be exact (an arc or rotation with irrational cosines): the "
                        "largest error allowed, in user units (default 2^-40); 'exact' refuses any approximation")
    if not several:
        p.add_argument("--curve", type=int, default=None, metavar="ID",
                       help="which curve of a file that holds several (ids as listed by the table)")


def _tolerance(text):
    from ..kernel.numbers import to_fmpq
    from ..io.svg import DEFAULT_TOLERANCE

    if text is None:
        return DEFAULT_TOLERANCE
    if text.strip().lower() == "exact":
        return None
    value = to_fmpq(text, "--tolerance")
    if value <= 0:
        raise InvalidCurveError("--tolerance must be > 0 (or 'exact')")
    return value


def read_input(name: str, args, *, stdin=None):
    """The :class:`certify.io.Drawing` of the input ``name`` ("-" reads standard input)."""
    from ..io import read
    from ..io.dispatch import kind_of
    from ..io.svg import read_svg

    text, glyphs = getattr(args, "text", None), getattr(args, "glyphs", None)
    tol = _tolerance(getattr(args, "tolerance", None))
    if name == "-":
        data = (stdin or sys.stdin.buffer).read()
        if not data:
            raise InvalidCurveError("standard input is empty")
        kind = kind_of(None, data)
        _check_font_args(kind, text, glyphs, "<stdin>")
        if kind == "svg":
            drawing = read_svg(data, tolerance=tol)
            drawing.source = "<stdin>"
        else:
            drawing = read(data, text=text, glyphs=glyphs, name="<stdin>")
    else:
        kind = kind_of(name)
        _check_font_args(kind, text, glyphs, name)
        drawing = read_svg(name, tolerance=tol) if kind == "svg" else read(name, text=text, glyphs=glyphs)
    if not len(drawing):
        raise InvalidCurveError(f"{drawing.source}: holds no curve")
    _announce(drawing)
    return drawing


def _check_font_args(kind, text, glyphs, name):
    if kind == "font":
        if text is None and glyphs is None:
            raise InvalidCurveError(f"{name} is a font: say which glyphs with --text STRING or --glyphs NAME ...")
    elif text is not None or glyphs is not None:
        raise InvalidCurveError(f"--text and --glyphs are for fonts; {name} is not one")


def _announce(drawing) -> None:
    approx = [it for it in drawing if not it.exact]
    if approx:
        print(f"note: {len(approx)} of {len(drawing)} curves of {drawing.source} approximate irrational data "
              f"(arcs or transforms) within {float(drawing.error):.3g}; every result is certified for the curves "
              "as read", file=sys.stderr)
    for note in drawing.dropped[:5]:
        print(f"note: {note}", file=sys.stderr)
    if len(drawing.dropped) > 5:
        print(f"note: ... and {len(drawing.dropped) - 5} more dropped segments or elements", file=sys.stderr)


def split_selector(name: str) -> tuple[str, int | None]:
    """``"drawing.svg#3"`` -> ("drawing.svg", 3): a file name may end with #ID to pick one of its curves."""
    import os

    base, sep, tail = name.rpartition("#")
    if sep and tail.isdigit() and (base == "-" or os.path.exists(base)) and not os.path.exists(name):
        return base, int(tail)
    return name, None


def read_one(name: str, args, *, stdin=None):
    """(curve, record, drawing): the one curve of the input, or the one chosen by ``FILE#ID`` or ``--curve ID``."""
    name, selected = split_selector(name)
    drawing = read_input(name, args, stdin=stdin)
    cid = selected if selected is not None else getattr(args, "curve", None)
    if cid is None:
        if len(drawing) != 1:
            raise CertifyError(f"{drawing.source} holds {len(drawing)} curves: choose one as FILE#ID "
                               f"(ID in 0..{len(drawing) - 1})")
        cid = 0
    if not 0 <= cid < len(drawing):
        raise InvalidCurveError(f"--curve {cid}: {drawing.source} holds curves 0..{len(drawing) - 1}")
    return drawing[cid].curve, drawing[cid], drawing
