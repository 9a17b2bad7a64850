#include "io/y4m.h"

#include <cmath>
#include <numeric>

namespace vkmorph {
namespace {

// BT.601 coefficients in 16.16 fixed point, rounded so that each row sums exactly to 1 (Y) or 0 (Cb, Cr): then
// white is exactly 255 and greys have no chroma, which floating point rounding would not promise.
constexpr std::int32_t kYr = 19595, kYg = 38470, kYb = 7471;      // 0.299, 0.587, 0.114
constexpr std::int32_t kCbR = -11059, kCbG = -21709, kCbB = 32768; // -0.168736, -0.331264, 0.5
constexpr std::int32_t kCrR = 32768, kCrG = -27439, kCrB = -5329;  // 0.5, -0.418688, -0.081312

std::uint8_t fixedToByte(std::int32_t value, std::int32_t offset) {
    // C++20 defines >> of a negative number as floor division, so adding a half first rounds to nearest.
    std::int32_t v = ((value + 32768) >> 16) + offset;
    return std::uint8_t(v < 0 ? 0 : v > 255 ? 255 : v);
}

} // namespace

Ycbcr rgbToYcbcr(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    return {fixedToByte(kYr * r + kYg * g + kYb * b, 0), fixedToByte(kCbR * r + kCbG * g + kCbB * b, 128),
            fixedToByte(kCrR * r + kCrG * g + kCrB * b, 128)};
}

FrameRate frameRateRatio(double fps) {
    double whole = std::round(fps);
    if (std::abs(fps - whole) < 1e-6) return {std::uint32_t(whole), 1};
    double ntsc = std::round(fps * 1.001);
    if (std::abs(fps * 1.001 - ntsc) < 1e-3) return {std::uint32_t(ntsc) * 1000, 1001};
    std::uint32_t thousandths = std::uint32_t(std::round(fps * 1000));
    std::uint32_t divisor = std::gcd(thousandths, 1000u);
    return {thousandths / divisor, 1000 / divisor};
}

std::string y4mHeader(std::uint32_t width, std::uint32_t height, FrameRate rate) {
    return "YUV4MPEG2 W" + std::to_string(width) + " H" + std::to_string(height) + " F" +
           std::to_string(rate.numerator) + ":" + std::to_string(rate.denominator) +
           " Ip A1:1 C444 XCOLORRANGE=FULL\n";
}

void appendY4mFrame(const RgbaImage& frame, std::vector<std::uint8_t>& out) {
    static constexpr char kFrameMarker[] = "FRAME\n";
    const std::size_t planeSize = std::size_t(frame.width) * frame.height;
    const std::size_t start = out.size() + sizeof kFrameMarker - 1;
    out.insert(out.end(), kFrameMarker, kFrameMarker + sizeof kFrameMarker - 1);
    out.resize(start + 3 * planeSize);
    std::uint8_t* y = out.data() + start;
    std::uint8_t* cb = y + planeSize;
    std::uint8_t* cr = cb + planeSize;
    const std::uint8_t* rgba = frame.pixels.data();
    for (std::size_t i = 0; i < planeSize; ++i, rgba += 4) {
        Ycbcr c = rgbToYcbcr(rgba[0], rgba[1], rgba[2]);
        y[i] = c.y;
        cb[i] = c.cb;
        cr[i] = c.cr;
    }
}

} // namespace vkmorph
