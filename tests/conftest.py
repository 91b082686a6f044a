"""Test-wide settings.

No test measures wall-clock time: hypothesis runs without its per-example deadline in every profile. Under CI
(the environment variable CI is set, as `.ci/run` runs) hypothesis is also derandomised and keeps no example
database, so a CI run is reproducible; locally it explores new examples on every run.
"""
import os

from hypothesis import settings

settings.register_profile("default", deadline=None)
settings.register_profile("ci", derandomize=True, database=None, deadline=None, print_blob=True)
settings.load_profile("ci" if os.environ.get("CI") else "default")
