#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "gpu/buffer.h"
#include "render/morph_pass.h"
#include "render/morph_reference.h"
#include "shared.h"
#include "support/validated_context.h"

using namespace vkmorph;

namespace {

MeshData randomMesh(std::size_t vertices, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> coordinate(-10.0f, 10.0f);
    MeshData mesh;
    mesh.source = "random mesh " + std::to_string(seed);
    for (std::size_t i = 0; i < vertices; ++i) {
        mesh.positions.push_back({coordinate(rng), coordinate(rng), coordinate(rng)});
        glm::vec3 n{coordinate(rng), coordinate(rng), coordinate(rng)};
        mesh.normals.push_back(glm::normalize(n));
    }
    return mesh;
}

std::vector<float> runMorph(gpu::Context& context, const MorphPass& pass, float t) {
    context.submitOnce([&](VkCommandBuffer cmd) { pass.record(cmd, t); });
    std::vector<std::byte> bytes = gpu::downloadBuffer(context, pass.output());
    std::vector<float> floats(bytes.size() / sizeof(float));
    std::memcpy(floats.data(), bytes.data(), bytes.size());
    return floats;
}

} // namespace

TEST_CASE("the morph pass matches a CPU reference, exactly at t=0 and t=1", "[gpu][morph]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    // Not a multiple of the workgroup size, so the last partial workgroup is exercised.
    const std::size_t n = 10 * MORPH_WORKGROUP_SIZE + 17;
    MeshData a = randomMesh(n, 1), b = randomMesh(n, 2);
    MorphPass pass(context, a, b);
    REQUIRE(pass.vertexCount() == n);
    CHECK(pass.outputByDescriptor()); // the fast path; the limits test covers the one by address

    for (float t : {0.0f, 0.25f, 0.5f, 0.7311f, 1.0f}) {
        INFO("t = " << t);
        std::vector<float> out = runMorph(context, pass, t);
        REQUIRE(out.size() == n * MORPHED_VERTEX_FLOATS);
        std::size_t positionMismatches = 0, normalMismatches = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const float* v = &out[i * MORPHED_VERTEX_FLOATS];
            glm::vec3 p{v[0], v[1], v[2]}, nrm{v[3], v[4], v[5]};
            glm::vec3 expectedP = a.positions[i] * (1.0f - t) + b.positions[i] * t;
            glm::vec3 blended = a.normals[i] * (1.0f - t) + b.normals[i] * t;
            glm::vec3 expectedN = glm::length(blended) > 1e-20f ? glm::normalize(blended) : glm::vec3(0, 0, 1);
            if (t == 0.0f || t == 1.0f) {
                const glm::vec3& exact = t == 0.0f ? a.positions[i] : b.positions[i];
                if (p != exact) ++positionMismatches; // bit-exact: no tolerance at the ends
            } else if (glm::length(p - expectedP) > 1e-5f) {
                ++positionMismatches;
            }
            if (glm::length(nrm - expectedN) > 1e-5f || std::abs(glm::length(nrm) - 1.0f) > 1e-5f) ++normalMismatches;
        }
        CHECK(positionMismatches == 0);
        CHECK(normalMismatches == 0);
    }
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("the morph pass gives a defined normal where the two normals cancel", "[gpu][morph]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    MeshData a, b;
    a.positions = b.positions = {{0, 0, 0}};
    a.normals = {{1, 0, 0}};
    b.normals = {{-1, 0, 0}};
    MorphPass pass(context, a, b);
    std::vector<float> out = runMorph(context, pass, 0.5f);
    CHECK(out[3] == 0.0f);
    CHECK(out[4] == 0.0f);
    CHECK(out[5] == 1.0f);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("meshes of different vertex counts are an input error for now", "[gpu][morph]") {
    gpu::Context& context = test::validatedContext();
    MeshData a = randomMesh(10, 3), b = randomMesh(11, 4);
    try {
        MorphPass pass(context, a, b);
        FAIL("a morph pass was made");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Input);
        CHECK_THAT(e.what(), Catch::Contains("10 vertices") && Catch::Contains("11"));
    }
}

TEST_CASE("the reference morph the benchmark compares with runs clean under validation", "[gpu][morph]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    REQUIRE(MorphReference::fits(context, 1000));
    // 32 bytes a vertex in one storage buffer: a morph of as many vertices as the range has bytes cannot fit.
    CHECK_FALSE(MorphReference::fits(context, context.limits().maxStorageBufferRange));
    MorphReference reference(context, 1000);
    for (float t : {0.25f, 0.75f}) CHECK(reference.measure(t) >= 0.0);
    REQUIRE(validation.messages() == 0);
}
