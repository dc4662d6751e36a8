"""A tube wall: the ring between two circles (radii 10 and 11.5), a face with one hole.

Run it: ``python models/tube.py`` meshes it and writes tube_model.png. A face with one hole whose
gap is narrow all round is meshed as a closed strip: no ends, no seam in the columns' spacing.
"""

import build123d as bd

INNER_RADIUS = 10.0  #: (mm)
WALL = 1.5  #: wall thickness (mm), the minimum width
MIN_WIDTH = WALL
SIZE = MIN_WIDTH


def model(inner_radius: float = INNER_RADIUS, wall: float = WALL, offset: float = 0.0):
    """The tube wall as a build123d Face (XY plane, mm); ``offset`` moves the bore off centre (an eccentric tube)."""
    return bd.Circle(inner_radius + wall) - bd.Pos(offset, 0) * bd.Circle(inner_radius)


face = model()
eccentric = model(offset=0.75)  #: the bore 0.75 off centre: walls 0.75 and 2.25 (ratio 3)

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("tube_model.png")
