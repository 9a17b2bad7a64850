// Shrinking an image by averaging: each output pixel is the mean of the input pixels it covers.
#pragma once

#include <cstdint>

#include "core/image.h"

namespace vkmorph {

// `image` scaled down to `width` x `height` (each at least 1 and at most the input's size) with a box filter: the
// input is cut into width x height cells on whole-pixel boundaries, and each output pixel is the rounded mean of
// its cell, all four channels alike. A solid image stays exactly that colour; thin lines fade instead of
// disappearing, as they would with nearest-pixel sampling.
RgbaImage boxDownscale(const RgbaImage& image, std::uint32_t width, std::uint32_t height);

} // namespace vkmorph
