"""Loading claims: TOML files with ``[[claim]]`` tables, Python files defining ``CLAIMS = [dict, ...]``, and the
built-in ledger (every ``proofs/claims/*.toml`` of the repository, installed as ``certify/ledger/claims``).

A Python claims file is *code*: loading it runs it with your rights, like ``python FILE``.  Only load Python
files you would run.  Reading the tables is cheap and happens here; parsing the formulas
(:func:`validate_claim`) can be costly for hostile input, so ``certify verify`` does it in a worker process
bounded by the claim's time limit (``load_claims(..., parse=False)``).
"""
from __future__ import annotations

import contextlib
import importlib.resources
import runpy
import sys
import tomllib
from pathlib import Path

from ...errors import InvalidClaimError
from .claims import Claim, claim_from_dict


def default_ledger_files() -> list:
    """The ledger's TOML files, sorted by name (package data of ``certify.ledger``)."""
    root = importlib.resources.files("certify.ledger") / "claims"
    try:
        entries = [p for p in root.iterdir() if p.name.endswith(".toml")]
    except (FileNotFoundError, NotADirectoryError):
        return []
    return sorted(entries, key=lambda p: p.name)


def _tables_from_toml(text: str, source: str) -> list:
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InvalidClaimError(f"{source}: invalid TOML: {exc}") from None
    unknown = set(data) - {"claim"}
    if unknown:
        raise InvalidClaimError(f"{source}: unknown top-level key(s) {', '.join(sorted(unknown))} (use [[claim]])")
    tables = data.get("claim", [])
    if not isinstance(tables, list):
        raise InvalidClaimError(f"{source}: 'claim' must be an array of tables ([[claim]])")
    return tables


def _tables_from_python(path: Path) -> list:
    if not path.is_file():
        raise InvalidClaimError(f"{path}: no such file")
    try:  # the file's own prints go to stderr, so that --json output stays valid
        with contextlib.redirect_stdout(sys.stderr):
            namespace = runpy.run_path(str(path), run_name="certify_claims")
    except KeyboardInterrupt:
        raise
    except SystemExit as exc:  # sys.exit() / exit() inside a claims file is an error, never a silent exit
        raise InvalidClaimError(f"{path}: the file called sys.exit({exc.code!r}) while being loaded "
                                f"(a claims file must only define CLAIMS)") from None
    except BaseException as exc:  # the user's file raised: report it as bad input
        raise InvalidClaimError(f"{path}: error while running the file: {type(exc).__name__}: {exc}") from None
    claims = namespace.get("CLAIMS")
    if not isinstance(claims, (list, tuple)):
        raise InvalidClaimError(f"{path}: a Python claims file must define CLAIMS = [dict, ...]")
    return list(claims)


def load_file(path, ledger: bool = False) -> list[Claim]:
    """Load and validate the claims of one TOML or Python file (or a ``Traversable`` of the package).

    In the built-in ledger (``ledger=True``) every claim must record ``expected``; user files may omit it.
    """
    name = str(path)
    if name.endswith(".py"):
        tables = _tables_from_python(Path(name))
    elif name.endswith(".toml"):
        try:
            text = path.read_text(encoding="utf-8") if hasattr(path, "read_text") else Path(name).read_text("utf-8")
        except FileNotFoundError:
            raise InvalidClaimError(f"{name}: no such file") from None
        tables = _tables_from_toml(text, name)
    else:
        raise InvalidClaimError(f"{name}: claims files are .toml or .py")
    label = Path(name).name
    return [claim_from_dict(t, label, require_expected=ledger) for t in tables]


def validate_claim(c: Claim) -> None:
    """Parse and resolve every formula of ``c`` (and of its correction / condition), its witness,
    counterexample and box; raise :class:`InvalidClaimError` on the first problem."""
    from .resolved import parse_box, resolve

    res = resolve(c)
    if c.witness:
        res.point(c.witness, "witness")
    if c.counterexample:
        res.point(c.counterexample, "counterexample")
    if c.box:
        parse_box(c)
    for sub in (c.correction, c.condition):
        if sub is not None:
            rs = resolve(sub)
            if sub.witness:
                rs.point(sub.witness, "witness")


def load_claims(paths=None, parse: bool = True) -> list[Claim]:
    """Load claims from ``paths`` (default: the built-in ledger), check ids are unique, check ``uses``
    references and their order (a cycle is an :class:`InvalidClaimError`), and (``parse=True``) parse every
    formula in this process (:func:`validate_claim`; unbounded in time — ``certify verify`` passes
    ``parse=False`` and validates each claim in a worker with a time limit)."""
    files = list(paths) if paths else default_ledger_files()
    claims: list[Claim] = []
    for f in files:
        claims.extend(load_file(f, ledger=not paths))
    seen: dict[str, str] = {}
    for c in claims:
        if c.id in seen:
            raise InvalidClaimError(f"claim {c.id!r}: duplicate id (in {seen[c.id]} and {c.source})")
        seen[c.id] = c.source
    if parse:
        for c in claims:
            validate_claim(c)
    by_id = {c.id: c for c in claims}
    for c in claims:
        for u in c.uses + [x for s in (c.correction, c.condition) if s for x in s.uses]:
            if u not in by_id:
                raise InvalidClaimError(f"claim {c.id!r}: uses unknown claim {u!r}")
            if by_id[u].kind == "exists":
                raise InvalidClaimError(f"claim {c.id!r}: cannot use the exists-claim {u!r} as a lemma")
    dependency_order(claims)
    return claims


def dependencies(c: Claim) -> set[str]:
    """Ids a claim's checks need first (its ``uses`` and those of its correction / condition)."""
    out = set(c.uses)
    for s in (c.correction, c.condition):
        if s is not None:
            out |= set(s.uses)
    return out


def dependency_order(claims: list[Claim]) -> list[Claim]:
    """Claims sorted so that every used claim comes first (stable otherwise); cycle -> InvalidClaimError."""
    by_id = {c.id: c for c in claims}
    state: dict[str, int] = {}
    out: list[Claim] = []

    def visit(c: Claim, chain: list[str]):
        st = state.get(c.id)
        if st == 2:
            return
        if st == 1:
            raise InvalidClaimError(f"claim {c.id!r}: cyclic 'uses': {' -> '.join(chain + [c.id])}")
        state[c.id] = 1
        for u in sorted(dependencies(c)):
            if u in by_id:
                visit(by_id[u], chain + [c.id])
        state[c.id] = 2
        out.append(c)

    for c in claims:
        visit(c, [])
    return out


def with_dependencies(claims: list[Claim], only: list[str]) -> list[Claim]:
    """The claims named in ``only`` plus (transitively) the claims they use."""
    by_id = {c.id: c for c in claims}
    for i in only:
        if i not in by_id:
            raise InvalidClaimError(f"--only: no claim with id {i!r}")
    keep: set[str] = set()
    stack = list(only)
    while stack:
        i = stack.pop()
        if i in keep:
            continue
        keep.add(i)
        stack.extend(dependencies(by_id[i]))
    return [c for c in claims if c.id in keep]
