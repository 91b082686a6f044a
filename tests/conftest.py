"""Test-wide settings.

Under CI (the environment variable CI is set, as `.ci/run` runs) hypothesis is derandomised and keeps no
example database, so a CI run is reproducible; locally it explores new examples on every run.
"""
import os

from hypothesis import settings

settings.register_profile("ci", derandomize=True, database=None, deadline=None, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")
