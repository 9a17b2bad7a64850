#include "morph/timeline.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace vkmorph {

Timeline::Timeline(std::uint32_t frames, std::uint32_t segments, std::uint32_t hold, Easing easing)
    : frames_(frames), segments_(std::max(segments, 1u)), hold_(std::max(hold, 1u)), easing_(easing) {
    std::uint64_t keyframeFrames = std::uint64_t(segments_ + 1) * hold_;
    if (frames_ == 1 && hold <= 1) {
        transitionFrames_.assign(segments_, 0); // a single frame: the first keyframe
        return;
    }
    if (frames_ < keyframeFrames)
        throw Error(ErrorKind::Usage, "--frames " + std::to_string(frames_) + " is too few to show " +
                                          std::to_string(segments_ + 1) + " keyframes for " + std::to_string(hold_) +
                                          " frame(s) each; need at least " + std::to_string(keyframeFrames));
    std::uint64_t between = frames_ - keyframeFrames;
    for (std::uint32_t s = 0; s < segments_; ++s)
        transitionFrames_.push_back(std::uint32_t(between / segments_ + (s < between % segments_ ? 1 : 0)));
}

FramePosition Timeline::at(std::uint32_t frame) const {
    FramePosition position;
    position.sequenceFraction = frames_ <= 1 ? 0.0f : float(frame) / float(frames_ - 1);
    if (frames_ == 1) return position;
    std::uint32_t f = frame;
    for (std::uint32_t s = 0; s < segments_; ++s) {
        position.segment = s;
        if (f < hold_) { // holding keyframe s
            position.t = 0.0f;
            return position;
        }
        f -= hold_;
        std::uint32_t n = transitionFrames_[s];
        if (f < n) {
            position.t = ease(easing_, float(f + 1) / float(n + 1));
            return position;
        }
        f -= n;
    }
    // The final keyframe, the end of the last segment.
    position.segment = segments_ - 1;
    position.t = 1.0f;
    return position;
}

} // namespace vkmorph
