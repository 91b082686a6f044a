"""Reading SVG drawings: every path and shape as exact rational Bezier curves.

What is read: ``<path>`` (M/L/H/V/Z, C/S, Q/T, A; absolute and relative), ``<line>``, ``<polyline>``,
``<polygon>``, ``<rect>`` (rounded corners too), ``<circle>``, ``<ellipse>``, inside ``<svg>``, ``<g>``, ``<a>``
and ``<use>`` (of an element of the same file), with the ``transform`` attributes of every ancestor applied
(matrix, translate, scale, rotate, skewX, skewY). Not drawn and not read: the content of ``<defs>``,
``<symbol>`` (unless used), ``<clipPath>``, ``<mask>``, ``<marker>``, ``<pattern>``, and elements with
``display="none"``; ``<text>`` and ``<image>`` are skipped and listed in :attr:`Drawing.dropped`.
Coordinates are the root's user units (the outermost viewBox is not applied).

**Numbers are exact decimals**: ``12.34`` is 1234/100, as in certify's JSON files. No SVG library keeps the
literal text (svgelements, svg.path and svgpathtools all convert to float on the way in), so the path data
is read by the small scanner below over the SVG path grammar (a regular language: numbers, flags, command
letters, comma-whitespace); the XML by ``defusedxml`` (entity expansion refused). svgelements serves the
tests as an independent float reference.

**Arcs.** An elliptical arc is the image of an arc of the unit circle under the affine map
u -> C + R(phi) diag(rx, ry) u (centre and radii from the endpoint parametrisation of SVG 1.1, F.6.5). The
unit-circle arc is split at rational points of the circle ((1 - m^2, 2m) / (1 + m^2) for rational m) into
pieces of at most 90 degrees; a piece from A to B is the rational quadratic with control points A,
T = (A + B) / (1 + A.B) (where the tangents meet) and B, and **weights ((1 + c)/2, (1 + c)/2, 1), c = A.B**.
Its shape invariant w1^2 / (w0 w2) = (1 + c)/2 = cos^2(theta/2) is that of the circular arc of angle theta,
so this *is* the arc (the symmetric weights (1, cos(theta/2), 1), usually irrational, are the same curve
after the reparametrisation of the standard form (9)-(10)); no approximation is made, and the weights are
rational. The arc is therefore **exact** whenever the map is rational: x-axis-rotation a multiple of 90
degrees, and the square roots of the centre (and of the radius scaling when the radii are too small) rational
— the case of circles, rounded rectangles, and arcs drawn with round numbers.

**Otherwise (irrational data) a stated approximation**: the same pieces are computed in Arb balls, their
inner control points rounded to a dyadic grid (the arc's endpoints stay the exact SVG points, so joins are
kept), and a rigorous bound of the Hausdorff distance to the true arc is recorded as the curve's ``error``
(at most ``tolerance``). The same holds for a transform with irrational entries (``rotate(30)``,
``skewX(10)``): the images of the control points are rounded with the error recorded. ``tolerance=None``
refuses any approximation (InvalidCurveError). Nothing is changed silently.
"""
from __future__ import annotations

import math
import os
import re
from fractions import Fraction

from flint import arb, ctx, fmpq

from ..curve import RationalBezier
from ..errors import CurveTypeError, InvalidCurveError
from ..kernel.balls import exact, pow_ball, sqrt_nonnegative
from ..kernel.decimals import decimal_string
from ..kernel.numbers import exact_root, fmpq_to_fraction, short_repr, to_fmpq
from .drawing import Drawing, PathCurve

DEFAULT_TOLERANCE = fmpq(1, 2 ** 40)

_NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_COMMA_WSP = re.compile(r"(?:[ \t\r\n\f]+,?[ \t\r\n\f]*|,[ \t\r\n\f]*)")
_WSP = re.compile(r"[ \t\r\n\f]*")
_ARITY = {"M": 2, "L": 2, "H": 1, "V": 1, "C": 6, "S": 4, "Q": 4, "T": 2, "A": 7, "Z": 0}
_UNITS = {"": fmpq(1), "px": fmpq(1), "in": fmpq(96), "cm": fmpq(4800, 127), "mm": fmpq(480, 127),
          "q": fmpq(120, 127), "pt": fmpq(4, 3), "pc": fmpq(16)}
_GROUPS = {"svg", "g", "a", "switch"}
_SHAPES = {"path", "line", "polyline", "polygon", "rect", "circle", "ellipse"}
_HIDDEN = {"defs", "symbol", "clipPath", "mask", "marker", "pattern", "linearGradient", "radialGradient", "filter",
           "style", "script", "title", "desc", "metadata"}
