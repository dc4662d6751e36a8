"""Shared test strips and timing helpers for the benchmark scripts."""

from __future__ import annotations

import time

import numpy as np


def curvy_strip(elements: int, width: float = 1.0, amplitude: float = 3.0, wavelength: float = 20.0):
    """Γ1, Γ2 (BSplineCurves) of a sine strip long enough for about ``elements`` square elements."""
    from quadlayer_cad import BSplineCurve

    length = elements * width / 1.19  # the sine's arc length is about 1.19 times its run
    n = max(400, int(2 * length / width))
    x = np.linspace(0.0, length, n)
    k = 2 * np.pi / wavelength
    centre = np.column_stack([x, amplitude * np.sin(k * x)])
    d = np.column_stack([np.ones(n), amplitude * k * np.cos(k * x)])
    normal = np.column_stack([-d[:, 1], d[:, 0]]) / np.linalg.norm(d, axis=1)[:, None]
    return BSplineCurve.interpolate(centre + width / 2 * normal), BSplineCurve.interpolate(centre - width / 2 * normal)


def best_time(function, repeat: int = 3):
    """(best wall time in seconds, last result) of ``repeat`` calls."""
    return best_times({"only": function}, repeat)["only"]


def best_times(functions: dict, repeat: int = 3) -> dict:
    """{name: (best wall time in seconds, last result)} over ``repeat`` rounds, each round calling
    every function once in turn: on a machine whose speed drifts, all of them see the drift alike."""
    best = {name: (np.inf, None) for name in functions}
    for _ in range(repeat):
        for name, function in functions.items():
            started = time.perf_counter()
            result = function()
            best[name] = (min(best[name][0], time.perf_counter() - started), result)
    return best


def counter_clockwise(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """Quads (M, 4) with each clockwise one reversed (gmsh orients by its surface normal)."""
    from quadlayer_cad.core.quality import signed_area

    flip = signed_area(nodes, quads) < 0
    out = quads.copy()
    out[flip] = out[flip][:, ::-1]
    return out


def gmsh_transfinite(gamma1, gamma2, elements: int, samples: int = 2000, kernel: str = "occ"):
    """gmsh's transfinite + recombine single-layer mesh of the same strip: (nodes (N, 2), quads (M, 4)).

    The sides enter gmsh as interpolating splines through ``samples`` points each,
    in gmsh's OCC kernel (``kernel="occ"``, a B-spline as from a CAD import) or in
    its built-in kernel (``"geo"``, a Catmull-Rom spline: much faster to mesh on long
    strips); both long sides get ``elements`` + 1 nodes spread uniformly by length,
    which is what a user does by hand for a thin strip. Only nodes of quads are returned.
    """
    import gmsh

    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        factory = {"occ": gmsh.model.occ, "geo": gmsh.model.geo}[kernel]
        s = np.linspace(0.0, 1.0, samples)
        curves = []
        for curve in (gamma1, gamma2):
            points = [factory.addPoint(x, y, 0.0) for x, y in curve.point(s)]
            curves.append((factory.addSpline(points), points[0], points[-1]))
        (c1, a1, b1), (c2, a2, b2) = curves
        end1, end2 = factory.addLine(a2, a1), factory.addLine(b1, b2)
        loop = factory.addCurveLoop([c1, end2, -c2, end1])
        surface = factory.addPlaneSurface([loop])
        factory.synchronize()
        for c in (c1, c2):
            gmsh.model.mesh.setTransfiniteCurve(c, elements + 1)
        for c in (end1, end2):
            gmsh.model.mesh.setTransfiniteCurve(c, 2)
        gmsh.model.mesh.setTransfiniteSurface(surface)
        gmsh.model.mesh.setRecombine(2, surface)
        gmsh.model.mesh.generate(2)
        tags, coords, _ = gmsh.model.mesh.getNodes()
        types, _, connectivity = gmsh.model.mesh.getElements(2)
        quads = np.asarray(connectivity[list(types).index(3)], dtype=np.int64).reshape(-1, 4)
        index = np.empty(int(tags.max()) + 1, dtype=np.int64)
        index[tags.astype(np.int64)] = np.arange(len(tags))
        nodes, quads = np.asarray(coords).reshape(-1, 3)[:, :2], index[quads]
        used, quads = np.unique(quads, return_inverse=True)  # the geo kernel also meshes every spline point
        nodes, quads = nodes[used], quads.reshape(-1, 4)
        return nodes, counter_clockwise(nodes, quads)
    finally:
        gmsh.finalize()


def _high_water_mb() -> float:
    """This process's peak resident size (VmHWM, MB). Unlike getrusage's ru_maxrss it does not start
    from the parent's size at fork."""
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmHWM:"):
                return float(line.split()[1]) / 1024.0
    raise RuntimeError("no VmHWM in /proc/self/status")


def _child(queue, function, args):
    before = _high_water_mb()
    function(*args)
    queue.put(_high_water_mb() - before)


def peak_memory_mb(function, *args) -> float:
    """Growth of the peak resident memory (MB) while ``function(*args)`` runs in a fresh process.

    A child process (spawned, so nothing is shared) reads its own high-water
    mark before and after the call: this sees numpy's and gmsh's C++ allocations alike.
    """
    import multiprocessing as mp

    context = mp.get_context("spawn")
    queue = context.Queue()
    process = context.Process(target=_child, args=(queue, function, args))
    process.start()
    result = queue.get(timeout=3600)
    process.join()
    return result


def quadlayer_strip(elements: int) -> None:
    """Make the curvy strip and mesh it with quadlayer_cad (for peak_memory_mb)."""
    import quadlayer_cad as ql

    g1, g2 = curvy_strip(elements)
    ql.mesh_strip(g1, g2, size=1.0)


def gmsh_samples(elements: int) -> int:
    """Points per side given to gmsh's spline: one every 5 elements, at least 2000."""
    return max(2000, elements // 5)


def gmsh_strip(elements: int, kernel: str = "occ") -> None:
    """Make the curvy strip and mesh it with gmsh transfinite (for peak_memory_mb)."""
    g1, g2 = curvy_strip(elements)
    gmsh_transfinite(g1, g2, elements, gmsh_samples(elements), kernel)
