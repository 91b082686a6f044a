"""Module fixtures that compute only what the selected tests need.

A fixture that runs a whole corpus (the outside claims, two routes per statement) serves tests parametrised
by one item of it; in the default run only a subset of those tests is selected (the rest are marked
``slow``), and :func:`selected_params` tells the fixture which items that subset needs.
"""
from __future__ import annotations

import pytest


def selected_params(request, argname: str) -> set | None:
    """The values of parameter ``argname`` of the tests selected in this session that use the fixture of
    ``request`` in its module; ``None`` if one of them uses the fixture without that parameter (it needs all)."""
    values = set()
    for item in request.session.items:
        if getattr(item, "module", None) is not request.module or request.fixturename not in item.fixturenames:
            continue
        callspec = getattr(item, "callspec", None)
        if callspec is None or argname not in callspec.params:
            return None
        values.add(callspec.params[argname])
    return values


def sizes(quick: int, full: int, name: str = "n") -> list:
    """Parameters for a test over the first ``n`` items of a corpus: ``quick`` in the default run, ``full``
    (marked ``slow``) under ``-m slow``."""
    return [pytest.param(quick, id=f"{name}{quick}"), pytest.param(full, id=f"{name}{full}", marks=pytest.mark.slow)]
