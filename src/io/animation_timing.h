// When each frame of an animation starts, in the whole units a format counts in (milliseconds for WebP,
// hundredths of a second for GIF): frame i at round(i * unitsPerSecond / fps), so that the durations, each a whole
// number of units, add up to the frame rate's timing instead of drifting.
#pragma once

#include <cmath>
#include <cstdint>

namespace vkmorph {

inline std::int64_t frameStart(std::uint32_t index, double fps, double unitsPerSecond) {
    return std::int64_t(std::llround(double(index) * unitsPerSecond / fps));
}

// Frame i's duration in those units, at least 1 (a zero delay is shown as a default one by most browsers).
inline std::int64_t frameDuration(std::uint32_t index, double fps, double unitsPerSecond) {
    std::int64_t d = frameStart(index + 1, fps, unitsPerSecond) - frameStart(index, fps, unitsPerSecond);
    return d < 1 ? 1 : d;
}

} // namespace vkmorph
