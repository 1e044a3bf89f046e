"""matfly_core: the library behind the matfly course-book (a Python MAT-Fly).

Modules, one idea each: frames, camera, world, scene, render, viewer, car, scenarios,
dataset, labelling, detect, track; the closed loop's blocks (blocks: the interfaces; vision,
reference, control, drone), the loop (sim), what a flight writes (flight_outputs), studies of
many flights (sweep);
resources (the shipped data), io (atomic writes, the rule for output places), limits (what the
machine can hold), workers, widgets, cli and commands (the command line; flight_cli: the fly command).
"""
__version__ = "0.1.0"
