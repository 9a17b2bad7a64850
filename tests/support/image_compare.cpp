#include "support/image_compare.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "io/png.h"
#include "support/validated_context.h"

namespace vkmorph::test {

ImageDifference compareImages(const RgbaImage& actual, const RgbaImage& expected, std::uint32_t channelTolerance) {
    ImageDifference d;
    d.sameSize = actual.width == expected.width && actual.height == expected.height;
    if (!d.sameSize) return d;
    std::size_t pixels = std::size_t(actual.width) * actual.height;
    for (std::size_t i = 0; i < pixels; ++i) {
        std::uint32_t worst = 0;
        for (int c = 0; c < 4; ++c)
            worst = std::max<std::uint32_t>(worst, std::abs(int(actual.pixels[i * 4 + c]) - int(expected.pixels[i * 4 + c])));
        d.maxChannelDifference = std::max(d.maxChannelDifference, worst);
        if (worst > channelTolerance) ++d.failingPixels;
    }
    d.failingFraction = pixels ? double(d.failingPixels) / double(pixels) : 0.0;
    return d;
}

GoldenResult compareWithGolden(const RgbaImage& actual, const std::string& name, std::uint32_t channelTolerance,
                               double maxFailingFraction) {
    std::filesystem::path golden = std::filesystem::path(VKMORPH_GOLDEN_DIR) / name;
    const char* update = std::getenv("VKMORPH_UPDATE_GOLDENS");
    if (update && std::strcmp(update, "1") == 0) {
        writePng(golden, actual);
        return {true, "updated " + golden.string()};
    }
    if (!std::filesystem::exists(golden))
        return {false, golden.string() + " is missing: run tools/approve-goldens.sh and look at the image"};

    RgbaImage expected = readPng(golden);
    ImageDifference d = compareImages(actual, expected, channelTolerance);
    std::string report = name + ": max channel difference " + std::to_string(d.maxChannelDifference) + ", " +
                         std::to_string(d.failingPixels) + " pixels beyond " + std::to_string(channelTolerance) +
                         " (" + std::to_string(d.failingFraction * 100.0) + " %, allowed " +
                         std::to_string(maxFailingFraction * 100.0) + " %)";
    bool matches = d.sameSize && d.failingFraction <= maxFailingFraction;
    if (!d.sameSize) report = name + ": size differs from the golden image";
    if (!matches) {
        std::filesystem::path dir = testOutputDir("golden-" + name);
        writePng(dir / "actual.png", actual);
        writePng(dir / "expected.png", expected);
        if (d.sameSize) {
            RgbaImage diff = actual;
            for (std::size_t i = 0; i < diff.pixels.size(); i += 4) {
                for (int c = 0; c < 3; ++c)
                    diff.pixels[i + c] = std::uint8_t(std::min(255, 8 * std::abs(int(actual.pixels[i + c]) -
                                                                                 int(expected.pixels[i + c]))));
                diff.pixels[i + 3] = 255;
            }
            writePng(dir / "diff.png", diff);
        }
        report += "; actual, expected and diff images in " + dir.string();
    }
    return {matches, report};
}

std::size_t pixelsDifferentFrom(const RgbaImage& image, const std::uint8_t background[3], std::uint32_t tolerance) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        for (int c = 0; c < 3; ++c) {
            if (std::uint32_t(std::abs(int(image.pixels[i + c]) - int(background[c]))) > tolerance) {
                ++count;
                break;
            }
        }
    }
    return count;
}

} // namespace vkmorph::test
