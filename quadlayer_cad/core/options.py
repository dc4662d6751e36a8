"""MeshOptions: every meshing option, with its default and its meaning, defined once.

``mesh_face``, ``mesh_faces``, ``mesh_strip`` and the command line all take these
options by name; :meth:`MeshOptions.from_keywords` turns the keywords into one
checked, frozen :class:`MeshOptions` and names the closest valid option when a
name is misspelt. A stack of plies (``mesh_faces``) takes only :data:`STACK_OPTIONS`.
"""

from __future__ import annotations

import difflib
import inspect
import math
from dataclasses import dataclass, field, fields, replace
from enum import Enum
from typing import Callable, Iterable

from ..errors import OptionError
from .bubbles import BubbleSettings
from .checks import whole_number
from .decomposition import WIDE_RATIO
from .layers import Toward, check_bias, check_layers, check_width_threshold
from .sizing import DEFAULT_GRADING, check_grading

__all__ = ["MeshOptions", "STACK_OPTIONS", "DEFAULT_MAX_ELEMENTS", "with_options"]

DEFAULT_MAX_ELEMENTS = 2_000_000
"""Element cap: a size field asking for more raises SizeFieldError instead of running for hours."""


def _option(default, meaning: str):
    return field(default=default, metadata={"meaning": meaning})


@dataclass(frozen=True)
class MeshOptions:
    """How to mesh, besides the element length (see :func:`quadlayer_cad.mesh_face`)."""

    layers: int = _option(1, "elements across every column (at least this many with width_threshold)")
    width_threshold: float | None = _option(
        None, "a column wider than this gets ceil(width / width_threshold) layers, with transition templates where the count changes (paper §7)"
    )
    max_layers: int = _option(2, "the most layers a column gets with width_threshold")
    bias: float | None = _option(None, "each layer is this many times as thick as its neighbour nearer `toward` (1: even layers; None: 1.75, "
                                       "less where a column has over three layers, its thickest at most 3.4 times its thinnest)")
    toward: Toward = _option(Toward.BENDS, "the side the thinnest layers are at: Toward.BENDS (the inside of each bend of a strip with smooth "
                                           "bends; even layers where it has none, and in rings, sharp bends and faces that branch), "
                                           "GAMMA1, GAMMA2, BOTH, INNER or OUTER (or 'inner', ...)")
    grading: float = _option(DEFAULT_GRADING, "neighbouring elements differ in length by at most this ratio")
    fraction: float = _option(1 / 3, "stage-1 bubble diameter over the local width, 1/10 to 1/3 (paper §6)")
    max_elements: int = _option(DEFAULT_MAX_ELEMENTS, "a size field asking for more elements than this is refused")
    smooth: bool = _option(True, "slide the boundary nodes along their edges to fix and improve elements")
    settings: BubbleSettings = _option(BubbleSettings(), "constants of the bubble dynamics (quadlayer_cad.BubbleSettings)")
    hub_ratio: float = _option(WIDE_RATIO, "where a face branches, a piece this many times as wide as its arms (a hub, a blob) is meshed "
                                    "as one all-quad patch, not as arms")
    cuts: tuple = _option((), "where a face that branches is cut across an arm: ((x0, y0), (x1, y1)) pairs of points on its boundary, "
                               "each moving the cut of the arm it crosses there")
    order: int = _option(1, "1: 4-node quads; 2: 8-node quads, their midside nodes on the exact CAD edges (mesh_face only)")
    columns: int | None = _option(None, "exactly this many columns along a strip (n elements along, spread as the size asks), for "
                                        "convergence studies; None: as many as the size asks")

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "layers", check_layers(self.layers))
        set_(self, "width_threshold", check_width_threshold(self.width_threshold))
        set_(self, "max_layers", check_layers(self.max_layers))
        ratio, side = check_bias(self.bias, self.toward)
        set_(self, "bias", ratio)
        set_(self, "toward", side)
        set_(self, "grading", check_grading(self.grading))
        if not isinstance(self.fraction, (int, float)) or isinstance(self.fraction, bool) or not (
            math.isfinite(self.fraction) and 0.1 - 1e-12 <= self.fraction <= 1 / 3 + 1e-12
        ):
            raise OptionError(f"fraction must be between 1/10 and 1/3 of the local width; got {self.fraction!r}")
        if isinstance(self.max_elements, bool) or not isinstance(self.max_elements, int) or self.max_elements < 1:
            raise OptionError(f"max_elements must be a whole number >= 1; got {self.max_elements!r}")
        if not isinstance(self.smooth, bool):
            raise OptionError(f"smooth must be True or False; got {self.smooth!r}")
        set_(self, "cuts", _checked_cuts(self.cuts))
        if isinstance(self.hub_ratio, bool) or not isinstance(self.hub_ratio, (int, float)) or not (math.isfinite(self.hub_ratio) and self.hub_ratio > 1):
            raise OptionError(f"hub_ratio must be a number above 1 (a hub this many times as wide as its arms); got {self.hub_ratio!r}")
        set_(self, "hub_ratio", float(self.hub_ratio))
        if self.columns is not None:
            set_(self, "columns", whole_number(self.columns, "columns"))
        if isinstance(self.order, bool) or self.order not in (1, 2):
            raise OptionError(f"order must be 1 (4-node quads) or 2 (8-node quads); got {self.order!r}")
        if not isinstance(self.settings, BubbleSettings):
            raise OptionError(f"settings must be a quadlayer_cad.BubbleSettings; got {type(self.settings).__name__}")

    @classmethod
    def from_keywords(cls, keywords: dict, caller: str, allowed: Iterable[str] | None = None) -> "MeshOptions":
        """The options named in ``keywords``, the others at their defaults.

        Raises OptionError for a name that is no option (naming the closest one) or that
        ``caller`` cannot use (not in ``allowed``, when given), and for a bad value.
        """
        names = [f.name for f in fields(cls)]
        for name in keywords:
            if name not in names:
                close = difflib.get_close_matches(name, names + ["ends", "name", "names"], n=1)
                hint = f"; did you mean {close[0]!r}?" if close else ""
                raise OptionError(f"{caller}() has no option {name!r}{hint} Its options: {', '.join(names)}")
            if allowed is not None and name not in allowed:
                raise OptionError(f"{caller}() cannot use the option {name!r}: a stack of plies takes {', '.join(allowed)}")
        return cls(**keywords)

    def but(self, **changes) -> "MeshOptions":
        """These options with some changed (checked again)."""
        return replace(self, **changes)


