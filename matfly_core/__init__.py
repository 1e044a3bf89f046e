"""matfly_core: the library behind the matfly course-book (a Python MAT-Fly).

Its folders follow the paper's Fig. 2:

    blocks.py        the blocks' interfaces (block_data.py: the data they pass); cli.py: the
                     command line
    scenario/        the world and the scenario: car, car_bodies, scenarios, scene, world
    rendering/       the camera and the renderer (and MeshCat's view of the same world): camera,
                     effects, ground_look, render, viewer
    vision/          the vision block (its __init__: detector + tracker + selector): camshift,
                     colour_model, realdata/, selector, track, trackers/
    detect/          the detector and its trainer (features, boosting, cascades, evaluation):
                     apart_views, boost, cascade, cli, data, default, detector, evaluate, haar,
                     hog, integral, lbp, model, opencv_xml, refine, synthetic, training,
                     views_eval, windows
    flight_control/  the reference generator and the flight controller: controller, reference
    vehicle/         the quad-rotor and the stepping core: drone, stepping
    loop/            the closed loop and what a flight writes: demo, flight_cli, flight_log,
                     flight_outputs, recordings/, sim
    training/        the detector's training data: dataset, flight_views, labelling, randomize
    sweep/           studies of many flights on Dask: binomial, cli, grid, plugins, report,
                     runid, runner, study, values, worker
    teaching/        exercises, the student edition, grading, the website: cli, exercises,
                     grading, kernel_client, notebooks, site, student, track_demo
    common/          small helpers shared by all (widgets: the test-mode switch and the
                     sliders): boxes, checks, frames, io, limits, resources, widgets, workers
    benchmarks/      the speed benchmarks: car_bench, cli_bench, dataset_bench, drone_bench,
                     fly_bench, render_bench, sweep_bench, train_bench

The flat module names of 0.1 (``matfly_core.track``, ...) still import for one release: the
finder below serves them from the table of :mod:`matfly_core._moved`.
"""
__version__ = "0.1.0"

# the old flat names, served for one release (the table: matfly_core._moved)
import importlib as _importlib
import importlib.abc as _abc
import importlib.util as _util
import sys as _sys
import warnings as _warnings


class _MovedLoader(_abc.Loader):
    """Loads an old name as the module of its new name (one object under both names)."""

    def __init__(self, new: str) -> None:
        self.new = new

    def create_module(self, spec):
        _warnings.warn(f"{spec.name} moved to {self.new}; import it from there",
                       DeprecationWarning, stacklevel=2)
        return _importlib.import_module(self.new)

    def exec_module(self, module) -> None:
        """Nothing to run: the new module ran when it was imported."""


class _MovedFinder(_abc.MetaPathFinder):
    """Finds ``matfly_core.OLD[.sub]`` of :data:`matfly_core._moved.MOVED` before the file system."""

    def find_spec(self, fullname, path=None, target=None):
        new = _new_name(fullname) if fullname.startswith(__name__ + ".") else None
        if new is None:
            return None
        module = _importlib.import_module(new)
        return _util.spec_from_loader(fullname, _MovedLoader(new), is_package=hasattr(module, "__path__"))


from ._moved import new_name as _new_name  # noqa: E402 - the table, read before any old name is asked for

if not any(isinstance(f, _MovedFinder) for f in _sys.meta_path):
    _sys.meta_path.insert(0, _MovedFinder())
