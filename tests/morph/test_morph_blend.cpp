// The morph pass beyond two shapes: blend-shape weights, per-vertex timing, recomputed normals, colours and
// texture coordinates; the timeline and easing that drive keyframe sequences.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include <glm/geometric.hpp>

#include "gpu/buffer.h"
#include "mesh/demo_shapes.h"
#include "morph/easing.h"
#include "render/morph_pass.h"
#include "morph/timeline.h"
#include "render/morph_renderer.h"
#include "shared.h"
#include "support/validated_context.h"

using namespace vkmorph;

namespace {

MeshData randomShape(std::size_t n, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> c(-5.0f, 5.0f);
    MeshData m;
    m.source = "shape " + std::to_string(seed);
    for (std::size_t i = 0; i < n; ++i) {
        m.positions.push_back({c(rng), c(rng), c(rng)});
        m.normals.push_back(glm::normalize(glm::vec3(c(rng), c(rng), c(rng))));
        m.colors.push_back(glm::vec3(0.1f * float(seed), 0.5f, 1.0f - 0.1f * float(seed)));
        m.texcoords.push_back(glm::vec2(float(seed), float(i)));
    }
    return m;
}

std::vector<float> download(gpu::Context& context, const gpu::Buffer& buffer) {
    std::vector<std::byte> bytes = gpu::downloadBuffer(context, buffer);
    std::vector<float> floats(bytes.size() / sizeof(float));
    std::memcpy(floats.data(), bytes.data(), bytes.size());
    return floats;
}

std::vector<float> run(gpu::Context& context, const MorphPass& pass, const MorphWeights& weights) {
    context.submitOnce([&](VkCommandBuffer cmd) { pass.record(cmd, weights); });
    return download(context, pass.output());
}

glm::vec3 positionAt(const std::vector<float>& out, std::size_t i) {
    return {out[i * MORPHED_VERTEX_FLOATS], out[i * MORPHED_VERTEX_FLOATS + 1], out[i * MORPHED_VERTEX_FLOATS + 2]};
}

} // namespace

