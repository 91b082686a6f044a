"""Typed errors of the certify package."""


class CertifyError(Exception):
    """Base class of every error certify raises on bad input."""


class InvalidCurveError(CertifyError, ValueError):
    """The curve data is not a valid rational Bezier curve (or not valid for the asked operation)."""


class CurveTypeError(InvalidCurveError, TypeError):
    """An argument has the wrong type (None, a dict where points are expected, a complex number, ...).

    Both an :class:`InvalidCurveError` and a :class:`TypeError`, so either ``except`` catches it."""


class InvalidClaimError(CertifyError, ValueError):
    """A ledger claim is malformed (unknown field, unparsable formula, missing witness, ...)."""


class MissingDependency(CertifyError, ImportError):
    """An optional dependency is not installed; the message says which extra to install."""
