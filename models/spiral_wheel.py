"""A spiral wheel (the paper's mechanical computing wheel kind, §8.3): a round hub with one arm winding out
round it as a spiral. The hub is not narrow: it is meshed as a wide patch, the spiral as a strip leaving it.

Run it: ``python models/spiral_wheel.py`` meshes it and writes spiral_wheel_model.png.
"""

import build123d as bd
import numpy as np

THICKNESS = 1.2  #: the spiral arm's thickness (mm), the minimum width
HUB_RADIUS = 4.0  #: (mm)
PITCH = 3.5  #: how much farther out the spiral's middle line is after each turn (mm)
TURNS = 1.5  #: how far round the spiral winds
MIN_WIDTH = THICKNESS
SIZE = MIN_WIDTH


def model(thickness: float = THICKNESS, hub_radius: float = HUB_RADIUS, pitch: float = PITCH, turns: float = TURNS):
    """The wheel as a build123d Face (XY plane, mm): the hub at the origin, the spiral's middle line from inside the
    hub's rim winding out at radius hub_radius - thickness / 2 + pitch * (angle / 360°), ending in a round cap."""
    angle = np.linspace(0.0, 2 * np.pi * turns, int(60 * turns) + 1)
    radius = hub_radius - 0.5 * thickness + pitch * angle / (2 * np.pi)
    points = [bd.Vector(r * np.cos(a), r * np.sin(a)) for r, a in zip(radius, angle)]
    middle = bd.Wire([bd.Edge.make_spline(points)])
    arm = bd.Face(middle.offset_2d(thickness / 2, side=bd.Side.BOTH))
    return (bd.Circle(hub_radius) + arm).face()


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("spiral_wheel_model.png")