def _checked_cuts(cuts) -> tuple:
    """``cuts`` as a tuple of ((x0, y0), (x1, y1)) float pairs, or OptionError naming the bad one."""
    try:
        made = tuple(tuple((float(x), float(y)) for x, y in cut) for cut in cuts)
    except (TypeError, ValueError):
        raise OptionError(f"cuts must be pairs of points ((x0, y0), (x1, y1)); got {cuts!r:.80}") from None
    for cut in made:
        if len(cut) != 2 or not all(math.isfinite(v) for point in cut for v in point) or cut[0] == cut[1]:
            raise OptionError(f"a cut must be two different finite points ((x0, y0), (x1, y1)); got {cut!r}")
    return made


STACK_OPTIONS = ("layers", "grading", "fraction", "max_elements", "smooth", "settings")
"""The options a stack of plies takes (``mesh_faces``): layers per ply, no width threshold or bias yet."""


def _shown(value) -> str:
    """A default as a user would write it: Toward.GAMMA1, BubbleSettings(), 0.3333, 2000000."""
    if isinstance(value, Enum):
        return f"{type(value).__name__}.{value.name}"
    if isinstance(value, BubbleSettings):
        return "BubbleSettings()"
    return f"{value:.4g}" if isinstance(value, float) else repr(value)


def with_options(function: Callable, allowed: Iterable[str] | None = None) -> Callable:
    """``function`` (which takes ``**options``) with the options in its signature and docstring, so
    that ``help()`` lists each with its default and meaning; ``allowed``: the ones it takes."""
    allowed = set(allowed) if allowed is not None else None
    chosen = [f for f in fields(MeshOptions) if allowed is None or f.name in allowed]
    signature = inspect.signature(function)
    parameters = [p for p in signature.parameters.values() if p.kind is not inspect.Parameter.VAR_KEYWORD]
    parameters += [inspect.Parameter(f.name, inspect.Parameter.KEYWORD_ONLY, default=f.default, annotation=f.type) for f in chosen]
    function.__signature__ = signature.replace(parameters=parameters)
    lines = [f"    {f.name}={_shown(f.default)}: {f.metadata['meaning']}" for f in chosen]
    heading = "\n\n    Options (keywords; a misspelt one raises OptionError naming the closest):\n\n"
    function.__doc__ = (function.__doc__ or "").rstrip() + heading + "\n".join(lines) + "\n"
    return function
