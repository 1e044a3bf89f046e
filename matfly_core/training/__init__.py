"""The training pipeline of the detector: the randomised conditions of a frame, frame acquisition,
auto-labelling, flight-like test views (the cascade's training itself is in matfly_core.detect).
"""
