#include "io/y4m_file_sink.h"

#include <cerrno>
#include <cstring>

#include <unistd.h>

#include "core/error.h"
#include "io/output_location.h"
#include "io/stream_sink.h"

namespace vkmorph {

Y4mFileSink::Y4mFileSink(std::filesystem::path path, std::uint32_t width, std::uint32_t height, FrameRate rate,
                         std::uint32_t frameCount)
    : path_(std::move(path)), width_(width), height_(height), frameCount_(frameCount), rate_(rate) {
    temporary_ = path_;
    temporary_ += ".tmp-" + std::to_string(::getpid());
}

Y4mFileSink::~Y4mFileSink() {
    stream_.reset();
    if (file_) {
        std::fclose(file_);
        std::remove(temporary_.c_str());
    }
}

void Y4mFileSink::write(std::uint32_t index, const RgbaImage& frame) {
    if (!file_) {
        createOutputDirectory(path_.parent_path());
        file_ = std::fopen(temporary_.c_str(), "wb");
        if (!file_)
            throw Error(ErrorKind::Runtime, path_.string() + ": cannot create the file: " + std::strerror(errno));
        stream_ = std::make_unique<StreamSink>(file_, path_.string(), StreamFormat::Y4m, width_, height_, rate_,
                                               frameCount_);
    }
    stream_->write(index, frame);
}

void Y4mFileSink::finish() {
    if (!file_) return;
    stream_->finish();
    stream_.reset();
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!closed || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
        const int error = errno;
        std::remove(temporary_.c_str());
        throw Error(ErrorKind::Runtime, path_.string() + ": cannot finish the file: " + std::strerror(error));
    }
}

std::string Y4mFileSink::describe() const {
    return path_.string() + " (Y4M 4:4:4, " + std::to_string(frameCount_) + " frames of " + std::to_string(width_) +
           "x" + std::to_string(height_) + ")";
}

} // namespace vkmorph
