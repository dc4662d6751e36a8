"""A Y seal lip: a foot with two lips curling away from each other, in one piece of rubber (a wiper, a
lip seal's section): a Y whose arms are curved, with rounded crotches.

Run it: ``python models/y_seal.py`` meshes it and writes y_seal_model.png.
"""

import numpy as np

from quadlayer_cad.cad.profiles import bent_strip

THICKNESS = 1.5  #: the foot's and the lips' thickness (mm), the minimum width
FOOT = 10.0  #: the foot's length below the fork (mm)
LIP = 12.0  #: each lip's length from the fork (mm)
SPREAD = 35.0  #: each lip's angle from the foot's line at the fork (degrees)
CURL = 40.0  #: how much further each lip turns outward along its length (degrees)
BEND_RADIUS = 6.0  #: the radius of each lip's curl along its middle (mm)
MIN_WIDTH = THICKNESS
SIZE = MIN_WIDTH


def _lip(side: float, lip: float, spread: float, curl: float) -> np.ndarray:
    """A lip's middle line from the fork: out at ``spread`` from the y axis, then curling by ``curl`` (side ±1)."""
    first = np.radians(spread) * side
    second = np.radians(spread + curl) * side
    knee = 0.45 * lip * np.array([np.sin(first), np.cos(first)])
    return np.array([[0.0, 0.0], knee, knee + 0.55 * lip * np.array([np.sin(second), np.cos(second)])])


def model(thickness: float = THICKNESS, foot: float = FOOT, lip: float = LIP, spread: float = SPREAD, curl: float = CURL,
          bend_radius: float = BEND_RADIUS):
    """The seal as a build123d Face (XY plane, mm): the foot along -y up to the fork at the origin, the lips
    up and out from it, each a strip bent once along its middle."""
    foot_strip = bent_strip(np.array([[0.0, -foot], [0.0, 0.0]]), [], thickness)
    lips = [bent_strip(_lip(side, lip, spread, curl), [bend_radius], thickness) for side in (-1.0, 1.0)]
    return (foot_strip + lips[0] + lips[1]).face()


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("y_seal_model.png")
