"""The registry of height bounds: one record per bound, from which everything else is produced.

A :class:`Bound` names the bound (the names are contracts: keys of :func:`certify.all_bounds`, criterion
names, CLI flags and JSON keys), cites its equation and theorem, says when it applies (degree; equal
weights; a condition on m — both as the paper states it and as the ledger proves it, where the ledger proves
more), gives its formula (a function of one :class:`~certify.bounds.data.CurveData`) and the ledger claims
(``proofs/claims/*.toml``) that prove it. :data:`SMALLEST` are the two derived bounds, ``zhang_wang`` and
``best``.

Produced from it: :data:`BOUNDS` and :func:`applicable` (:mod:`certify.bounds`), the criteria lists of
:mod:`certify.intersection.criteria` and :mod:`certify.flattening.criteria`, the labels of ``certify
bound``, and the table of bounds in the README (:func:`markdown_table`). "Which bounds apply, take the
smallest" is :func:`evaluate` with :func:`least_upper` (a criterion: the candidate with the smallest upper
end) or :func:`enclose_min` (``all_bounds``: a ball containing the smallest exact value).
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

from flint import arb, fmpq

from ..kernel.balls import ball_min
from . import formulas as F
from .data import ONE_THIRD, SEVEN_THIRDS, CurveData

PAPER_RULE = "paper"  # a bound applies where the paper states it
PROVED_RULE = "proved"  # ... or wherever the ledger proves it (eq16 for m > 1/3)


@dataclass(frozen=True)
class MCondition:
    """A condition ``m OP q`` on m = min inner w_i* (``op`` one of "<=", ">=", ">"), decided exactly on
    exact data, three-valued on ball data (:meth:`CurveData.m_at_most` ...)."""

    op: str
    q: fmpq

    def decide(self, c: CurveData) -> bool | None:
        if self.op == "<=":
            return c.m_at_most(self.q)
        if self.op == ">=":
            return c.m_at_least(self.q)
        return c.m_above(self.q)

    @property
    def text(self) -> str:
        return f"m {self.op} {self.q}"


@dataclass(frozen=True)
class Bound:
    """One height bound. ``degree``: (lowest, highest) degree it applies to (highest None: any);
    ``equal_weights``: only for polynomial curves; ``m_paper``: the paper's condition on m, ``m_proved``:
    the weaker condition the ledger proves (``proved_by``), None where the same; ``formula``: the ball of
    its value on data (``optimal`` also takes ``prec``); ``ledger``: the claims proving it; ``source``:
    "paper" ((12)-(18), the paper's own theorems), "cited" (the paper's (2), (5), (7), from earlier work)
    or "beyond" (this project's); ``every_curve``: it applies to every curve of degree >= 2 (the criteria
    the intersector offers, one for all its pieces; degree 1 needs none)."""

    name: str
    equation: str
    theorem: str
    label: str
    formula: Callable
    degree: tuple
    ledger: tuple
    source: str
    summary: str
    equal_weights: bool = False
    m_paper: MCondition | None = None
    m_proved: MCondition | None = None
    proved_by: tuple = ()

    @property
    def every_curve(self) -> bool:
        return self.degree[0] <= 2 and self.degree[1] is None and not self.equal_weights and self.m_paper is None

    def applies(self, c: CurveData, rule: str = PAPER_RULE) -> bool | None:
        """Whether the bound applies to the data: True, False, or None when ball data leave the condition
        on m undecided. ``rule``: the paper's condition or the ledger's (:data:`PROVED_RULE`)."""
        lo, hi = self.degree
        if c.n < lo or (hi is not None and c.n > hi):
            return False
        if self.equal_weights and not c.polynomial:
            return False
        cond = self.m_proved if rule == PROVED_RULE and self.m_proved is not None else self.m_paper
        return True if cond is None else cond.decide(c)

    def conditions(self, rule: str = PAPER_RULE) -> str:
        """When it applies, in words (for tables)."""
        lo, hi = self.degree
        parts = [f"n = {lo}" if hi == lo else (f"n >= {lo}" if hi is None else f"{lo} <= n <= {hi}")]
        if self.equal_weights:
            parts.append("equal weights")
        cond = self.m_proved if rule == PROVED_RULE and self.m_proved is not None else self.m_paper
        if cond is not None:
            parts.append(cond.text)
        return ", ".join(parts)


@dataclass(frozen=True)
class Smallest:
    """A derived bound: the smallest of the bounds ``of`` that apply."""

    name: str
    label: str
    of: tuple
    summary: str


REGISTRY: tuple[Bound, ...] = (
    Bound("lane_riesenfeld", "(2)", "Lane-Riesenfeld (convex hull)", "(2)", F.lane_riesenfeld, (1, None),
          ("eq2",), "cited", "d = max d_i"),
    Bound("wang_xu", "(5)", "Theorem A (Wang-Xu)", "(5) Thm A", F.wang_xu, (1, None),
          ("eq5.n2", "eq5", "eq5.n4"), "cited",
          "{1 - [1 + max(w_0, w_n) max w_i / (w_0 w_n) (2^(n-1) - 1)]^-1} d"),
    Bound("eq7", "(7)", "corollary of Theorem A", "(7) corollary", F.eq7, (1, None),
          ("eq7.from5", "eq7.n2", "eq7", "eq7.n4"), "cited", "d (2^n - 2) / 2^n", equal_weights=True),
    Bound("eq12", "(12)", "Theorem 2", "(12) Thm 2", F.eq12, (2, 2), ("eq12", "eq12.original"), "paper",
          "w_1* d_1 / (1 + w_1*), exact"),
    Bound("eq13", "(13)", "Theorem 3 (a)", "(13) Thm 3a", F.eq13, (3, 3), ("eq13",), "paper",
          "3 / (1 + 3m) max w_i* d_i"),
    Bound("eq14", "(14)", "Theorem 3 (b)", "(14) Thm 3b", F.eq14, (3, 3), ("eq14",), "paper",
          "3 sqrt(S) / (sqrt 2 + 3 sqrt(S)) d, S = w_1*^2 + w_2*^2"),
    Bound("eq15", "(15)", "Theorem 3 (c) (1)", "(15) Thm 3c, m<=7/3", F.eq15, (3, 3), ("eq15",), "paper",
          "3 / (1 + 3m) sqrt(((w_1* d_1)^2 + (w_2* d_2)^2) / 2)", m_paper=MCondition("<=", SEVEN_THIRDS)),
    Bound("eq16", "(16)", "Theorem 3 (c) (2)", "(16) Thm 3c, m>=7/3", F.eq16, (3, 3), ("eq16",), "paper",
          "6 / (6m + r - 3) sqrt((r - 1) / (r + 3)) sqrt((w_1* d_1)^2 + (w_2* d_2)^2), r = sqrt(12m - 3)",
          m_paper=MCondition(">=", SEVEN_THIRDS), m_proved=MCondition(">", ONE_THIRD), proved_by=("split.16_all",)),
    Bound("eq17", "(17)", "Theorem 4", "(17) Thm 4", F.eq17, (4, 4), ("eq17",), "paper",
          "7 / (1 + 7m) max w_i* d_i"),
    Bound("eq18", "(18)", "Theorem 4", "(18) Thm 4", F.eq18, (4, 4), ("eq18",), "paper",
          "sqrt(Q) / (1 + sqrt(Q)) d, Q = 14 w_1*^2 + 21 w_2*^2 + 14 w_3*^2"),
    Bound("general_n", "-", "this project's: the pattern of (12), (13), (17)", "n>=2 pattern", F.general_n,
          (2, None), ("beyond.general_n.n2", "beyond.general_n.n3", "beyond.general_n.n4", "beyond.general_n.n5"),
          "beyond", "k / (1 + k m) max w_i* d_i, k = 2^(n-1) - 1"),
    Bound("optimal", "max of (11)", "this project's: (11) maximised by Arb branch-and-bound", "max of (11)",
          F.optimal, (1, None), ("eq11", "T1", "beyond.eq11.n2", "beyond.eq11.n4", "beyond.eq11.n5"), "beyond",
          "max_t sum B_i w_i* d_i / sum B_i w_i*"),
)

BY_NAME: dict[str, Bound] = {b.name: b for b in REGISTRY}
_NAMES = tuple(BY_NAME)
PAPER_BOUNDS = tuple(b.name for b in REGISTRY if b.source == "paper")  # (12)-(18)
PROJECT_BOUNDS = tuple(b.name for b in REGISTRY if b.source == "beyond")
#: the closed forms, in the order a criterion takes them: on equal upper ends the earlier is kept (general_n
#: is the same formula as (13) at n = 3 and (17) at n = 4, and named first)
CLOSED_FORMS = ("lane_riesenfeld", "wang_xu", "general_n", "eq7") + PAPER_BOUNDS

SMALLEST: tuple[Smallest, ...] = (
    Smallest("zhang_wang", "smallest of (12)-(18)", PAPER_BOUNDS,
             "the smallest of the paper's own bounds (12)-(18) that apply"),
    Smallest("best", "smallest", tuple(b.name for b in REGISTRY), "the smallest of every bound that applies"),
)
SMALLEST_BY_NAME = {s.name: s for s in SMALLEST}

#: the one formula that is the smallest closed form on polynomial data (w_i* = 1, m = 1), per degree: the
#: closed forms are then constants times max d_i, except (15), a constant times the root mean square of
#: (d_1, d_2). n = 2: (12) = (5) = (7) = general_n = d_1/2; n = 3: (15) <= (13) = (14) = (7) = (5) =
#: general_n = 3/4 max d_i (m = 1 <= 7/3, so (15) applies); n = 4: (17) = (7) = (5) = general_n = 7/8 max
#: d_i < (18) (sqrt 70/(1+sqrt 70) = 0.893...); n >= 5: (7) = (5) = general_n; (2) is max d_i.
POLYNOMIAL_SMALLEST = {2: "eq12", 3: "eq15", 4: "eq17"}


def record(name: str) -> Bound:
    return BY_NAME[name]


@lru_cache(maxsize=None)
def _plan(names: tuple, n: int, polynomial: bool, rule: str) -> tuple:
    """(name, formula, condition on m or None) for the bounds among ``names`` that apply to degree-n data
    (``polynomial``: equal weights) but for a condition on m."""
    out = []
    for name in names:
        b = BY_NAME[name]
        lo, hi = b.degree
        if n < lo or (hi is not None and n > hi) or (b.equal_weights and not polynomial):
            continue
        cond = b.m_proved if rule == PROVED_RULE and b.m_proved is not None else b.m_paper
        out.append((name, b.formula, cond))
    return tuple(out)


def _candidates(c: CurveData, names, rule: str):
    for name, formula, cond in _plan(names, c.n, c.polynomial, rule):
        if cond is None or cond.decide(c) is True:
            yield name, formula


def applicable(c: CurveData, rule: str = PAPER_RULE) -> list[str]:
    """Names of the bounds that certainly apply to the data, in registry order (on exact data: by degree;
    eq7 only for equal weights; eq15 when m <= 7/3 and eq16 when m >= 7/3, decided exactly, both at
    m = 7/3)."""
    return [name for name, _ in _candidates(c, _NAMES, rule)]


def evaluate(c: CurveData, names, rule: str = PAPER_RULE, prec: int = 128) -> dict[str, arb]:
    """{name: ball} of the bounds among ``names`` that certainly apply to the data, in the order of
    ``names`` (``prec``: the precision of ``optimal``'s branch-and-bound)."""
    return {name: formula(c, prec) if name == "optimal" else formula(c) for name, formula in _candidates(c, names, rule)}


def least_upper(values: dict) -> tuple[arb | None, str | None]:
    """The finite ball with the smallest upper end and its name (the first of equal ones): each value
    bounds the height, so its upper end is the best bound of them. (None, None) when none is finite."""
    best = name = None
    for k, v in values.items():
        if v.is_finite() and (best is None or v.upper() < best.upper()):
            best, name = v, k
    return best, name


def enclose_min(values) -> arb | None:
    """A ball containing the smallest of the exact values the balls ``values`` contain (None if empty)."""
    values = list(values)
    return ball_min(values) if values else None


def smallest(c: CurveData, names, rule: str = PAPER_RULE, polynomial_shortcut: bool = False
             ) -> tuple[arb | None, str | None]:
    """The smallest (by upper end, as :func:`least_upper`) of the closed-form bounds among ``names`` (a tuple)
    that apply to the data, and its name. ``polynomial_shortcut``: on polynomial data take the one formula :data:`POLYNOMIAL_SMALLEST`
    proves smallest (eq7 for n >= 5) when it is among ``names``, without evaluating the others."""
    if polynomial_shortcut and c.polynomial:
        name = POLYNOMIAL_SMALLEST.get(c.n, "eq7")
        if name in names:
            return BY_NAME[name].formula(c), name
    best = found = None
    for name, formula, cond in _plan(names, c.n, c.polynomial, rule):
        if cond is None or cond.decide(c) is True:
            v = formula(c)
            if v.is_finite() and (best is None or v.upper() < best.upper()):
                best, found = v, name
    return best, found


def criteria_names(every_curve_only: bool) -> tuple[str, ...]:
    """A criteria list in its contract order: the paper's bounds ((2), (5), (7), (12)-(18)), then
    ``zhang_wang``, this project's bounds, then ``best``. ``every_curve_only``: only the bounds that apply
    to every curve (the intersector's list)."""
    use = [b for b in REGISTRY if b.every_curve or not every_curve_only]
    return (tuple(b.name for b in use if b.source != "beyond") + ("zhang_wang",)
            + tuple(b.name for b in use if b.source == "beyond") + ("best",))


def labels() -> dict[str, str]:
    """{name: the paper column of ``certify bound``} for every bound and ``best``."""
    return {b.name: b.label for b in REGISTRY} | {"best": SMALLEST_BY_NAME["best"].label}


def markdown_table() -> str:
    """The README's table of bounds, produced from the registry."""
    rows = ["| name | equation | theorem | applies (paper) | applies (ledger) | formula | ledger claims | source |",
            "|---|---|---|---|---|---|---|---|"]
    for b in REGISTRY:
        proved = b.conditions(PROVED_RULE) + (f" (`{'`, `'.join(b.proved_by)}`)" if b.proved_by else "")
        rows.append(f"| `{b.name}` | {b.equation} | {b.theorem} | {b.conditions()} | {proved} | `{b.summary}` | "
                    f"{', '.join(f'`{x}`' for x in b.ledger)} | {b.source} |")
    for s in SMALLEST:
        rows.append(f"| `{s.name}` | - | {s.summary} | | | | | derived |")
    return "\n".join(rows) + "\n"
