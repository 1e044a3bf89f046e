"""The scenario and its world: the scene's meshes, the car and its bodies, the named scenarios.
"""
