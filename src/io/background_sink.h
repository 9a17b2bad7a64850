// Another sink's encoding on a thread of its own: frames go to it in order through a short queue, so that the
// renderer draws the next frames while an animation or video encoder works on the last one (the pipelined path
// keeps its overlap) and at most `depth` frames wait in memory.
#pragma once

#include <cstddef>
#include <memory>
#include <thread>

#include "io/frame_queue.h"
#include "io/frame_sink.h"

namespace vkmorph {

class BackgroundSink : public FrameSink {
public:
    explicit BackgroundSink(std::unique_ptr<FrameSink> inner, std::size_t depth = 2);
    // Stops the thread (frames still queued are dropped) and destroys the inner sink, which removes what it had
    // begun: a run that did not finish leaves nothing.
    ~BackgroundSink() override;

    // Copies the frame into the queue, blocking while it is full. Throws the error of an earlier frame.
    void write(std::uint32_t index, const RgbaImage& frame) override;
    // Waits for the queue to drain, then finishes the inner sink on this thread; throws the first error.
    void finish() override;
    std::string describe() const override;

private:
    std::unique_ptr<FrameSink> inner_;
    FrameQueue queue_;
    std::thread worker_;
};

} // namespace vkmorph
