# glTF through the Python module: meshes from bytes, morph targets and their weights, and morphs written as glTF
# morph targets (the report says which targets were carried across keyframes of other topologies). CPU only.
import numpy as np
import pytest

import vkmorph

# A tetrahedron and an octahedron, counter-clockwise seen from outside: two topologies.
TETRAHEDRON = (np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], np.float32),
               np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], np.uint32))
OCTAHEDRON = (np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], np.float32),
              np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]],
                       np.uint32))


def mesh(shape, name, scale=(1, 1, 1)):
    positions, triangles = shape
    return vkmorph.Mesh.fromArrays(positions * np.array(scale, np.float32), triangles, name=name)


def test_a_glb_in_memory_parses_as_the_geometry_written(tmp_path):
    positions, triangles = TETRAHEDRON
    vkmorph.saveGltf(tmp_path / "t.glb", vkmorph.Geometry(positions, triangles))
    parsed = vkmorph.Mesh.parse((tmp_path / "t.glb").read_bytes(), "t.glb")
    assert parsed.source() == "t.glb"
    assert np.allclose(parsed.positions(), positions)
    assert np.array_equal(parsed.triangles(), triangles)
    info = parsed.info()
    assert info["format"] == "glTF binary (GLB)"
    assert len(info["sceneMeshes"]) == 1 and info["sceneMeshes"][0]["targets"] == 0
    assert info["targets"] == [] and info["animations"] == []
    assert parsed.targetCount() == 0 and parsed.defaultWeights() == []
    assert vkmorph.Mesh.fromArrays(positions, triangles).info()["format"] == ""


def test_bytes_that_are_no_glb_raise_an_input_error_naming_them():
    with pytest.raises(vkmorph.Error) as raised:
        vkmorph.Mesh.parse(b"glTF\x02\x00\x00\x00\xff\x00\x00\x00", "broken.glb")
    assert raised.value.kind == vkmorph.ErrorKind.Input
    assert "broken.glb" in str(raised.value)


def test_a_morph_written_as_glTF_reads_back_as_targets_and_weights(tmp_path):
    morph = vkmorph.Morph([mesh(TETRAHEDRON, "tetra"), mesh(OCTAHEDRON, "octa", (1, 2, 1))],
                          vkmorph.MorphSettings(correspondence=vkmorph.CorrespondenceMethod.TwoWay))
    report = vkmorph.saveGltf(tmp_path / "m.gltf", morph, vkmorph.sequenceTimes(morph, 5), fps=10)
    assert [(t.name, t.keyframe, t.carried, t.fidelity) for t in report.targets] == [("octa", 1, False, 0.0)]
    m = vkmorph.Mesh.load(tmp_path / "m.gltf")
    assert m.targetCount() == 1
    assert np.allclose(m.positions(), morph.segmentStart(0).positions, atol=1e-5)
    assert np.allclose(m.target(0).positions(), morph.segmentEnd(0).positions, atol=1e-5)
    assert m.defaultWeights() == [0.0]
    assert m.animationWeights(0, 0.0) == [0.0]
    assert m.animationWeights(0, 0.2) == pytest.approx([0.5])
    assert m.animationWeights(0, 0.4) == [1.0]
    info = m.info()
    assert info["format"] == "glTF"
    assert info["targets"] == [{"name": "octa", "defaultWeight": 0.0}]
    (animation,) = info["animations"]
    assert animation["movesWeights"] and animation["interpolation"] == "LINEAR"
    assert animation["keyframes"] == 5 and animation["duration"] == pytest.approx(0.4)


def test_three_topologies_carry_the_first_mesh_and_say_how_faithfully(tmp_path):
    two_way = vkmorph.MorphSettings(correspondence=vkmorph.CorrespondenceMethod.TwoWay)
    morph = vkmorph.Morph([mesh(TETRAHEDRON, "a"), mesh(OCTAHEDRON, "b"), mesh(TETRAHEDRON, "c", (1, 1.5, 1))],
                          two_way)
    report = vkmorph.saveGltf(tmp_path / "m.glb", morph)
    assert [(t.name, t.keyframe, t.carried) for t in report.targets] == [("b", 1, False), ("c", 2, True)]
    assert 0.0 <= report.targets[1].fidelity < 0.5
    assert "GltfTargetReport(name='c'" in repr(report.targets[1])
    m = vkmorph.Mesh.load(tmp_path / "m.glb")
    assert m.targetCount() == 2 and m.info()["animations"] == []
    assert m.target(1).vertexCount() == m.vertexCount() == morph.segmentStart(0).positions.shape[0]
