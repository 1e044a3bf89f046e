"""The camera and the renderer: the pinhole camera, the software rasteriser, the camera's effects,
the ground's look, and the MeshCat viewer of the same world.
"""
