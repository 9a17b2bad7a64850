// Frames as PNG files named by a pattern: out/frame_0000.png, out/frame_0001.png, ... or one file for one frame.
#pragma once

#include <cstdint>
#include <string>

#include "io/file_pattern.h"
#include "io/frame_sink.h"

namespace vkmorph {

class PngSequenceSink : public FrameSink {
public:
    // Frame i goes to pattern.expand(i). The pattern is taken as valid for `frameCount` frames (makeFrameSink
    // checks that it is numbered when there are several, and that its directory is usable).
    PngSequenceSink(FilePattern pattern, std::uint32_t frameCount);

    // Creates the directory on the first call, then writes the PNG atomically (temporary name, then rename).
    void write(std::uint32_t index, const RgbaImage& frame) override;
    void finish() override {}
    // "out/frame_0000.png .. frame_0029.png", or the one file's name.
    std::string describe() const override;

private:
    FilePattern pattern_;
    std::uint32_t frameCount_;
    bool directoryReady_ = false;
};

} // namespace vkmorph