_MAX_USE_DEPTH = 32


def read_svg(source, *, tolerance=DEFAULT_TOLERANCE) -> Drawing:
    """Every path and shape of an SVG file as a :class:`Drawing` of exact rational Bezier curves.

    ``source``: a file name, the file's bytes, or a binary file object. ``path`` numbers the shape elements in
    document order, ``subpath`` the subpaths within one, ``segment`` the segments within one (an arc gives one
    segment per piece of at most 90 degrees). ``tolerance``: the largest error allowed where the data are
    irrational (see the module docstring; the error of each curve is recorded), or None to refuse any.
    Raises InvalidCurveError on malformed XML or path data (naming the element and the position)."""
    data, name = _read_bytes(source)
    tol = None if tolerance is None else to_fmpq(tolerance, "tolerance")
    if tol is not None and tol <= 0:
        raise InvalidCurveError(f"tolerance must be > 0 (or None for exact only), got {tol}")
    root = _parse_xml(data, name)
    try:
        return _Reader(root, name, tol).run()
    except InvalidCurveError as exc:
        raise type(exc)(f"{name}: {exc}") from None


# -- XML -------------------------------------------------------------------------------------------------
def _read_bytes(source) -> tuple[bytes, str]:
    if isinstance(source, (bytes, bytearray)):
        return bytes(source), "<svg>"
    if hasattr(source, "read"):
        data = source.read()
        if isinstance(data, str):
            data = data.encode()
        return data, getattr(source, "name", "<svg>")
    if isinstance(source, bool) or not isinstance(source, (str, os.PathLike)):
        raise CurveTypeError(f"read_svg needs a file name, bytes or a binary file, got {type(source).__name__} "
                             f"{short_repr(source)}")
    try:
        with open(source, "rb") as fh:
            return fh.read(), str(source)
    except OSError as exc:
        raise InvalidCurveError(f"cannot read {source}: {exc.strerror or exc}") from None


def _parse_xml(data: bytes, name: str):
    try:
        from defusedxml import ElementTree as ET
        from defusedxml import DefusedXmlException
    except ImportError:  # pragma: no cover - defusedxml is a dependency
        import xml.etree.ElementTree as ET

        DefusedXmlException = ()
    try:
        root = ET.fromstring(data)
    except DefusedXmlException as exc:
        raise InvalidCurveError(f"{name}: refused unsafe XML ({exc})") from None
    except ET.ParseError as exc:
        raise InvalidCurveError(f"{name}: not valid XML ({exc})") from None
    if _tag(root) != "svg":
        raise InvalidCurveError(f"{name}: the root element is <{_tag(root)}>, not <svg>")
    return root


def _tag(el) -> str:
    tag = el.tag if isinstance(el.tag, str) else ""
    return tag.rsplit("}", 1)[-1]


def _attr(el, key: str, default=None):
    for k, v in el.attrib.items():
        if k == key or k.rsplit("}", 1)[-1] == key:
            return v
    return default


def _style(el, key: str):
    style = el.attrib.get("style", "")
    for decl in style.split(";"):
        if ":" in decl:
            k, v = decl.split(":", 1)
            if k.strip() == key:
                return v.strip()
    return el.attrib.get(key)


# -- numbers and lengths --------------------------------------------------------------------------------------
def number(text: str, what: str) -> fmpq:
    """An SVG number as an exact rational (the literal decimal: "12.34" is 1234/100)."""
    t = text.strip()
    if _NUMBER.fullmatch(t) is None:
        raise InvalidCurveError(f"{what}: {t!r} is not an SVG number")
    return to_fmpq(t, what)


def length(text, what: str, default=None) -> fmpq | None:
    """An SVG length (a number with an optional absolute unit) in user units, exactly."""
    if text is None:
        return default
    t = text.strip()
    m = _NUMBER.match(t)
    if m is None:
        raise InvalidCurveError(f"{what}: {t!r} is not a length")
    unit = t[m.end():].strip().lower()
    if unit not in _UNITS:
        raise InvalidCurveError(f"{what}: unit {unit!r} of {t!r} is not supported (relative units such as %, "
                                "em, ex need a layout)")
    return to_fmpq(m.group(), what) * _UNITS[unit]


