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

#: the slowest test files (each runs every chapter, or a browser, or a cluster), started first:
#: ``make test`` hands whole files to its two workers in collection order (pytest-xdist's
#: ``--dist loadfile``), and one of these taken up last would run on alone at the end
_SLOW_FIRST = ("tests/test_grading.py", "tests/test_site.py", "tests/test_jupyterlab.py",
               "tests/test_rerun_picture.py", "tests/test_sweep_cluster.py", "tests/test_grading_cli.py",
               "book/10_comparing_configurations.ipynb", "book/05_camshift.ipynb")


def pytest_collection_modifyitems(session, config, items):
    from pathlib import Path
    root = Path(__file__).resolve().parent
    rank = {name: k for k, name in enumerate(_SLOW_FIRST)}

    def slow_first(item) -> int:
        try:
            return rank.get(Path(str(item.fspath)).resolve().relative_to(root).as_posix(), len(rank))
        except ValueError:                  # a file outside the checkout
            return len(rank)

    items.sort(key=slow_first)              # stable: every file keeps its own order
