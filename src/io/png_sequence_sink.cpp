#include "io/png_sequence_sink.h"

#include <utility>

#include "io/output_location.h"
#include "io/png.h"

namespace vkmorph {

PngSequenceSink::PngSequenceSink(FilePattern pattern, std::uint32_t frameCount)
    : pattern_(std::move(pattern)), frameCount_(frameCount) {}

void PngSequenceSink::write(std::uint32_t index, const RgbaImage& frame) {
    std::filesystem::path path = pattern_.expand(index);
    // The pattern keeps its number in the file name, so every frame shares this one directory.
    if (!directoryReady_) {
        createOutputDirectory(path.parent_path());
        directoryReady_ = true;
    }
    writePng(path, frame);
}

std::string PngSequenceSink::describe() const {
    std::string first = pattern_.expand(0).string();
    if (frameCount_ <= 1) return first;
    return first + " .. " + pattern_.expand(frameCount_ - 1).filename().string();
}

} // namespace vkmorph