TEST_CASE("blend shapes: p = base + sum w_k (target_k - base) in one dispatch, against a CPU reference",
          "[gpu][morph][blend]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    const std::size_t n = 300;
    MeshData base = randomShape(n, 1), t1 = randomShape(n, 2), t2 = randomShape(n, 3), t3 = randomShape(n, 4);
    MorphPass pass(context, {&base, &t1, &t2, &t3});
    const std::vector<std::vector<float>> cases = {{0.0f, 0.0f, 0.0f}, {0.25f, 0.5f, -0.3f}, {1.0f, 0.0f, 0.0f},
                                                   {0.0f, 0.0f, 1.0f}, {0.7f, 0.2f, 0.6f}};
    for (const std::vector<float>& w : cases) {
        INFO("weights " << w[0] << " " << w[1] << " " << w[2]);
        std::vector<float> out = run(context, pass, MorphWeights::blend(w));
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < n; ++i) {
            glm::vec3 expected = base.positions[i] + w[0] * (t1.positions[i] - base.positions[i]) +
                                 w[1] * (t2.positions[i] - base.positions[i]) +
                                 w[2] * (t3.positions[i] - base.positions[i]);
            glm::vec3 got = positionAt(out, i);
            // A single shape at full weight is that shape bit for bit (the CPU formula above is not).
            const MeshData* exact = w == std::vector<float>{0, 0, 0}   ? &base
                                : w == std::vector<float>{1, 0, 0} ? &t1
                                : w == std::vector<float>{0, 0, 1} ? &t3
                                                                   : nullptr;
            if (exact ? got != exact->positions[i] : glm::length(got - expected) > 1e-4f) ++mismatches;
        }
        CHECK(mismatches == 0);
    }
    std::vector<float> colors = download(context, *pass.colors());
    REQUIRE(pass.texcoords() != nullptr);
    CHECK(colors.size() == n * 3);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("colours and texture coordinates are interpolated when both ends have them", "[gpu][morph][blend]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    MeshData a = randomShape(10, 1), b = randomShape(10, 5);
    MorphPass pass(context, a, b);
    context.submitOnce([&](VkCommandBuffer cmd) { pass.record(cmd, 0.25f); });
    std::vector<float> colors = download(context, *pass.colors()), uv = download(context, *pass.texcoords());
    for (std::size_t i = 0; i < 10; ++i) {
        glm::vec3 c = a.colors[i] * 0.75f + b.colors[i] * 0.25f;
        CHECK(colors[3 * i] == Approx(c.r).margin(1e-6));
        CHECK(colors[3 * i + 2] == Approx(c.b).margin(1e-6));
        CHECK(uv[2 * i] == Approx(0.75f * 1 + 0.25f * 5).margin(1e-6));
        CHECK(uv[2 * i + 1] == Approx(float(i)).margin(1e-4));
    }
    b.colors.clear();
    MorphPass without(context, a, b);
    CHECK(without.colors() == nullptr);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("per-vertex timing: a sweep is monotonic and exact at both ends", "[gpu][morph][sweep]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    const std::size_t n = 200;
    MeshData a, b;
    for (std::size_t i = 0; i < n; ++i) {
        a.positions.push_back({float(i), 0.0f, 0.0f});
        b.positions.push_back({float(i), 1.0f, 0.0f}); // every vertex moves up by one
        a.normals.push_back({0, 0, 1});
        b.normals.push_back({0, 0, 1});
    }
    MorphPassOptions options;
    for (std::size_t i = 0; i < n; ++i) options.phase.push_back(float(i) / float(n - 1));
    options.softness = 0.3f;
    MorphPass pass(context, a, b, options);
    for (float t : {0.0f, 0.2f, 0.5f, 0.8f, 1.0f}) {
        INFO("t = " << t);
        std::vector<float> out = run(context, pass, MorphWeights::between(2, 0, 1, t));
        float previous = 2.0f;
        bool monotonic = true, inRange = true;
        for (std::size_t i = 0; i < n; ++i) {
            float progress = positionAt(out, i).y; // how far vertex i has come
            monotonic &= progress <= previous;     // vertices later in the sweep are never ahead
            inRange &= progress >= 0.0f && progress <= 1.0f;
            previous = progress;
            float expected = std::clamp((t * 1.3f - options.phase[i]) / 0.3f, 0.0f, 1.0f);
            if (std::abs(progress - expected) > 1e-5f) monotonic = false;
        }
        CHECK(monotonic);
        CHECK(inRange);
        if (t == 0.0f || t == 1.0f)
            for (std::size_t i = 0; i < n; ++i) REQUIRE(positionAt(out, i) == (t == 0.0f ? a : b).positions[i]);
    }
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("recomputed normals match the CPU's area-weighted normals of the morphed shape", "[gpu][morph][normals]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    MeshData a = demoSphere(6), b = demoCube(6);
    MorphPass pass(context, a, b, {.recomputeNormals = true});
    CHECK(pass.normalsByDescriptor()); // the limits test covers the normal pass by address
    for (float t : {0.0f, 0.4f, 1.0f}) {
        INFO("t = " << t);
        std::vector<float> out = run(context, pass, MorphWeights::between(2, 0, 1, t));
        std::vector<glm::vec3> positions;
        for (std::size_t i = 0; i < a.vertexCount(); ++i) positions.push_back(positionAt(out, i));
        std::vector<glm::vec3> expected = computeNormals(positions, a.triangles);
        std::size_t off = 0;
        for (std::size_t i = 0; i < a.vertexCount(); ++i) {
            const float* n = &out[i * MORPHED_VERTEX_FLOATS + 3];
            if (glm::length(glm::vec3(n[0], n[1], n[2]) - expected[i]) > 1e-4f) ++off;
        }
        CHECK(off == 0);
    }
    // At t = 0.4 lerped normals differ from the recomputed ones: the test above is not vacuous.
    MorphPass lerp(context, a, b);
    std::vector<float> recomputed = run(context, pass, MorphWeights::between(2, 0, 1, 0.4f));
    std::vector<float> lerped = run(context, lerp, MorphWeights::between(2, 0, 1, 0.4f));
    CHECK(recomputed != lerped);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("easing curves are exact at the ends and monotonic", "[morph][easing]") {
    for (Easing e : {Easing::Linear, Easing::Smoothstep, Easing::QuadInOut, Easing::CubicInOut, Easing::SineInOut}) {
        INFO(std::string(easingName(e)));
        CHECK(ease(e, 0.0f) == 0.0f);
        CHECK(ease(e, 1.0f) == 1.0f);
        CHECK(ease(e, 0.5f) == Approx(0.5f).margin(1e-6));
        float previous = 0.0f;
        for (int i = 1; i <= 100; ++i) {
            float v = ease(e, float(i) / 100.0f);
            CHECK(v >= previous);
            previous = v;
        }
    }
    CHECK(ease(Easing::Smoothstep, 0.25f) < 0.25f); // slow in
}

TEST_CASE("the timeline shows every keyframe, holds it, and never jumps back", "[morph][timeline]") {
    SECTION("two keyframes, no hold: frame i is at t = i / (N - 1)") {
        Timeline timeline(11, 1);
        for (std::uint32_t i = 0; i < 11; ++i) {
            CHECK(timeline.at(i).segment == 0);
            CHECK(timeline.at(i).t == Approx(float(i) / 10.0f));
        }
        CHECK(timeline.at(0).t == 0.0f);
        CHECK(timeline.at(10).t == 1.0f);
    }
    SECTION("three segments with holds and easing") {
        Timeline timeline(40, 3, 4, Easing::CubicInOut);
        double previous = -1.0;
        std::vector<int> keyframeFrames(4, 0);
        for (std::uint32_t i = 0; i < 40; ++i) {
            FramePosition p = timeline.at(i);
            double u = p.segment + p.t;
            CHECK(u >= previous); // monotonic over the whole sequence
            previous = u;
            if (p.t == 0.0f) ++keyframeFrames[p.segment];
            if (p.t == 1.0f) ++keyframeFrames[p.segment + 1];
        }
        CHECK(keyframeFrames == std::vector<int>{4, 4, 4, 4});
        CHECK(timeline.at(39).segment == 2);
        CHECK(timeline.at(39).t == 1.0f);
    }
    CHECK_THROWS_WITH(Timeline(5, 3, 2), Catch::Contains("too few"));
}

TEST_CASE("keyframes of one topology meet without a jump", "[gpu][morph][keyframes]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    MeshData a = demoSphere(6), b = demoCube(6), c = demoSphere(6);
    for (glm::vec3& p : c.positions) p *= glm::vec3(1.5f, 0.5f, 1.0f);
    c.normals = computeNormals(c.positions, c.triangles);
    RenderSettings settings;
    settings.width = settings.height = 48;
    std::vector<MorphSegment> segments = {{a, b, 0, 1, {.recomputeNormals = true}},
                                          {b, c, 1, 2, {.recomputeNormals = true}}};
    MorphRenderer renderer(context, segments, settings);
    RgbaImage endOfFirst, startOfSecond, middle;
    renderer.renderFrame(0, 1.0f, endOfFirst);
    renderer.renderFrame(1, 0.0f, startOfSecond);
    renderer.renderFrame(1, 0.5f, middle);
    CHECK(endOfFirst.pixels == startOfSecond.pixels); // same positions and normals at the keyframe
    CHECK(middle.pixels != startOfSecond.pixels);
    REQUIRE(validation.messages() == 0);
}
