// The public API (src/vkmorph/vkmorph.hpp): meshes from memory, blend shapes, errors.
#include <catch2/catch.hpp>

#include <filesystem>
#include <limits>
#include <vector>

#include "support/validated_context.h"
#include "vkmorph/vkmorph.hpp"

namespace {

const std::vector<float> kSquare = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0};
const std::vector<std::uint32_t> kTriangles = {0, 1, 2, 0, 2, 3};

std::vector<float> shifted(float dx) {
    std::vector<float> p = kSquare;
    for (std::size_t i = 0; i < p.size(); i += 3) p[i] += dx;
    return p;
}

double centroidX(const vkmorph::RgbaImage& image) {
    double sum = 0, n = 0;
    for (std::uint32_t y = 0; y < image.height; ++y)
        for (std::uint32_t x = 0; x < image.width; ++x)
            if (image.pixel(x, y)[0] > 100) {
                sum += x;
                n += 1;
            }
    return n > 0 ? sum / n : -1.0;
}

} // namespace

TEST_CASE("API: blend-shape weights move the model as p = base + sum w (target - base)", "[gpu][api]") {
    vkmorph::Engine engine({.validation = true});
    auto base = vkmorph::meshFromArrays(kSquare, kTriangles);
    auto right = vkmorph::meshFromArrays(shifted(1.0f), kTriangles);
    auto left = vkmorph::meshFromArrays(shifted(-1.0f), kTriangles);
    vkmorph::Morph morph = vkmorph::Morph::blendShapes(base, {right, left});
    vkmorph::RenderSettings settings;
    settings.width = settings.height = 64;
    settings.camera.view = {0.0f, 0.0f};
    vkmorph::Renderer renderer(engine, morph, settings);
    double atBase = centroidX(renderer.render(std::vector<float>{0.0f, 0.0f}));
    double atRight = centroidX(renderer.render(std::vector<float>{1.0f, 0.0f}));
    double halfway = centroidX(renderer.render(std::vector<float>{0.5f, 0.0f}));
    double cancelled = centroidX(renderer.render(std::vector<float>{1.0f, 1.0f})); // +1 and -1 cancel
    CHECK(atBase == Approx(31.5).margin(1.0));
    CHECK(atRight > atBase + 10.0);
    CHECK(halfway == Approx((atBase + atRight) / 2).margin(1.0));
    CHECK(cancelled == Approx(atBase).margin(1.0));
    CHECK(engine.validationMessages() == 0);
}

TEST_CASE("API: keyframes render over the whole sequence, and the version is the headers'", "[gpu][api]") {
    vkmorph::Engine engine({.validation = true});
    std::vector<float> wide = kSquare; // a different shape even after alignment (which centres and rescales)
    for (std::size_t i = 0; i < wide.size(); i += 3) wide[i] *= 3.0f;
    vkmorph::Morph morph({vkmorph::meshFromArrays(kSquare, kTriangles), vkmorph::meshFromArrays(wide, kTriangles),
                          vkmorph::meshFromArrays(kSquare, kTriangles)});
    CHECK(morph.segmentCount() == 2);
    vkmorph::RenderSettings settings;
    settings.width = settings.height = 48;
    vkmorph::Renderer renderer(engine, morph, settings);
    CHECK(renderer.render(0.0f).pixels == renderer.render(1.0f).pixels); // A -> B -> A
    CHECK(renderer.render(0.5f).pixels != renderer.render(0.0f).pixels);
    CHECK(std::string(vkmorph::version()) == std::to_string(VKMORPH_VERSION_MAJOR) + "." +
                                                 std::to_string(VKMORPH_VERSION_MINOR) + "." +
                                                 std::to_string(VKMORPH_VERSION_PATCH));
    CHECK(engine.validationMessages() == 0);
}

