#include "io/box_filter.h"

#include <cassert>
#include <vector>

namespace vkmorph {

RgbaImage boxDownscale(const RgbaImage& image, std::uint32_t width, std::uint32_t height) {
    assert(width >= 1 && height >= 1 && width <= image.width && height <= image.height);
    RgbaImage out{.width = width, .height = height};
    out.pixels.resize(std::size_t(width) * height * 4);
    // Cell x covers input columns [x * W / w, (x + 1) * W / w): whole pixels, none skipped, none counted twice.
    auto cellStart = [](std::uint32_t i, std::uint32_t in, std::uint32_t outSize) {
        return std::uint32_t(std::uint64_t(i) * in / outSize);
    };
    for (std::uint32_t y = 0; y < height; ++y) {
        const std::uint32_t y0 = cellStart(y, image.height, height), y1 = cellStart(y + 1, image.height, height);
        for (std::uint32_t x = 0; x < width; ++x) {
            const std::uint32_t x0 = cellStart(x, image.width, width), x1 = cellStart(x + 1, image.width, width);
            std::uint64_t sum[4] = {0, 0, 0, 0};
            for (std::uint32_t sy = y0; sy < y1; ++sy)
                for (std::uint32_t sx = x0; sx < x1; ++sx) {
                    const std::uint8_t* p = image.pixel(sx, sy);
                    for (int c = 0; c < 4; ++c) sum[c] += p[c];
                }
            const std::uint64_t count = std::uint64_t(x1 - x0) * (y1 - y0);
            std::uint8_t* q = out.pixels.data() + (std::size_t(y) * width + x) * 4;
            for (int c = 0; c < 4; ++c) q[c] = std::uint8_t((sum[c] + count / 2) / count);
        }
    }
    return out;
}

} // namespace vkmorph
