"""A load case end to end: the tire section of models/tire.py meshed, inflated by a pressure on its INNER surface with
its bead ends (PI1, PI2) held, and solved in plane strain by scikit-fem (the ``fea`` extra): small strain, linear
elastic, a stand-in for the rubber. Writes tire_inflation.png (the deformed section, magnified) and prints the
displacement and the check that the reactions at the beads balance the pressure's resultant.

    python docs/examples/tire_inflation.py [OUTPUT.png]
"""

from __future__ import annotations

import runpy
import sys
from pathlib import Path

import numpy as np

import quadlayer_cad as ql

YOUNG = 1000.0  #: MPa: the cord-reinforced rubber of a carcass, smeared (a stand-in: linear, small strain)
POISSON = 0.45
PRESSURE = 0.25  #: MPa on the inner surface (2.5 bar)


def solve(mesh: ql.QuadMesh, pressure: float = PRESSURE) -> dict:
    """Displacements (N, 2) of the section under ``pressure`` on SURF_INNER, beads held; the load's resultant and the
    reactions' (2,) each."""
    from skfem import Basis, ElementQuad1, ElementVector, FacetBasis, LinearForm, MeshQuad1, asm, condense, solve
    from skfem.models.elasticity import lame_parameters, linear_elasticity

    fe_mesh = MeshQuad1(mesh.nodes.T.copy(), mesh.quads.T.copy())
    element = ElementVector(ElementQuad1())
    basis = Basis(fe_mesh, element)
    stiffness = asm(linear_elasticity(*lame_parameters(YOUNG, POISSON)), basis)  # plane strain
    facet_of = {tuple(f): k for k, f in enumerate(fe_mesh.facets.T.tolist())}
    elements, sides = mesh.surfaces["INNER"]
    a, b = mesh.quads[elements, sides], mesh.quads[elements, (sides + 1) % 4]
    inner = FacetBasis(fe_mesh, element, facets=np.array([facet_of[(min(i, j), max(i, j))] for i, j in zip(a, b)]))

    @LinearForm
    def pushed(v, w):  # the pressure pushes against the outward normal
        return -pressure * (w.n[0] * v[0] + w.n[1] * v[1])

    load = asm(pushed, inner)
    held = basis.get_dofs(nodes=np.concatenate([mesh.node_sets["PI1"], mesh.node_sets["PI2"]])).all()
    u = solve(*condense(stiffness, load, D=held))
    reaction = stiffness @ u - load
    x, y = basis.nodal_dofs
    return {"u": np.column_stack([u[x], u[y]]), "load": np.array([load[x].sum(), load[y].sum()]),
            "reaction": np.array([reaction[x].sum(), reaction[y].sum()])}


def main(out: str = "tire_inflation.png") -> dict:
    from quadlayer_cad.io.plot import draw_quads, new_figure, save_figure

    tire = runpy.run_path(str(Path(__file__).resolve().parents[2] / "models" / "tire.py"), run_name="example")
    mesh = ql.mesh_face(tire["face"], size=tire["SIZE"] / 2, layers=4)
    result = solve(mesh)
    u = result["u"]
    scale = 0.1 * float(np.ptp(mesh.nodes, axis=0).max()) / max(float(np.abs(u).max()), 1e-300)
    fig, ax = new_figure(mesh.nodes, f"inflated by {PRESSURE} MPa on SURF_INNER, beads held: displacement x {scale:.0f}")
    draw_quads(ax, mesh.nodes, mesh.quads)
    draw_quads(ax, mesh.nodes + scale * u, mesh.quads, np.linalg.norm(u[mesh.quads].mean(axis=1), axis=1) / np.abs(u).max(),
               "displacement / its largest")
    save_figure(fig, out)
    print(f"{len(mesh.quads)} quads; largest displacement {np.abs(u).max():.3g} mm; pressure resultant {result['load'].round(3)} N/mm, "
          f"reactions at the beads {result['reaction'].round(3)} N/mm")
    return result


if __name__ == "__main__":
    main(*sys.argv[1:])
