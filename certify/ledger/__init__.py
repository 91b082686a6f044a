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
* :mod:`.engine` — methods, ``lemmas``, one claim;  :mod:`.verdict` — verdicts from method results
* :mod:`.worker` — whole runs: worker processes, time limits, interrupts;  :mod:`.options`
* :mod:`.report`, :mod:`.junit`, :mod:`.smt` — outputs

The names below are imported on first use, so that ``certify verify``'s main process (which only loads
files and schedules workers) does not import SymPy and the solvers.
"""
import importlib
import sys
import types

_EXPORTS = {
    "Claim": "claims", "claim_from_dict": "claims", "Options": "options", "verify_all": "engine",
    "verify_claim": "engine", "load_claims": "loader", "load_file": "loader", "resolve": "resolve",
}

__all__ = sorted(_EXPORTS)


class _Package(types.ModuleType):
    """``certify.ledger`` with its exports imported on first use.  ``resolve`` is both a submodule and the
    exported function: as before, the package attribute is the function."""

    def __getattr__(self, name):
        if name in _EXPORTS:
            value = getattr(importlib.import_module(f".{_EXPORTS[name]}", __name__), name)
            super().__setattr__(name, value)
            return value
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

    def __setattr__(self, name, value):
        if name in _EXPORTS and isinstance(value, types.ModuleType) and value.__name__ == f"{__name__}.{name}":
            value = getattr(value, name)  # the import system binding the submodule: bind the function instead
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package
