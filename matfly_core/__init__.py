"""matfly_core: the library behind the matfly course-book (a Python MAT-Fly).

Modules, one idea each: frames, camera, world, scene, render, viewer, car, scenarios,
dataset, labelling, detect, track, drone, control, sim, sweep, widgets, cli.
"""
__version__ = "0.1.0"
