#include "io/frame_sequence.h"

#include <cstdio>
#include <system_error>

#include "core/error.h"
#include "io/png.h"

namespace vkmorph {

FrameSequence::FrameSequence(std::filesystem::path directory, std::uint32_t frameCount)
    : directory_(std::move(directory)), frameCount_(frameCount) {
    std::error_code error;
    auto status = std::filesystem::status(directory_, error);
    if (std::filesystem::exists(status) && !std::filesystem::is_directory(status))
        throw Error(ErrorKind::Input, directory_.string() + ": exists and is not a directory");
}

void FrameSequence::prepare() const {
    std::error_code error;
    std::filesystem::create_directories(directory_, error);
    if (error) throw Error(ErrorKind::Runtime, directory_.string() + ": cannot create the directory: " + error.message());
}

float FrameSequence::t(std::uint32_t i) const {
    return frameCount_ <= 1 ? 0.0f : float(i) / float(frameCount_ - 1);
}

std::filesystem::path FrameSequence::path(std::uint32_t i) const {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04u.png", i);
    return directory_ / name;
}

void FrameSequence::write(std::uint32_t i, const RgbaImage& frame) const { writePng(path(i), frame); }

std::string FrameSequence::describe() const {
    std::string first = path(0).string();
    return frameCount_ == 1 ? first : first + " .. " + path(frameCount_ - 1).filename().string();
}

} // namespace vkmorph
