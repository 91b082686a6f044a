"""Optional dependencies, imported only where they are used, with one message when one is missing.

The message names what works for every user: the package itself (``pip install matplotlib``), or, in a
clone of certify, the extra relative to the checkout (``pip install -e ".[plot]"``) — ``certify[plot]``
alone would ask PyPI for a package of that name.
"""
from __future__ import annotations

from ..errors import MissingDependency

#: extra of pyproject.toml -> the packages it installs (what the hint names)
EXTRAS = {"plot": "matplotlib", "fonts": "fonttools", "dask": "distributed", "recheck": "cvc5"}


def install_hint(extra: str) -> str:
    """How to install the optional dependency of ``extra``: ``pip install matplotlib (in a clone of
    certify: pip install -e ".[plot]")``."""
    return f'pip install {EXTRAS[extra]} (in a clone of certify: pip install -e ".[{extra}]")'


def missing(what: str, extra: str) -> MissingDependency:
    """The error for ``what`` (what needs it) when the dependency of ``extra`` is not installed."""
    return MissingDependency(f"{what} needs {EXTRAS[extra]}: {install_hint(extra)}")


def pyplot(what: str = "plotting"):
    """matplotlib.pyplot on the Agg backend (files only, no display), or MissingDependency saying how to
    install it (``what``: what needs it, for the message)."""
    try:
        import matplotlib
    except ImportError:
        raise missing(what, "plot") from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt
