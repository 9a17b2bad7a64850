// YUV4MPEG2 (Y4M), the uncompressed video stream that ffmpeg, mpv and x264 read from a pipe:
//   vkmorph render --out - | ffmpeg -i - morph.mp4
// vkmorph writes 4:4:4 (no chroma subsampling, so any frame size works and colours stay sharp) in full-range
// BT.601 YCbCr, which the header says (C444 XCOLORRANGE=FULL). Y4M has no alpha channel: alpha is dropped, not
// composited, since rendered frames are opaque.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"

namespace vkmorph {

struct Ycbcr {
    std::uint8_t y, cb, cr;
};

// Full-range BT.601 (JPEG) YCbCr of an sRGB-encoded colour, rounded to nearest: Y = 0.299 R + 0.587 G + 0.114 B,
// Cb = 128 + 0.564 (B - Y), Cr = 128 + 0.713 (R - Y). Greys have Cb = Cr = 128 exactly, white is Y = 255.
Ycbcr rgbToYcbcr(std::uint8_t r, std::uint8_t g, std::uint8_t b);

struct FrameRate {
    std::uint32_t numerator = 30;
    std::uint32_t denominator = 1;
};

// The exact ratio Y4M wants for `fps` (> 0): whole numbers as N:1, the NTSC rates (29.97, 23.976, 59.94) as
// N*1000:1001, anything else to a thousandth of a frame per second.
FrameRate frameRateRatio(double fps);

// The stream header, "YUV4MPEG2 W512 H512 F30:1 Ip A1:1 C444 XCOLORRANGE=FULL\n".
std::string y4mHeader(std::uint32_t width, std::uint32_t height, FrameRate rate);

// Appends one frame, "FRAME\n" then the Y, Cb and Cr planes (width x height bytes each, top row first), to `out`.
void appendY4mFrame(const RgbaImage& frame, std::vector<std::uint8_t>& out);

} // namespace vkmorph
