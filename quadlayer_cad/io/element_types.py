"""Which Abaqus element a quad mesh is written as, chosen by analysis: plane stress, plane strain, axisymmetric.

=============  =============================  =====================================================
analysis       4-node elements                what the letters say
=============  =============================  =====================================================
plane stress   CPS4, CPS4R                    R: reduced integration (one point, hourglass control)
plane strain   CPE4, CPE4R, CPE4H, CPE4RH     H: hybrid (pressure as an unknown: incompressible
axisymmetric   CAX4, CAX4R, CAX4H, CAX4RH        rubber); plane stress has none (the thickness
                                                 strain takes up the volume change)
=============  =============================  =====================================================

A second-order mesh (``order=2``) is written with the 8-node elements of the same names: CPS8, CPE8RH,
CAX8H, ...

CalculiX reads the same file (``solver="calculix"``): it has these elements but the hybrid ones (it asks for
a slightly compressible rubber instead), and numbers a quad's faces, a hexahedron's and a wedge's as
Abaqus does (its manual, "*DFLUX"/"*DLOAD": face 1 = nodes 1-2, ... 4 = 4-1).

The nodes of a 2D analysis are written in the face's own plane (x, y). Axisymmetric: x is the radius r
and y the axis of revolution, so every node must lie at x >= 0 (a section drawn on build123d's Plane.XZ
has x = X and y = Z).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum

from ..errors import OptionError

__all__ = ["Analysis", "Solver", "ElementType", "element_type", "for_solver"]


class Analysis(Enum):
    """The 2D analysis a mesh is written for."""

    PLANE_STRESS = "plane_stress"
    PLANE_STRAIN = "plane_strain"
    AXISYMMETRIC = "axisymmetric"


class Solver(Enum):
    """The FE code an .inp file is written for."""

    ABAQUS = "abaqus"
    CALCULIX = "calculix"


def for_solver(name: str, hybrid: bool, solver: "Solver | str") -> Solver:
    """``solver`` as a :class:`Solver`, or OptionError for an unknown one or an element type ``name`` it does not have."""
    try:
        chosen = solver if isinstance(solver, Solver) else Solver(str(solver).strip().lower())
    except ValueError:
        raise OptionError(f"unknown solver {solver!r}; expected one of {', '.join(s.value for s in Solver)}") from None
    if chosen is Solver.CALCULIX and hybrid:
        raise OptionError(f"CalculiX has no hybrid elements ({name}); it takes rubber as slightly compressible instead: write "
                          "hybrid=False for CalculiX, or solver='abaqus'")
    return chosen


_PREFIX = {Analysis.PLANE_STRESS: "CPS", Analysis.PLANE_STRAIN: "CPE", Analysis.AXISYMMETRIC: "CAX"}
_NAME = re.compile(r"^(CPS|CPE|CAX)([48])(R?)(H?)$")


@dataclass(frozen=True)
class ElementType:
    """An Abaqus continuum quad: its analysis, reduced integration (R), hybrid (H), order (1: 4 nodes, 2: 8 nodes)."""

    analysis: Analysis = Analysis.PLANE_STRESS
    reduced: bool = False
    hybrid: bool = False
    order: int = 1

    def __post_init__(self) -> None:
        if self.hybrid and self.analysis is Analysis.PLANE_STRESS:
            raise OptionError("plane stress has no hybrid elements (there is no CPS4H: the thickness strain takes up the volume "
                              "change); for incompressible rubber use plane_strain or axisymmetric with hybrid=True")

    @property
    def name(self) -> str:
        """The Abaqus name: CPS4, CPE4RH, CAX4H, ..."""
        return f"{_PREFIX[self.analysis]}{4 * self.order}{'R' if self.reduced else ''}{'H' if self.hybrid else ''}"

    @classmethod
    def from_name(cls, name: str) -> "ElementType":
        """The element type an Abaqus name stands for; OptionError for a name that is not one of the table's."""
        match = _NAME.match(str(name).strip().upper()) if isinstance(name, str) else None
        if match is None:
            raise OptionError(f"unknown element type {name!r}; expected one of {', '.join(_ALL_NAMES)} (or their 8-node forms, "
                              "CPS8, ...)")
        prefix, nodes, reduced, hybrid = match.groups()
        analysis = next(a for a, p in _PREFIX.items() if p == prefix)
        return cls(analysis, bool(reduced), bool(hybrid), int(nodes) // 4)


def element_type(analysis: Analysis | str = Analysis.PLANE_STRESS, *, reduced: bool = False, hybrid: bool = False,
                 name: str | None = None) -> ElementType:
    """The element type of ``analysis`` (an :class:`Analysis` or its value, "plane_strain", ...) with reduced
    integration and/or hybrid pressure; or, given ``name`` (CPE4H, ...), the one it names. OptionError for an
    analysis that is not one of them, or a combination Abaqus has no element for."""
    if name is not None:
        if analysis is not Analysis.PLANE_STRESS or reduced or hybrid:
            raise OptionError(f"give the element type by name ({name!r}) or by analysis, reduced and hybrid, not both")
        return ElementType.from_name(name)
    if isinstance(analysis, str) and not isinstance(analysis, Analysis):
        try:
            analysis = Analysis(analysis.strip().lower().replace(" ", "_").replace("-", "_"))
        except ValueError:
            raise OptionError(f"unknown analysis {analysis!r}; expected one of {', '.join(a.value for a in Analysis)}") from None
    if not isinstance(analysis, Analysis):
        raise OptionError(f"analysis must be an Analysis or one of {', '.join(a.value for a in Analysis)}; got {analysis!r}")
    for flag, value in (("reduced", reduced), ("hybrid", hybrid)):
        if not isinstance(value, bool):
            raise OptionError(f"{flag} must be True or False; got {value!r}")
    return ElementType(analysis, reduced, hybrid)


_ALL_NAMES = tuple(ElementType(a, r, h).name for a in Analysis for r in (False, True) for h in (False, True)
                   if not (h and a is Analysis.PLANE_STRESS))
