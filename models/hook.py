"""A hook with a hub (the paper's film-strip hook kind, §8.3): a round boss with a straight shank down from
it and a curved arm round to a rounded tip. The boss is not narrow: it is meshed as a wide patch, the shank
and the arm as strips leaving it.

Run it: ``python models/hook.py`` meshes it and writes hook_model.png.
"""

import build123d as bd

THICKNESS = 1.6  #: the shank's and the arm's thickness (mm), the minimum width
HUB_RADIUS = 4.0  #: the boss (mm)
SHANK = 18.0  #: the shank's length below the boss's centre (mm)
HOOK_RADIUS = 9.0  #: the radius of the arm's middle line (mm)
HOOK_TURN = 200.0  #: how far the arm turns round (degrees)
MIN_WIDTH = THICKNESS
SIZE = MIN_WIDTH


def model(thickness: float = THICKNESS, hub_radius: float = HUB_RADIUS, shank: float = SHANK, hook_radius: float = HOOK_RADIUS,
          hook_turn: float = HOOK_TURN):
    """The hook as a build123d Face (XY plane, mm): the boss at the origin, the shank down along -y, the arm from
    the boss's top round to the right and down."""
    shank_strip = bd.Pos(0, -shank / 2) * bd.Rectangle(thickness, shank)
    arc = bd.Wire([bd.CenterArc((hook_radius, 0), hook_radius, 180 - hook_turn, hook_turn)])
    arm = bd.Face(arc.offset_2d(thickness / 2, side=bd.Side.BOTH))
    return (bd.Circle(hub_radius) + shank_strip + arm).face()


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("hook_model.png")
