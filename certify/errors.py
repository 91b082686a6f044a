"""Typed errors of the certify package."""


class CertifyError(Exception):
    """Base class of every error certify raises on bad input."""


class InvalidCurveError(CertifyError, ValueError):
    """The curve data is not a valid rational Bezier curve (or not valid for the asked operation)."""


class InvalidClaimError(CertifyError, ValueError):
    """A ledger claim is malformed (unknown field, unparsable formula, missing witness, ...)."""
