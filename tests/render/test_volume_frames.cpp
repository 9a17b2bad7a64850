// The volumetric morph on the device (render/volume_pass, shaders/volume.comp): the same surface as polygonise()
// on the CPU, drawn in every style, the inputs themselves at the ends, deterministic frames.
#include <catch2/catch.hpp>

#include <cstring>
#include <utility>

#include "correspond/correspond_checks.h"
#include "correspond/correspondence.h"
#include "correspond/mesh_stats.h"
#include "correspond/volume_shapes.h"
#include "gpu/buffer.h"
#include "mesh/demo_shapes.h"
#include "render/morph_renderer.h"
#include "render/volume_pass.h"
#include "shared.h"
#include "support/image_compare.h"
#include "support/modes.h"
#include "support/validated_context.h"

using namespace vkmorph;

namespace {

MorphTopology sphereToTorus() {
    MeshData sphere = demoSphere(16), torus = volumetest::torus(32, 16, 1.0f, 0.45f);
    return buildCorrespondence(sphere, torus, CorrespondenceMethod::Volume, 40);
}

// Pixels of another colour than the top-left one (the background).
std::size_t litPixels(const RgbaImage& image) {
    std::size_t lit = 0;
    for (std::size_t p = 0; p < image.pixels.size(); p += 4)
        lit += std::memcmp(&image.pixels[p], image.pixels.data(), 4) != 0;
    return lit;
}

// The device's frame at t against polygonise(field, t): the same vertices (within 10^-3 of a cell, normals within
// 10^-3) and the same triangles in the same order.
void requireCpuSurface(gpu::Context& context, const VolumePass& pass, const VolumeField& field, float t) {
    INFO("t = " << t);
    context.submitOnce([&](VkCommandBuffer cmd) { pass.record(cmd, t); });
    const MeshData cpu = polygonise(field, t);
    VolumePass::Made made = pass.made();
    REQUIRE(made.vertices == cpu.vertexCount());
    REQUIRE(2 * made.quads == cpu.triangleCount());
    std::vector<std::byte> triangles = gpu::downloadBuffer(context, pass.triangles());
    std::vector<std::uint32_t> indices(cpu.triangles.size());
    std::memcpy(indices.data(), triangles.data(), indices.size() * 4);
    CHECK(indices == cpu.triangles);
    std::vector<std::byte> vertices = gpu::downloadBuffer(context, pass.vertices());
    std::vector<float> v(cpu.vertexCount() * MORPHED_VERTEX_FLOATS);
    std::memcpy(v.data(), vertices.data(), v.size() * 4);
    float worst = 0, worstNormal = 0;
    for (std::size_t i = 0; i < cpu.vertexCount(); ++i) {
        glm::vec3 p(v[8 * i], v[8 * i + 1], v[8 * i + 2]), n(v[8 * i + 3], v[8 * i + 4], v[8 * i + 5]);
        worst = std::max(worst, glm::length(p - cpu.positions[i]));
        worstNormal = std::max(worstNormal, glm::length(n - cpu.normals[i]));
    }
    CHECK(worst < 1e-3f * field.cell);
    CHECK(worstNormal < 1e-3f);
}

} // namespace