def _numbers(text: str, what: str) -> list[fmpq]:
    out, pos = [], _WSP.match(text, 0).end()
    while pos < len(text):
        m = _NUMBER.match(text, pos)
        if m is None:
            raise InvalidCurveError(f"{what}: bad number list at character {pos}: {text[pos:pos + 12]!r}")
        out.append(to_fmpq(m.group(), what))
        pos = m.end()
        sep = _COMMA_WSP.match(text, pos)
        if sep is not None:
            pos = sep.end()
    return out


# -- affine maps: entries exact (fmpq) where they can be, else Arb balls -----------------------------------------
class Affine:
    """x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)); entries fmpq or arb."""

    __slots__ = ("m",)

    def __init__(self, a=1, b=0, c=0, d=1, e=0, f=0):
        self.m = tuple(x if isinstance(x, arb) else fmpq(x) for x in (a, b, c, d, e, f))

    @property
    def exact(self) -> bool:
        return all(isinstance(x, fmpq) for x in self.m)

    def __matmul__(self, o: "Affine") -> "Affine":
        a, b, c, d, e, f = self.m
        A, B, C, D, E, F = o.m
        return Affine(a * A + c * B, b * A + d * B, a * C + c * D, b * C + d * D, a * E + c * F + e, b * E + d * F + f)

    def apply(self, p):
        a, b, c, d, e, f = self.m
        return (a * p[0] + c * p[1] + e, b * p[0] + d * p[1] + f)

    def norm(self) -> fmpq:
        """An upper bound of the operator norm of the linear part (its Frobenius norm, rounded up)."""
        a, b, c, d = (arb(x) for x in self.m[:4])
        return _upper(sqrt_nonnegative(a * a + b * b + c * c + d * d))


def _cos_sin_degrees(angle: fmpq):
    """(cos, sin) of an angle in degrees: exact for multiples of 90, Arb balls otherwise."""
    turns = angle / 90
    if turns.q == 1:
        return ((1, 0), (0, 1), (-1, 0), (0, -1))[int(turns.p) % 4]
    return arb.sin_cos_pi_fmpq(angle / 180)[::-1]


def _tan_degrees(angle: fmpq, what: str):
    r = angle / 45
    if r.q == 1:
        k = int(r.p) % 4
        if k == 2:
            raise InvalidCurveError(f"{what}: tan({angle} degrees) is infinite")
        return (0, 1, None, -1)[k]
    s, c = arb.sin_cos_pi_fmpq(angle / 180)
    return s / c


_TRANSFORM = re.compile(r"\s*(matrix|translate|scale|rotate|skewX|skewY)\s*\(([^()]*)\)\s*,?")


def parse_transform(text: str, what: str = "transform") -> Affine:
    """An SVG transform list as an :class:`Affine` (composed left to right, as SVG applies them)."""
    out = Affine()
    pos = 0
    text = text.strip()
    while pos < len(text):
        m = _TRANSFORM.match(text, pos)
        if m is None:
            raise InvalidCurveError(f"{what}: cannot parse {text[pos:pos + 30]!r}")
        kind, args = m.group(1), _numbers(m.group(2), f"{what} {m.group(1)}")
        out = out @ _one_transform(kind, args, what)
        pos = m.end()
    return out


def _one_transform(kind: str, v: list, what: str) -> Affine:
    counts = {"matrix": (6,), "translate": (1, 2), "scale": (1, 2), "rotate": (1, 3), "skewX": (1,), "skewY": (1,)}
    if len(v) not in counts[kind]:
        raise InvalidCurveError(f"{what}: {kind} takes {' or '.join(map(str, counts[kind]))} numbers, got {len(v)}")
    if kind == "matrix":
        return Affine(*v)
    if kind == "translate":
        return Affine(1, 0, 0, 1, v[0], v[1] if len(v) > 1 else 0)
    if kind == "scale":
        return Affine(v[0], 0, 0, v[1] if len(v) > 1 else v[0], 0, 0)
    if kind == "rotate":
        c, s = _cos_sin_degrees(v[0])
        rot = Affine(c, s, -s, c, 0, 0)
        if len(v) == 3:
            return Affine(1, 0, 0, 1, v[1], v[2]) @ rot @ Affine(1, 0, 0, 1, -v[1], -v[2])
        return rot
    t = _tan_degrees(v[0], what)
    return Affine(1, 0, t, 1, 0, 0) if kind == "skewX" else Affine(1, t, 0, 1, 0, 0)


# -- rounding balls to rationals -----------------------------------------------------------------------------
def _upper(x: arb) -> fmpq:
    """A rational >= every point of the ball ``x``."""
    return exact(x.upper())


