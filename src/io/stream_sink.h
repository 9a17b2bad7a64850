// Frames as one uncompressed video stream on an open file, usually stdout into a pipe:
//   vkmorph render --out - | ffmpeg -i - morph.mp4                                   (Y4M, self-describing)
//   vkmorph render --out - --format rgba | ffmpeg -f rawvideo -pix_fmt rgba -s 512x512 -i - morph.mp4
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "io/frame_sink.h"
#include "io/y4m.h"

namespace vkmorph {

enum class StreamFormat {
    Y4m,  // YUV4MPEG2 4:4:4, full range (see y4m.h); alpha dropped
    Rgba, // the frames' bytes back to back, width x height x 4 each, top row first, no header
};

class StreamSink : public FrameSink {
public:
    // Writes to `stream` (not closed by the sink); `name` ("stdout") is for messages. Frames must come in order.
    StreamSink(std::FILE* stream, std::string name, StreamFormat format, std::uint32_t width, std::uint32_t height,
               FrameRate rate, std::uint32_t frameCount);

    // Writes the header with the first frame, then the frame, and flushes, so that a reader sees each frame as
    // soon as it is rendered and a closed pipe is noticed at once. A failed write (EPIPE when the reader has gone
    // and SIGPIPE is ignored, ENOSPC) is a vkmorph::Error of kind Runtime.
    void write(std::uint32_t index, const RgbaImage& frame) override;
    void finish() override;
    // "stdout (Y4M 4:4:4, 30 frames of 512x512 at 30 fps)".
    std::string describe() const override;

private:
    void put(const std::uint8_t* bytes, std::size_t size);

    std::FILE* stream_;
    std::string name_;
    StreamFormat format_;
    std::uint32_t width_, height_;
    FrameRate rate_;
    std::uint32_t frameCount_;
    std::uint32_t written_ = 0;
    std::vector<std::uint8_t> buffer_; // one encoded frame, reused
};

} // namespace vkmorph
