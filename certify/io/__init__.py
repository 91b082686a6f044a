"""Readers that turn files and other libraries' objects into :class:`certify.RationalBezier` curves.

* :mod:`certify.io.json_file` — certify's JSON curve files (and the ``bezier`` package's fixture shape);
* :mod:`certify.io.svg` — SVG drawings: paths, shapes, arcs and transforms, numbers as exact decimals;
* :mod:`certify.io.fonts` — glyph outlines of TrueType and CFF fonts (fontTools, extra ``[fonts]``);
* :mod:`certify.io.nurbs` — NURBS curves (and geomdl's) split exactly into rational Bezier pieces;
* :mod:`certify.io.bezier_package` — ``bezier.Curve`` objects.

The file readers return a :class:`Drawing`: :class:`PathCurve` records with their provenance (path,
subpath, segment), so that shared endpoints of consecutive segments can be told apart from crossings.
:func:`read` picks the reader by the file's suffix (or its content).
"""
from .bezier_package import from_bezier
from .drawing import Drawing, PathCurve
from .json_file import curve_from_dict, load_curve, read_json
from .nurbs import from_nurbs
from .dispatch import read
from .svg import read_svg
from .fonts import read_glyphs

__all__ = ["Drawing", "PathCurve", "curve_from_dict", "from_bezier", "from_nurbs", "load_curve", "read",
           "read_glyphs", "read_json", "read_svg"]
