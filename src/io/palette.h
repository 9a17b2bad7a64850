// A palette of at most 256 colours for one frame, and the frame mapped onto it: what a GIF stores.
//
// Median cut (Heckbert): the frame's colours, counted in a histogram of 5 bits per channel, are split box by box
// (the box with the most pixels times its longest side, at the pixel-weighted median of that side) until there are
// 256 boxes; each box's colour is the mean of its pixels. A frame of 256 colours or fewer keeps them exactly.
// Optional ordered dithering (an 8x8 Bayer matrix) trades banding in smooth shading for a fixed fine pattern that
// does not crawl from frame to frame, as error diffusion would.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/image.h"

namespace vkmorph {

struct PalettedImage {
    std::vector<std::array<std::uint8_t, 3>> palette; // 1 to 256 colours
    std::vector<std::uint8_t> indices;                // one per pixel, rows top to bottom
};

// The frame's RGB (alpha is ignored: a GIF frame here is opaque) on a palette of at most `maxColors` (2..256).
PalettedImage quantize(const RgbaImage& frame, bool dither, std::uint32_t maxColors = 256);

} // namespace vkmorph
