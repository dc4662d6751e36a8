"""Loading a model: a build123d/cadquery script, or a STEP or BREP file."""

from __future__ import annotations

import runpy
from pathlib import Path

from ..errors import ModelError

__all__ = ["load_model"]


def _read_step(path: Path):
    from OCP.IFSelect import IFSelect_RetDone
    from OCP.STEPControl import STEPControl_Reader

    reader = STEPControl_Reader()
    if reader.ReadFile(str(path)) != IFSelect_RetDone:
        raise ModelError(f"{path} is not a readable STEP file")
    if reader.TransferRoots() == 0:
        raise ModelError(f"{path} holds no shape")
    shape = reader.OneShape()
    if shape.IsNull():
        raise ModelError(f"{path} holds no shape")
    return shape


def _read_brep(path: Path):
    from OCP.BRep import BRep_Builder
    from OCP.BRepTools import BRepTools
    from OCP.TopoDS import TopoDS_Shape

    shape = TopoDS_Shape()
    if not BRepTools.Read_s(shape, str(path), BRep_Builder()) or shape.IsNull():
        raise ModelError(f"{path} is not a readable BREP file")
    return shape


def _run_script(path: Path) -> dict:
    try:
        return runpy.run_path(str(path), run_name="quadlayer_model")
    except SystemExit as exc:
        raise ModelError(f"the model script {path} exited ({exc.code})") from None
    except Exception as exc:
        raise ModelError(f"the model script {path} raised {type(exc).__name__}: {exc}") from exc


def load_model(path: str | Path, **parameters) -> tuple[object, dict]:
    """The face of a model file and the script's namespace (empty for CAD files).

    A script must define ``faces`` (a stack of plies, returned as a list),
    ``face``, or a function ``model(**parameters)``; with ``parameters``
    given, ``model`` is called with them.
    """
    path = Path(path)
    if not path.is_file():
        raise ModelError(f"no model file {path}")
    suffix = path.suffix.lower()
    if suffix in (".step", ".stp"):
        return _read_step(path), {}
    if suffix in (".brep", ".brp"):
        return _read_brep(path), {}
    if suffix != ".py":
        raise ModelError(f"unknown model type {suffix!r}; expected a .py script or a .step/.brep file")
    namespace = _run_script(path)
    if "model" in namespace and callable(namespace["model"]) and (parameters or "face" not in namespace):
        try:
            face = namespace["model"](**parameters)
        except TypeError as exc:
            raise ModelError(f"model() in {path} does not take these parameters: {exc}") from None
        except Exception as exc:
            raise ModelError(f"model() in {path} raised {type(exc).__name__}: {exc}") from exc
    elif "faces" in namespace:
        face = list(namespace["faces"])
    elif "face" in namespace:
        face = namespace["face"]
    else:
        raise ModelError(f"the model script {path} defines neither `face` nor `model()`")
    return face, namespace
