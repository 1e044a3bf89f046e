"""Root pytest configuration.

- The chapters run in their short test mode under pytest (``MATFLY_TEST_MODE=1``).
- Hypothesis property tests are derandomised (the same examples on every run and machine,
  so CI is reproducible) and keep no example database; ``HYPOTHESIS_PROFILE=explore``
  draws fresh random examples instead.
"""
import os

os.environ.setdefault("MATFLY_TEST_MODE", "1")
os.environ.setdefault("MPLBACKEND", "Agg")

try:
    from hypothesis import settings
except ImportError:  # pragma: no cover - hypothesis is in environment.txt
    pass
else:
    settings.register_profile("matfly", derandomize=True, database=None, deadline=None)
    settings.register_profile("explore", derandomize=False, database=None, deadline=None)
    settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "matfly"))
