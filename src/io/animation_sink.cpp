#include "io/animation_sink.h"

#include <cstdio>
#include <utility>

#include "core/error.h"

namespace vkmorph {

std::string describeFrames(std::uint32_t frameCount, std::uint32_t width, std::uint32_t height, double fps) {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", fps);
    return std::to_string(frameCount) + " frame" + (frameCount == 1 ? "" : "s") + " of " + std::to_string(width) +
           "x" + std::to_string(height) + " at " + rate + " fps";
}

void checkInOrder(std::uint32_t index, std::uint32_t written, const std::string& what) {
    if (index != written)
        throw Error(ErrorKind::Usage, what + ": frame " + std::to_string(index) + " given where frame " +
                                          std::to_string(written) + " was due: an animation takes every frame, in order");
}

AnimationSink::AnimationSink(std::filesystem::path path, std::uint32_t frameCount, std::uint32_t width,
                             std::uint32_t height, AnimationOptions options, std::uint32_t maxSide, const char* format)
    : path_(std::move(path)), frameCount_(frameCount), width_(width), height_(height), options_(options),
      format_(format) {
    if (width_ > maxSide || height_ > maxSide)
        throw Error(ErrorKind::Usage, path_.string() + ": " + format_ + " frames are at most " + std::to_string(maxSide) +
                                          " pixels wide and high");
}

void AnimationSink::checkInOrder(std::uint32_t index) const { vkmorph::checkInOrder(index, written_, path_.string()); }

std::string AnimationSink::describeAs(const std::string& detail) const {
    return path_.string() + " (animated " + format_ + ", " + (detail.empty() ? "" : detail + ", ") +
           describeFrames(frameCount_, width_, height_, options_.fps) + ")";
}

} // namespace vkmorph
