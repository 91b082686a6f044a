"""Flatness criteria: is a piece within eps of its segment? Certified, with Arb.

**Why the test is sound.** A height bound of the paper bounds the distance of the piece from the chord
*line* P0Pn (eq (3)). The polyline needs the distance to the *segment* [A, B]. Write a point X of the
piece as A + s v + y with y perpendicular to v = B - A. If |y| <= h and 0 <= s <= 1 then A + s v lies on
the segment, so dist(X, [A, B]) <= h (ledger ``flatten.segment.in_range``). The projection parameter of
the piece, s(t) = sum B_j w_j s_j / sum B_j w_j, is a convex combination of the s_j of the control points
(positive weights; ledger ``flatten.hull.projection``), so if every control point projects into [0, 1]
the whole piece does. Otherwise let o >= |v| max(0, -s_j, s_j - 1) over the control points: every point
of the piece projects within o of the segment, and dist(X, [A, B])^2 <= h^2 + o^2 (ledger
``flatten.segment.overshoot``). A piece is accepted when h^2 + o^2 <= eps^2, every quantity an Arb ball.

A piece whose chord is a point (A = B, e.g. a whole closed curve) has no chord line: there every bound
criterion uses the convex hull radius max_j |Q_j - A| instead, which bounds the distance to the point A.

Criteria (names as in :mod:`certify.bounds`): ``lane_riesenfeld`` (2), ``wang_xu`` (5), ``eq7`` (7, equal
weights), ``eq12`` ... ``eq18`` (Theorems 2-4; (15) where m <= 7/3, (16) where m > 1/3, ledger
``split.16_all``), ``zhang_wang`` (the smallest of (12)-(18) for the degree), ``general_n``, ``optimal``
(max of the right side of (11), certified by a Bernstein sign certificate of sum B_j w_j (d_j - eps) <= 0
instead of a branch-and-bound maximisation), ``best`` (the smallest of all of them: the closed forms,
then ``optimal``), and ``true`` (the certified distance itself, :mod:`.deviation`).
"""
from __future__ import annotations

from flint import arb, fmpq

from ..bounds.registry import BY_NAME, CLOSED_FORMS, PAPER_BOUNDS, PROVED_RULE, criteria_names, evaluate, smallest
from ..curve import RationalBezier
from ..errors import InvalidCurveError
from ..kernel.balls import exact
from ..kernel.bernstein import nonpositive
from .deviation import HALF, within
from .frame import Frame

CRITERIA = criteria_names(every_curve_only=False) + ("true",)
PAPER = CRITERIA[:CRITERIA.index("zhang_wang") + 1]  # the paper's bounds (2), (5), (7), (12)-(18), zhang_wang


def check_criterion(name, curve: RationalBezier) -> str:
    """The criterion name, validated for this curve up front: InvalidCurveError if it is unknown or can
    never apply (wrong degree; eq7 with unequal weights). Degree 1 needs no criterion (a segment is its
    own polyline), so any known name is accepted for it."""
    if not isinstance(name, str) or name not in CRITERIA:
        raise InvalidCurveError(f"unknown criterion {name!r}; known: {', '.join(CRITERIA)}")
    n = curve.degree
    if n == 1:
        return name
    lo, hi = BY_NAME[name].degree if name in BY_NAME else (None, None)
    if lo is not None and lo == hi and n != lo:
        raise InvalidCurveError(f"criterion {name} applies to degree {lo} curves only; this curve "
                                f"has degree {n}")
    if name == "zhang_wang" and not 2 <= n <= 4:
        raise InvalidCurveError(f"criterion zhang_wang ((12)-(18)) applies to degrees 2-4; this curve has "
                                f"degree {n} (use general_n, optimal or best)")
    if name in BY_NAME and BY_NAME[name].equal_weights and not curve.is_polynomial:
        raise InvalidCurveError("criterion eq7 applies to polynomial curves (all weights equal) only")
    return name


def height_bound(frame: Frame, name: str) -> arb | None:
    """A ball whose upper end bounds the distance of the piece from its chord line by the closed-form
    criterion ``name`` (None when it does not apply to this piece, e.g. (15) where m > 7/3). Each bound
    applies wherever the ledger proves it: (16) for m > 1/3 (``split.16_all``)."""
    c = frame.curve_data()
    if name == "zhang_wang":
        return smallest(c, PAPER_BOUNDS, PROVED_RULE)[0]
    if name == "best":
        return best_form(frame)[0]
    if name in PAPER_BOUNDS:
        return evaluate(c, (name,), PROVED_RULE).get(name)
    if name in BY_NAME and name != "optimal":
        return BY_NAME[name].formula(c)
    raise ValueError(name)


