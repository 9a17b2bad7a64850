// Frames as one animated WebP file (libwebp's WebPAnimEncoder, from libwebpmux), lossless or lossy.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "io/frame_sink.h"

struct WebPAnimEncoder;

namespace vkmorph {

struct AnimationOptions {
    double fps = 30;
    std::uint32_t loopCount = 0; // 0: for ever
    std::optional<float> quality; // WebP: nullopt lossless, else lossy 0..100
    bool dither = false;         // GIF
};

class WebpSink : public FrameSink {
public:
    WebpSink(std::filesystem::path path, std::uint32_t frameCount, std::uint32_t width, std::uint32_t height,
             AnimationOptions options);
    ~WebpSink() override;
    // Encodes the frame at once (the encoder keeps the compressed frames, and a frame or two of pixels to compare
    // the next against, never the whole sequence of pixels). Frames must come in order.
    void write(std::uint32_t index, const RgbaImage& frame) override;
    // Closes the animation and writes the file atomically, creating its directory.
    void finish() override;
    // "morph.webp (animated WebP, lossless, 30 frames of 512x512 at 30 fps)".
    std::string describe() const override;

private:
    std::filesystem::path path_;
    std::uint32_t frameCount_, width_, height_;
    AnimationOptions options_;
    std::uint32_t written_ = 0;
    WebPAnimEncoder* encoder_ = nullptr;
};

// "30 frames of 512x512 at 30 fps", for the sinks' descriptions.
std::string describeFrames(std::uint32_t frameCount, std::uint32_t width, std::uint32_t height, double fps);

// Throws a Usage Error unless frame `index` is the next one (`written`) of an output that needs every frame in
// order; `what` names the output.
void checkInOrder(std::uint32_t index, std::uint32_t written, const std::string& what);

} // namespace vkmorph
