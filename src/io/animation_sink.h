// What the animated-file sinks (WebpSink, GifSink) share: the file, the frames' size and count, the timing and
// loop, the frames written so far, and the checks and description that follow from them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "io/frame_sink.h"

namespace vkmorph {

struct AnimationOptions {
    double fps = 30;
    std::uint32_t loopCount = 0;  // 0: for ever
    std::optional<float> quality; // WebP: nullopt lossless, else lossy 0..100
    bool dither = false;          // GIF
};

class AnimationSink : public FrameSink {
protected:
    // A Usage Error when a side exceeds `maxSide`, the most the format holds (`format` names it).
    AnimationSink(std::filesystem::path path, std::uint32_t frameCount, std::uint32_t width, std::uint32_t height,
                  AnimationOptions options, std::uint32_t maxSide, const char* format);
    // Throws a Usage Error unless frame `index` is the next one: an animation takes every frame, in order.
    void checkInOrder(std::uint32_t index) const;
    // "morph.gif (animated GIF, 30 frames of 512x512 at 30 fps)", `detail` after the format when not empty.
    std::string describeAs(const std::string& detail) const;

    std::filesystem::path path_;
    std::uint32_t frameCount_, width_, height_;
    AnimationOptions options_;
    std::uint32_t written_ = 0;

private:
    const char* format_;
};

// "30 frames of 512x512 at 30 fps", for the sinks' descriptions.
std::string describeFrames(std::uint32_t frameCount, std::uint32_t width, std::uint32_t height, double fps);

// Throws a Usage Error unless frame `index` is the next one (`written`) of an output that needs every frame in
// order; `what` names the output.
void checkInOrder(std::uint32_t index, std::uint32_t written, const std::string& what);

} // namespace vkmorph
