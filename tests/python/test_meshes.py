# Meshes from numpy arrays, and arrays that do not make a mesh: each raises vkmorph.Error naming the argument and
# the problem, and nothing crashes.
import numpy as np
import pytest

import vkmorph
from conftest import MODELS

# A tetrahedron, counter-clockwise seen from outside.
POSITIONS = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32)
TRIANGLES = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], np.int64)


def test_a_mesh_from_arrays_keeps_them():
    mesh = vkmorph.Mesh.fromArrays(POSITIONS, TRIANGLES, name="tetrahedron")
    assert (mesh.vertexCount(), mesh.triangleCount(), mesh.edgeCount()) == (4, 4, 6)
    assert mesh.source() == "tetrahedron"
    assert np.array_equal(mesh.positions(), POSITIONS) and mesh.positions().dtype == np.float32
    assert np.array_equal(mesh.triangles(), TRIANGLES) and mesh.triangles().dtype == np.uint32
    assert np.allclose(np.linalg.norm(mesh.normals(), axis=1), 1)
    info = mesh.info()
    assert info["vertices"] == 4 and info["genus"] == 0 and info["components"] == 1
    assert info["bounds"] == {"min": (0.0, 0.0, 0.0), "max": (1.0, 1.0, 1.0)}
    view = mesh.positions()
    with pytest.raises(ValueError):
        view[0, 0] = 5.0  # meshes are immutable
    del mesh
    assert view[1, 0] == 1.0  # the view keeps the mesh's data alive


@pytest.mark.parametrize("positions, triangles", [
    (POSITIONS.astype(np.float64), TRIANGLES.astype(np.uint32)),          # float64, uint32
    (np.asfortranarray(POSITIONS), TRIANGLES.astype(np.int16)),           # not C-ordered, int16
    (np.repeat(POSITIONS, 2, axis=1)[:, ::2], TRIANGLES[::-1][::-1]),   # strided
    (POSITIONS.tolist(), TRIANGLES.tolist()),                              # lists
])
def test_arrays_of_any_float_and_integer_layout_make_the_same_mesh(positions, triangles):
    mesh = vkmorph.meshFromArrays(positions, triangles)
    assert np.array_equal(mesh.positions(), POSITIONS)
    assert np.array_equal(mesh.triangles(), TRIANGLES)


def test_given_normals_are_kept():
    normals = np.tile(np.array([0, 0, 1], np.float32), (4, 1))
    mesh = vkmorph.Mesh.fromArrays(POSITIONS, TRIANGLES, normals)
    assert np.array_equal(mesh.normals(), normals)
    assert mesh.info()["normalsFromFile"]
    # A normal that is not finite (or zero) is the library's (0, 0, 1), as from a file.
    normals[1] = [np.nan, 0, 0]
    assert np.array_equal(vkmorph.Mesh.fromArrays(POSITIONS, TRIANGLES, normals).normals()[1], [0, 0, 1])


def nan_positions():
    p = POSITIONS.copy()
    p[2, 1] = np.nan
    return p


def inf_positions():
    p = POSITIONS.astype(np.float64)
    p[3, 0] = 1e300  # finite as float64, not as float32
    return p


