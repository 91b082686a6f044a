"""The claim-checking engine of ``certify verify`` (file format: ``proofs/SCHEMA.md``).

Modules, one job each:

* :mod:`.parsing` — exact SymPy parsing of formulas (real symbols, no floats)
* :mod:`.claims` — the :class:`Claim` record and field validation
* :mod:`.resolve` — auxiliary definitions, free variables
* :mod:`.loader` — TOML / Python / built-in ledger loading, ``uses`` order
* :mod:`.arbeval` — SymPy -> python-flint (fmpq / arb) evaluator, three-valued formulas
* :mod:`.cex` — counterexample checker and random search
* :mod:`.z3enc`, :mod:`.z3check` — Z3 encoding and the ``z3`` method
* :mod:`.exact` — the ``sympy`` method;  :mod:`.bnb` — Arb branch-and-bound;  :mod:`.witness`
* :mod:`.engine` — methods, verdicts, ``lemmas``, whole-ledger runs;  :mod:`.report`, :mod:`.smt`
"""
from .claims import Claim, claim_from_dict
from .engine import Options, verify_all, verify_claim
from .loader import load_claims, load_file
from .resolve import resolve

__all__ = ["Claim", "claim_from_dict", "Options", "verify_all", "verify_claim", "load_claims", "load_file",
           "resolve"]
