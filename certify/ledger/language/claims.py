"""The :class:`Claim` record: one ledger claim, validated field by field (see ``proofs/SCHEMA.md``)."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ...errors import InvalidClaimError

KINDS = ("forall", "exists", "identity")
VERDICTS = ("proved", "refuted", "erratum", "conditional", "open")
METHODS = ("sympy", "z3", "bnb", "witness", "lemmas", "sos")

FIELDS = {
    "id", "where", "statement", "kind", "formula", "domain", "expected", "methods", "box", "compactify",
    "witness", "counterexample", "correction", "condition", "uses", "timeout", "note",
    # extensions (documented in SCHEMA.md)
    "variables", "budget",
}
REQUIRED = ("id", "where", "statement", "formula", "domain", "expected")
SUBCLAIM_FIELDS = {"formula", "domain", "methods", "box", "compactify", "uses", "timeout", "budget", "witness",
                   "variables", "note", "statement"}
DEFAULT_TIMEOUT = 10.0
EXISTS_COUNTEREXAMPLE = ("an exists-claim has no counterexample (a point where the formula fails does not show "
                         "that no point satisfies it): remove the 'counterexample' field")


@dataclass
class Claim:
    """A validated but not yet parsed claim (raw strings kept for reports)."""

    id: str
    where: str
    statement: str
    formula: str
    domain: list[str]
    expected: str | None
    kind: str = "forall"
    methods: list[str] = field(default_factory=list)
    box: dict[str, tuple[str, str]] = field(default_factory=dict)
    compactify: dict[str, str] = field(default_factory=dict)
    witness: dict | None = None  # {var: "p/q" | {"root_of": ..., "interval": [...]}}
    counterexample: dict | None = None
    correction: "Claim | None" = None
    condition: "Claim | None" = None
    uses: list[str] = field(default_factory=list)
    timeout: float = DEFAULT_TIMEOUT
    note: str = ""
    variables: list[str] = field(default_factory=list)
    budget: dict[str, float] = field(default_factory=dict)
    source: str = ""
    raw: dict = field(default_factory=dict, repr=False)


def _str(data: dict, key: str, cid: str, required: bool = True, default: str = "") -> str:
    value = data.get(key, None)
    if value is None:
        if required:
            raise InvalidClaimError(f"claim {cid!r}: missing field {key!r}")
        return default
    if not isinstance(value, str):
        raise InvalidClaimError(f"claim {cid!r}: field {key!r} must be a string")
    return value


def _point(value: Any, key: str, cid: str) -> dict | None:
    """A point: ``{var: "p/q"}``, a coordinate may be algebraic ``{root_of = "x**2 - 2", interval = [lo, hi]}``
    (checked when the claim is resolved)."""
    if value is None:
        return None
    if not isinstance(value, dict) or not value:
        raise InvalidClaimError(f"claim {cid!r}: {key} must be a table {{var = \"p/q\", ...}}")
    out: dict = {}
    for var, val in value.items():
        if isinstance(val, dict):
            out[str(var)] = dict(val)
            continue
        if isinstance(val, bool) or not isinstance(val, (str, int)):
            raise InvalidClaimError(f"claim {cid!r}: {key}.{var} must be an exact rational string like \"3/7\"")
        out[str(var)] = str(val)
    return out


def _strlist(value: Any, key: str, cid: str) -> list[str]:
    if value is None:
        return []
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise InvalidClaimError(f"claim {cid!r}: {key} must be a list of strings")
    return list(value)


def claim_from_dict(data: Any, source: str = "", parent: Claim | None = None, role: str = "",
                    require_expected: bool = True) -> Claim:
    """Validate one claim table (or a correction/condition sub-table when ``parent`` is given).

    ``expected`` is required in the built-in ledger; user files may omit it (``require_expected=False``).
    """
    if not isinstance(data, dict):
        raise InvalidClaimError(f"{source}: a claim must be a table/dict, got {type(data).__name__}")
    if parent is None:
        cid = data.get("id")
        if not isinstance(cid, str) or not cid.strip():
            raise InvalidClaimError(f"{source}: claim without a string 'id'")
        unknown = set(data) - FIELDS
        if unknown:
            raise InvalidClaimError(f"claim {cid!r}: unknown field(s) {', '.join(sorted(unknown))}")
        for key in REQUIRED:
            if key == "expected" and not require_expected:
                continue
            if key not in data:
                raise InvalidClaimError(f"claim {cid!r}: missing field {key!r}")
    else:
        cid = f"{parent.id}.{role}"
        unknown = set(data) - SUBCLAIM_FIELDS
        if unknown:
            raise InvalidClaimError(f"claim {parent.id!r}: unknown field(s) in {role}: {', '.join(sorted(unknown))}")
        if "formula" not in data and "domain" not in data:
            raise InvalidClaimError(f"claim {parent.id!r}: {role} needs a formula and/or a domain")

    def inherit(key, default):
        if key in data:
            return data[key]
        if parent is not None:
            return getattr(parent, key)
        return default

    kind = parent.kind if parent is not None else data.get("kind", "forall")
    if kind not in KINDS:
        raise InvalidClaimError(f"claim {cid!r}: kind must be one of {', '.join(KINDS)}, not {kind!r}")
    if parent is None:
        expected = data.get("expected")
        if expected is not None and expected not in VERDICTS:
            raise InvalidClaimError(f"claim {cid!r}: expected must be one of {', '.join(VERDICTS)}, not {expected!r}")
    else:
        expected = "proved"
    formula = data.get("formula", parent.formula if parent else None)
    if isinstance(formula, bool):
        formula = str(formula)
    if not isinstance(formula, str):
        raise InvalidClaimError(f"claim {cid!r}: formula must be a string")
    domain = data.get("domain", None)
    if parent is not None:
        domain = _strlist(domain, f"{role}.domain", parent.id)
        if role == "condition":  # the condition is *added* to the domain (duplicates ignored)
            domain = parent.domain + [d for d in domain if d not in parent.domain]
        elif "domain" not in data:
            domain = list(parent.domain)
    else:
        domain = _strlist(domain, "domain", cid)
    witness = _point(data.get("witness", None), "witness", cid)
    default_methods = ["witness"] if kind == "exists" else ["z3", "bnb"]
    methods = _strlist(inherit("methods", None), "methods", cid) or default_methods
    for meth in methods:
        if meth not in METHODS:
            raise InvalidClaimError(f"claim {cid!r}: unknown method {meth!r} (known: {', '.join(METHODS)})")
    box_raw = inherit("box", {}) or {}
    if not isinstance(box_raw, dict):
        raise InvalidClaimError(f"claim {cid!r}: box must be a table {{var = [\"lo\", \"hi\"]}}")
    box = {}
    for var, bounds in box_raw.items():
        if isinstance(bounds, tuple):
            bounds = list(bounds)
        if not isinstance(bounds, list) or len(bounds) != 2:
            raise InvalidClaimError(f"claim {cid!r}: box.{var} must be [\"lo\", \"hi\"]")
        if any(isinstance(b, bool) or not isinstance(b, (str, int)) for b in bounds):
            raise InvalidClaimError(f"claim {cid!r}: box.{var} must be exact rationals as strings like \"3/7\"")
        box[str(var)] = (str(bounds[0]), str(bounds[1]))
    compactify = inherit("compactify", {}) or {}
    if not isinstance(compactify, dict) or not all(isinstance(v, str) for v in compactify.values()):
        raise InvalidClaimError(f"claim {cid!r}: compactify must be a table {{var = \"expr\"}}")
    if kind == "exists" and witness is None and "witness" in methods:
        raise InvalidClaimError(f"claim {cid!r}: kind 'exists' needs a witness (or methods = [\"z3\"]: a Z3 "
                                f"model, rational or algebraic, is then the witness)")
    if "witness" in methods and witness is None:
        raise InvalidClaimError(f"claim {cid!r}: method 'witness' needs a witness")
    counterexample = _point(data.get("counterexample"), "counterexample", cid) if parent is None else None
    if counterexample is not None and kind == "exists":
        raise InvalidClaimError(f"claim {cid!r}: {EXISTS_COUNTEREXAMPLE}")
    uses = _strlist(inherit("uses", []), "uses", cid)
    if "lemmas" in methods and not uses:
        raise InvalidClaimError(f"claim {cid!r}: method 'lemmas' needs 'uses = [ids]'")
    timeout = inherit("timeout", DEFAULT_TIMEOUT)
    if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or timeout <= 0:
        raise InvalidClaimError(f"claim {cid!r}: timeout must be a positive number of seconds")
    budget = inherit("budget", {}) or {}
    if not isinstance(budget, dict) or not all(k in ("boxes", "seconds") for k in budget):
        raise InvalidClaimError(f"claim {cid!r}: budget must be a table with keys boxes, seconds")
    claim = Claim(
        id=cid,
        where=parent.where if parent else _str(data, "where", cid),
        statement=_str(data, "statement", cid, required=False, default=parent.statement if parent else ""),
        formula=formula,
        domain=domain,
        expected=expected,
        kind=kind,
        methods=methods,
        box=box,
        compactify=dict(compactify),
        witness=witness,
        counterexample=counterexample,
        uses=uses,
        timeout=float(timeout),
        note=_str(data, "note", cid, required=False),
        variables=_strlist(inherit("variables", []), "variables", cid),
        budget=dict(budget),
        source=source,
        raw=dict(data),
    )
    if parent is None:
        if claim.statement == "":
            raise InvalidClaimError(f"claim {cid!r}: missing field 'statement'")
        if "correction" in data:
            claim.correction = claim_from_dict(data["correction"], source, claim, "correction")
        if "condition" in data:
            claim.condition = claim_from_dict(data["condition"], source, claim, "condition")
        if expected == "erratum" and claim.correction is None:
            raise InvalidClaimError(f"claim {cid!r}: expected 'erratum' needs a 'correction'")
        if expected == "conditional" and claim.condition is None:
            raise InvalidClaimError(f"claim {cid!r}: expected 'conditional' needs a 'condition'")
    return claim
