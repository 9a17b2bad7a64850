#include "io/png_sequence_sink.h"

#include <cstdlib>
#include <string>
#include <utility>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/output_location.h"
#include "io/png.h"

namespace vkmorph {

// One frame needs no thread; two queued per thread keep each busy without holding many frames in memory.
PngSequenceSink::PngSequenceSink(FilePattern pattern, std::uint32_t frameCount, std::uint32_t encoderThreads)
    : pattern_(std::move(pattern)), frameCount_(frameCount),
      queue_(2 * std::size_t(frameCount > 1 ? encoderThreads : 0)) {
    std::uint32_t threads = frameCount_ > 1 ? encoderThreads : 0;
    for (std::uint32_t i = 0; i < threads; ++i)
        workers_.emplace_back([this] {
            queue_.serve([this](std::uint32_t index, const RgbaImage& frame) { writePng(pattern_.expand(index), frame); });
        });
}

PngSequenceSink::~PngSequenceSink() {
    // The frames handed over are still written (each file whole), unless writing has failed already.
    queue_.stop(false);
    for (std::thread& worker : workers_) worker.join();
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
    queue_.push(index, frame);
}

void PngSequenceSink::finish() {
    if (!workers_.empty()) queue_.drain();
}

std::string PngSequenceSink::describe() const {
    std::string first = pattern_.expand(0).string();
    if (frameCount_ <= 1) return first;
    return first + " .. " + pattern_.expand(frameCount_ - 1).filename().string();
}

} // namespace vkmorph