TEST_CASE("The volume pass makes the CPU's surface nets, vertex for vertex and triangle for triangle",
          "[gpu][render][volume]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    const MorphTopology m = sphereToTorus();
    REQUIRE(m.volume);
    VolumePass pass(context, *m.volume, glm::mat4(1.0f));
    // Near the ends the caps on the outside distances (blendCaps) shape the surface: the device must apply them too.
    VolumeField plain = *m.volume;
    plain.reach = 0.0f;
    REQUIRE(polygonise(plain, 0.15f).positions != polygonise(*m.volume, 0.15f).positions);
    for (float t : {0.0f, 0.15f, 0.5f, 0.85f, 1.0f}) requireCpuSurface(context, pass, *m.volume, t);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("The volume pass takes out the specks polygonise() takes out", "[gpu][render][volume]") {
    // A cube with a bubble inside (a box wound inwards) and a box beside it, into the cube alone: the blend fills
    // the bubble and shrinks the box, and the frames take each out once it is a speck.
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    MeshData hole = correspondtest::cube(glm::vec3(0.3f), 0.4f);
    for (std::size_t i = 0; i < hole.triangles.size(); i += 3) std::swap(hole.triangles[i + 1], hole.triangles[i + 2]);
    const MeshData b = correspondtest::cube();
    const MeshData a =
        correspondtest::combined(correspondtest::combined(b, hole), correspondtest::cube(glm::vec3(1.3f, 0.3f, 0.3f), 0.45f));
    const VolumeField field = buildVolumeField(a, b, 32);
    VolumeField plain = field;
    plain.speckReach = 0;
    REQUIRE(analyse(polygonise(plain, 0.3f)).components == 3);
    REQUIRE(analyse(polygonise(field, 0.3f)).components == 1);
    VolumePass pass(context, field, glm::mat4(1.0f));
    for (float t : {0.05f, 0.2f, 0.3f, 0.5f, 1.0f}) requireCpuSurface(context, pass, field, t);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("The volume pass takes out the fragments polygonise() takes out", "[gpu][render][volume]") {
    // A body whose neck the blend wears through, cutting off the knob at its end (a fragment, which goes), and a
    // box of its own beside it (which stays), into the body alone.
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    const MeshData b = volumetest::revolved(24, {{0.0f, 0.5f}, {1.0f, 0.5f}});
    const MeshData a = correspondtest::combined(
        volumetest::revolved(24, {{0.0f, 0.5f}, {1.0f, 0.5f}, {1.0f, 0.09f}, {1.6f, 0.09f}, {1.6f, 0.4f}, {2.2f, 0.4f}}),
        correspondtest::cube(glm::vec3(0.3f, 0.7f, -0.2f), 0.4f));
    const VolumeField field = buildVolumeField(a, b, 32);
    VolumeField kept = field;
    kept.owner.clear();
    REQUIRE(analyse(polygonise(kept, 0.25f)).components == 3);
    REQUIRE(analyse(polygonise(field, 0.25f)).components == 2);
    VolumePass pass(context, field, glm::mat4(1.0f));
    for (float t : {0.0f, 0.1f, 0.25f, 0.5f, 0.9f, 1.0f}) requireCpuSurface(context, pass, field, t);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("A volume segment draws the inputs at its ends, the field between, in every style, deterministically",
          "[gpu][render][volume]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    MorphTopology m = sphereToTorus();
    for (const char* modes : {"surface", "wire", "points", "surface+wire+points", "hidden-line"}) {
        INFO(modes);
        RenderSettings settings;
        settings.width = settings.height = 96;
        settings.modes = parseModes(modes);
        // Edges and markers alone in compute: the ends' frames go straight into the readback buffers, the
        // middle's through the colour image, one after the other in the same frame slots.
        settings.raster.path = RasterPath::Compute;
        Bounds both = merge(computeBounds(m.start), computeBounds(m.end));
        settings.fitBounds = Box{fromGlm(both.min), fromGlm(both.max)};
        MorphSegment segment{.start = m.start, .end = m.end, .startKey = 0, .endKey = 1, .volume = m.volume};
        MorphRenderer volume(context, std::vector<MorphSegment>{segment}, settings);
        MorphRenderer sphere(context, m.start, m.start, settings);
        MorphRenderer torus(context, m.end, m.end, settings);
        // The ends are the meshes themselves, pixel for pixel.
        CHECK(test::compareImages(volume.renderFrame(0.0f), sphere.renderFrame(0.0f), 0).failingPixels == 0);
        CHECK(test::compareImages(volume.renderFrame(1.0f), torus.renderFrame(0.0f), 0).failingPixels == 0);
        // Between them, the field's surface: something drawn, what the pass made counted, the same every time.
        RgbaImage middle = volume.renderFrame(0.5f);
        CHECK(litPixels(middle) > 200);
        MorphRenderer::VolumeCounts counts = volume.volumeCounts(0);
        CHECK(counts.vertices == polygonise(*m.volume, 0.5f).vertexCount());
        CHECK(counts.triangles <= counts.capacity);
        CHECK(volume.renderFrame(0.5f).pixels == middle.pixels);
        std::vector<RgbaImage> sequence;
        volume.renderSequence(
            5, [](std::uint32_t n) { return FramePosition{.segment = 0, .t = float(n) / 4.0f, .sequenceT = 0.0}; },
            [&](std::uint32_t, const RgbaImage& frame) { sequence.push_back(frame); });
        REQUIRE(sequence.size() == 5);
        CHECK(sequence[2].pixels == middle.pixels);
    }
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("A volume segment refuses a transform of one keyframe alone", "[gpu][render][volume]") {
    gpu::Context& context = test::validatedContext();
    MorphTopology m = sphereToTorus();
    RenderSettings settings;
    settings.width = settings.height = 16;
    settings.models = {Transform{}, Transform{.translate = {1.0f, 0.0f, 0.0f}}};
    MorphSegment segment{.start = m.start, .end = m.end, .startKey = 0, .endKey = 1, .volume = m.volume};
    CHECK_THROWS_WITH(MorphRenderer(context, std::vector<MorphSegment>{segment}, settings),
                      Catch::Contains("transform of one keyframe alone"));
}
