"""Small helpers shared by every part: rotations and transforms, atomic writes and the
output-folder check, number checks, boxes and their overlap, the shipped data, process pools,
limits, the test-mode switch and the chapters' sliders.
"""
