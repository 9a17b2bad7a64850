// A contact sheet: one PNG with a grid of frames across the morph, first to last, to see a whole run at a glance.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/frame_sink.h"

namespace vkmorph {

struct ContactSheetLimits {
    std::uint32_t maxTiles = 12;    // frames shown at most
    std::uint32_t maxTileSize = 256; // a tile fits in this many pixels square; frames are never scaled up
    std::uint32_t gap = 4;           // pixels between tiles and around them
};

// The frames a sheet shows: all of them when there are at most `maxTiles`, else `maxTiles` evenly spaced ones,
// always including the first and the last. Increasing, no repeats.
std::vector<std::uint32_t> sheetFrameIndices(std::uint32_t frameCount, std::uint32_t maxTiles);

class ContactSheetSink : public FrameSink {
public:
    // A sheet of frames of `width` x `height` written to `path` at finish(). `columns` 0 picks about the square
    // root of the tile count (4 x 3 for 12); more columns than tiles means one row.
    ContactSheetSink(std::filesystem::path path, std::uint32_t frameCount, std::uint32_t width, std::uint32_t height,
                     std::uint32_t columns = 0, ContactSheetLimits limits = {});

    // Keeps a scaled-down copy of the frame if the sheet shows it (so memory stays at most maxTiles small tiles);
    // the first frame's top-left pixel becomes the colour of the gaps.
    void write(std::uint32_t index, const RgbaImage& frame) override;
    // Lays the tiles out left to right, top to bottom, and writes the PNG atomically, creating its directory.
    void finish() override;
    // "contact sheet sheet.png (12 of 30 frames)".
    std::string describe() const override;

    std::uint32_t columns() const { return columns_; }
    std::uint32_t rows() const { return rows_; }
    std::uint32_t tileWidth() const { return tileWidth_; }
    std::uint32_t tileHeight() const { return tileHeight_; }
    std::uint32_t gap() const { return limits_.gap; }

private:
    std::filesystem::path path_;
    ContactSheetLimits limits_;
    std::vector<std::uint32_t> indices_;
    std::vector<RgbaImage> tiles_; // parallel to indices_; empty until that frame arrives
    std::uint32_t frameCount_;
    std::uint32_t columns_ = 1, rows_ = 1;
    std::uint32_t tileWidth_ = 1, tileHeight_ = 1;
    std::uint8_t background_[4] = {0, 0, 0, 255};
};

} // namespace vkmorph