BAD = {
    "positions 1-D": (lambda: (POSITIONS.ravel(), TRIANGLES, None), "positions", "N x 3 array, not one of shape (12,)"),
    "positions N x 2": (lambda: (POSITIONS[:, :2], TRIANGLES, None), "positions", "shape (4, 2)"),
    "positions 3-D": (lambda: (POSITIONS[None], TRIANGLES, None), "positions", "shape (1, 4, 3)"),
    "positions int": (lambda: (POSITIONS.astype(np.int32), TRIANGLES, None), "positions", "dtype int32"),
    "positions float16": (lambda: (POSITIONS.astype(np.float16), TRIANGLES, None), "positions", "float16"),
    "positions complex": (lambda: (POSITIONS.astype(complex), TRIANGLES, None), "positions", "complex128"),
    "positions object": (lambda: (POSITIONS.astype(object), TRIANGLES, None), "positions", "dtype object"),
    "positions strings": (lambda: ([["a", "b", "c"]], TRIANGLES, None), "positions", "dtype <U1"),
    "positions ragged": (lambda: ([[0, 0], [1, 0, 0]], TRIANGLES, None), "positions", "not an array"),
    "positions None": (lambda: (None, TRIANGLES, None), "positions", "not one of shape ()"),
    "positions NaN": (lambda: (nan_positions(), TRIANGLES, None), "", "vertex 2 is not finite"),
    "positions beyond float32": (lambda: (inf_positions(), TRIANGLES, None), "", "vertex 3 is not finite"),
    "triangles float": (lambda: (POSITIONS, TRIANGLES.astype(np.float32), None), "triangles", "dtype float32"),
    "triangles bool": (lambda: (POSITIONS, TRIANGLES > 0, None), "triangles", "dtype bool"),
    "triangles M x 4": (lambda: (POSITIONS, np.zeros((2, 4), int), None), "triangles", "shape (2, 4)"),
    "triangles negative": (lambda: (POSITIONS, TRIANGLES - 1, None), "triangles", "negative index -1"),
    "triangles out of range": (lambda: (POSITIONS, TRIANGLES + 1, None), "", "index 4 is out of range (4 vertices)"),
    "triangles beyond 32 bits": (lambda: (POSITIONS, TRIANGLES + 2**32, None), "triangles", "beyond 32 bits"),
    "triangles huge unsigned": (lambda: (POSITIONS, TRIANGLES.astype(np.uint64) + 2**63, None), "triangles",
                                "beyond 32 bits"),
    "normals N x 2": (lambda: (POSITIONS, TRIANGLES, np.zeros((4, 2), np.float32)), "normals", "shape (4, 2)"),
    "normals too few": (lambda: (POSITIONS, TRIANGLES, np.ones((3, 3), np.float32)), "", "need 3 floats per vertex"),
}


@pytest.mark.parametrize("case", BAD.keys())
@pytest.mark.filterwarnings("ignore:overflow encountered in cast")
def test_bad_arrays_raise_a_clear_error(case):
    make, setting, message = BAD[case]
    positions, triangles, normals = make()
    with pytest.raises(vkmorph.Error) as raised:
        vkmorph.Mesh.fromArrays(positions, triangles, normals)
    error = raised.value
    assert error.kind == vkmorph.ErrorKind.Input
    assert error.setting == setting
    assert message in str(error)
    if setting:
        assert str(error).startswith(setting + ": ") and error.problem in str(error)


def test_bad_images_raise_a_clear_error(tmp_path):
    for image, message in [(np.zeros((4, 4, 3), np.uint8), "shape (4, 4, 3)"),
                           (np.zeros((4, 4, 4), np.float32), "dtype float32"),
                           (np.zeros((0, 4, 4), np.uint8), "shape (0, 4, 4)"),
                           ([[[0, 0, 0, 0]]], "numpy array")]:
        with pytest.raises(vkmorph.Error, match="^image: ") as raised:
            vkmorph.savePng(tmp_path / "x.png", image)
        assert message in str(raised.value)
    assert not (tmp_path / "x.png").exists()


def test_a_missing_or_malformed_file_names_itself(tmp_path):
    with pytest.raises(vkmorph.Error) as raised:
        vkmorph.loadMesh(tmp_path / "missing.obj")
    assert raised.value.kind == vkmorph.ErrorKind.Input and "missing.obj" in str(raised.value)
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    with pytest.raises(vkmorph.Error, match=r"bad\.obj:4: "):
        vkmorph.Mesh.load(bad)


def test_a_numpy_mesh_morphs_and_renders(engine):
    tetra = vkmorph.Mesh.fromArrays(POSITIONS, TRIANGLES)
    morph = vkmorph.Morph([tetra, vkmorph.loadMesh(MODELS / "suzanne.obj")])
    frame = vkmorph.Renderer(engine, morph, vkmorph.RenderSettings(width=32, height=32)).render(0.0)
    background = frame[0, 0]
    assert (frame != background).any(axis=2).sum() > 50  # the tetrahedron covers pixels


def test_the_morph_build_reports_its_stages_and_a_raising_hook_stops_it():
    tetra = vkmorph.Mesh.fromArrays(POSITIONS, TRIANGLES)
    suzanne = vkmorph.loadMesh(MODELS / "suzanne.obj")
    told = []
    vkmorph.Morph([tetra, suzanne], progress=lambda *args: told.append(args))
    assert told, "the hook was never called"
    segment, segments, stage, fraction = told[0]
    assert (segment, segments) == (0, 1)
    assert stage == "sphere map" and fraction == 0.0
    assert all(0.0 <= f < 1.0 for *_, f in told)

    def stop(*args):
        raise KeyError("stop")

    with pytest.raises(KeyError):
        vkmorph.Morph([tetra, suzanne], progress=stop)