def best_form(frame: Frame) -> tuple[arb | None, str | None]:
    """The smallest closed-form bound that applies to the piece, and its name."""
    return smallest(frame.curve_data(), CLOSED_FORMS, PROVED_RULE)


def optimal_within(frame: Frame, level: arb, hint=None, max_boxes: int = 64) -> tuple[bool | None, int]:
    """Certify max_t R(t) <= level for R the right side of (11), R = sum B_j w_j d_j / sum B_j w_j (the
    maximum is the same in the original and the standard parametrisation, which differ by a Moebius map of
    [0, 1] onto itself): the Bernstein coefficients w_j d_j - level w_j = |c_j|/|v| - level w_j must be <= 0
    on every box of a subdivision."""
    inv, w = frame.chord.inv_len, frame.w
    coeffs = []
    for j, o in enumerate(frame.offsets()):
        coeffs.append(o * inv - (level if w is None else level * w[j]))
    coeffs[0] = -level if w is None else -level * w[0]
    coeffs[-1] = -level if w is None else -level * w[-1]
    return nonpositive(coeffs, HALF, max_boxes, hint)


class Verdict:
    """The outcome of a certified test: ``ok`` (True: proved within the level; otherwise not proved),
    ``upper`` (an exact rational >= the piece's distance from its segment, when known: the bound's upper
    end, or the level a certificate proved), ``by`` (what decided), ``boxes`` (certificate boxes used)."""

    __slots__ = ("ok", "upper", "by", "boxes")

    def __init__(self, ok, upper=None, by=None, boxes=0):
        self.ok, self.upper, self.by, self.boxes = ok, upper, by, boxes


def _square(x: arb) -> arb:
    """x^2 as x * x: python-flint's x ** 2 is NaN for a ball that straddles 0."""
    return x * x


def upper_of(x: arb) -> fmpq | None:
    """The upper end of a ball as an exact rational (None when not finite)."""
    return exact(x.upper()) if x.is_finite() else None


def test(frame: Frame, name: str, level: fmpq, hint=None, budget: int | None = None) -> Verdict:
    """Is the piece within ``level`` (exact rational) of its segment, by criterion ``name``? Certified; see
    the module docstring for why. ``hint``: split points (Arb balls in (0, 1)) for the certificates of
    ``optimal``, ``best`` and ``true``; ``budget``: their box budget (default 64 / 96).

    ``best`` runs the ``optimal`` certificate first — optimal <= every closed form, all of them being
    derived from (11) — and the closed forms only when the certificate ran out of budget."""
    if frame.n == 1:
        return Verdict(True, fmpq(0), "segment")
    lev = arb(level)
    if name == "true":
        ok, boxes = within(frame, lev, hint) if budget is None else within(frame, lev, hint, budget)
        return Verdict(ok is True, level if ok else None, "true", boxes)
    if frame.chord.degenerate:
        r = frame.hull_radius()
        return Verdict(bool(r <= lev), upper_of(r), "hull_radius")
    if name in ("optimal", "best"):
        v = _optimal(frame, lev, level, hint, budget)
        if v.ok or name == "optimal" or v.boxes < 0:
            v.boxes = abs(v.boxes)
            return v
        name_boxes = v.boxes
    else:
        name_boxes = 0
    h, by = best_form(frame) if name == "best" else (height_bound(frame, name), name)
    if h is None:
        return Verdict(False, None, by, name_boxes)
    # h^2 + o^2 >= 0 exactly; a ball of o straddling 0 squares to a ball reaching below 0
    total = h if frame.in_range() else (h * h + _square(frame.overshoot())).nonnegative_part().sqrt()
    return Verdict(bool(total <= lev), upper_of(total), by, name_boxes)


def _optimal(frame: Frame, lev: arb, level: fmpq, hint, budget: int | None = None) -> Verdict:
    """The certificate of ``optimal`` at ``level``: R <= l with l^2 = level^2 - overshoot^2. A certified
    failure is marked by negative ``boxes``."""
    if frame.in_range():
        cert = lev
    else:
        over = frame.overshoot()
        rest = lev * lev - over * over
        if not rest > 0:
            return Verdict(False, None, "optimal", -1)
        cert = arb(arb(rest.lower()).sqrt().lower())
    ok, boxes = optimal_within(frame, cert, hint) if budget is None else optimal_within(frame, cert, hint, budget)
    if ok:
        return Verdict(True, level, "optimal" if boxes > 1 else "lane_riesenfeld", boxes)
    return Verdict(False, None, "optimal", -boxes if ok is False else boxes)
