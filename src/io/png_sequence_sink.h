// Frames as PNG files named by a pattern: out/frame_0000.png, out/frame_0001.png, ... or one file for one frame.
// Encoding runs on worker threads, so that the renderer draws the next frames meanwhile.
#pragma once

#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "io/file_pattern.h"
#include "io/frame_queue.h"
#include "io/frame_sink.h"

namespace vkmorph {

class PngSequenceSink : public FrameSink {
public:
    // Frame i goes to pattern.expand(i). The pattern is taken as valid for `frameCount` frames (makeFrameSink
    // checks that it is numbered when there are several, and that its directory is usable). `encoderThreads`
    // 0 encodes and writes each frame inside write().
    PngSequenceSink(FilePattern pattern, std::uint32_t frameCount, std::uint32_t encoderThreads = 1);
    ~PngSequenceSink() override;

    // Creates the directory and writes the frame on the first call, then queues the frames for the encoder
    // threads; each PNG is written atomically (temporary name, then rename). Throws the error of an earlier frame
    // that failed. Blocks while the queue is full. A sink destroyed without finish() still writes the frames it
    // was given, unless one has failed.
    void write(std::uint32_t index, const RgbaImage& frame) override;
    // Waits until every queued frame is written; throws the first error.
    void finish() override;
    // "out/frame_0000.png .. frame_0029.png", or the one file's name.
    std::string describe() const override;
    bool framesStandAlone() const override { return true; }

private:
    FilePattern pattern_;
    std::uint32_t frameCount_;
    bool directoryReady_ = false;
    bool firstWritten_ = false;
    FrameQueue queue_;
    std::vector<std::thread> workers_;
};

} // namespace vkmorph
