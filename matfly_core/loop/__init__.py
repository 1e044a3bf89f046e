"""The closed loop and what it writes: the flight, its log, its outputs and recordings, the fly and
demo commands.
"""
