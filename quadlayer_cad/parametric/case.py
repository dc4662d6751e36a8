"""One case of a sweep: its key, and the task a worker runs for it.

A case is (the model, its parameters, the mesh options). Its key is the SHA-256 of all three in a
canonical form: of the model script's bytes (or, for a function, of its source), of the parameters
and of the options, so a changed script, value or option is a new case and an unchanged one is the
same case in every run. The task builds the face, meshes it, writes the mesh file and then, last,
the case's record (:mod:`~quadlayer_cad.parametric.store`); a model or mesh that raises gives a record
that says so.
"""

from __future__ import annotations

import hashlib
import inspect
import json
import os
import socket
import time
import traceback
from pathlib import Path
from typing import Callable

from ..errors import ModelError

__all__ = ["case_key", "model_digest", "run_case", "MESH_OPTIONS"]

MESH_OPTIONS = ("layers", "width_threshold", "max_layers", "bias", "toward", "grading", "hub_ratio", "cuts", "ends")
"""The options of :func:`~quadlayer_cad.mesh_face` a sweep passes on (the command line's ``quadlayer mesh`` ones)."""


def model_digest(model: str | os.PathLike | Callable) -> str:
    """The SHA-256 (hex) that stands for a model: of a script's bytes, or of a function's module and source."""
    if callable(model):
        try:
            source = inspect.getsource(model)
        except (OSError, TypeError):  # defined where its source cannot be read: its bytecode
            source = repr(model.__code__.co_code) if hasattr(model, "__code__") else repr(model)
        text = f"{getattr(model, '__module__', '')}.{getattr(model, '__qualname__', '')}\n{source}"
        return hashlib.sha256(text.encode()).hexdigest()
    path = Path(model)
    if not path.is_file():
        raise ModelError(f"no model file {path}")
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _canonical(value):
    """A JSON-able form of a parameter or option value (numbers, text, lists; a size field by its repr)."""
    if isinstance(value, (bool, int, str)) or value is None:
        return value
    if isinstance(value, float):
        return repr(value)  # exact: 0.1 + 0.2 is not 0.3
    if isinstance(value, (list, tuple)):
        return [_canonical(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _canonical(v) for k, v in sorted(value.items())}
    if hasattr(value, "item"):  # a numpy scalar
        return _canonical(value.item())
    return repr(value)


def case_key(digest: str, parameters: dict, options: dict) -> str:
    """The case's key: 20 hex digits of the SHA-256 of the model's digest, the parameters and the mesh options."""
    text = json.dumps({"model": digest, "parameters": _canonical(parameters), "options": _canonical(options)}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:20]


def _face_and_size(model, parameters: dict, size):
    """The face a model makes with ``parameters`` and the element length (``size``, or the script's SIZE)."""
    if callable(model):
        try:
            face = model(**parameters)
        except TypeError as exc:
            raise ModelError(f"the model does not take these parameters: {exc}") from None
        namespace = {}
    else:
        from ..cad.load import load_model

        face, namespace = load_model(model, **parameters)
        if parameters and not callable(namespace.get("model")):
            raise ModelError(f"the model script {model} defines no model(); a sweep varies the keyword arguments of model(**params)")
    size = size if size is not None else namespace.get("SIZE")
    if size is None:
        from ..errors import SizeFieldError

        raise SizeFieldError("no element length: give size= (the model defines no SIZE)")
    return face, size


def run_case(model, key: str, parameters: dict, options: dict, directory: str, file_format: str = "inp",
             element_type: str | None = None) -> dict:
    """Build, mesh and write one case into ``directory`` (its mesh file ``mesh.<format>``, then ``record.json``, both
    atomically); returns the record. A model or mesh that raises gives a record with ``error`` set, not an exception."""
    from ..cad.face import mesh_face, mesh_faces
    from .store import write_record

    started = time.perf_counter()
    record = {"key": key, "parameters": parameters, "options": _canonical(options), "error": None,
              "worker": f"{socket.gethostname()}:{os.getpid()}"}
    timings = {}
    folder = Path(directory)
    for stale in folder.glob(".*") if folder.is_dir() else []:  # a temporary file of a run killed mid-write
        stale.unlink(missing_ok=True)
    try:
        mesh_options = {k: v for k, v in options.items() if k in MESH_OPTIONS and v is not None}
        face, size = _face_and_size(model, parameters, options.get("size"))
        timings["model_s"] = time.perf_counter() - started
        at = time.perf_counter()
        if isinstance(face, list):  # a stack of plies
            mesh = mesh_faces(face, size, **{k: v for k, v in mesh_options.items() if k != "ends"})
        else:
            mesh = mesh_face(face, size, **mesh_options)
        timings["mesh_s"] = time.perf_counter() - at
        at = time.perf_counter()
        mesh_file = folder / f"mesh.{file_format.lstrip('.')}"
        mesh.write(mesh_file, element_type=element_type)
        timings["write_s"] = time.perf_counter() - at
        q = mesh.quality()
        record.update(elements=int(q["elements"]), nodes=int(len(mesh.nodes)), layers=int(mesh.layers),
                      min_scaled_jacobian=float(q["min_scaled_jacobian"]), mean_scaled_jacobian=float(q["mean_scaled_jacobian"]),
                      max_aspect_ratio=float(q["max_aspect_ratio"]), inverted=int(q["inverted"]), mesh_file=mesh_file.name,
                      mesh_sha256=hashlib.sha256(mesh_file.read_bytes()).hexdigest())
    except Exception as exc:  # the case failed: say how, and go on with the others
        record["error"] = {"type": type(exc).__name__, "message": str(exc)}
        if not isinstance(exc, _expected_errors()):
            record["error"]["traceback"] = traceback.format_exc(limit=8)
    timings["total_s"] = time.perf_counter() - started
    record["timings"] = timings
    write_record(folder, record)
    return record


def _expected_errors() -> tuple[type, ...]:
    """Errors that are the case's, not a bug: ours, and a model script's own."""
    from ..errors import QuadLayerError

    return (QuadLayerError, ValueError, ArithmeticError)
