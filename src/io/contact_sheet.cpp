#include "io/contact_sheet.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <utility>

#include "io/box_filter.h"
#include "io/output_location.h"
#include "io/png.h"

namespace vkmorph {

std::vector<std::uint32_t> sheetFrameIndices(std::uint32_t frameCount, std::uint32_t maxTiles) {
    const std::uint32_t count = std::min(frameCount, std::max(maxTiles, 1u));
    std::vector<std::uint32_t> indices(count);
    if (count == 1) return indices;
    // Tile k shows frame round(k (N - 1) / (M - 1)): consecutive ones are at least 1 apart since N >= M.
    for (std::uint32_t k = 0; k < count; ++k)
        indices[k] = std::uint32_t((2 * std::uint64_t(k) * (frameCount - 1) + (count - 1)) / (2 * (count - 1)));
    return indices;
}

ContactSheetSink::ContactSheetSink(std::filesystem::path path, std::uint32_t frameCount, std::uint32_t width,
                                   std::uint32_t height, std::uint32_t columns, ContactSheetLimits limits)
    : path_(std::move(path)), limits_(limits), indices_(sheetFrameIndices(frameCount, limits.maxTiles)),
      tiles_(indices_.size()), frameCount_(frameCount) {
    assert(frameCount >= 1 && width >= 1 && height >= 1);
    const auto tileCount = std::uint32_t(indices_.size());
    columns_ = columns == 0 ? std::uint32_t(std::ceil(std::sqrt(double(tileCount)))) : std::min(columns, tileCount);
    rows_ = (tileCount + columns_ - 1) / columns_;
    const double scale =
        std::min({1.0, double(limits.maxTileSize) / width, double(limits.maxTileSize) / height});
    tileWidth_ = std::max(1u, std::uint32_t(std::lround(width * scale)));
    tileHeight_ = std::max(1u, std::uint32_t(std::lround(height * scale)));
}

void ContactSheetSink::write(std::uint32_t index, const RgbaImage& frame) {
    if (index == 0) std::memcpy(background_, frame.pixel(0, 0), 4);
    auto slot = std::lower_bound(indices_.begin(), indices_.end(), index);
    if (slot == indices_.end() || *slot != index) return;
    tiles_[std::size_t(slot - indices_.begin())] = boxDownscale(frame, tileWidth_, tileHeight_);
}

void ContactSheetSink::finish() {
    const std::uint32_t gap = limits_.gap;
    RgbaImage sheet;
    sheet.width = columns_ * tileWidth_ + (columns_ + 1) * gap;
    sheet.height = rows_ * tileHeight_ + (rows_ + 1) * gap;
    sheet.pixels.resize(std::size_t(sheet.width) * sheet.height * 4);
    for (std::size_t i = 0; i < sheet.pixels.size(); i += 4) std::memcpy(&sheet.pixels[i], background_, 4);
    // A tile whose frame never came stays background: finish() after a partial run still makes a valid sheet.
    for (std::size_t k = 0; k < tiles_.size(); ++k) {
        if (tiles_[k].pixels.empty()) continue;
        const std::uint32_t left = gap + std::uint32_t(k % columns_) * (tileWidth_ + gap);
        const std::uint32_t top = gap + std::uint32_t(k / columns_) * (tileHeight_ + gap);
        for (std::uint32_t y = 0; y < tileHeight_; ++y)
            std::memcpy(&sheet.pixels[(std::size_t(top + y) * sheet.width + left) * 4], tiles_[k].pixel(0, y),
                        std::size_t(tileWidth_) * 4);
    }
    createOutputDirectory(path_.parent_path());
    writePng(path_, sheet);
}

std::string ContactSheetSink::describe() const {
    return "contact sheet " + path_.string() + " (" + std::to_string(indices_.size()) + " of " +
           std::to_string(frameCount_) + " frames)";
}

} // namespace vkmorph
