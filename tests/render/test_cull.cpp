// The compute cull pass (CullPass) draws fewer triangles and the same image, byte for byte.
#include <catch2/catch.hpp>

#include "support/modes.h"

#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mesh/sphere_pair.h"
#include "render/morph_renderer.h"
#include "support/validated_context.h"

using namespace vkmorph;

namespace {

struct Frames {
    std::vector<RgbaImage> images;
    std::vector<MorphRenderer::TriangleCounts> counts;
};

Frames render(gpu::Context& context, const MeshData& a, const MeshData& b, RenderSettings settings, Switch cull,
              const std::vector<float>& ts) {
    settings.raster.computeCull = cull;
    MorphRenderer renderer(context, a, b, settings);
    Frames frames;
    for (float t : ts) {
        frames.images.push_back(renderer.renderFrame(t));
        frames.counts.push_back(renderer.surfaceTriangles(0));
    }
    return frames;
}

// 96 x 80 pixels: a 20k-vertex sphere is dense there (about 10 triangles a pixel). The graphics path's cull pass
// (auto would draw so dense a surface's small triangles in compute: test_compute_raster.cpp).
RenderSettings smallFrame() {
    RenderSettings settings;
    settings.width = 96;
    settings.height = 80;
    settings.raster.path = RasterPath::Graphics;
    return settings;
}

// The same frames without and with the cull pass.
struct Both {
    Frames plain, culled;
};
Both renderBoth(gpu::Context& context, const SpherePair& pair, const RenderSettings& settings,
                const std::vector<float>& ts) {
    return {render(context, pair.sphere, pair.cube, settings, Switch::Off, ts),
            render(context, pair.sphere, pair.cube, settings, Switch::On, ts)};
}

// `keptAtMost`: the largest fraction of the triangles the pass may keep.
void checkSame(gpu::Context& context, const RenderSettings& settings, double keptAtMost) {
    SpherePair pair = makeSpherePair(20'000, true);
    const std::vector<float> ts = {0.0f, 0.4f, 1.0f};
    auto [plain, culled] = renderBoth(context, pair, settings, ts);
    for (std::size_t i = 0; i < ts.size(); ++i) {
        INFO("t = " << ts[i]);
        REQUIRE(culled.counts[i].culled);
        CHECK_FALSE(plain.counts[i].culled);
        std::uint32_t all = culled.counts[i].triangles, kept = culled.counts[i].kept;
        CHECK(all == pair.sphere.triangleCount());
        CHECK(kept > 0);
        CHECK(kept < keptAtMost * all);
        CHECK(culled.images[i].pixels == plain.images[i].pixels);
    }
    CHECK(plain.images[0].pixels != plain.images[1].pixels); // the frames are not blank
}

} // namespace

TEST_CASE("the cull pass keeps the image and drops what covers no pixel centre", "[gpu][render][cull]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    RenderSettings settings = smallFrame();
    SECTION("surface, orthographic") {
        settings.modes = parseModes("surface");
        // 40k triangles on about 64 x 64 pixels: half face away, and most of the others cover no pixel centre.
        checkSame(context, settings, 0.25);
    }
    SECTION("hidden lines with 4 samples a pixel, perspective") {
        settings.modes = parseModes("hidden-line");
        settings.samples = 4;
        settings.camera.projection = Projection::Perspective;
        // Samples lie anywhere in a pixel, so only the triangles facing away go.
        checkSame(context, settings, 0.6);
    }
    REQUIRE(validation.messages() == 0);
}

// A file's mesh does not say it is closed (MeshData::closed unset): the renderer finds out, and culls back faces
// only where the shapes face outwards. One wound inside out would lose its front faces.
TEST_CASE("back faces are culled for a closed mesh from a file, not for one wound inside out", "[gpu][render][cull]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    RenderSettings settings = smallFrame();
    settings.width = settings.height = 192; // most of the 4,000 triangles cover a pixel centre
    settings.modes = parseModes("surface");
    SpherePair pair = makeSpherePair(2'000, true);
    pair.sphere.closed.reset();
    pair.cube.closed.reset();
    const std::vector<float> ts = {0.4f};
    auto [plain, culled] = renderBoth(context, pair, settings, ts);
    std::uint32_t all = culled.counts[0].triangles;
    CHECK(culled.counts[0].kept < 0.6 * all); // the half facing away goes
    CHECK(culled.images[0].pixels == plain.images[0].pixels);

    for (MeshData* shape : {&pair.sphere, &pair.cube})
        for (std::size_t i = 0; i < shape->triangles.size(); i += 3)
            std::swap(shape->triangles[i + 1], shape->triangles[i + 2]);
    auto [insideOutPlain, insideOutCulled] = renderBoth(context, pair, settings, ts);
    CHECK(insideOutCulled.counts[0].kept > 0.9 * all); // only what covers no pixel centre goes
    CHECK(insideOutCulled.images[0].pixels == insideOutPlain.images[0].pixels);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("the cull pass leaves triangles crossing the eye plane to the rasterizer", "[gpu][render][cull]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    SpherePair pair = makeSpherePair(20'000, false);
    RenderSettings settings = smallFrame();
    settings.camera.projection = Projection::Perspective;
    settings.camera.eye = vkmorph::Vec3{0.0f, 0.0f, 9.5f}; // inside the sphere (radius 10), outside a cube face (9)
    auto [plain, culled] = renderBoth(context, pair, settings, {0.0f, 1.0f});
    for (std::size_t i = 0; i < 2; ++i) CHECK(culled.images[i].pixels == plain.images[i].pixels);
    CHECK(culled.counts[0].kept < culled.counts[0].triangles);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("more kept triangles than the compacted buffer holds: the frame draws them all", "[gpu][render][cull]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    SpherePair pair = makeSpherePair(20'000, false);
    RenderSettings settings = smallFrame();
    Frames plain = render(context, pair.sphere, pair.cube, settings, Switch::Off, {0.5f});
    settings.raster.cullCapacity = 100;
    Frames culled = render(context, pair.sphere, pair.cube, settings, Switch::On, {0.5f});
    CHECK(culled.counts[0].kept == culled.counts[0].triangles);
    CHECK(culled.images[0].pixels == plain.images[0].pixels);
    REQUIRE(validation.messages() == 0);
}
