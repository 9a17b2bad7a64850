// A Y4M video as a file ("-o morph.y4m"): the stream of StreamSink written under a temporary name beside the
// target and renamed into place by finish(), so that a run that fails or is interrupted leaves no partial video.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "io/frame_sink.h"
#include "io/y4m.h"

namespace vkmorph {

class AtomicFile;
class StreamSink;

class Y4mFileSink : public FrameSink {
public:
    Y4mFileSink(std::filesystem::path path, std::uint32_t width, std::uint32_t height, FrameRate rate,
                std::uint32_t frameCount);
    ~Y4mFileSink() override; // the temporary file goes unless finish() renamed it into place

    void write(std::uint32_t index, const RgbaImage& frame) override;
    void finish() override;
    std::string describe() const override;

private:
    std::filesystem::path path_;
    std::uint32_t width_, height_, frameCount_;
    FrameRate rate_;
    std::unique_ptr<AtomicFile> file_; // opened with the first frame
    std::unique_ptr<StreamSink> stream_;
};

} // namespace vkmorph
