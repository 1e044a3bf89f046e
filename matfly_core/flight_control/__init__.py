"""The flight control system: the image-based reference generator and the integral-backstepping
flight controller.
"""