def _round(x, grid: fmpq) -> fmpq:
    """The grid point nearest the midpoint of ``x`` (fmpq values are returned as they are)."""
    if isinstance(x, fmpq):
        return x
    m = exact(x.mid())
    k = m / grid
    return fmpq(int((k.p * 2 + k.q) // (2 * k.q))) * grid


def _distance_bound(q, ball) -> fmpq:
    """An upper bound of |q - y| for every y in the box of balls ``ball`` (exact points give 0)."""
    if all(isinstance(b, fmpq) for b in ball):
        return fmpq(0) if tuple(q) == tuple(ball) else _upper(_dist(q, ball))
    return _upper(_dist(q, ball))


def _dist(q, ball) -> arb:
    return sqrt_nonnegative(sum((pow_ball(arb(a) - arb(b), 2) for a, b in zip(q, ball)), arb(0)))


# -- segments before the transform ------------------------------------------------------------------------
class _Seg:
    """A segment in the element's local coordinates: exact control points, weights, error bound."""

    __slots__ = ("points", "weights", "error")

    def __init__(self, points, weights=None, error=fmpq(0)):
        self.points, self.weights, self.error = points, weights, error


class _Path:
    """Builds the segments of one element, subpath by subpath; arcs as rational quadratics."""

    def __init__(self, tol: fmpq | None, what: str):
        self.subpaths: list[tuple[list, bool]] = []  # (segments, closed)
        self.tol, self.what = tol, what
        self.cur = self.start = None
        self.dropped: list[str] = []
        self.count = 0

    def move(self, p):
        self._end_subpath(False)
        self.cur = self.start = p

    def _end_subpath(self, closed: bool):
        if self.subpaths and self.subpaths[-1][1] is None:
            segs = self.subpaths[-1][0]
            self.subpaths[-1] = (segs, closed)

    def _add(self, seg: _Seg):
        if not self.subpaths or self.subpaths[-1][1] is not None:
            self.subpaths.append(([], None))
        index = self.count
        self.count += 1
        if all(p == seg.points[0] for p in seg.points):
            self.dropped.append(f"{self.what} segment {index}: zero length (a point), no curve")
        else:
            self.subpaths[-1][0].append((index, seg))
        self.cur = seg.points[-1]

    def line(self, p):
        self._add(_Seg([self.cur, p]))

    def quad(self, c, p):
        self._add(_Seg([self.cur, c, p]))

    def cubic(self, c1, c2, p):
        self._add(_Seg([self.cur, c1, c2, p]))

    def close(self):
        if self.cur is None:
            return
        if self.cur != self.start:
            self.line(self.start)
        elif not self.subpaths or self.subpaths[-1][1] is not None:
            self.subpaths.append(([], None))
        self._end_subpath(True)
        self.cur = self.start

    def finish(self):
        self._end_subpath(False)
        return [(segs, bool(closed)) for segs, closed in self.subpaths if segs]

    def arc(self, rx, ry, phi, large: bool, sweep: bool, p):
        p1 = self.cur
        if p1 == p:
            self.dropped.append(f"{self.what}: an arc whose endpoints coincide (SVG draws nothing)")
            return
        rx, ry = abs(rx), abs(ry)
        if rx == 0 or ry == 0:
            self.line(p)
            return
        for seg in arc_pieces(p1, p, rx, ry, phi, large, sweep, self.tol, self.what):
            self._add(seg)


def _sqrt(x):
    """sqrt(x) for x >= 0: an exact fmpq when x is a rational square, else a ball."""
    if isinstance(x, fmpq):
        r = exact_root(x, 2)
        if r is not None:
            return r
    return sqrt_nonnegative(arb(x))


def arc_pieces(p1, p2, rx: fmpq, ry: fmpq, phi: fmpq, large: bool, sweep: bool, tol, what: str) -> list[_Seg]:
    """The SVG arc from p1 to p2 as rational quadratic pieces of at most 90 degrees (module docstring)."""
    cos, sin = _cos_sin_degrees(phi)
    cos, sin = (fmpq(x) if isinstance(x, int) else x for x in (cos, sin))
    hx, hy = (p1[0] - p2[0]) / 2, (p1[1] - p2[1]) / 2
    x1, y1 = cos * hx + sin * hy, -sin * hx + cos * hy  # F.6.5.1
    lam = x1 * x1 / (rx * rx) + y1 * y1 / (ry * ry)
    exact = isinstance(lam, fmpq)
    if exact and lam >= 1 or not exact and lam > 1:  # radii too small: scaled up, centre at the midpoint
        k = _sqrt(lam)
        rx, ry = rx * k, ry * k
        cx1 = cy1 = fmpq(0)
    elif exact or lam < 1:
        num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1
        co = _sqrt(num / (rx * rx * y1 * y1 + ry * ry * x1 * x1))
        if large == sweep:
            co = -co
        cx1, cy1 = co * rx * y1 / ry, -co * ry * x1 / rx
    else:  # lam straddles 1 (irrational data): the true values of both branches of F.6.6 lie in these balls
        num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1
        co = _sqrt(num / (rx * rx * y1 * y1 + ry * ry * x1 * x1))
        co = co.union(-co)
        k = sqrt_nonnegative(arb(lam).max(arb(1)).union(arb(1)))
        cx1, cy1 = co * rx * y1 / ry, -co * ry * x1 / rx
        rx, ry = rx * k, ry * k
    centre = (cos * cx1 - sin * cy1 + (p1[0] + p2[0]) / 2, sin * cx1 + cos * cy1 + (p1[1] + p2[1]) / 2)
    u1 = ((x1 - cx1) / rx, (y1 - cy1) / ry)
    u2 = ((-x1 - cx1) / rx, (-y1 - cy1) / ry)
    flip = 1 if sweep else -1  # sweep-flag 0: reflect the unit circle, so the arc always runs counter-clockwise
    a1 = (u1[0], flip * u1[1])
    b = (u2[0], flip * u2[1])
    v2 = (a1[0] * b[0] + a1[1] * b[1], a1[0] * b[1] - a1[1] * b[0])  # conj(a1) * b: the end, start rotated to 1

    def to_local(z):  # unit circle (start at 1) -> the element's coordinates
        w = (a1[0] * z[0] - a1[1] * z[1], a1[1] * z[0] + a1[0] * z[1])
        w = (rx * w[0], ry * flip * w[1])
        return (centre[0] + cos * w[0] - sin * w[1], centre[1] + sin * w[0] + cos * w[1])

    exact = all(isinstance(x, fmpq) for x in (*centre, rx, ry, cos, sin, *v2))
    if not exact and tol is None:
        raise InvalidCurveError(f"{what}: this arc has irrational data (rotation {phi} degrees, or an irrational "
                                "centre or radius scaling) and exact reading was asked (tolerance=None)")
    fl = (float(arb(v2[0]).mid()), float(arb(v2[1]).mid()))
    delta = math.atan2(fl[1], fl[0]) % (2 * math.pi) or 2 * math.pi
    pieces = max(1, math.ceil(delta / (math.pi / 2) - 1e-9))
    if exact:
        end, cover = v2, fmpq(0)
    else:  # the true end v2 is irrational: end at a rational point near it; the arc between costs `cover`
        end = _unit_point_near(v2)
        rmax = _upper(arb(rx).max(arb(ry)))
        cover = rmax * fmpq(16, 10) * _upper(_dist(end, v2))  # arc length <= (pi/2) chord, pi/2 < 1.6
    while True:
        zs = [(fmpq(1), fmpq(0))] + [_unit_point(delta * k / pieces) for k in range(1, pieces)] + [end]
        if all(_dot(a, c) >= 0 and _cross(a, c) > 0 for a, c in zip(zs, zs[1:])):
            break
        pieces += 1  # a piece came out above 90 degrees: split finer
    grid = None
    if not exact:
        grid = _grid(tol / 2)
    segs = []
    for k, (a, c) in enumerate(zip(zs, zs[1:])):
        dot = _dot(a, c)
        t = ((a[0] + c[0]) / (1 + dot), (a[1] + c[1]) / (1 + dot))
        weights = [(1 + dot) / 2, (1 + dot) / 2, fmpq(1)]
        ctrl = [to_local(a), to_local(t), to_local(c)]
        if exact:
            segs.append(_Seg(ctrl, weights))
            continue
        q = [tuple(_round(x, grid) for x in pt) for pt in ctrl]
        if k == 0:
            q[0] = p1
        if k == len(zs) - 2:
            q[-1] = p2
        err = max(_distance_bound(qi, ci) for qi, ci in zip(q, ctrl))
        if k == len(zs) - 2:
            err += cover
        segs.append(_Seg(q, weights, err))
    if exact:
        assert segs[0].points[0] == tuple(p1) and segs[-1].points[-1] == tuple(p2), "exact arc endpoints"
    return segs


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def _cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def _grid(step: fmpq) -> fmpq:
    """The largest power of 2 that is <= step."""
    k = 0
    g = fmpq(1)
    while g > step:
        g /= 2
        k += 1
    while g * 2 <= step:
        g *= 2
    return g


def _unit_point(angle: float) -> tuple[fmpq, fmpq]:
    """A rational point of the unit circle near the angle: i^q ((1 - m^2), 2m) / (1 + m^2), m near tan(r/2)."""
    q = round(angle / (math.pi / 2))
    m = Fraction(math.tan((angle - q * math.pi / 2) / 2)).limit_denominator(1 << 12)
    return _turn(_stereo(fmpq(m.numerator, m.denominator)), q)


def _stereo(m: fmpq):
    return ((1 - m * m) / (1 + m * m), 2 * m / (1 + m * m))


def _turn(z, q: int):
    for _ in range(q % 4):
        z = (-z[1], z[0])
    return z


def _unit_point_near(v):
    """A rational point of the unit circle close to the ball point ``v`` (on the circle): m = y / (1 + x) after
    a quarter turn that puts v within 45 degrees of 1."""
    ang = math.atan2(float(arb(v[1]).mid()), float(arb(v[0]).mid()))
    q = round(ang / (math.pi / 2))
    w = _turn(v, -q % 4)
    m = arb(w[1]) / (1 + arb(w[0]))
    return _turn(_stereo(exact(m.mid())), q)


# -- path data ---------------------------------------------------------------------------------------------
def parse_path(d: str, builder: _Path) -> None:
    """Feed SVG path data to ``builder`` (absolute coordinates, exact); InvalidCurveError with the position."""
    pos, n = _WSP.match(d, 0).end(), len(d)
    cmd = None
    prev_ctrl = None  # (kind, point): the last control point of a C/S or Q/T, for the reflections of S and T
    what = builder.what

    def fail(msg):
        raise InvalidCurveError(f"{what}: path data at character {pos}: {msg} (near {d[max(0, pos - 8):pos + 8]!r})")

    def num():
        nonlocal pos
        m = _NUMBER.match(d, pos)
        if m is None:
            fail("a number was expected")
        pos = m.end()
        sep = _COMMA_WSP.match(d, pos)
        if sep is not None:
            pos = sep.end()
        return to_fmpq(m.group(), "path number")

    def flag():
        nonlocal pos
        if pos >= n or d[pos] not in "01":
            fail("an arc flag (0 or 1) was expected")
        value = d[pos] == "1"
        pos += 1
        sep = _COMMA_WSP.match(d, pos)
        if sep is not None:
            pos = sep.end()
        return value

    while pos < n:
        ch = d[pos]
        if ch.upper() in _ARITY:
            cmd = ch
            pos = _WSP.match(d, pos + 1).end()
            repeat = False
        elif cmd is None:
            fail("path data must start with a moveto (M or m)")
        else:
            if cmd in "Zz":
                fail("numbers after a closepath")
            repeat = True
        up = cmd.upper()
        if builder.cur is None and up != "M":
            fail(f"{cmd!r} before any moveto")
        if up == "Z":
            builder.close()
            prev_ctrl = None
            continue
        rel = cmd.islower()
        base = builder.cur if rel and builder.cur is not None else (fmpq(0), fmpq(0))

        def pt(x, y):
            return (base[0] + x, base[1] + y) if rel else (x, y)

        if up == "M":
            p = pt(num(), num())
            if repeat:
                builder.line(p)
            else:
                builder.move(p)
            cmd = "l" if rel else "L"  # further pairs are linetos
            prev_ctrl = None
        elif up == "L":
            builder.line(pt(num(), num()))
            prev_ctrl = None
        elif up == "H":
            x = num()
            builder.line((base[0] + x if rel else x, builder.cur[1]))
            prev_ctrl = None
        elif up == "V":
            y = num()
            builder.line((builder.cur[0], base[1] + y if rel else y))
            prev_ctrl = None
        elif up == "C":
            c1, c2, p = pt(num(), num()), pt(num(), num()), pt(num(), num())
            builder.cubic(c1, c2, p)
            prev_ctrl = ("C", c2)
        elif up == "S":
            c2, p = pt(num(), num()), pt(num(), num())
            c1 = _reflect(prev_ctrl, "C", builder.cur)
            builder.cubic(c1, c2, p)
            prev_ctrl = ("C", c2)
        elif up == "Q":
            c, p = pt(num(), num()), pt(num(), num())
            builder.quad(c, p)
            prev_ctrl = ("Q", c)
        elif up == "T":
            p = pt(num(), num())
            c = _reflect(prev_ctrl, "Q", builder.cur)
            builder.quad(c, p)
            prev_ctrl = ("Q", c)
        elif up == "A":
            rx, ry, phi = num(), num(), num()
            large, sweep = flag(), flag()
            p = pt(num(), num())
            builder.arc(rx, ry, phi, large, sweep, p)
            prev_ctrl = None


def _reflect(prev, kind: str, cur):
    if prev is None or prev[0] != kind:
        return cur
    return (2 * cur[0] - prev[1][0], 2 * cur[1] - prev[1][1])


# -- the document ----------------------------------------------------------------------------------------------
class _Reader:
    def __init__(self, root, name: str, tol):
        self.root, self.name, self.tol = root, name, tol
        self.items: list[PathCurve] = []
        self.dropped: list[str] = []
        self.ids = {}
        for el in root.iter():
            i = el.attrib.get("id")
            if i is not None:
                self.ids.setdefault(i, el)
        self.path_index = 0

    def run(self) -> Drawing:
        prec = 128 if self.tol is None else max(128, 2 * int(self.tol.q).bit_length() + 96)
        with ctx.workprec(prec):
            stack = [(self.root, Affine(), ())]
            while stack:  # depth-first, document order, no recursion (deep nesting is fine)
                el, ctm, uses = stack.pop()
                children = self._visit(el, ctm, uses)
                stack.extend(reversed(children))
        return Drawing(self.items, self.name, self.dropped)

    def _visit(self, el, ctm: Affine, uses):
        tag = _tag(el)
        label = f"<{tag}{' id=' + repr(el.attrib['id']) if 'id' in el.attrib else ''}>"
        if tag in _HIDDEN or not tag:
            return []
        if (_style(el, "display") or "").strip() == "none":
            self.dropped.append(f"{label}: display none, not read")
            return []
        t = _attr(el, "transform")
        if t is not None:
            ctm = ctm @ parse_transform(t, f"{label} transform")
        if tag in _GROUPS:
            if tag == "svg" and el is not self.root:
                if _attr(el, "viewBox") is not None:
                    raise InvalidCurveError(f"{label}: a nested <svg> with a viewBox is not supported")
                ctm = ctm @ Affine(1, 0, 0, 1, length(_attr(el, "x"), "x", fmpq(0)), length(_attr(el, "y"), "y", fmpq(0)))
            return [(child, ctm, uses) for child in el]
        if tag == "use":
            return self._use(el, ctm, uses, label)
        if tag in _SHAPES:
            self._shape(el, tag, ctm, label)
            return []
        self.dropped.append(f"{label}: not geometry certify reads, skipped")
        return []

    def _use(self, el, ctm, uses, label):
        href = _attr(el, "href")
        if not href or not href.startswith("#") or href[1:] not in self.ids:
            raise InvalidCurveError(f"{label}: href {href!r} does not name an element of this file")
        if href in uses or len(uses) >= _MAX_USE_DEPTH:
            raise InvalidCurveError(f"{label}: <use> references form a cycle (or nest deeper than {_MAX_USE_DEPTH})")
        x, y = length(_attr(el, "x"), "x", fmpq(0)), length(_attr(el, "y"), "y", fmpq(0))
        ctm = ctm @ Affine(1, 0, 0, 1, x, y)
        target = self.ids[href[1:]]
        if _tag(target) == "symbol":
            return [(child, ctm, uses + (href,)) for child in target]
        return [(_Unhidden(target), ctm, uses + (href,))]

    def _shape(self, el, tag, ctm, label):
        el = el.el if isinstance(el, _Unhidden) else el
        index = self.path_index
        self.path_index += 1
        what = f"path {index} {label}"
        local_tol = None
        if self.tol is not None:
            local_tol = self.tol / 2 / max(fmpq(1), ctm.norm())
        b = _Path(local_tol, what)
        L = lambda key, default=None: length(_attr(el, key), f"{label} {key}", default)  # noqa: E731
        if tag == "path":
            parse_path(_attr(el, "d", ""), b)
        elif tag == "line":
            b.move((L("x1", fmpq(0)), L("y1", fmpq(0))))
            b.line((L("x2", fmpq(0)), L("y2", fmpq(0))))
        elif tag in ("polyline", "polygon"):
            v = _numbers(_attr(el, "points", ""), f"{label} points")
            if len(v) % 2:
                raise InvalidCurveError(f"{label}: 'points' has an odd count of numbers ({len(v)})")
            pts = list(zip(v[::2], v[1::2]))
            if pts:
                b.move(pts[0])
                for p in pts[1:]:
                    b.line(p)
                if tag == "polygon":
                    b.close()
        elif tag == "rect":
            self._rect(b, L, label)
        elif tag in ("circle", "ellipse"):
            cx, cy = L("cx", fmpq(0)), L("cy", fmpq(0))
            rx = L("r", fmpq(0)) if tag == "circle" else L("rx", fmpq(0))
            ry = rx if tag == "circle" else L("ry", fmpq(0))
            if rx < 0 or ry < 0:
                raise InvalidCurveError(f"{label}: a negative radius")
            if rx > 0 and ry > 0:
                b.move((cx + rx, cy))
                for p in ((cx, cy + ry), (cx - rx, cy), (cx, cy - ry), (cx + rx, cy)):
                    b.arc(rx, ry, fmpq(0), False, True, p)
                b.close()
        self.dropped.extend(b.dropped)
        self._emit(b.finish(), ctm, index, el)

    def _rect(self, b: _Path, L, label):
        x, y, w, h = L("x", fmpq(0)), L("y", fmpq(0)), L("width", fmpq(0)), L("height", fmpq(0))
        if w < 0 or h < 0:
            raise InvalidCurveError(f"{label}: a negative width or height")
        if w == 0 or h == 0:
            return
        rx, ry = L("rx"), L("ry")
        if rx is None:
            rx = ry
        if ry is None:
            ry = rx
        rx, ry = min(abs(rx or fmpq(0)), w / 2), min(abs(ry or fmpq(0)), h / 2)
        if rx == 0 or ry == 0:
            b.move((x, y))
            for p in ((x + w, y), (x + w, y + h), (x, y + h)):
                b.line(p)
            b.close()
            return
        b.move((x + rx, y))
        b.line((x + w - rx, y))
        b.arc(rx, ry, fmpq(0), False, True, (x + w, y + ry))
        b.line((x + w, y + h - ry))
        b.arc(rx, ry, fmpq(0), False, True, (x + w - rx, y + h))
        b.line((x + rx, y + h))
        b.arc(rx, ry, fmpq(0), False, True, (x, y + h - ry))
        b.line((x, y + ry))
        b.arc(rx, ry, fmpq(0), False, True, (x + rx, y))
        b.close()

    def _emit(self, subpaths, ctm: Affine, index: int, el):
        name = el.attrib.get("id", "")
        exact_map = ctm.exact
        if not exact_map and self.tol is None:
            raise InvalidCurveError(f"path {index}: its transform has irrational entries (a rotation or skew by an "
                                    "angle whose cosine or tangent is irrational) and exact reading was asked "
                                    "(tolerance=None)")
        norm = ctm.norm() if any(s.error for segs, _ in subpaths for _, s in segs) else fmpq(0)
        grid = None if exact_map else _grid(self.tol / 2)
        for sub, (segs, closed) in enumerate(subpaths):
            for seg_index, seg in segs:
                err = norm * seg.error
                pts = []
                for p in seg.points:
                    img = ctm.apply(p)
                    if exact_map:
                        pts.append(img)
                    else:
                        q = (_round(img[0], grid), _round(img[1], grid))
                        err_p = _distance_bound(q, img)
                        pts.append(q)
                        err = max(err, norm * seg.error + err_p)
                try:
                    curve = RationalBezier(pts, seg.weights)
                except InvalidCurveError as exc:  # pragma: no cover - the builder makes valid data
                    raise InvalidCurveError(f"path {index} segment {seg_index}: {exc}") from None
                if all(p == pts[0] for p in pts):
                    self.dropped.append(f"path {index} segment {seg_index}: a point after the transform, no curve")
                    continue
                self.items.append(PathCurve(curve, path=index, segment=seg_index, subpath=sub, closed=closed,
                                            error=_nice_upper(err), element=index, name=name))


class _Unhidden:
    """A <use> target read as a shape even when it sits inside <defs>."""

    def __init__(self, el):
        self.el = el
        self.tag = el.tag
        self.attrib = el.attrib

    def __iter__(self):
        return iter(self.el)


def _nice_upper(x: fmpq) -> fmpq:
    """``x`` rounded up to 3 significant binary-decimal digits (a short number for an error bound)."""
    if x == 0:
        return x
    return to_fmpq(decimal_string(fmpq_to_fraction(x), 3, up=True))
