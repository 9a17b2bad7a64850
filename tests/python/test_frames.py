# Frames as numpy arrays: the same bytes as the vkmorph tool's for the same job, through every way of rendering.
import gc

import numpy as np
import pytest

import vkmorph
from conftest import MODELS, run_cli

SIZE = 64


def demo_renderer(engine, **settings):
    morph = vkmorph.Morph([vkmorph.Mesh.demoSphere(), vkmorph.Mesh.demoCube()])
    return vkmorph.Renderer(engine, morph, vkmorph.RenderSettings(width=SIZE, height=SIZE, **settings))


def cli_rgba(*args):
    raw = run_cli("render", *args, "--size", f"{SIZE}x{SIZE}", "-o", "-", "--format", "rgba", "-q")
    return np.frombuffer(raw, np.uint8).reshape(-1, SIZE, SIZE, 4)


def test_a_frame_is_an_rgba_array_that_owns_its_pixels(engine):
    renderer = demo_renderer(engine)
    frame = renderer.render(0.5)
    assert frame.shape == (SIZE, SIZE, 4) and frame.dtype == np.uint8
    assert frame.flags.c_contiguous and frame.flags.writeable
    assert frame.base is not None  # the library's buffer, not a copy numpy made
    copy = frame.copy()
    del renderer
    gc.collect()
    assert np.array_equal(frame, copy)  # still valid without its renderer


def test_a_frame_equals_the_cli_frame_for_the_same_job(engine, tmp_path):
    frame = demo_renderer(engine).render(0.5)
    assert np.array_equal(frame, cli_rgba("--t", "0.5")[0])
    # The module's PNG writer writes the tool's bytes.
    run_cli("render", "--t", "0.5", "--size", f"{SIZE}x{SIZE}", "-o", str(tmp_path / "cli.png"), "-q")
    vkmorph.savePng(tmp_path / "module.png", frame)
    assert (tmp_path / "module.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    assert vkmorph.encodePng(frame) == (tmp_path / "cli.png").read_bytes()


def test_settings_reach_the_frame_as_the_cli_options_do(engine):
    frame = demo_renderer(engine, modes={"surface": True, "wire": True}, shading="flat").render(0.25)
    assert np.array_equal(frame, cli_rgba("--t", "0.25", "--mode", "surface+wire", "--shading", "flat")[0])
    assert not np.array_equal(frame, demo_renderer(engine).render(0.25))


def test_a_sequence_through_the_iterator_equals_the_cli_sequence(engine):
    renderer = demo_renderer(engine)
    morph = vkmorph.Morph([vkmorph.Mesh.demoSphere(), vkmorph.Mesh.demoCube()])
    times = vkmorph.sequenceTimes(morph, 10)
    frames = list(renderer.frames(times))
    assert len(frames) == 10
    expected = cli_rgba("-n", "10")
    for i, frame in enumerate(frames):
        assert np.array_equal(frame, expected[i]), f"frame {i}"
    taken = []
    renderer.renderFrames(times[:3], lambda i, f: taken.append((i, f)))
    assert [i for i, _ in taken] == [0, 1, 2]
    assert all(np.array_equal(f, expected[i]) for i, f in taken)


def test_an_exception_in_the_callback_stops_the_sequence(engine):
    renderer = demo_renderer(engine)

    def take(i, frame):
        if i == 1:
            raise KeyError("stop")

    with pytest.raises(KeyError):
        renderer.renderFrames([0.0, 0.5, 1.0], take)
    assert renderer.render(0.5).shape == (SIZE, SIZE, 4)  # the renderer still works


def test_blend_shape_weights(engine):
    sphere, cube = vkmorph.Mesh.generatedPair(500)
    renderer = vkmorph.Renderer(engine, vkmorph.Morph.blendShapes(sphere, [cube]),
                                vkmorph.RenderSettings(width=SIZE, height=SIZE))
    assert np.array_equal(renderer.render([0.0]), renderer.render(0.0))
    assert np.array_equal(renderer.render(np.array([1.0], np.float32)), renderer.render(1.0))
    assert not np.array_equal(renderer.render([0.5]), renderer.render(0.0))


def test_geometry_at_t_and_export_equal_the_cli(engine, tmp_path):
    a, b = MODELS / "spot.obj", MODELS / "suzanne.obj"
    two_way = vkmorph.MorphSettings(correspondence=vkmorph.CorrespondenceMethod.TwoWay)  # one mesh at every t
    morph = vkmorph.Morph([vkmorph.loadMesh(a), vkmorph.loadMesh(b)], two_way)
    g = morph.geometry(engine, 0.3)
    assert g.positions.shape[1] == 3 and g.positions.dtype == np.float32
    assert g.triangles.shape[1] == 3 and g.triangles.max() < len(g.positions)
    assert np.allclose(np.linalg.norm(g.normals, axis=1), 1, atol=1e-3)
    start = morph.segmentStart(0)
    assert start.positions.shape == g.positions.shape
    assert not np.allclose(start.positions, g.positions)
    vkmorph.saveObj(tmp_path / "module.obj", g)
    run_cli("export", str(a), str(b), "--t", "0.3", "--correspondence", "two-way", "-o", str(tmp_path / "cli.obj"), "-q")
    assert (tmp_path / "module.obj").read_bytes() == (tmp_path / "cli.obj").read_bytes()
    with pytest.raises(ValueError):
        g.positions[0, 0] = 1.0  # read-only views of the Geometry


def test_frame_writer_writes_the_cli_files(engine, tmp_path):
    renderer = demo_renderer(engine)
    morph = vkmorph.Morph([vkmorph.Mesh.demoSphere(), vkmorph.Mesh.demoCube()])
    writer = vkmorph.FrameWriter(vkmorph.OutputSettings(out=str(tmp_path / "py") + "/", frameCount=3,
                                                        width=SIZE, height=SIZE))
    for i, frame in enumerate(renderer.frames(vkmorph.sequenceTimes(morph, 3))):
        writer.write(i, frame)
    writer.finish()
    assert "frame_0000.png" in writer.describe()
    run_cli("render", "-n", "3", "--size", f"{SIZE}x{SIZE}", "-o", str(tmp_path / "cli") + "/", "-q")
    for i in range(3):
        name = f"frame_{i:04d}.png"
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()


def test_the_engine_and_morph_describe_themselves(engine):
    assert engine.deviceName() == engine.device().name
    assert any(d.name == engine.deviceName() and d.usable for d in vkmorph.listDevices())
    morph = vkmorph.Morph([vkmorph.loadMesh(MODELS / "spot.obj"), vkmorph.loadMesh(MODELS / "suzanne.obj")])
    assert morph.segmentCount() == 1 and morph.keyframeCount() == 2
    assert morph.keyframeSource(1).endswith("suzanne.obj")
    assert morph.report(0).method != vkmorph.CorrespondenceMethod.Auto
    position = vkmorph.locate(morph, 0.25)
    assert position.segment == 0 and position.local == pytest.approx(0.25)
    with pytest.raises(IndexError):
        morph.report(1)
    assert vkmorph.version() == vkmorph.__version__
