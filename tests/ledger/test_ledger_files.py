"""The built-in ledger and the examples load and validate (ids unique, every formula parses, every `uses`
resolves, witnesses/counterexamples name every free variable; the default run checks the tables, -m slow
parses every formula of the built-in ledger).  Verdicts are checked by `certify verify`."""
from __future__ import annotations

from pathlib import Path

import pytest

from certify.ledger import load_claims, load_file
from certify.ledger.language.loader import default_ledger_files

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("parse", [False, pytest.param(True, marks=pytest.mark.slow)],
                         ids=["tables", "every formula parsed"])
def test_default_ledger_loads(parse):
    files = default_ledger_files()
    claims = load_claims(parse=parse)
    if not files:
        assert claims == []
        return
    assert len({c.id for c in claims}) == len(claims)
    assert all(c.expected is not None for c in claims)


def test_examples_load():
    for name in ("user_claims.toml", "user_claims.py"):
        claims = load_file(ROOT / "proofs" / "examples" / name)
        assert len(claims) >= 3
        assert {"proved", "refuted"} <= {c.expected for c in claims}
        assert any(c.kind == "exists" for c in claims)
