"""The claim-checking engine of ``certify verify`` (file format: ``proofs/SCHEMA.md``).

Modules, one job each:

* :mod:`.parsing` — exact SymPy parsing of formulas (real symbols, no floats)
* :mod:`.claims` — the :class:`Claim` record and field validation
* :mod:`.resolved` — auxiliary definitions, free variables
* :mod:`.loader` — TOML / Python / built-in ledger loading, ``uses`` order
* :mod:`.arbeval` — SymPy -> python-flint (fmpq / arb) evaluator, three-valued formulas
* :mod:`.cex` — counterexample checker and random search
* :mod:`.z3enc`, :mod:`.z3check` — Z3 encoding and the ``z3`` method
* :mod:`.exact` — the ``sympy`` method;  :mod:`.bnb` — Arb branch-and-bound;  :mod:`.witness`
* :mod:`.engine` — methods, ``lemmas``, one claim;  :mod:`.verdict` — verdicts from method results
* :mod:`.worker` — whole runs: worker processes, time limits, interrupts;  :mod:`.options`
* :mod:`.report`, :mod:`.junit`, :mod:`.smt` — outputs

The names below are imported on first use, so that ``certify verify``'s main process (which only loads
files and schedules workers) does not import SymPy and the solvers.
"""
import importlib

_EXPORTS = {
    "Claim": "claims", "claim_from_dict": "claims", "Options": "options", "verify_all": "worker",
    "verify_claim": "engine", "load_claims": "loader", "load_file": "loader", "resolve": "resolved",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value
