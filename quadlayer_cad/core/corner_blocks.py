"""Templates for the corner blocks of sharp bends (and the quarters of round end caps).

A block has a corner R inside the face's material and two straight sides from it, the node
columns ``a`` (R to F_a) and ``b`` (R to F_b), already meshed; its third side, the *rim*, is
the face's boundary from F_a to F_b. :func:`grid_block` puts a corner X on the rim and meshes
R, F_a, X, F_b as one structured grid (cut A's fractions repeated from F_b to X, cut B's from
F_a to X: with k layers on both, k × k); right for a sharp outer corner X = O::

    F_b ----- X            F_b --- C2 ----             three patches round a node C inside
     |        |             |       \\      \\           (:func:`three_sided_block`), so that
     |  grid  |             |  at R  C ---- C1         no element has a corner of nearly 180°
     |        |             |       /        |         on a smooth rim
     R ----- F_a            R ---- S_a ---- F_a

:func:`round_block` takes whichever of the two is better where the rim is smooth.
"""

from __future__ import annotations

import numpy as np

from .assembly import Assembly, Rim
from .curve import Curve
from .intersect import intersect_lines
from .planar import norms, turn_degrees
from .quality import scaled_jacobian

__all__ = ["grid_block", "grid_block_ids", "three_sided_block", "spread_on_rim", "round_block", "best_block", "fillet_corner_block"]


def _fractions(points: np.ndarray) -> np.ndarray:
    along = np.concatenate([[0.0], norms(points[1:] - points[:-1]).cumsum()])
    return along / along[-1]


def grid_block(assembly: Assembly, rim: Rim, a: np.ndarray, b: np.ndarray, u_a: float, u_b: float, u_x: float) -> np.ndarray:
    """The block R, F_a, X, F_b as one grid, X at parameter u_x of the rim (F_a at u_a, F_b at u_b);
    a (k_a + 1,), b (k_b + 1,): node indices from R to F_a and to F_b. Its quads (k_a k_b, 4)."""
    return grid_block_ids(assembly, rim, a, b, u_a, u_b, u_x)[0]


