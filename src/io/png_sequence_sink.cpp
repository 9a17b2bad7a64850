#include "io/png_sequence_sink.h"

#include <cstdlib>
#include <string>
#include <utility>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/output_location.h"
#include "io/png.h"

namespace vkmorph {

PngSequenceSink::PngSequenceSink(FilePattern pattern, std::uint32_t frameCount, std::uint32_t encoderThreads)
    : pattern_(std::move(pattern)), frameCount_(frameCount) {
    // One frame needs no thread; two queued per thread keep each busy without holding many frames in memory.
    std::uint32_t threads = frameCount_ > 1 ? encoderThreads : 0;
    capacity_ = 2 * std::size_t(threads);
    for (std::uint32_t i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

PngSequenceSink::~PngSequenceSink() {
    {
        // The frames handed over are still written (each file whole), unless writing has failed already.
        std::lock_guard lock(mutex_);
        stopping_ = true;
        if (error_) queue_.clear();
    }
    changed_.notify_all();
    for (std::thread& worker : workers_) worker.join();
}

void PngSequenceSink::rethrow() {
    if (error_) std::rethrow_exception(error_);
}

void PngSequenceSink::write(std::uint32_t index, const RgbaImage& frame) {
    std::filesystem::path path = pattern_.expand(index);
    // The pattern keeps its number in the file name, so every frame shares this one directory.
    if (!directoryReady_) {
        createOutputDirectory(path.parent_path());
        removeStaleTemporaries(path.parent_path(), ".png");
        directoryReady_ = true;
    }
    // The first frame is written in place, so that a path that cannot be written fails the first write().
    if (workers_.empty() || !firstWritten_) {
        writePng(path, frame);
        firstWritten_ = true;
        return;
    }
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return error_ || queue_.size() < capacity_; });
    rethrow();
    RgbaImage copy;
    if (!spare_.empty()) {
        copy = std::move(spare_.back());
        spare_.pop_back();
    }
    copy.width = frame.width;
    copy.height = frame.height;
    copy.pixels.assign(frame.pixels.begin(), frame.pixels.end());
    queue_.push_back({index, std::move(copy)});
    lock.unlock();
    changed_.notify_all();
}

void PngSequenceSink::work() {
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
        if (queue_.empty() || (stopping_ && error_)) return; // stopping, nothing (more) to write
        Job job = std::move(queue_.front());
        queue_.pop_front();
        ++busy_;
        lock.unlock();
        std::exception_ptr failure;
        try {
            writePng(pattern_.expand(job.index), job.frame);
        } catch (...) {
            failure = std::current_exception();
        }
        lock.lock();
        --busy_;
        if (failure && !error_) error_ = failure;
        spare_.push_back(std::move(job.frame));
        changed_.notify_all();
    }
}

void PngSequenceSink::finish() {
    if (workers_.empty()) return;
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return error_ || (queue_.empty() && busy_ == 0); });
    rethrow();
}

std::string PngSequenceSink::describe() const {
    std::string first = pattern_.expand(0).string();
    if (frameCount_ <= 1) return first;
    return first + " .. " + pattern_.expand(frameCount_ - 1).filename().string();
}

} // namespace vkmorph
