#include <catch2/catch.hpp>

#include <cstring>

#include "io/box_filter.h"
#include "io/contact_sheet.h"
#include "io/png.h"
#include "io_test_support.h"

using namespace vkmorph;
using vkmorph::test::ScratchDir;

namespace {

bool pixelIs(const RgbaImage& image, std::uint32_t x, std::uint32_t y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const std::uint8_t* p = image.pixel(x, y);
    return p[0] == r && p[1] == g && p[2] == b && p[3] == 255;
}

// Whether every pixel of tile k of `sheet` (tiles of w x h, `columns` per row, 4 px gaps) is the one colour.
bool tileIs(const RgbaImage& sheet, std::uint32_t k, std::uint32_t columns, std::uint32_t w, std::uint32_t h,
            std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const std::uint32_t left = 4 + (k % columns) * (w + 4), top = 4 + (k / columns) * (h + 4);
    for (std::uint32_t y = top; y < top + h; ++y)
        for (std::uint32_t x = left; x < left + w; ++x)
            if (!pixelIs(sheet, x, y, r, g, b)) return false;
    return true;
}

} // namespace

TEST_CASE("the sheet shows evenly spaced frames including the first and the last", "[io][sheet]") {
    CHECK(sheetFrameIndices(1, 12) == std::vector<std::uint32_t>{0});
    CHECK(sheetFrameIndices(2, 12) == std::vector<std::uint32_t>{0, 1});
    CHECK(sheetFrameIndices(5, 12) == std::vector<std::uint32_t>{0, 1, 2, 3, 4});
    CHECK(sheetFrameIndices(12, 12).size() == 12);
    CHECK(sheetFrameIndices(12, 12).back() == 11);
    CHECK(sheetFrameIndices(23, 12) == std::vector<std::uint32_t>{0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22});
    CHECK(sheetFrameIndices(100, 5) == std::vector<std::uint32_t>{0, 25, 50, 74, 99});
    for (std::uint32_t n : {13u, 30u, 31u, 1000u, 1000000u}) {
        INFO(n);
        auto indices = sheetFrameIndices(n, 12);
        REQUIRE(indices.size() == 12);
        CHECK(indices.front() == 0);
        CHECK(indices.back() == n - 1);
        for (std::size_t k = 1; k < indices.size(); ++k) CHECK(indices[k] > indices[k - 1]);
    }
}

TEST_CASE("box downscaling averages and keeps solid colours exact", "[io][sheet]") {
    RgbaImage solid = boxDownscale(test::solidFrame(1000, 500, 255, 0, 0), 256, 128);
    CHECK(solid.width == 256);
    CHECK(solid.height == 128);
    CHECK(solid.pixels == test::solidFrame(256, 128, 255, 0, 0).pixels);

    RgbaImage four{.width = 2, .height = 2,
                   .pixels = {0, 0, 0, 255, 100, 10, 1, 255, 200, 20, 2, 255, 255, 30, 3, 255}};
    RgbaImage one = boxDownscale(four, 1, 1);
    CHECK(std::vector<int>(one.pixels.begin(), one.pixels.end()) == std::vector<int>{139, 15, 2, 255});
    CHECK(boxDownscale(four, 2, 2).pixels == four.pixels);

    // Columns of black and white halve to grey; a 3-to-2 cut covers every input pixel exactly once.
    RgbaImage stripes{.width = 4, .height = 1,
                      .pixels = {0, 0, 0, 255, 254, 254, 254, 255, 0, 0, 0, 255, 254, 254, 254, 255}};
    CHECK(boxDownscale(stripes, 2, 1).pixels == std::vector<std::uint8_t>{127, 127, 127, 255, 127, 127, 127, 255});
}

