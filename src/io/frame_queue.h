// Frames handed from the rendering thread to encoder threads: a bounded queue of copies (their storage reused, so
// nothing is allocated per frame), the first error an encoder met, and a way to stop. PngSequenceSink runs it with
// several workers, BackgroundSink with one.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

#include "core/image.h"

namespace vkmorph {

class FrameQueue {
public:
    explicit FrameQueue(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}

    // Copies the frame in, waiting while the queue is full; throws the first error an encoder met.
    void push(std::uint32_t index, const RgbaImage& frame);
    // A worker's loop: encodes frames in queue order until stop(); the first error is kept and the frames still
    // queued behind it are dropped. Returns when stopped and the queue is empty.
    void serve(const std::function<void(std::uint32_t, const RgbaImage&)>& encode);
    // Waits until every queued frame is encoded; throws the first error.
    void drain();
    // Tells the workers to end: after the queued frames, or at once when `dropQueued` (or after an error).
    void stop(bool dropQueued);

private:
    struct Job {
        std::uint32_t index;
        RgbaImage frame;
    };
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Job> queue_;
    std::vector<RgbaImage> spare_; // images of encoded frames, reused
    std::size_t capacity_;
    std::size_t busy_ = 0; // frames being encoded
    bool stopping_ = false;
    std::exception_ptr error_;
};

} // namespace vkmorph
