#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "io/frame_sink.h"
#include "io/y4m.h"
#include "io_test_support.h"

using namespace vkmorph;

namespace {

// The bytes a sink made from `spec` writes for `frames`, through an in-memory stream standing in for stdout.
std::string streamBytes(const OutputSpec& spec, const std::vector<RgbaImage>& frames,
                        std::string* described = nullptr) {
    char* buffer = nullptr;
    std::size_t size = 0;
    std::FILE* stream = ::open_memstream(&buffer, &size);
    REQUIRE(stream);
    {
        auto sink = makeFrameSink(spec, stream);
        for (std::uint32_t i = 0; i < frames.size(); ++i) sink->write(i, frames[i]);
        sink->finish();
        if (described) *described = sink->describe();
    }
    std::fclose(stream);
    std::string bytes(buffer, size);
    std::free(buffer);
    return bytes;
}

OutputSpec stdoutSpec(std::uint32_t frames, std::uint32_t width, std::uint32_t height) {
    OutputSpec s;
    s.out = "-";
    s.frameCount = frames;
    s.width = width;
    s.height = height;
    return s;
}

} // namespace

TEST_CASE("full-range BT.601 conversion of known colours", "[io][y4m]") {
    struct Case {
        std::uint8_t r, g, b;
        std::uint8_t y, cb, cr;
    };
    // Expected values from the formulas in double precision, rounded (Cr of red and Cb of blue clip at 255).
    const Case cases[] = {
        {0, 0, 0, 0, 128, 128},       {255, 255, 255, 255, 128, 128}, {128, 128, 128, 128, 128, 128},
        {1, 1, 1, 1, 128, 128},       {255, 0, 0, 76, 85, 255},      {0, 255, 0, 150, 44, 21},
        {0, 0, 255, 29, 255, 107},    {200, 120, 40, 135, 75, 175},
    };
    for (const Case& c : cases) {
        INFO(int(c.r) << "," << int(c.g) << "," << int(c.b));
        Ycbcr v = rgbToYcbcr(c.r, c.g, c.b);
        CHECK(int(v.y) == c.y);
        CHECK(int(v.cb) == c.cb);
        CHECK(int(v.cr) == c.cr);
    }
}

TEST_CASE("every grey has no chroma", "[io][y4m]") {
    for (int g = 0; g < 256; ++g) {
        Ycbcr v = rgbToYcbcr(std::uint8_t(g), std::uint8_t(g), std::uint8_t(g));
        INFO(g);
        CHECK(int(v.y) == g);
        CHECK(int(v.cb) == 128);
        CHECK(int(v.cr) == 128);
    }
}

TEST_CASE("frame rates become exact ratios", "[io][y4m]") {
    auto ratio = [](double fps) {
        FrameRate r = frameRateRatio(fps);
        return std::to_string(r.numerator) + ":" + std::to_string(r.denominator);
    };
    CHECK(ratio(30) == "30:1");
    CHECK(ratio(1) == "1:1");
    CHECK(ratio(29.97) == "30000:1001");
    CHECK(ratio(30000.0 / 1001) == "30000:1001");
    CHECK(ratio(23.976) == "24000:1001");
    CHECK(ratio(59.94) == "60000:1001");
    CHECK(ratio(12.5) == "25:2");
    CHECK(ratio(0.5) == "1:2");
    CHECK(ratio(7.123) == "7123:1000");
}

TEST_CASE("a Y4M stream has its header once, then FRAME and three planes per frame", "[io][y4m]") {
    const std::uint32_t w = 5, h = 3, n = 4;
    std::vector<RgbaImage> frames;
    for (std::uint32_t i = 0; i < n; ++i) frames.push_back(test::patternFrame(w, h, i));
    std::string described;
    OutputSpec spec = stdoutSpec(n, w, h);
    spec.fps = 24;
    std::string bytes = streamBytes(spec, frames, &described);

    const std::string header = "YUV4MPEG2 W5 H3 F24:1 Ip A1:1 C444 XCOLORRANGE=FULL\n";
    REQUIRE(bytes.size() == header.size() + n * (6 + 3 * w * h));
    CHECK(bytes.substr(0, header.size()) == header);
    for (std::uint32_t i = 0; i < n; ++i) {
        std::size_t at = header.size() + i * (6 + 3 * w * h);
        CHECK(bytes.substr(at, 6) == "FRAME\n");
        const auto* planes = reinterpret_cast<const std::uint8_t*>(bytes.data() + at + 6);
        for (std::uint32_t p = 0; p < w * h; ++p) {
            const std::uint8_t* rgba = &frames[i].pixels[p * 4];
            Ycbcr c = rgbToYcbcr(rgba[0], rgba[1], rgba[2]);
            CHECK(planes[p] == c.y);
            CHECK(planes[w * h + p] == c.cb);
            CHECK(planes[2 * w * h + p] == c.cr);
        }
    }
    CHECK(described == "stdout (Y4M 4:4:4, 4 frames of 5x3 at 24 fps)");
}

TEST_CASE("Y4M drops alpha: a transparent red is written as red", "[io][y4m]") {
    std::string bytes = streamBytes(stdoutSpec(1, 2, 2), {test::solidFrame(2, 2, 255, 0, 0, 0)});
    std::size_t planes = bytes.find("FRAME\n") + 6;
    REQUIRE(bytes.size() == planes + 12);
    for (int p = 0; p < 4; ++p) {
        CHECK(std::uint8_t(bytes[planes + p]) == 76);
        CHECK(std::uint8_t(bytes[planes + 4 + p]) == 85);
        CHECK(std::uint8_t(bytes[planes + 8 + p]) == 255);
    }
}

TEST_CASE("raw RGBA is the frames' bytes back to back, nothing else", "[io][stream]") {
    const std::uint32_t w = 7, h = 2, n = 3;
    std::vector<RgbaImage> frames;
    std::string expected;
    for (std::uint32_t i = 0; i < n; ++i) {
        frames.push_back(test::patternFrame(w, h, i));
        expected.append(frames.back().pixels.begin(), frames.back().pixels.end());
    }
    OutputSpec spec = stdoutSpec(n, w, h);
    spec.format = "rgba";
    std::string described;
    std::string bytes = streamBytes(spec, frames, &described);
    CHECK(bytes.size() == std::size_t(n) * w * h * 4);
    CHECK(bytes == expected);
    CHECK(described == "stdout (raw RGBA, 3 frames of 7x2)");
}

TEST_CASE("a stream writes nothing before the first frame", "[io][stream]") {
    CHECK(streamBytes(stdoutSpec(3, 4, 4), {}).empty());
}
