// Where each frame of a morph sits between the start mesh (t = 0) and the end mesh (t = 1).
#pragma once

#include <cstdint>

namespace vkmorph {

// The morph parameter of frame `index` of `frameCount`: index / (frameCount - 1). The first frame is exactly 0 and
// the last exactly 1 (the division is exact there), so the ends of a morph are the input meshes themselves; a
// single frame is the start mesh (0).
inline float frameT(std::uint32_t index, std::uint32_t frameCount) {
    return frameCount <= 1 ? 0.0f : float(index) / float(frameCount - 1);
}

} // namespace vkmorph
