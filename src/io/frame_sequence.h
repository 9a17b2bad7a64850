// A numbered PNG frame sequence in a directory: DIR/frame_0000.png, DIR/frame_0001.png, ...
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/image.h"

namespace vkmorph {

class FrameSequence {
public:
    // Checks that `directory` is usable (absent or a directory) without creating anything yet.
    FrameSequence(std::filesystem::path directory, std::uint32_t frameCount);

    // Creates the directory; call once all input has been validated, just before the first frame.
    void prepare() const;

    // The morph parameter of frame i: i / (frameCount - 1), exactly 0 for the first frame and 1 for the last.
    float t(std::uint32_t i) const;
    std::filesystem::path path(std::uint32_t i) const;
    // Writes frame i atomically.
    void write(std::uint32_t i, const RgbaImage& frame) const;
    // "DIR/frame_0000.png .. frame_0029.png", for messages.
    std::string describe() const;

private:
    std::filesystem::path directory_;
    std::uint32_t frameCount_;
};

} // namespace vkmorph
