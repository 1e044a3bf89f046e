"""Root pytest configuration: the chapters run in their short test mode under pytest."""
import os

os.environ.setdefault("MATFLY_TEST_MODE", "1")
os.environ.setdefault("MPLBACKEND", "Agg")
