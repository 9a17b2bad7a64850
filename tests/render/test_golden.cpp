#include <catch2/catch.hpp>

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
