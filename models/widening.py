"""A gently curved strip whose width grows linearly from 1 to 6: for partially multi-layered meshes.

With ``width_threshold`` it gets one layer where it is narrow and more where it is wide.
Run it: ``python models/widening.py`` writes widening_model.png (threshold 2, up to 2 layers).
"""

import numpy as np

from quadlayer_cad.cad.profiles import offset_strip

MIN_WIDTH = 1.0
MAX_WIDTH = 6.0
SIZE = MIN_WIDTH


def model(min_width: float = MIN_WIDTH, max_width: float = MAX_WIDTH, length: float = 60.0):
    """The widening strip as a build123d Face."""
    x = np.linspace(0.0, length, 60)
    centerline = np.column_stack([x, 4.0 * np.sin(np.pi * x / length)])
    return offset_strip(centerline, lambda t: min_width + (max_width - min_width) * t, samples=60)


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE, width_threshold=2.0)
    print(mesh, mesh.quality())
    mesh.plot("widening_model.png")
