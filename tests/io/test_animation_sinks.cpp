#include <catch2/catch.hpp>

#include <cstring>
#include <fstream>
#include <iterator>
#include <set>

#include "io/animation_timing.h"
#include "io/frame_sink.h"
#include "io/palette.h"
#include "io_test_support.h"

using namespace vkmorph;
using vkmorph::test::errorOf;
using vkmorph::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

OutputSpec animationSpec(const fs::path& out, std::uint32_t frames = 3) {
    OutputSpec s;
    s.out = out.string();
    s.frameCount = frames;
    s.width = 20;
    s.height = 10;
    s.fps = 12;
    return s;
}

std::string bytesOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// A smooth gradient of far more than 256 colours.
RgbaImage gradient(std::uint32_t width, std::uint32_t height) {
    RgbaImage image{.width = width, .height = height};
    for (std::uint32_t y = 0; y < height; ++y)
        for (std::uint32_t x = 0; x < width; ++x)
            image.pixels.insert(image.pixels.end(), {std::uint8_t(x * 255 / (width - 1)), std::uint8_t(y * 255 / (height - 1)),
                                                     std::uint8_t(128 + (x + y) % 64), 255});
    return image;
}

} // namespace

TEST_CASE("frame timing in whole units adds up to the frame rate", "[io][animation]") {
    // 12 fps in milliseconds: 83, 84, 83, ...; 30 fps in hundredths: 3, 4, 3, 3, 4, 3 ...
    CHECK(frameStart(12, 12, 1000) == 1000);
    CHECK(frameDuration(0, 12, 1000) == 83);
    CHECK(frameDuration(1, 12, 1000) == 84);
    std::int64_t total = 0;
    for (std::uint32_t i = 0; i < 30; ++i) total += frameDuration(i, 30, 100);
    CHECK(total == 100);
    CHECK(frameDuration(0, 1000, 100) == 1); // never 0, which browsers would show as a default delay
}

TEST_CASE("a frame of 256 colours or fewer keeps them exactly", "[io][animation]") {
    RgbaImage frame = test::patternFrame(16, 16, 1); // 256 pixels
    PalettedImage p = quantize(frame, false);
    REQUIRE(p.palette.size() <= 256);
    for (std::size_t i = 0; i < 256; ++i)
        CHECK(std::memcmp(p.palette[p.indices[i]].data(), frame.pixels.data() + 4 * i, 3) == 0);
}

TEST_CASE("median cut keeps a smooth gradient close, dithered or not, and is deterministic", "[io][animation]") {
    RgbaImage frame = gradient(128, 96);
    for (bool dither : {false, true}) {
        INFO("dither " << dither);
        PalettedImage p = quantize(frame, dither);
        CHECK(p.palette.size() == 256);
        CHECK(p.indices.size() == 128u * 96u);
        double total = 0;
        int largest = 0;
        for (std::size_t i = 0; i < p.indices.size(); ++i)
            for (int c = 0; c < 3; ++c) {
                int d = std::abs(int(p.palette[p.indices[i]][std::size_t(c)]) - int(frame.pixels[4 * i + std::size_t(c)]));
                total += d;
                largest = std::max(largest, d);
            }
        // A uniform 3-3-2 palette would be off by about 10 on average here.
        CHECK(total / double(3 * p.indices.size()) < (dither ? 6.0 : 5.0));
        CHECK(largest <= 32);
        PalettedImage again = quantize(frame, dither);
        CHECK(again.indices == p.indices);
        CHECK(again.palette == p.palette);
    }
}

TEST_CASE("WebP and GIF files appear whole at finish, not before, and not at all from a run that failed",
          "[io][animation]") {
    ScratchDir dir("anim");
    for (const char* name : {"a.webp", "a.gif"}) {
        INFO(name);
        const fs::path path = dir / (std::string("sub-") + name) / name;
        {
            auto sink = makeFrameSink(animationSpec(path));
            CHECK(!fs::exists(path.parent_path())); // nothing before the first frame
            sink->write(0, test::patternFrame(20, 10, 0));
            sink->write(1, test::patternFrame(20, 10, 1));
            // destroyed without finish(): the run failed
        }
        CHECK(!fs::exists(path));
        for (const auto& entry : fs::recursive_directory_iterator(dir.path))
            CHECK(entry.path().filename().string().find(".tmp-") == std::string::npos);
        auto sink = makeFrameSink(animationSpec(path));
        for (std::uint32_t i = 0; i < 3; ++i) sink->write(i, test::patternFrame(20, 10, i));
        sink->finish();
        REQUIRE(fs::is_regular_file(path));
        std::string bytes = bytesOf(path);
        if (std::string(name) == "a.gif")
            CHECK(bytes.substr(0, 6) == "GIF89a");
        else
            CHECK((bytes.substr(0, 4) == "RIFF" && bytes.substr(8, 4) == "WEBP" && bytes.find("ANIM") != std::string::npos));
        CHECK_THAT(sink->describe(), Catch::Contains("3 frames of 20x10 at 12 fps"));
        CHECK(!sink->framesStandAlone());
    }
}

TEST_CASE("an animation takes its frames in order", "[io][animation]") {
    ScratchDir dir("anim-order");
    for (const char* name : {"a.webp", "a.gif"}) {
        INFO(name);
        auto sink = makeFrameSink(animationSpec(dir / name));
        sink->write(0, test::patternFrame(20, 10, 0));
        // The encoder thread finds the gap; the error comes back from a later call.
        auto error = errorOf([&] {
            sink->write(2, test::patternFrame(20, 10, 2));
            sink->finish();
        });
        REQUIRE(error);
        CHECK_THAT(error->what(), Catch::Contains("frame 2 given where frame 1 was due"));
    }
}

TEST_CASE("a video needs its program: a clear error naming it, before anything is written", "[io][animation]") {
    ScratchDir dir("anim-video");
    OutputSpec s = animationSpec(dir / "v/morph.mp4");
    s.ffmpeg = "vkmorph-no-such-ffmpeg";
    auto error = errorOf([&] { makeFrameSink(s); });
    REQUIRE(error);
    CHECK(error->kind() == ErrorKind::Input);
    CHECK_THAT(error->what(), Catch::Contains("made by the program vkmorph-no-such-ffmpeg, which cannot be run"));
    CHECK(dir.entryCount() == 0);
}
