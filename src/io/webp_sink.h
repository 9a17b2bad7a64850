// Frames as one animated WebP file (libwebp's WebPAnimEncoder, from libwebpmux), lossless or lossy.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "io/animation_sink.h"

struct WebPAnimEncoder;

namespace vkmorph {

class WebpSink : public AnimationSink {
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
    WebPAnimEncoder* encoder_ = nullptr;
};

} // namespace vkmorph
