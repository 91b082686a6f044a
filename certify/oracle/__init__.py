"""The exact algebraic intersector: every common point of two planar rational Bezier curves by resultants,
factorisation over Q and exact root isolation, answered with algebraic numbers (:mod:`.core`).

It is the tests' oracle for :mod:`certify.intersection` and shares no code with it: only the standard library,
python-flint, :mod:`certify.errors` and the ball and decimal helpers of :mod:`certify.kernel` are imported
(``tests/oracle/test_oracle_imports.py``).
"""
from .core import (AlgebraicReal, OracleError, OracleOverlap, OraclePoint, OracleResult, algebraic_json, equations,
                   intersect, real_roots_in_unit_interval, separate, sign_variations)

__all__ = ["AlgebraicReal", "OracleError", "OracleOverlap", "OraclePoint", "OracleResult", "algebraic_json",
           "equations", "intersect", "real_roots_in_unit_interval", "separate", "sign_variations"]
