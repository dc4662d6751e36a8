"""An annular sector: the section of a sheet-metal bend, or a segment of a ring: two arcs about one centre
(radii 10 and 12), cut by two radial lines 90 degrees apart.

Run it: ``python models/sector.py`` meshes it and writes sector_model.png. Its columns are radial and
divide both arcs alike, in closed form (no bubbles needed at one element length).
"""

import build123d as bd

INNER_RADIUS = 10.0  #: (mm)
THICKNESS = 2.0  #: the wall (mm), the minimum width
ANGLE = 90.0  #: (degrees)
MIN_WIDTH = THICKNESS
SIZE = MIN_WIDTH / 2


def model(inner_radius: float = INNER_RADIUS, thickness: float = THICKNESS, angle: float = ANGLE):
    """The sector as a build123d Face (XY plane, mm): from the x axis, ``angle`` degrees counter-clockwise."""
    with bd.BuildSketch() as sketch:
        with bd.BuildLine():
            outer = bd.CenterArc((0, 0), inner_radius + thickness, 0, angle)
            inner = bd.CenterArc((0, 0), inner_radius, 0, angle)
            bd.Line(outer @ 0, inner @ 0)
            bd.Line(outer @ 1, inner @ 1)
        bd.make_face()
    return sketch.sketch.faces()[0]


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("sector_model.png")
