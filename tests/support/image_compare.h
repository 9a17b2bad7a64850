// Comparing rendered frames with golden images under a stated tolerance.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/image.h"

namespace vkmorph::test {

struct ImageDifference {
    bool sameSize = false;
    std::uint32_t maxChannelDifference = 0;
    std::size_t failingPixels = 0;    // pixels with any channel off by more than the tolerance
    double failingFraction = 1.0;
};

ImageDifference compareImages(const RgbaImage& actual, const RgbaImage& expected, std::uint32_t channelTolerance);

// Checks `actual` against the golden PNG `name` in tests/golden/. With VKMORPH_UPDATE_GOLDENS=1 it writes the golden
// instead (tools/approve-goldens.sh; look at the image before committing it). On a mismatch the actual image and an
// amplified difference image go to the test output directory; the returned text says where.
struct GoldenResult {
    bool matches = false;
    std::string report;
};
GoldenResult compareWithGolden(const RgbaImage& actual, const std::string& name, std::uint32_t channelTolerance,
                               double maxFailingFraction);

// Number of pixels whose RGB differs from `background` by more than `tolerance` in any channel.
std::size_t pixelsDifferentFrom(const RgbaImage& image, const std::uint8_t background[3], std::uint32_t tolerance);

} // namespace vkmorph::test
