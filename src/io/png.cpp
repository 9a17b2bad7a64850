#include "io/png.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include <spng.h>

#include "core/error.h"
#include "io/atomic_file.h"

namespace vkmorph {
namespace {

constexpr int kFilterChoice = SPNG_FILTER_CHOICE_NONE;
constexpr int kCompressionLevel = 3;

struct ContextDeleter {
    void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};
using SpngContext = std::unique_ptr<spng_ctx, ContextDeleter>;

void checkSpng(int result, const std::string& what) {
    if (result != 0) throw Error(ErrorKind::Runtime, what + ": " + spng_strerror(result));
}

} // namespace

std::vector<std::uint8_t> encodePng(const RgbaImage& image) {
    SpngContext ctx(spng_ctx_new(SPNG_CTX_ENCODER));
    if (!ctx) throw Error(ErrorKind::Runtime, "PNG encoder: out of memory");
    checkSpng(spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1), "PNG encoder");
    // Rendered frames are mostly flat colour: unfiltered rows at zlib level 3 encode 4-5x faster than spng's
    // default (all five filters tried per row, level 6) and come out about as small (README: Performance).
    checkSpng(spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, kFilterChoice), "PNG encoder");
    checkSpng(spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, kCompressionLevel), "PNG encoder");
    spng_ihdr header{};
    header.width = image.width;
    header.height = image.height;
    header.bit_depth = 8;
    header.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
    checkSpng(spng_set_ihdr(ctx.get(), &header), "PNG encoder");
    checkSpng(spng_encode_image(ctx.get(), image.pixels.data(), image.pixels.size(), SPNG_FMT_PNG,
                                SPNG_ENCODE_FINALIZE),
              "PNG encoding");
    std::size_t length = 0;
    int error = 0;
    void* data = spng_get_png_buffer(ctx.get(), &length, &error);
    checkSpng(error, "PNG encoding");
    auto* bytes = static_cast<std::uint8_t*>(data);
    std::vector<std::uint8_t> png(bytes, bytes + length);
    std::free(data);
    return png;
}

void writePng(const std::filesystem::path& path, const RgbaImage& image) {
    writeFileAtomic(path, encodePng(image));
}

RgbaImage readPng(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw Error(ErrorKind::Input, path.string() + ": cannot open the PNG file");
    std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());

    SpngContext ctx(spng_ctx_new(0));
    if (!ctx) throw Error(ErrorKind::Runtime, "PNG decoder: out of memory");
    auto fail = [&](int result) {
        if (result != 0) throw Error(ErrorKind::Input, path.string() + ": not a valid PNG: " + spng_strerror(result));
    };
    fail(spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size()));
    spng_ihdr header{};
    fail(spng_get_ihdr(ctx.get(), &header));
    std::size_t size = 0;
    fail(spng_decoded_image_size(ctx.get(), SPNG_FMT_RGBA8, &size));
    RgbaImage image{.width = header.width, .height = header.height, .pixels = std::vector<std::uint8_t>(size)};
    fail(spng_decode_image(ctx.get(), image.pixels.data(), size, SPNG_FMT_RGBA8, 0));
    return image;
}

} // namespace vkmorph
