# Settings as the C++ API has them: the same names and defaults, keyword and dict constructors, enums by name, and
# bad values raising vkmorph.Error with the field's name. The type stubs name what the module has.
import ast
import pathlib

import pytest

import vkmorph


def test_defaults_and_fields_are_the_cpp_ones():
    s = vkmorph.RenderSettings()
    assert (s.width, s.height, s.samples, s.shading) == (512, 512, 1, vkmorph.Shading.Gouraud)
    assert s.modes.surface and not s.modes.wire and s.edgeColor is None and s.fitBounds is None
    assert vkmorph.MorphSettings().align == vkmorph.Alignment.Bounds
    assert vkmorph.OutputSettings().format == "auto"
    assert vkmorph.MorphSettings().grid == 0  # the automatic grid


def test_the_volume_grid_as_given_is_reported_so():
    morph = vkmorph.Morph([vkmorph.Mesh.demoSphere(), vkmorph.Mesh.demoCube()],
                          vkmorph.MorphSettings(correspondence="Volume", grid=16))
    r = morph.report(0)
    assert (r.volumeGrid, r.volumeGridAutomatic, r.volumeGridSteppedUp) == (16, False, False)
    assert r.volumeFieldStart is None and r.volumeFieldEnd is None and r.volumeGridReason == "16, as asked"
    with pytest.raises(vkmorph.Error) as raised:
        vkmorph.Morph([vkmorph.Mesh.demoSphere(), vkmorph.Mesh.demoCube()], vkmorph.MorphSettings(grid=8))
    assert raised.value.setting == "grid" and "0 for automatic" in raised.value.problem


def test_keywords_dicts_sequences_and_enum_names():
    s = vkmorph.RenderSettings(width=64, shading="phong", modes={"wire": True}, background=(0, 0, 0, 0),
                               camera=vkmorph.CameraSettings(projection="Perspective", eye=(1, 2, 3)))
    assert s.width == 64 and s.shading == vkmorph.Shading.Phong and s.modes.wire
    assert s.background == vkmorph.Color(0, 0, 0, 0)
    assert s.camera.projection == vkmorph.Projection.Perspective and s.camera.eye == vkmorph.Vec3(1, 2, 3)
    s.camera.fovDegrees = 25  # nested settings change in place
    assert s.camera.fovDegrees == 25
    s.edgeColor = (1, 0, 0)
    assert s.edgeColor == vkmorph.Color(1, 0, 0, 1)
    assert vkmorph.MorphSettings(sweep="none_").sweep == vkmorph.SweepAxis.None_
    assert vkmorph.MorphSettings(sweep="None").sweep == vkmorph.SweepAxis.None_
    assert "width=64" in repr(s)


def test_unknown_or_ill_typed_fields_name_themselves():
    with pytest.raises(vkmorph.Error) as raised:
        vkmorph.RenderSettings(widht=64)
    assert raised.value.setting == "widht" and "RenderSettings has no field 'widht'" in str(raised.value)
    with pytest.raises(vkmorph.Error) as raised:
        vkmorph.RenderSettings(width=-1)
    assert raised.value.setting == "width" and raised.value.kind == vkmorph.ErrorKind.Usage
    with pytest.raises(vkmorph.Error, match="'sideways' is not one of"):
        vkmorph.Shading("sideways")
    with pytest.raises(vkmorph.Error, match="needs 3 numbers"):
        vkmorph.Vec3((1, 2))


def test_a_value_the_library_refuses_names_its_setting(engine):
    morph = vkmorph.Morph([vkmorph.Mesh.demoSphere(), vkmorph.Mesh.demoCube()])
    with pytest.raises(vkmorph.Error) as raised:
        vkmorph.Renderer(engine, morph, vkmorph.RenderSettings(width=32, height=32, edgeWidth=0))
    e = raised.value
    assert (e.kind, e.setting, e.exitCode) == (vkmorph.ErrorKind.Usage, "edgeWidth", 2)
    assert str(e) == f"edgeWidth: {e.problem}" and e.problem
    assert isinstance(e, RuntimeError)
    with pytest.raises(vkmorph.Error) as raised:
        vkmorph.sequenceTimes(vkmorph.Morph([vkmorph.Mesh.demoSphere(), vkmorph.Mesh.demoCube()]), 0)
    assert raised.value.setting == "frames"


def stub_names(node):
    names = set()
    for item in node.body:
        if isinstance(item, (ast.FunctionDef, ast.ClassDef)):
            names.add(item.name)
        elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
            names.add(item.target.id)
    return names


def test_the_stubs_name_what_the_module_has():
    stub = pathlib.Path(vkmorph.__file__).with_name("__init__.pyi")
    tree = ast.parse(stub.read_text())
    public = lambda names: {n for n in names if not n.startswith("_")}
    assert public(dir(vkmorph)) == public(stub_names(tree))
    for node in tree.body:
        if not isinstance(node, ast.ClassDef):
            continue
        cls = getattr(vkmorph, node.name)
        declared = public(stub_names(node))
        if issubclass(cls, BaseException):
            assert all(hasattr(cls, n) for n in declared), node.name
        elif isinstance(getattr(cls, "__members__", None), dict):  # an enum: its members
            assert declared == set(cls.__members__), node.name
        else:
            assert declared == public(dir(cls)), node.name
