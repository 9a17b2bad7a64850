// A morph larger than one storage-buffer binding can reach (lavapipe's maxStorageBufferRange, 128 MiB): the
// shaders reach their buffers by address, so it is blended completely and correctly.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>

#include "gpu/buffer.h"
#include "gpu/frame_commands.h"
#include "render/morph_pass.h"
#include "shared.h"
#include "support/validated_context.h"

using namespace vkmorph;

TEST_CASE("a morph past maxStorageBufferRange is blended to its last vertex", "[gpu][morph][limits]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    const VkDeviceSize limit = context.limits().maxStorageBufferRange; // lavapipe: 128 MiB
    const VkDeviceSize bytesPerVertex = MORPHED_VERTEX_FLOATS * sizeof(float);
    // The morphed vertices alone are past the limit: 4,194,305 vertices on lavapipe.
    const std::size_t vertices = std::size_t(limit / bytesPerVertex) + 1;
    if (vertices > 12'000'000) {
        WARN("maxStorageBufferRange of " << context.info().name << " is " << (limit >> 20)
                                         << " MiB: a mesh past it needs too much memory for a test");
        return;
    }
    MeshData start, end;
    start.source = "generated start";
    end.source = "generated end";
    start.positions.resize(vertices);
    end.positions.resize(vertices);
    for (std::size_t i = 0; i < vertices; ++i) {
        start.positions[i] = glm::vec3(float(i % 1024), float(i / 1024), 0.0f);
        end.positions[i] = start.positions[i] + glm::vec3(2.0f, 4.0f, 8.0f);
    }
    start.positions[vertices - 1].z = 5.0f; // one triangle out of the plane, at the end: the normal pass's
    end.positions[vertices - 1].z = 13.0f;  // reads and writes there go by address too
    start.normals.assign(vertices, glm::vec3(0.0f, 0.0f, 1.0f));
    end.normals = start.normals;
    const std::uint32_t last = std::uint32_t(vertices - 1);
    start.triangles = {last - 2, last - 1, last};

    MorphPass pass(context, start, end, {.recomputeNormals = true});
    CHECK_FALSE(pass.outputByDescriptor()); // past the descriptor's range: written by address
    CHECK_FALSE(pass.normalsByDescriptor());
    gpu::FrameCommands commands(context);
    pass.record(commands.begin(), 0.25f);
    commands.submitAndWait();
    std::vector<std::byte> bytes = gpu::downloadBuffer(context, pass.output());
    REQUIRE(bytes.size() == vertices * bytesPerVertex);
    for (std::size_t i : {std::size_t(0), vertices / 2, vertices - 2, vertices - 1}) {
        float v[MORPHED_VERTEX_FLOATS];
        std::memcpy(v, bytes.data() + i * bytesPerVertex, sizeof v);
        INFO("vertex " << i);
        glm::vec3 expected = 0.75f * start.positions[i] + 0.25f * end.positions[i];
        CHECK(v[0] == Approx(expected.x));
        CHECK(v[1] == Approx(expected.y));
        CHECK(v[2] == Approx(expected.z));
        if (i < vertices - 3) CHECK(v[5] == Approx(1.0f)); // no triangle: the blended normal
    }
    // The triangle's corners: its normal, recomputed from the morphed positions.
    auto morphed = [&](std::size_t i) { return 0.75f * start.positions[i] + 0.25f * end.positions[i]; };
    const glm::vec3 normal = glm::normalize(glm::cross(morphed(last - 1) - morphed(last - 2),
                                                       morphed(last) - morphed(last - 2)));
    for (std::size_t i = last - 2; i <= last; ++i) {
        float v[MORPHED_VERTEX_FLOATS];
        std::memcpy(v, bytes.data() + i * bytesPerVertex, sizeof v);
        INFO("corner " << i);
        CHECK(glm::length(glm::vec3(v[3], v[4], v[5]) - normal) < 1e-4f);
    }
    CHECK(validation.messages() == 0);
}
