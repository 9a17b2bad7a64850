#include "io/background_sink.h"

#include <utility>

namespace vkmorph {

BackgroundSink::BackgroundSink(std::unique_ptr<FrameSink> inner, std::size_t depth)
    : inner_(std::move(inner)), queue_(depth) {
    worker_ = std::thread([this] {
        queue_.serve([this](std::uint32_t index, const RgbaImage& frame) { inner_->write(index, frame); });
    });
}

BackgroundSink::~BackgroundSink() {
    queue_.stop(true);
    worker_.join();
}

void BackgroundSink::write(std::uint32_t index, const RgbaImage& frame) { queue_.push(index, frame); }

void BackgroundSink::finish() {
    queue_.drain();
    inner_->finish();
}

std::string BackgroundSink::describe() const { return inner_->describe(); }

} // namespace vkmorph
