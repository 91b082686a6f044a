"""Test-wide settings.

No test measures wall-clock time: hypothesis runs without its per-example deadline in every profile. Under CI
(the environment variable CI is set, as `.ci/run` runs) hypothesis is also derandomised and keeps no example
database, so a CI run is reproducible; locally it explores new examples on every run.

Two runs (`pyproject.toml` registers the marker ``slow`` and deselects it by default):

* ``python -m pytest -q`` — every area checked, quickly: the exhaustive checks (the whole claims ledger, two
  routes per statement, 10 000-curve bulk bounds, the outside-claims corpus, ...) run on a subset, and each
  hypothesis test runs a twentieth of its examples, at least 3 (:func:`quick_examples`);
* ``python -m pytest -q -m slow`` — the rest: the exhaustive checks in full, and every hypothesis test again
  with all its examples (the ``[N-examples]`` items).  `.ci/run` runs both, so CI checks everything.
"""
import os

import pytest
from hypothesis import settings

settings.register_profile("default", deadline=None)
settings.register_profile("ci", derandomize=True, database=None, deadline=None, print_blob=True)
settings.load_profile("ci" if os.environ.get("CI") else "default")


# --- hypothesis tests: a twentieth of the examples by default, all of them under -m slow ----------------------

_USE = "_hypothesis_internal_use_settings"  # the settings a @given test runs with, read when it is called
_UNWRAPPED = "_hypothesis_internal_unwrapped_settings"  # hypothesis's own copy for parametrised tests


def quick_examples(n: int) -> int:
    """The examples a hypothesis test of ``n`` examples runs by default (it runs all ``n`` under -m slow)."""
    return max(3, n // 20)


def _given_function(fn):
    fn = getattr(fn, "__func__", fn)
    return fn if getattr(fn, "is_hypothesis_test", False) and hasattr(fn, _USE) else None


def pytest_generate_tests(metafunc):
    """Every hypothesis test not already marked slow becomes two items: ``[k-examples]`` with
    :func:`quick_examples` examples, and ``[n-examples]`` (marked slow) with its own ``max_examples``."""
    fn = _given_function(metafunc.function)
    if fn is None or metafunc.definition.get_closest_marker("slow") is not None:
        return
    n = getattr(fn, _USE).max_examples
    k = quick_examples(n)
    if k >= n:
        return
    metafunc.parametrize("hypothesis_examples", [pytest.param(k, id=f"{k}-examples"),
                                                 pytest.param(n, id=f"{n}-examples", marks=pytest.mark.slow)],
                         indirect=True)


@pytest.fixture(autouse=True)
def hypothesis_examples(request):
    """Runs the hypothesis test of this item with the number of examples of its parameter (if it has one)."""
    n = getattr(request, "param", None)
    if n is None:
        yield None
        return
    fn = _given_function(request.function)
    saved = {a: fn.__dict__[a] for a in (_USE, _UNWRAPPED) if a in fn.__dict__}
    fn.__dict__.pop(_UNWRAPPED, None)
    setattr(fn, _USE, settings(saved[_USE], max_examples=n))
    try:
        yield n
    finally:
        for a in (_USE, _UNWRAPPED):
            fn.__dict__.pop(a, None)
        fn.__dict__.update(saved)
