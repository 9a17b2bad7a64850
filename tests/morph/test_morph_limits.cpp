// A mesh too large for the device (issue 6, item 5): the morph pass refuses it before allocating anything, with an
// error that names the limit, rather than creating buffers the device cannot bind as storage buffers.
#include <catch2/catch.hpp>

#include <string>

#include "core/error.h"
#include "morph/morph_pass.h"
#include "shared.h"
#include "support/validated_context.h"

using namespace vkmorph;
using Catch::Matchers::Contains;

TEST_CASE("a morph past maxStorageBufferRange fails with an error naming the limit", "[gpu][morph][limits]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    const VkDeviceSize limit = context.limits().maxStorageBufferRange; // lavapipe: 128 MiB
    const VkDeviceSize bytesPerVertex = MORPHED_VERTEX_FLOATS * sizeof(float);
    // One vertex more than the morphed vertex buffer can hold: 5,592,406 on lavapipe, 128 MiB of positions and
    // normals on the host.
    const std::size_t vertices = std::size_t(limit / bytesPerVertex) + 1;
    if (vertices > 12'000'000) {
        WARN("maxStorageBufferRange of " << context.info().name << " is " << (limit >> 20)
                                         << " MiB: a mesh past it needs too much host memory for a test");
        return;
    }
    Mesh mesh;
    mesh.source = "generated mesh";
    mesh.positions.assign(vertices, glm::vec3(0.0f));
    mesh.normals.assign(vertices, glm::vec3(0.0f, 0.0f, 1.0f));

    std::string message;
    ErrorKind kind = ErrorKind::Runtime;
    try {
        MorphPass pass(context, mesh, mesh);
        FAIL("a morph pass of " << vertices << " vertices was created");
    } catch (const Error& e) {
        message = e.what();
        kind = e.kind();
    }
    INFO(message);
    CHECK(kind == ErrorKind::Input);
    CHECK_THAT(message, Contains(std::to_string(vertices) + " vertices"));
    CHECK_THAT(message, Contains("exceeds maxStorageBufferRange (" + std::to_string(limit >> 20) + " MiB)"));
    CHECK_THAT(message, Contains(context.info().name));
    CHECK(validation.messages() == 0);
}
