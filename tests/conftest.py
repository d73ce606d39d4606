"""Hypothesis for the whole suite: where the environment variable CI is set, the "ci" profile runs
every property test derandomized (the same examples each run, nothing stored); elsewhere each run
explores new examples and keeps the failing ones in .hypothesis/ (git-ignored), replayed first."""

import os

from hypothesis import settings

settings.register_profile("ci", derandomize=True, database=None)
settings.load_profile("ci" if "CI" in os.environ else "default")
