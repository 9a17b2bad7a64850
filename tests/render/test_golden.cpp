#include <catch2/catch.hpp>

#include "support/modes.h"

#include "mesh/demo_shapes.h"
#include "render/morph_renderer.h"
#include "support/image_compare.h"
#include "support/validated_context.h"

using namespace vkmorph;

// Tolerance for all golden images (tests/golden/README.md): a pixel fails when any channel differs by more than
// 8 levels; at most 1 % of the pixels may fail. Lavapipe reproduces them exactly; the slack is for other drivers.
constexpr std::uint32_t kChannelTolerance = 8;
constexpr double kMaxFailingFraction = 0.01;

TEST_CASE("the demo morph at t = 0.5 matches its golden image", "[gpu][render][golden]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    RenderSettings settings;
    settings.width = settings.height = 128;
    MorphRenderer renderer(context, demoSphere(), demoCube(), settings);
    RgbaImage frame = renderer.renderFrame(0.5f);
    test::GoldenResult result = test::compareWithGolden(frame, "demo_t0.50_128x128.png", kChannelTolerance,
                                                        kMaxFailingFraction);
    INFO(result.report);
    CHECK(result.matches);
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("every mode and shading of the demo at t = 0.5 matches its golden image", "[gpu][render][golden]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    struct Style {
        const char* name;
        const char* mode;
        Shading shading;
        std::uint32_t samples;
        EdgeStyle edges;
    };
    const Style styles[] = {
        {"flat", "surface", Shading::Flat, 1, EdgeStyle::Solid},
        {"phong", "surface", Shading::Phong, 1, EdgeStyle::Solid},
        {"wire", "wire", Shading::Gouraud, 1, EdgeStyle::Solid},
        {"points", "points", Shading::Gouraud, 1, EdgeStyle::Solid},
        {"surface+wire", "surface+wire", Shading::Gouraud, 1, EdgeStyle::Solid},
        {"wire+points", "wire+points", Shading::Gouraud, 1, EdgeStyle::Solid},
        {"hidden-line", "hidden-line", Shading::Gouraud, 1, EdgeStyle::Solid},
        {"dotted-msaa4", "surface+wire", Shading::Gouraud, 4, EdgeStyle::Dotted},
    };
    // On both raster paths (the compute one draws the edges and markers of the single-sampled solid styles).
    for (RasterPath path : {RasterPath::Graphics, RasterPath::Compute})
    for (const Style& style : styles) {
        RenderSettings settings;
        settings.raster.path = path;
        settings.width = settings.height = 128;
        settings.modes = parseModes(style.mode);
        settings.shading = style.shading;
        settings.samples = style.samples;
        settings.edgeStyle = style.edges;
        settings.vertexSize = 3.0f;
        MorphRenderer renderer(context, demoSphere(8), demoCube(8), settings);
        RgbaImage frame = renderer.renderFrame(0.5f);
        test::GoldenResult result = test::compareWithGolden(frame, std::string("demo_") + style.name + "_t0.50_128x128.png",
                                                            kChannelTolerance, kMaxFailingFraction);
        INFO((path == RasterPath::Compute ? "compute: " : "graphics: ") << result.report);
        CHECK(result.matches);
    }
    REQUIRE(validation.messages() == 0);
}

TEST_CASE("the same frame renders to the same bytes twice, and t changes the picture", "[gpu][render]") {
    gpu::Context& context = test::validatedContext();
    test::ValidationScope validation(context);
    RenderSettings settings;
    settings.width = 96;
    settings.height = 64;
    MorphRenderer renderer(context, demoSphere(), demoCube(), settings);
    RgbaImage first = renderer.renderFrame(0.3f);
    RgbaImage other = renderer.renderFrame(0.9f);
    RgbaImage again = renderer.renderFrame(0.3f);
    CHECK(first.width == 96);
    CHECK(first.height == 64);
    CHECK(first.pixels == again.pixels);
    CHECK(first.pixels != other.pixels);
    REQUIRE(validation.messages() == 0);
}
