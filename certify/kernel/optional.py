"""Optional dependencies, imported only where they are used, with one message when one is missing."""
from __future__ import annotations

from ..errors import MissingDependency


def pyplot(what: str = "plotting"):
    """matplotlib.pyplot on the Agg backend (files only, no display), or MissingDependency saying how to
    install it (``what``: what needs it, for the message)."""
    try:
        import matplotlib
    except ImportError:
        raise MissingDependency(f'{what} needs matplotlib: pip install matplotlib (or pip install "certify[plot]")') from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt
