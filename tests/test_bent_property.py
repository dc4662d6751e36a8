"""Random sheet-metal profiles as users draw them: each is meshed right (by an independent judge) or refused."""

from __future__ import annotations

import numpy as np
from helpers import coverage_problems

import quadlayer_cad as ql
from quadlayer_cad.cad.profiles import bent_polygon, bent_strip


def _random_profile(rng: np.random.Generator):
    """A sheet of thickness t bent 1 to 3 times by 10° to 150° either way, flanges 3t to 30 long: drawn
    sharp, press-braked (inner radius 0), with small fillets (0.1 t) or with fillets of radius t."""
    t = rng.uniform(0.5, 3)
    bends = int(rng.integers(1, 4))
    turns = rng.choice([-1, 1], bends) * rng.uniform(10, 150, bends)
    heading, points = 0.0, [np.zeros(2)]
    for k, length in enumerate(rng.uniform(3 * t, 30, bends + 1)):
        heading += np.radians(turns[k - 1]) if k else 0.0
        points.append(points[-1] + length * np.array([np.cos(heading), np.sin(heading)]))
    kind = rng.choice(["sharp", "press brake", "small fillets", "fillets"])
    inner = {"press brake": 0.0, "small fillets": 0.1 * t, "fillets": t}.get(kind)
    face = bent_polygon(np.array(points), t) if inner is None else bent_strip(np.array(points), inner + t / 2, t)
    return face, t, kind


def test_random_bent_profiles_are_meshed_right_or_refused():
    rng = np.random.default_rng(7)
    meshed, tried = 0, 0
    while tried < 24:
        try:
            face, t, kind = _random_profile(rng)
        except ql.GeometryError:  # bends that overlap: no profile to mesh
            continue
        tried += 1
        layers, size = int(rng.integers(1, 4)), float(rng.uniform(0.5, 2) * t)
        try:
            mesh = ql.mesh_face(face, size=size, layers=layers)
        except ql.QuadLayerError:
            continue  # refused, saying why (a profile that crosses itself, a fold that touches)
        assert coverage_problems(mesh, face, corner_degrees=0.5) == [], (kind, layers, size)
        assert mesh.quality()["min_scaled_jacobian"] > 0.3, (kind, layers, size)
        meshed += 1
    assert meshed >= 20  # not by refusing them