def grid_block_ids(assembly: Assembly, rim: Rim, a: np.ndarray, b: np.ndarray, u_a: float, u_b: float,
                   u_x: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`grid_block`'s quads, cell (i, j) at row i k_b + j, and its grid's node indices (k_a + 1, k_b + 1):
    node (i, j) is i along a and j along b from R."""
    u_right = u_a + _fractions(assembly.nodes[b]) * (u_x - u_a)  # F_a -> X, as many nodes as cut B
    u_top = u_b + _fractions(assembly.nodes[a]) * (u_x - u_b)  # F_b -> X, as many as cut A
    new = assembly.rim_nodes(rim, np.concatenate([u_right[1:], u_top[1:-1]]))  # X once; F_a and F_b are the cuts'
    right = np.concatenate([[a[-1]], new[: len(b) - 1]])
    top = np.concatenate([[b[-1]], new[len(b) - 1 :], [right[-1]]])
    return assembly.patch_grid(a, right, top, b)


def three_sided_block(assembly: Assembly, rim: Rim, a: np.ndarray, b: np.ndarray, u_a: float, u_b: float) -> np.ndarray:
    """The block R, F_a, F_b (the rim smooth from F_a at u_a to F_b at u_b) as three patches round a node
    inside, each joined to a point of a side: p_a + p_b segments on the rim, p_a of a and p_b of b at R,
    as even as the counts k_a, k_b >= 2 allow. Its quads."""
    k_a, k_b = len(a) - 1, len(b) - 1
    p_a = (k_a + 1) // 2
    p_b = p_a - (k_a - k_b)
    if p_b < 1 or k_a - p_a < 1:
        p_b = (k_b + 1) // 2
        p_a = p_b + (k_a - k_b)
    u = np.linspace(u_a, u_b, p_a + p_b + 1)
    arc = np.concatenate([[a[-1]], assembly.rim_nodes(rim, u[1:-1]), [b[-1]]])
    s_a, s_b, s_c = a[p_a], b[p_b], arc[p_b]
    centre = int(assembly.add_nodes(assembly.nodes[[s_a, s_b, s_c]].mean(axis=0)[None])[0])
    spoke_a, spoke_b, spoke_c = assembly.spoke(s_a, centre, p_b), assembly.spoke(s_b, centre, p_a), assembly.spoke(s_c, centre, k_a - p_a)
    return np.concatenate([
        assembly.patch(a[: p_a + 1], spoke_a, spoke_b, b[: p_b + 1]),  # at R
        assembly.patch(a[p_a:], arc[: p_b + 1], spoke_c[::-1], spoke_a),  # at F_a
        assembly.patch(spoke_b, spoke_c[::-1], arc[p_b:][::-1], b[p_b:]),  # at F_b
    ])


_RIM_SAMPLES = 65  #: tangents along a block's rim, for how it turns


def spread_on_rim(curve: Curve, u_a: float, u_b: float, segments: int) -> np.ndarray:
    """Parameters (segments + 1,) from u_a to u_b on ``curve`` at even parts of its length and of its turn there, half
    each: a rim that turns evenly (an arc) is cut evenly, and one that turns at a small fillet between straight runs
    (a bend whose outer corner is rounded by less than the sheet is thick) gets nodes in the fillet, whose chord would
    otherwise leave it out."""
    u = np.linspace(u_a, u_b, _RIM_SAMPLES)
    points, tangents = curve.point_and_tangent(u)
    length = np.concatenate([[0.0], norms(np.diff(points, axis=0)).cumsum()])
    turned = np.concatenate([[0.0], np.abs(turn_degrees(tangents[:-1], tangents[1:])).cumsum()])
    measure = length / length[-1]
    if turned[-1] > 1e-9:
        measure = 0.5 * (measure + turned / turned[-1])
    at = np.interp(np.linspace(0.0, 1.0, segments + 1), measure, u)
    at[0], at[-1] = u_a, u_b
    return at


def round_block(assembly: Assembly, rim: Rim, a: np.ndarray, b: np.ndarray, u_a: float, u_b: float, u_x: float) -> np.ndarray:
    """The better (by smallest scaled Jacobian) of :func:`grid_block` (X at u_x) and
    :func:`three_sided_block` for a block whose rim is smooth; the grid alone where a side has one
    segment. Its quads; ``assembly`` takes the nodes of the one chosen."""
    if min(len(a), len(b)) < 3:
        return grid_block(assembly, rim, a, b, u_a, u_b, u_x)
    return best_block(assembly, [lambda twin: grid_block(twin, rim, a, b, u_a, u_b, u_x),
                                 lambda twin: three_sided_block(twin, rim, a, b, u_a, u_b)])


def best_block(assembly: Assembly, makers: list, real_edges: int | None = None) -> np.ndarray:
    """The quads of whichever template (each a function of an assembly, returning its quads) has the best worst
    element, each tried on a copy of ``assembly`` (a maker may return None: it has nothing other than the others to
    offer); ``assembly`` takes the nodes and sets of the one chosen. With ``real_edges`` (the face's edge count: those
    after it are cuts), each is rated by the worst element round it once smoothed
    (:meth:`~quadlayer_cad.core.assembly.Assembly.smoothed_worst`), the first kept on a tie."""
    tries = [assembly.copy() for _ in makers]
    made = [make(twin) for make, twin in zip(makers, tries)]
    tries, made = [t for t, m in zip(tries, made) if m is not None], [m for m in made if m is not None]
    if len(made) == 1:
        rating = [0.0]
    elif real_edges is None:
        rating = [scaled_jacobian(twin.nodes, quads).min() for twin, quads in zip(tries, made)]
    else:
        rating = [twin.smoothed_worst(quads, real_edges) for twin, quads in zip(tries, made)]
    best = int(np.argmax(np.round(rating, 9)))
    assembly.__dict__.update(tries[best].__dict__)
    return made[best]


def fillet_corner_block(assembly: Assembly, fillet: Rim, rim: Rim, a: np.ndarray, b: np.ndarray, v: tuple[float, float],
                        u: tuple[float, float, float], along: int) -> tuple[np.ndarray, np.ndarray] | None:
    """The block of an inner fillet (from v[0] at T_a to v[1] at T_b on ``fillet``) inside a sharp outer corner O
    (u = parameters of F_a, O and F_b on ``rim``), so that O is the corner of one element only: the
    sharp-corner grid k x k at O whose inner corner is the fillet's middle M, and a patch k x ``along``
    on either side, between a cut and the line from M across to the outer side (X before O, Z after)::

        T_b --- F_b             a (k + 1,): node indices from T_a to F_a; b: from T_b to F_b
         \\  P_B  |
          M ---- Z              None where X or Z would not lie between its foot and O
         /|  P_O |
    T_a / P_A    |
     |   |       |
    F_a --X----- O

    Its quads and each one's layer, counted from the fillet."""
    nodes = assembly.nodes
    u_a, u_o, u_b = u
    if u_o is None:  # no outer corner O to give an element of its own
        return None
    middle = fillet.curve.point(np.array([0.5 * (v[0] + v[1])]))[0]
    hits = []
    for foot, cut, lo, hi in ((u_a, a, u_a, u_o), (u_b, b, u_o, u_b)):
        direction = nodes[cut[-1]] - nodes[cut[0]]  # across the strip, as the cut
        t, ok = intersect_lines(rim.curve, middle[None], direction[None], np.array([0.5 * (lo + hi)]))
        if not ok[0] or not lo < t[0] < hi:
            return None
        hits.append(float(t[0]))
    u_x, u_z = hits
    k = len(a) - 1
    m = assembly.rim_nodes(fillet, np.array([0.5 * (v[0] + v[1])]))[0]
    half_a = np.linspace(v[0], 0.5 * (v[0] + v[1]), along + 1)[1:-1]
    half_b = np.linspace(v[1], 0.5 * (v[0] + v[1]), along + 1)[1:-1]
    left_a = np.concatenate([[a[0]], assembly.rim_nodes(fillet, half_a), [m]])  # T_a -> M
    left_b = np.concatenate([[b[0]], assembly.rim_nodes(fillet, half_b), [m]])  # T_b -> M
    x, o, z = assembly.rim_nodes(rim, np.array([u_x, u_o, u_z]))
    to_x = np.concatenate([[a[-1]], assembly.rim_nodes(rim, np.linspace(u_a, u_x, along + 1)[1:-1]), [x]])  # F_a -> X
    to_z = np.concatenate([[b[-1]], assembly.rim_nodes(rim, np.linspace(u_b, u_z, along + 1)[1:-1]), [z]])  # F_b -> Z
    x_o = np.concatenate([[x], assembly.rim_nodes(rim, np.linspace(u_x, u_o, k + 1)[1:-1]), [o]])
    z_o = np.concatenate([[z], assembly.rim_nodes(rim, np.linspace(u_z, u_o, k + 1)[1:-1]), [o]])
    m_x, m_z = assembly.spoke(m, x, k), assembly.spoke(m, z, k)
    quads = np.concatenate([
        assembly.patch(a, to_x, m_x, left_a),  # P_A: cut A, F_a -> X, M -> X, T_a -> M
        assembly.patch(m_x, x_o, z_o, m_z),  # P_O: the grid at O, its corner M opposite
        assembly.patch(b, to_z, m_z, left_b),  # P_B
    ])
    i, j = np.meshgrid(np.arange(k), np.arange(k), indexing="ij")
    side_layers = np.repeat(np.arange(k), along)
    return quads, np.concatenate([side_layers, np.maximum(i, j).ravel(), side_layers])
