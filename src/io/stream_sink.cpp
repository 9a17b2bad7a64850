#include "io/stream_sink.h"

#include <cassert>
#include <cerrno>
#include <cstring>
#include <utility>

#include "core/error.h"

namespace vkmorph {

StreamSink::StreamSink(std::FILE* stream, std::string name, StreamFormat format, std::uint32_t width,
                       std::uint32_t height, FrameRate rate, std::uint32_t frameCount)
    : stream_(stream), name_(std::move(name)), format_(format), width_(width), height_(height), rate_(rate),
      frameCount_(frameCount) {}

void StreamSink::put(const std::uint8_t* bytes, std::size_t size) {
    errno = 0;
    bool ok = std::fwrite(bytes, 1, size, stream_) == size && std::fflush(stream_) == 0;
    if (ok) return;
    int error = errno;
    std::string reason = error == EPIPE ? "the reading end of the pipe was closed"
                         : error != 0   ? std::strerror(error)
                                        : "write failed";
    throw Error(ErrorKind::Runtime, name_ + ": cannot write frame " + std::to_string(written_) + ": " + reason);
}

void StreamSink::write(std::uint32_t index, const RgbaImage& frame) {
    // A stream has no frame numbers: frames out of order or of another size would silently corrupt it.
    assert(index == written_ && frame.width == width_ && frame.height == height_);
    (void)index;
    buffer_.clear();
    if (format_ == StreamFormat::Y4m) {
        if (written_ == 0) {
            std::string header = y4mHeader(width_, height_, rate_);
            buffer_.assign(header.begin(), header.end());
        }
        appendY4mFrame(frame, buffer_);
        put(buffer_.data(), buffer_.size());
    } else {
        put(frame.pixels.data(), frame.pixels.size());
    }
    ++written_;
}

void StreamSink::finish() {
    errno = 0;
    if (std::fflush(stream_) != 0)
        throw Error(ErrorKind::Runtime, name_ + ": cannot finish the stream: " + std::strerror(errno));
}

std::string StreamSink::describe() const {
    std::string what = format_ == StreamFormat::Y4m ? "Y4M 4:4:4" : "raw RGBA";
    std::string text = name_ + " (" + what + ", " + std::to_string(frameCount_) + " frames of " +
                       std::to_string(width_) + "x" + std::to_string(height_);
    if (format_ == StreamFormat::Y4m) {
        text += " at " + std::to_string(rate_.numerator);
        if (rate_.denominator != 1) text += "/" + std::to_string(rate_.denominator);
        text += " fps";
    }
    return text + ")";
}

} // namespace vkmorph
