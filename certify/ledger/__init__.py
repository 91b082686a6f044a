"""The claim-checking engine of ``certify verify`` (file format: ``proofs/SCHEMA.md``).

Packages by role, one job per module:

* :mod:`.language` — the claim language: :mod:`~.language.syntax` (the ``ast`` whitelist),
  :mod:`~.language.parsing` (exact SymPy parsing), :mod:`~.language.terms`, :mod:`~.language.definedness`,
  :mod:`~.language.claims` (the :class:`Claim` record), :mod:`~.language.resolved` (auxiliary definitions,
  free variables), :mod:`~.language.loader` (TOML / Python / built-in ledger, ``uses`` order),
  :mod:`~.language.budget` (size estimates)
* :mod:`.methods` — one module per TOML method: :mod:`~.methods.z3check` (``z3``, with
  :mod:`~.methods.z3enc`, :mod:`~.methods.cpuwatch`, :mod:`~.methods.smt` for the cvc5 re-check),
  :mod:`~.methods.exact` (``sympy``), :mod:`~.methods.bnb` (``bnb``, over :mod:`~.methods.arbeval`),
  :mod:`~.methods.witness` (``witness``), :mod:`~.methods.sos` (``sos``, over :mod:`~.methods.certificates`);
  shared: :mod:`~.methods.cex` (counterexamples), :mod:`~.methods.algebraic`, :mod:`~.methods.exists`,
  :mod:`~.methods.nonempty`
* :mod:`.run` — :mod:`~.run.engine` (a claim's methods and ``lemmas``), :mod:`~.run.verdict`,
  :mod:`~.run.results`, :mod:`~.run.options`, :mod:`~.run.worker` (worker processes, time limits, interrupts)
* :mod:`.output` — :mod:`~.output.report` (JSON, tables, Markdown), :mod:`~.output.junit`

The names below are imported on first use, so that ``certify verify``'s main process (which only loads
files and schedules workers) does not import SymPy and the solvers.
"""
import importlib

_EXPORTS = {
    "Claim": "language.claims", "claim_from_dict": "language.claims", "Options": "options",
    "verify_all": "run.worker", "verify_claim": "run.engine", "load_claims": "language.loader",
    "load_file": "language.loader", "resolve": "language.resolved",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value
