"""A wavy strip whose curvature changes quickly (paper Fig. 2): where uniform nodes fail.

Run it: ``python models/wavy.py`` meshes it and writes wavy_model.png.
"""

import numpy as np

from quadlayer_cad.cad.profiles import offset_strip

THICKNESS = 2.0
MIN_WIDTH = THICKNESS
SIZE = MIN_WIDTH


def model(thickness: float = THICKNESS, amplitude: float = 4.0, length: float = 60.0):
    """The wavy strip as a build123d Face: a sine whose wavelength shortens along the strip."""
    x = np.linspace(0.0, length, 200)
    phase = 2 * np.pi * (x / 30.0 + 0.5 * (x / length) ** 2)
    centerline = np.column_stack([x, amplitude * np.sin(phase)])
    return offset_strip(centerline, lambda t: np.full_like(t, thickness), samples=160)


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("wavy_model.png")
