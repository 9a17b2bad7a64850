#include "io/y4m_file_sink.h"

#include "io/atomic_file.h"
#include "io/output_location.h"
#include "io/stream_sink.h"

namespace vkmorph {

Y4mFileSink::Y4mFileSink(std::filesystem::path path, std::uint32_t width, std::uint32_t height, FrameRate rate,
                         std::uint32_t frameCount)
    : path_(std::move(path)), width_(width), height_(height), frameCount_(frameCount), rate_(rate) {}

Y4mFileSink::~Y4mFileSink() = default;

void Y4mFileSink::write(std::uint32_t index, const RgbaImage& frame) {
    if (!file_) {
        createOutputDirectory(path_.parent_path());
        file_ = std::make_unique<AtomicFile>(path_);
        stream_ = std::make_unique<StreamSink>(file_->stream(), path_.string(), StreamFormat::Y4m, width_, height_,
                                               rate_, frameCount_);
    }
    stream_->write(index, frame);
}

void Y4mFileSink::finish() {
    if (!file_) return;
    stream_.reset();
    file_->commit(); // flushes, closes and renames; on failure the temporary file is removed
    file_.reset();
}

std::string Y4mFileSink::describe() const {
    return path_.string() + " (Y4M 4:4:4, " + std::to_string(frameCount_) + " frames of " + std::to_string(width_) +
           "x" + std::to_string(height_) + ")";
}

} // namespace vkmorph
