"""Read STL meshes (binary or ASCII) and write them as Wavefront OBJ.

Drake's parser accepts .obj/.vtk/.gltf meshes but not .stl, while the
``icub-models`` package ships STL.  This module holds the one conversion the
project needs, and the OBJ writer of its generated meshes (with texture
coordinates: the textured toys); it has no dependency beyond numpy.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from drake_curio.atomic import write_atomic

_BINARY_RECORD = np.dtype(
    [("normal", "<f4", 3), ("vertices", "<f4", (3, 3)), ("attribute", "<u2")]
)


def read_stl(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Return ``(vertices, faces)`` of an STL file, duplicates merged.

    ``vertices`` is (V, 3) float64, ``faces`` is (F, 3) int64 indices.
    """
    data = Path(path).read_bytes()
    corners = _binary_corners(data)
    if corners is None:
        corners = _ascii_corners(data, path)
    vertices, inverse = np.unique(corners.reshape(-1, 3), axis=0, return_inverse=True)
    return vertices.astype(np.float64), inverse.reshape(-1, 3).astype(np.int64)


def _binary_corners(data: bytes) -> np.ndarray | None:
    if len(data) < 84:
        return None
    count = int(np.frombuffer(data, dtype="<u4", count=1, offset=80)[0])
    if 84 + count * _BINARY_RECORD.itemsize != len(data):
        return None
    records = np.frombuffer(data, dtype=_BINARY_RECORD, count=count, offset=84)
    return np.asarray(records["vertices"], dtype=np.float64)


def _ascii_corners(data: bytes, path) -> np.ndarray:
    numbers = [
        line.split()[1:4]
        for line in data.decode("ascii", errors="replace").splitlines()
        if line.strip().startswith("vertex")
    ]
    if not numbers or len(numbers) % 3:
        raise ValueError(f"{path}: not a readable STL file (binary size mismatch, no ASCII facets)")
    return np.asarray(numbers, dtype=np.float64).reshape(-1, 3, 3)


def write_obj(path: str | os.PathLike, vertices: np.ndarray, faces: np.ndarray, uvs: np.ndarray | None = None,
              material: tuple[str, str] | None = None) -> None:
    """Write an OBJ with one normal per face (flat shading; Drake's renderer
    requires normals), atomically: temporary file in the same folder, then rename.

    ``uvs``: (V, 2) texture coordinates, one per vertex; ``material``:
    (library file, material name) the faces use (an MTL beside the OBJ whose
    ``map_Kd`` names the texture)."""
    path = Path(path)
    corners = vertices[faces]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    lengths = np.linalg.norm(normals, axis=1, keepdims=True)
    normals = np.divide(normals, lengths, out=np.tile([0.0, 0.0, 1.0], (len(faces), 1)), where=lengths > 0)
    lines = ["# written by drake_curio.scenes.stl"]
    if material is not None:
        lines += [f"mtllib {material[0]}", f"usemtl {material[1]}"]
    lines += [f"v {x:.7g} {y:.7g} {z:.7g}" for x, y, z in vertices]
    if uvs is not None:
        lines += [f"vt {u:.6f} {v:.6f}" for u, v in uvs]
    lines += [f"vn {x:.5f} {y:.5f} {z:.5f}" for x, y, z in normals]
    slash = "/{0}/" if uvs is not None else "//"
    lines += ["f " + " ".join(f"{i + 1}{slash.format(i + 1)}{k}" for i in face) for k, face in enumerate(faces, start=1)]
    write_atomic(path, "\n".join(lines) + "\n")


def stl_to_obj(source: str | os.PathLike, target: str | os.PathLike) -> None:
    write_obj(target, *read_stl(source))
