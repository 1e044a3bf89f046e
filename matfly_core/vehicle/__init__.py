"""The vehicle: the quad-rotor model and the stepping core that advances it with its controller.
"""