TEST_CASE("API: a t outside 0..1, or NaN, is a usage error naming t", "[gpu][api]") {
    vkmorph::Engine engine({.validation = true});
    vkmorph::Morph morph({vkmorph::meshFromArrays(kSquare, kTriangles), vkmorph::meshFromArrays(shifted(1.0f), kTriangles)});
    vkmorph::RenderSettings settings;
    settings.width = settings.height = 16;
    vkmorph::Renderer renderer(engine, morph, settings);
    for (double t : {-0.25, 1.5, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        try {
            (void)renderer.render(t);
            FAIL("render(" << t << ") did not throw");
        } catch (const vkmorph::Error& e) {
            CHECK(e.kind() == vkmorph::ErrorKind::Usage);
            CHECK(e.setting() == "t");
        }
        CHECK_THROWS_AS(morph.geometry(engine, t), vkmorph::Error);
        CHECK_THROWS_AS(vkmorph::locate(morph, t), vkmorph::Error);
        std::vector<double> times = {0.0, t};
        CHECK_THROWS_AS(renderer.renderFrames(times, [](std::size_t, const vkmorph::RgbaImage&) {}), vkmorph::Error);
    }
    CHECK_THROWS_WITH(renderer.render(1.5), "t: must be in 0..1, not 1.5");
    CHECK(renderer.render(1.0).width == 16); // the ends themselves are in range
    CHECK(engine.validationMessages() == 0);
}

TEST_CASE("API: the progress hook is told every segment's stages in order, and can stop the build", "[api]") {
    // A square of two triangles and one of four (a centre vertex): different topologies, so each segment is built.
    const std::vector<float> fan = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0, 0, 0, 0};
    const std::vector<std::uint32_t> fanTriangles = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
    auto keyframes = [&] {
        return std::vector<vkmorph::Mesh>{vkmorph::meshFromArrays(kSquare, kTriangles),
                                          vkmorph::meshFromArrays(fan, fanTriangles),
                                          vkmorph::meshFromArrays(shifted(0.5f), kTriangles)};
    };
    std::vector<vkmorph::MorphProgress> told;
    vkmorph::Morph morph(keyframes(), {}, [&](const vkmorph::MorphProgress& p) { told.push_back(p); });
    REQUIRE(told.size() >= 2);
    CHECK(told.front().segment == 0);
    CHECK(told.back().segment == 1);
    for (std::size_t i = 0; i < told.size(); ++i) {
        INFO(i << ": segment " << told[i].segment << " " << told[i].stage << " " << told[i].fraction);
        CHECK(told[i].segments == 2);
        CHECK_FALSE(told[i].stage.empty());
        CHECK(told[i].fraction >= 0.0);
        CHECK(told[i].fraction < 1.0);
        if (i > 0) CHECK(told[i].fraction >= told[i - 1].fraction);
        if (i > 0) CHECK(told[i].segment >= told[i - 1].segment);
    }
    CHECK(told.back().fraction >= 0.5); // the second of two segments

    // The hook's exception ends the build and reaches the caller.
    struct Stop {};
    CHECK_THROWS_AS(vkmorph::Morph(keyframes(), {}, [](const vkmorph::MorphProgress&) { throw Stop{}; }), Stop);
}

TEST_CASE("API: a mesh without a name is called so in messages", "[api]") {
    CHECK_THROWS_WITH(vkmorph::Morph({vkmorph::Mesh(), vkmorph::meshFromArrays(kSquare, kTriangles)}),
                      Catch::StartsWith("a mesh without a name: "));
}

TEST_CASE("API: FrameWriter refuses a frame of another size or beyond the sequence, and writes nothing for it", "[api]") {
    const std::filesystem::path dir = vkmorph::test::testOutputDir("api-frame-writer");
    std::filesystem::remove_all(dir / "frames");
    vkmorph::OutputSettings out;
    out.out = (dir / "frames").string() + "/";
    out.frameCount = 2;
    out.width = out.height = 4;
    vkmorph::FrameWriter writer(out);
    vkmorph::RgbaImage big{.width = 8, .height = 8, .pixels = std::vector<std::uint8_t>(8 * 8 * 4, 255)};
    CHECK_THROWS_WITH(writer.write(0, big), "FrameWriter::write: a 8x8 frame where the output is 4x4");
    vkmorph::RgbaImage frame{.width = 4, .height = 4, .pixels = std::vector<std::uint8_t>(4 * 4 * 4, 255)};
    CHECK_THROWS_WITH(writer.write(7, frame), "FrameWriter::write: frame 7 of a sequence of 2 frames (0..1)");
    vkmorph::RgbaImage torn{.width = 4, .height = 4, .pixels = std::vector<std::uint8_t>(10, 0)};
    CHECK_THROWS_AS(writer.write(1, torn), vkmorph::Error);
    writer.write(0, frame);
    writer.write(1, frame);
    writer.finish();
    CHECK(std::filesystem::exists(dir / "frames/frame_0000.png"));
    CHECK(std::filesystem::exists(dir / "frames/frame_0001.png"));
    CHECK_FALSE(std::filesystem::exists(dir / "frames/frame_0007.png"));
}

TEST_CASE("API: bad arrays are input errors", "[api]") {
    using vkmorph::Error;
    CHECK_THROWS_AS(vkmorph::meshFromArrays(std::vector<float>{0, 0}, kTriangles), Error);
    CHECK_THROWS_WITH(vkmorph::meshFromArrays(kSquare, std::vector<std::uint32_t>{0, 1, 7}),
                      Catch::Contains("index 7 is out of range"));
    std::vector<float> nan = kSquare;
    nan[4] = std::numeric_limits<float>::quiet_NaN();
    CHECK_THROWS_WITH(vkmorph::meshFromArrays(nan, kTriangles), Catch::Contains("not finite"));
    CHECK_THROWS_WITH(vkmorph::Morph::blendShapes(vkmorph::meshFromArrays(kSquare, kTriangles), {}),
                      Catch::Contains("1 to 7 targets"));
}
