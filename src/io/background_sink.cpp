#include "io/background_sink.h"

#include <utility>

namespace vkmorph {

BackgroundSink::BackgroundSink(std::unique_ptr<FrameSink> inner, std::size_t depth)
    : inner_(std::move(inner)), depth_(depth < 1 ? 1 : depth) {
    worker_ = std::thread([this] { work(); });
}

BackgroundSink::~BackgroundSink() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
        queue_.clear();
    }
    changed_.notify_all();
    worker_.join();
}

void BackgroundSink::work() {
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
        if (stopping_) return;
        Job job = std::move(queue_.front());
        queue_.pop_front();
        busy_ = true;
        lock.unlock();
        std::exception_ptr error;
        try {
            inner_->write(job.index, job.frame);
        } catch (...) {
            error = std::current_exception();
        }
        lock.lock();
        busy_ = false;
        spare_.push_back(std::move(job.frame));
        if (error && !error_) error_ = error;
        if (error_) queue_.clear();
        changed_.notify_all();
    }
}

void BackgroundSink::write(std::uint32_t index, const RgbaImage& frame) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return error_ || queue_.size() < depth_; });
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
    changed_.notify_all();
}

void BackgroundSink::finish() {
    {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return error_ || (queue_.empty() && !busy_); });
        if (error_) std::rethrow_exception(error_);
    }
    inner_->finish();
}

std::string BackgroundSink::describe() const { return inner_->describe(); }

} // namespace vkmorph