TEST_CASE("a sheet of three frames: 2 x 2 tiles, frames in order, gaps in the first frame's corner colour",
          "[io][sheet]") {
    ScratchDir dir("sheet-small");
    ContactSheetSink sink(dir / "sheet.png", 3, 64, 48);
    CHECK(sink.columns() == 2);
    CHECK(sink.rows() == 2);
    RgbaImage first = test::solidFrame(64, 48, 255, 0, 0);
    std::memcpy(first.pixels.data(), "\x10\x20\x30\xff", 4); // the corner pixel: the background
    sink.write(0, first);
    sink.write(1, test::solidFrame(64, 48, 0, 255, 0));
    sink.write(2, test::solidFrame(64, 48, 0, 0, 255));
    CHECK(dir.entryCount() == 0);
    sink.finish();

    RgbaImage sheet = readPng(dir / "sheet.png");
    REQUIRE(sheet.width == 2 * 64 + 3 * 4);
    REQUIRE(sheet.height == 2 * 48 + 3 * 4);
    CHECK(pixelIs(sheet, 0, 0, 0x10, 0x20, 0x30));
    CHECK(pixelIs(sheet, 4 + 64 + 1, 10, 0x10, 0x20, 0x30));            // the gap between tiles 0 and 1
    CHECK(pixelIs(sheet, 4 + 64 + 4 + 10, 4 + 48 + 4 + 10, 0x10, 0x20, 0x30)); // the empty fourth tile
    CHECK(pixelIs(sheet, 4, 4, 0x10, 0x20, 0x30));                      // frame 0's own corner, unscaled
    CHECK(pixelIs(sheet, 5, 4, 255, 0, 0));
    CHECK(tileIs(sheet, 1, 2, 64, 48, 0, 255, 0));
    CHECK(tileIs(sheet, 2, 2, 64, 48, 0, 0, 255));
    CHECK(sink.describe() == "contact sheet " + (dir / "sheet.png").string() + " (3 of 3 frames)");
}

TEST_CASE("large frames are scaled down to 256 px tiles, twelve of thirty frames in 4 x 3", "[io][sheet]") {
    ScratchDir dir("sheet-large");
    const std::uint32_t n = 30, w = 1024, h = 512;
    ContactSheetSink sink(dir / "sheet.png", n, w, h);
    CHECK(sink.tileWidth() == 256);
    CHECK(sink.tileHeight() == 128);
    const auto shown = sheetFrameIndices(n, 12);
    // Shown frames get the colour of their tile number, the others black: any mix-up shows.
    for (std::uint32_t i = 0; i < n; ++i) {
        auto k = std::find(shown.begin(), shown.end(), i);
        auto c = std::uint8_t(k == shown.end() ? 0 : 20 * (k - shown.begin() + 1));
        sink.write(i, test::solidFrame(w, h, c, 255 - c, 7));
    }
    sink.finish();
    RgbaImage sheet = readPng(dir / "sheet.png");
    REQUIRE(sheet.width == 4 * 256 + 5 * 4);
    REQUIRE(sheet.height == 3 * 128 + 4 * 4);
    for (std::uint32_t k = 0; k < 12; ++k) {
        INFO("tile " << k);
        auto c = std::uint8_t(20 * (k + 1));
        CHECK(tileIs(sheet, k, 4, 256, 128, c, 255 - c, 7));
    }
    CHECK(sink.describe() == "contact sheet " + (dir / "sheet.png").string() + " (12 of 30 frames)");
}

TEST_CASE("tall frames fit the tile by their height, and small frames are not scaled up", "[io][sheet]") {
    ContactSheetSink tall("unused.png", 4, 300, 1200);
    CHECK(tall.tileWidth() == 64);
    CHECK(tall.tileHeight() == 256);
    ContactSheetSink small("unused.png", 4, 30, 20);
    CHECK(small.tileWidth() == 30);
    CHECK(small.tileHeight() == 20);
    ContactSheetSink thin("unused.png", 4, 10000, 3);
    CHECK(thin.tileWidth() == 256);
    CHECK(thin.tileHeight() == 1);
}

TEST_CASE("given columns are kept, and capped at the tile count", "[io][sheet]") {
    ContactSheetSink five("unused.png", 30, 8, 8, 5);
    CHECK(five.columns() == 5);
    CHECK(five.rows() == 3);
    ContactSheetSink wide("unused.png", 3, 8, 8, 20);
    CHECK(wide.columns() == 3);
    CHECK(wide.rows() == 1);
    ContactSheetSink one("unused.png", 1, 8, 8);
    CHECK(one.columns() == 1);
    CHECK(one.rows() == 1);
    ContactSheetSink seven("unused.png", 7, 8, 8);
    CHECK(seven.columns() == 3);
    CHECK(seven.rows() == 3);
}
