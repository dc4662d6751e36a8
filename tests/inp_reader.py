"""A minimal reader of the Abaqus keywords quadlayer_cad writes, independent of its writer and of meshio:
*NODE, *ELEMENT, *NSET, *ELSET, *SURFACE (TYPE=ELEMENT). Ids come back 0-based as the mesh's."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class Inp:
    nodes: np.ndarray  # (N, d)
    elements: np.ndarray  # (M, k), 0-based node indices: the first *ELEMENT block's
    element_type: str  # the first block's
    blocks: list[tuple[str, np.ndarray]] = field(default_factory=list)  # every *ELEMENT block: type, (m, k) 0-based
    node_sets: dict[str, np.ndarray] = field(default_factory=dict)
    element_sets: dict[str, np.ndarray] = field(default_factory=dict)
    surfaces: dict[str, tuple[np.ndarray, np.ndarray]] = field(default_factory=dict)  # elements (k,), side 0..3 (k,)
    heading: str = ""


def _keyword(line: str) -> tuple[str, dict[str, str]]:
    parts = [p.strip() for p in line[1:].split(",")]
    options = {}
    for p in parts[1:]:
        key, _, value = p.partition("=")
        options[key.strip().upper()] = value.strip()
    return parts[0].upper(), options


def read_inp(path) -> Inp:
    blocks: list[tuple[str, dict, list[str]]] = []
    for raw in open(path).read().splitlines():
        line = raw.strip()
        if not line or line.startswith("**"):
            continue
        if line.startswith("*"):
            blocks.append((*_keyword(line), []))
        else:
            blocks[-1][2].append(line)
    node_ids, coordinates, element_ids, element_blocks = [], [], [], []
    for keyword, options, data in blocks:
        if keyword == "NODE":
            for row in data:
                values = row.split(",")
                node_ids.append(int(values[0]))
                coordinates.append([float(v) for v in values[1:]])
        elif keyword == "ELEMENT":
            rows = [[int(v) for v in row.split(",")] for row in data]
            element_ids += [r[0] for r in rows]
            element_blocks.append((options["TYPE"], np.array([r[1:] for r in rows])))
    node_index = {n: i for i, n in enumerate(node_ids)}
    element_index = {m: i for i, m in enumerate(element_ids)}
    typed = [(kind, np.vectorize(node_index.get)(connectivity)) for kind, connectivity in element_blocks]
    out = Inp(np.array(coordinates), typed[0][1], typed[0][0], typed,
              heading=next((d[0] for k, _, d in blocks if k == "HEADING" and d), ""))
    for keyword, options, data in blocks:
        if keyword in ("NSET", "ELSET"):
            ids = [int(v) for row in data for v in row.split(",") if v.strip()]
            index = node_index if keyword == "NSET" else element_index
            target = out.node_sets if keyword == "NSET" else out.element_sets
            target[options[keyword]] = np.array([index[i] for i in ids], dtype=np.int64)
        elif keyword == "SURFACE":
            assert options["TYPE"] == "ELEMENT"
            rows = [row.split(",") for row in data]
            elements = np.array([element_index[int(e)] for e, _ in rows], dtype=np.int64)
            sides = np.array([int(s.strip().upper().removeprefix("S")) - 1 for _, s in rows], dtype=np.int64)
            out.surfaces[options["NAME"]] = (elements, sides)
    return out
