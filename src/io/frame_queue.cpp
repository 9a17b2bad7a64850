#include "io/frame_queue.h"

#include <utility>

namespace vkmorph {

void FrameQueue::push(std::uint32_t index, const RgbaImage& frame) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return error_ || queue_.size() < capacity_; });
    if (error_) std::rethrow_exception(error_);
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

void FrameQueue::serve(const std::function<void(std::uint32_t, const RgbaImage&)>& encode) {
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
        if (queue_.empty()) return; // stopping, nothing (more) to encode
        Job job = std::move(queue_.front());
        queue_.pop_front();
        ++busy_;
        lock.unlock();
        std::exception_ptr failure;
        try {
            encode(job.index, job.frame);
        } catch (...) {
            failure = std::current_exception();
        }
        lock.lock();
        --busy_;
        if (failure && !error_) error_ = failure;
        if (error_) queue_.clear();
        spare_.push_back(std::move(job.frame));
        changed_.notify_all();
    }
}

void FrameQueue::drain() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return error_ || (queue_.empty() && busy_ == 0); });
    if (error_) std::rethrow_exception(error_);
}

void FrameQueue::stop(bool dropQueued) {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
        if (dropQueued || error_) queue_.clear();
    }
    changed_.notify_all();
}

} // namespace vkmorph
