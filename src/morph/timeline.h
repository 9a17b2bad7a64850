// Which segment of a keyframe sequence, and where in it, each frame shows. A sequence of K keyframes has K - 1
// segments (K with --loop, the last going back to the first). Each keyframe is shown for `hold` frames (at least
// one); the frames between are spread evenly over the segments and eased.
#pragma once

#include <cstdint>
#include <vector>

#include "morph/easing.h"

namespace vkmorph {

struct FramePosition {
    std::uint32_t segment = 0; // 0 .. segments - 1
    float t = 0.0f;            // eased, 0 = the segment's start keyframe, 1 = its end keyframe
    float sequenceFraction = 0.0f; // frame / (frames - 1): for a camera orbit
};

class Timeline {
public:
    // Throws a Usage Error when `frames` cannot show every keyframe `hold` times.
    Timeline(std::uint32_t frames, std::uint32_t segments, std::uint32_t hold = 0, Easing easing = Easing::Linear);

    std::uint32_t frameCount() const { return frames_; }
    FramePosition at(std::uint32_t frame) const;

private:
    std::uint32_t frames_, segments_, hold_;
    Easing easing_;
    std::vector<std::uint32_t> transitionFrames_; // in-between frames of each segment
};

} // namespace vkmorph
