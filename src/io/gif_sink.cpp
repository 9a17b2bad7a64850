#include "io/gif_sink.h"

#include <algorithm>
#include <utility>
#include <vector>

#include <gif_lib.h>

#include "core/error.h"
#include "io/animation_timing.h"
#include "io/output_location.h"
#include "io/palette.h"

namespace vkmorph {
namespace {

constexpr double kCentiseconds = 100.0;
constexpr std::uint32_t kMaxSide = 65535;

int writeBytes(GifFileType* gif, const GifByteType* bytes, int size) {
    auto* output = static_cast<GifSink::Output*>(gif->UserData);
    if (output->error) return 0;
    try {
        output->file->write(bytes, std::size_t(size));
    } catch (...) {
        output->error = std::current_exception();
        return 0;
    }
    return size;
}

int bitsFor(std::size_t colors) {
    int bits = 1;
    while ((std::size_t(1) << bits) < colors) ++bits;
    return bits;
}

} // namespace

GifSink::GifSink(std::filesystem::path path, std::uint32_t frameCount, std::uint32_t width, std::uint32_t height,
                 AnimationOptions options)
    : AnimationSink(std::move(path), frameCount, width, height, options, kMaxSide, "GIF") {}

GifSink::~GifSink() { closeGif(); } // output_.file, not committed, removes the temporary file

void GifSink::closeGif() {
    if (!gif_) return;
    int error = 0;
    EGifCloseFile(gif_, &error); // frees it, whatever the result
    gif_ = nullptr;
}

void GifSink::check(int result, const char* what) {
    if (result == GIF_OK) return;
    std::exception_ptr writeError = output_.error;
    int code = gif_ ? gif_->Error : 0;
    closeGif();
    output_.file.reset();
    if (writeError) std::rethrow_exception(writeError);
    throw Error(ErrorKind::Runtime, path_.string() + ": cannot write the GIF (" + what + "): " +
                                        (GifErrorString(code) ? GifErrorString(code) : "unknown error"));
}

void GifSink::begin() {
    createOutputDirectory(path_.parent_path());
    output_.file = std::make_unique<AtomicFile>(path_);
    int error = 0;
    gif_ = EGifOpen(&output_, writeBytes, &error);
    if (!gif_)
        throw Error(ErrorKind::Runtime, path_.string() + ": cannot start the GIF: " +
                                            (GifErrorString(error) ? GifErrorString(error) : "unknown error"));
    EGifSetGifVersion(gif_, true);
    check(EGifPutScreenDesc(gif_, int(width_), int(height_), 8, 0, nullptr), "screen");
    if (options_.loopCount != 1) {
        // NETSCAPE2.0: how often the animation repeats after it has played once (0: for ever).
        const std::uint32_t repeats = options_.loopCount == 0 ? 0 : std::min<std::uint32_t>(options_.loopCount - 1, 65535);
        const GifByteType name[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
        const GifByteType loop[] = {1, GifByteType(repeats & 0xff), GifByteType(repeats >> 8)};
        check(EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE), "loop");
        check(EGifPutExtensionBlock(gif_, sizeof name, name), "loop");
        check(EGifPutExtensionBlock(gif_, sizeof loop, loop), "loop");
        check(EGifPutExtensionTrailer(gif_), "loop");
    }
}

void GifSink::write(std::uint32_t index, const RgbaImage& frame) {
    checkInOrder(index);
    if (!gif_) begin();
    PalettedImage image = quantize(frame, options_.dither);

    // Graphic control: the frame replaces the last one whole (disposal 1, "leave in place", under a full frame).
    const std::int64_t delay = std::min<std::int64_t>(frameDuration(index, options_.fps, kCentiseconds), 65535);
    const GifByteType control[] = {1 << 2, GifByteType(delay & 0xff), GifByteType(delay >> 8), 0};
    check(EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, sizeof control, control), "frame timing");

    const int bits = bitsFor(image.palette.size());
    std::vector<GifColorType> colors(std::size_t(1) << bits, GifColorType{0, 0, 0});
    for (std::size_t i = 0; i < image.palette.size(); ++i)
        colors[i] = GifColorType{image.palette[i][0], image.palette[i][1], image.palette[i][2]};
    ColorMapObject* map = GifMakeMapObject(int(colors.size()), colors.data());
    if (!map) throw Error(ErrorKind::Runtime, path_.string() + ": out of memory for a GIF palette");
    int result = EGifPutImageDesc(gif_, 0, 0, int(width_), int(height_), false, map);
    GifFreeMapObject(map);
    check(result, "frame");
    for (std::uint32_t y = 0; y < height_; ++y)
        check(EGifPutLine(gif_, image.indices.data() + std::size_t(y) * width_, int(width_)), "frame");
    ++written_;
}

void GifSink::finish() {
    if (!gif_) begin(); // no frames: still a valid (empty) file
    int error = 0;
    int result = EGifCloseFile(gif_, &error);
    gif_ = nullptr;
    if (output_.error) {
        output_.file.reset();
        std::rethrow_exception(output_.error);
    }
    if (result != GIF_OK) {
        output_.file.reset();
        throw Error(ErrorKind::Runtime, path_.string() + ": cannot finish the GIF: " +
                                            (GifErrorString(error) ? GifErrorString(error) : "unknown error"));
    }
    output_.file->commit();
    output_.file.reset();
}

std::string GifSink::describe() const { return describeAs(options_.dither ? "dithered" : ""); }

} // namespace vkmorph
