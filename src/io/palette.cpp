#include "io/palette.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <unordered_map>

namespace vkmorph {
namespace {

constexpr int kBits = 5;
constexpr int kLevels = 1 << kBits;
constexpr std::uint32_t kUnmapped = 0xffffffffu;

std::uint32_t cellOf(int r, int g, int b) {
    return std::uint32_t(((r >> (8 - kBits)) << (2 * kBits)) | ((g >> (8 - kBits)) << kBits) | (b >> (8 - kBits)));
}

struct Cell {
    std::uint32_t count = 0;
    std::uint64_t sum[3] = {0, 0, 0};
};

// A box of histogram cells: the cells' indices and the bounds of their coordinates.
struct ColourBox {
    std::vector<std::uint32_t> cells;
    std::uint64_t pixels = 0;
    int low[3] = {kLevels, kLevels, kLevels}, high[3] = {-1, -1, -1};
};

int coordinate(std::uint32_t cell, int axis) { return int(cell >> (kBits * (2 - axis))) & (kLevels - 1); }

void fitBounds(ColourBox& box, const std::vector<Cell>& histogram) {
    box.pixels = 0;
    for (int a = 0; a < 3; ++a) {
        box.low[a] = kLevels;
        box.high[a] = -1;
    }
    for (std::uint32_t c : box.cells) {
        box.pixels += histogram[c].count;
        for (int a = 0; a < 3; ++a) {
            box.low[a] = std::min(box.low[a], coordinate(c, a));
            box.high[a] = std::max(box.high[a], coordinate(c, a));
        }
    }
}

int longestAxis(const ColourBox& box) {
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (box.high[a] - box.low[a] > box.high[axis] - box.low[axis]) axis = a;
    return axis;
}

// The 8x8 Bayer threshold matrix, as offsets of -0.5 .. 0.5 of a step.
float bayer(std::uint32_t x, std::uint32_t y) {
    static constexpr std::uint8_t kMatrix[8][8] = {
        {0, 32, 8, 40, 2, 34, 10, 42},  {48, 16, 56, 24, 50, 18, 58, 26}, {12, 44, 4, 36, 14, 46, 6, 38},
        {60, 28, 52, 20, 62, 30, 54, 22}, {3, 35, 11, 43, 1, 33, 9, 41},  {51, 19, 59, 27, 49, 17, 57, 25},
        {15, 47, 7, 39, 13, 45, 5, 37}, {63, 31, 55, 23, 61, 29, 53, 21}};
    return (float(kMatrix[y & 7][x & 7]) + 0.5f) / 64.0f - 0.5f;
}

std::uint8_t nearest(const std::vector<std::array<std::uint8_t, 3>>& palette, int r, int g, int b) {
    std::uint32_t best = 0;
    int bestDistance = 1 << 30;
    for (std::uint32_t i = 0; i < palette.size(); ++i) {
        int dr = r - palette[i][0], dg = g - palette[i][1], db = b - palette[i][2];
        int d = dr * dr + dg * dg + db * db;
        if (d < bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    return std::uint8_t(best);
}

// Fewer colours than the palette holds: each its own entry.
bool exactPalette(const RgbaImage& frame, std::uint32_t maxColors, PalettedImage& out) {
    std::unordered_map<std::uint32_t, std::uint8_t> index;
    const std::size_t pixels = std::size_t(frame.width) * frame.height;
    out.indices.resize(pixels);
    for (std::size_t p = 0; p < pixels; ++p) {
        const std::uint8_t* px = frame.pixels.data() + 4 * p;
        std::uint32_t key = std::uint32_t(px[0]) << 16 | std::uint32_t(px[1]) << 8 | px[2];
        auto [it, added] = index.try_emplace(key, std::uint8_t(out.palette.size()));
        if (added) {
            if (out.palette.size() == maxColors) return false;
            out.palette.push_back({px[0], px[1], px[2]});
        }
        out.indices[p] = it->second;
    }
    return true;
}

} // namespace

PalettedImage quantize(const RgbaImage& frame, bool dither, std::uint32_t maxColors) {
    assert(maxColors >= 2 && maxColors <= 256);
    PalettedImage out;
    if (exactPalette(frame, maxColors, out)) return out;
    out.palette.clear();

    std::vector<Cell> histogram(kLevels * kLevels * kLevels);
    const std::size_t pixels = std::size_t(frame.width) * frame.height;
    for (std::size_t p = 0; p < pixels; ++p) {
        const std::uint8_t* px = frame.pixels.data() + 4 * p;
        Cell& cell = histogram[cellOf(px[0], px[1], px[2])];
        ++cell.count;
        for (int a = 0; a < 3; ++a) cell.sum[a] += px[a];
    }
    std::vector<ColourBox> boxes(1);
    for (std::uint32_t c = 0; c < histogram.size(); ++c)
        if (histogram[c].count > 0) boxes[0].cells.push_back(c);
    fitBounds(boxes[0], histogram);

    while (boxes.size() < maxColors) {
        // The box that most needs splitting: many pixels over a long side.
        std::size_t pick = boxes.size();
        std::uint64_t bestScore = 0;
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            if (boxes[i].cells.size() < 2) continue;
            int axis = longestAxis(boxes[i]);
            std::uint64_t score = boxes[i].pixels * std::uint64_t(boxes[i].high[axis] - boxes[i].low[axis] + 1);
            if (score > bestScore) {
                bestScore = score;
                pick = i;
            }
        }
        if (pick == boxes.size()) break; // every box is one cell
        ColourBox& box = boxes[pick];
        const int axis = longestAxis(box);
        std::sort(box.cells.begin(), box.cells.end(),
                  [axis](std::uint32_t a, std::uint32_t b) { return coordinate(a, axis) < coordinate(b, axis); });
        // The weighted median, keeping at least one cell on each side.
        std::uint64_t seen = 0;
        std::size_t cut = 1;
        for (; cut < box.cells.size() - 1; ++cut) {
            seen += histogram[box.cells[cut - 1]].count;
            if (2 * seen >= box.pixels) break;
        }
        ColourBox upper;
        upper.cells.assign(box.cells.begin() + std::ptrdiff_t(cut), box.cells.end());
        box.cells.resize(cut);
        fitBounds(box, histogram);
        fitBounds(upper, histogram);
        boxes.push_back(std::move(upper));
    }

    std::vector<std::uint32_t> cellColor(histogram.size(), kUnmapped);
    for (const ColourBox& box : boxes) {
        std::uint64_t sum[3] = {0, 0, 0};
        for (std::uint32_t c : box.cells)
            for (int a = 0; a < 3; ++a) sum[a] += histogram[c].sum[a];
        std::array<std::uint8_t, 3> color{};
        for (int a = 0; a < 3; ++a) color[std::size_t(a)] = std::uint8_t((sum[a] + box.pixels / 2) / box.pixels);
        out.palette.push_back(color);
    }

    // Each pixel to the palette colour nearest its histogram cell's mean, looked up once per cell, so that the
    // search runs once per colour cell, not once per pixel (dithered pixels may land in cells no pixel had).
    const float step = dither ? 256.0f / float(kLevels) : 0.0f; // the dither's amplitude: one cell
    out.indices.resize(pixels);
    for (std::uint32_t y = 0; y < frame.height; ++y) {
        for (std::uint32_t x = 0; x < frame.width; ++x) {
            const std::size_t p = std::size_t(y) * frame.width + x;
            const std::uint8_t* px = frame.pixels.data() + 4 * p;
            int rgb[3] = {px[0], px[1], px[2]};
            if (dither) {
                const int offset = int(std::lround(bayer(x, y) * step));
                for (int& v : rgb) v = std::clamp(v + offset, 0, 255);
            }
            const std::uint32_t c = cellOf(rgb[0], rgb[1], rgb[2]);
            std::uint32_t& mapped = cellColor[c];
            if (mapped == kUnmapped) {
                const Cell& cell = histogram[c];
                if (cell.count > 0)
                    mapped = nearest(out.palette, int(cell.sum[0] / cell.count), int(cell.sum[1] / cell.count),
                                     int(cell.sum[2] / cell.count));
                else
                    mapped = nearest(out.palette, rgb[0], rgb[1], rgb[2]);
            }
            out.indices[p] = std::uint8_t(mapped);
        }
    }
    return out;
}

} // namespace vkmorph
