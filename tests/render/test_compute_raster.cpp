#include <string>

#include <catch2/catch.hpp>

#include "support/modes.h"

#include "core/error.h"
#include "mesh/demo_shapes.h"
#include "render/compute_raster_pass.h"
#include "render/morph_renderer.h"
#include "support/image_compare.h"
#include "support/validated_context.h"

using namespace vkmorph;

namespace {

RgbaImage renderWith(gpu::Context& context, RenderSettings settings, RasterPath path, std::uint32_t divisions) {
    settings.raster.path = path;
    MorphRenderer renderer(context, demoSphere(divisions), demoCube(divisions), settings);
    return renderer.renderFrame(0.5f);
}

} // namespace

// The compute raster pass draws the pixels the graphics pipeline draws: a lost edge or marker, or a lost depth
// test (edges behind the surface showing through), changes many of them.
TEST_CASE("compute-rasterised edges and markers match the graphics pipeline's", "[gpu][render][crast]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    struct Case {
        const char* mode;
        VertexShape shape;
        float size;
    };
    const Case cases[] = {
        {"wire", VertexShape::Circle, 5.0f},         {"points", VertexShape::Circle, 5.0f},
        {"points", VertexShape::Square, 4.0f},       {"wire+points", VertexShape::Circle, 3.0f},
        {"surface+wire", VertexShape::Circle, 5.0f}, {"hidden-line", VertexShape::Circle, 5.0f},
        {"surface+wire+points", VertexShape::Square, 1.0f},
    };
    for (Projection projection : {Projection::Orthographic, Projection::Perspective}) {
        // Sparse (150 vertices: a lost edge or marker shows), and dense (3,700 vertices, about one per two pixels)
        // in the modes that combine edges, markers and the surface's depth.
        for (std::uint32_t divisions : {4u, 24u}) {
            for (const Case& c : cases) {
                std::string mode = c.mode;
                if (divisions > 4 && mode != "wire+points" && mode != "surface+wire+points" && mode != "hidden-line")
                    continue;
                RenderSettings settings;
                settings.width = 96;
                settings.height = 80;
                settings.modes = parseModes(mode);
                settings.vertexShape = c.shape;
                settings.vertexSize = c.size;
                settings.camera.projection = projection;
                RgbaImage graphics = renderWith(context, settings, RasterPath::Graphics, divisions);
                RgbaImage compute = renderWith(context, settings, RasterPath::Compute, divisions);
                test::ImageDifference d = test::compareImages(compute, graphics, 0);
                const std::uint8_t background[3] = {31, 33, 41};
                std::size_t drawn = test::pixelsDifferentFrom(graphics, background, 0);
                INFO(c.mode << " " << divisions << " divisions, "
                            << (projection == Projection::Perspective ? "perspective" : "orthographic") << ": "
                            << d.failingPixels << " of " << drawn << " drawn pixels differ");
                CHECK(drawn > 300);
                CHECK(d.failingPixels <= 2 + drawn / 1000);
            }
        }
    }
    REQUIRE(validation.messages() == 0);
}

// The near plane cuts edges and markers in the compute pass as it cuts the graphics pipeline's: a camera inside
// the model sees the edges that cross the plane from their cut on.
TEST_CASE("compute-rasterised edges are clipped at the near plane as lines are", "[gpu][render][crast]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    RenderSettings settings;
    settings.width = 96;
    settings.height = 80;
    settings.modes = parseModes("wire+points");
    settings.vertexSize = 3.0f;
    settings.camera.projection = Projection::Perspective;
    settings.camera.eye = Vec3{0.2f, 0.1f, 0.3f}; // inside the demo's bounds
    RgbaImage graphics = renderWith(context, settings, RasterPath::Graphics, 12);
    RgbaImage compute = renderWith(context, settings, RasterPath::Compute, 12);
    test::ImageDifference d = test::compareImages(compute, graphics, 0);
    const std::uint8_t background[3] = {31, 33, 41};
    std::size_t drawn = test::pixelsDifferentFrom(graphics, background, 0);
    INFO(d.failingPixels << " of " << drawn << " drawn pixels differ");
    CHECK(drawn > 300);
    CHECK(d.failingPixels <= 2 + drawn / 1000);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("the raster path refuses a value outside its enumeration", "[render][crast]") {
    RenderSettings settings;
    settings.raster.path = RasterPath(7);
    try {
        checkRenderSettings(settings);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.setting() == "raster.path");
    }
}

TEST_CASE("auto leaves sparse overlays to the graphics pipeline and draws dense ones in compute",
          "[gpu][render][crast]") {
    gpu::Context& context = test::validatedContext();
    RenderSettings s; // 512 x 512
    s.modes = parseModes("wire+points");
    // 0.004 and 1.1 primitives per pixel: below and above the rule on any device.
    ComputeRasterChoice sparse = chooseComputeRaster(context, s, 700, 300);
    ComputeRasterChoice dense = chooseComputeRaster(context, s, 200'000, 100'000);
    CHECK_FALSE(sparse.any());
    CHECK((dense.edges && dense.points));
    s.raster.path = RasterPath::Compute;
    CHECK(chooseComputeRaster(context, s, 700, 300).edges);
    s.raster.path = RasterPath::Graphics;
    CHECK_FALSE(chooseComputeRaster(context, s, 200'000, 100'000).any());
    // What the compute pass does not match stays on the graphics pipeline.
    s.raster.path = RasterPath::Compute;
    RenderSettings dotted = s;
    dotted.edgeStyle = EdgeStyle::Dotted;
    ComputeRasterChoice d = chooseComputeRaster(context, dotted, 700, 300);
    CHECK((!d.edges && d.points));
    RenderSettings large = s;
    large.vertexSize = 20.0f; // markers over 16 px stay quads, and the edges under them too
    CHECK_FALSE(chooseComputeRaster(context, large, 700, 300).any());
    RenderSettings msaa = s;
    msaa.samples = 4;
    CHECK_FALSE(chooseComputeRaster(context, msaa, 700, 300).any());
}
