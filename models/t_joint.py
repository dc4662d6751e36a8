"""A T-joint: a stem square onto a bar, sharp or with weld fillets in its two inner corners (a web on a
flange, a stiffener on a plate, a rib on a wall).

Run it: ``python models/t_joint.py`` meshes the sharp T and the welded one and writes t_joint_model.png
and t_joint_welded_model.png. The face branches: it is cut where the stem meets the bar, each arm meshed
as a strip and the junction between them mapped (element sets FACE_ARM_k and FACE_JUNCTION_0).
"""

import build123d as bd

THICKNESS = 2.0  #: the bar's thickness (mm), the minimum width
STEM_THICKNESS = 2.0  #: the stem's (mm)
BAR_LENGTH = 60.0  #: (mm)
STEM_HEIGHT = 30.0  #: from the bar's underside to the stem's end (mm)
WELD_RADIUS = 1.0  #: the welded T's fillet radius in its inner corners (mm)
MIN_WIDTH = THICKNESS
SIZE = MIN_WIDTH


def model(thickness: float = THICKNESS, stem_thickness: float = STEM_THICKNESS, bar_length: float = BAR_LENGTH,
          stem_height: float = STEM_HEIGHT, weld_radius: float = 0.0):
    """The T as a build123d Face (XY plane, mm): the bar along x with its top at y = 0, the stem down from its
    middle; ``weld_radius`` > 0 rounds the two inner corners."""
    b, s = bar_length / 2, stem_thickness / 2
    face = bd.Face(bd.Wire.make_polygon([(-b, 0), (-b, -thickness), (-s, -thickness), (-s, -thickness - stem_height),
                                         (s, -thickness - stem_height), (s, -thickness), (b, -thickness), (b, 0)], close=True))
    if weld_radius > 0:
        inner = [v for v in face.vertices() if abs(v.Y + thickness) < 1e-9 and abs(abs(v.X) - s) < 1e-9]
        face = face.fillet_2d(weld_radius, inner)
    return face


face = model()
welded_face = model(weld_radius=WELD_RADIUS)

if __name__ == "__main__":
    import quadlayer_cad as ql

    for name, shape in (("t_joint", face), ("t_joint_welded", welded_face)):
        mesh = ql.mesh_face(shape, size=SIZE)
        print(name, mesh, mesh.quality())
        mesh.plot(f"{name}_model.png")
