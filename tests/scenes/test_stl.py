import numpy as np
import pytest

from drake_curio.scenes.stl import read_stl, stl_to_obj

TETRA = np.array(
    [[[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 0], [0, 0, 1], [1, 0, 0]],
     [[0, 0, 0], [0, 1, 0], [0, 0, 1]], [[1, 0, 0], [0, 0, 1], [0, 1, 0]]],
    dtype=np.float32,
)


def _binary_stl(path, triangles):
    record = np.zeros(len(triangles), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    record["v"] = triangles
    path.write_bytes(b"\0" * 80 + np.uint32(len(triangles)).tobytes() + record.tobytes())


def _ascii_stl(path, triangles):
    facets = "".join(
        "facet normal 0 0 0\n outer loop\n" + "".join(f"  vertex {x} {y} {z}\n" for x, y, z in tri) + " endloop\nendfacet\n"
        for tri in triangles
    )
    path.write_text(f"solid t\n{facets}endsolid t\n")


@pytest.mark.parametrize("writer", [_binary_stl, _ascii_stl])
def test_stl_reads_merged_vertices(tmp_path, writer):
    path = tmp_path / "t.stl"
    writer(path, TETRA)
    vertices, faces = read_stl(path)
    assert vertices.shape == (4, 3) and faces.shape == (4, 3)
    np.testing.assert_allclose(vertices[faces], TETRA)


def test_obj_has_one_normal_per_face_pointing_out(tmp_path):
    _binary_stl(tmp_path / "t.stl", TETRA)
    stl_to_obj(tmp_path / "t.stl", tmp_path / "t.obj")
    lines = (tmp_path / "t.obj").read_text().splitlines()
    normals = np.array([line.split()[1:] for line in lines if line.startswith("vn ")], dtype=float)
    faces = [line for line in lines if line.startswith("f ")]
    assert len(normals) == len(faces) == 4
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-4)
    # The first facet (z = 0 plane, wound counter-clockwise seen from +z) has normal +z.
    np.testing.assert_allclose(normals[0], [0, 0, 1], atol=1e-5)


def test_garbage_is_refused(tmp_path):
    path = tmp_path / "bad.stl"
    path.write_bytes(b"not a mesh at all")
    with pytest.raises(ValueError, match="bad.stl"):
        read_stl(path)
