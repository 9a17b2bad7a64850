#include "io/webp_sink.h"

#include <cstdio>
#include <span>
#include <utility>

#include <webp/encode.h>
#include <webp/mux.h>

#include "core/error.h"
#include "io/animation_timing.h"
#include "io/atomic_file.h"
#include "io/output_location.h"

namespace vkmorph {

namespace {

constexpr double kMilliseconds = 1000.0;

WebPConfig encoderConfig(const AnimationOptions& options) {
    WebPConfig config;
    WebPConfigInit(&config);
    if (options.quality) {
        config.lossless = 0;
        config.quality = *options.quality;
    } else {
        config.lossless = 1;
        config.exact = 1;     // keep the colour under transparent pixels: decoded frames are the frames exactly
        config.quality = 25;  // lossless effort: 25 of 100 is within a few per cent of the default's size, faster
        config.method = 2;
    }
    return config;
}

} // namespace

WebpSink::WebpSink(std::filesystem::path path, std::uint32_t frameCount, std::uint32_t width, std::uint32_t height,
                   AnimationOptions options)
    : AnimationSink(std::move(path), frameCount, width, height, options, WEBP_MAX_DIMENSION, "WebP") {
    WebPAnimEncoderOptions encoderOptions;
    if (!WebPAnimEncoderOptionsInit(&encoderOptions))
        throw Error(ErrorKind::Runtime, "libwebp: the animation encoder's version does not match");
    encoderOptions.anim_params.loop_count = int(options_.loopCount);
    encoderOptions.allow_mixed = 0;
    encoderOptions.kmax = 0; // keyframes are chosen by size, no forced interval
    encoder_ = WebPAnimEncoderNew(int(width_), int(height_), &encoderOptions);
    if (!encoder_) throw Error(ErrorKind::Runtime, path_.string() + ": cannot create the WebP animation encoder");
}

WebpSink::~WebpSink() { WebPAnimEncoderDelete(encoder_); }

void WebpSink::write(std::uint32_t index, const RgbaImage& frame) {
    checkInOrder(index);
    WebPConfig config = encoderConfig(options_);
    WebPPicture picture;
    if (!WebPPictureInit(&picture)) throw Error(ErrorKind::Runtime, "libwebp: the picture's version does not match");
    picture.use_argb = 1;
    picture.width = int(frame.width);
    picture.height = int(frame.height);
    bool ok = WebPPictureImportRGBA(&picture, frame.pixels.data(), int(frame.width * 4)) &&
              WebPAnimEncoderAdd(encoder_, &picture, int(frameStart(index, options_.fps, kMilliseconds)), &config);
    WebPPictureFree(&picture);
    if (!ok)
        throw Error(ErrorKind::Runtime, path_.string() + ": cannot encode frame " + std::to_string(index) + ": " +
                                            WebPAnimEncoderGetError(encoder_));
    ++written_;
}

void WebpSink::finish() {
    // The end of the last frame closes the timeline.
    if (!WebPAnimEncoderAdd(encoder_, nullptr, int(frameStart(written_, options_.fps, kMilliseconds)), nullptr))
        throw Error(ErrorKind::Runtime, path_.string() + ": " + WebPAnimEncoderGetError(encoder_));
    WebPData data;
    WebPDataInit(&data);
    if (!WebPAnimEncoderAssemble(encoder_, &data))
        throw Error(ErrorKind::Runtime, path_.string() + ": cannot assemble the animation: " +
                                            WebPAnimEncoderGetError(encoder_));
    try {
        createOutputDirectory(path_.parent_path());
        writeFileAtomic(path_, std::span<const std::uint8_t>(data.bytes, data.size));
    } catch (...) {
        WebPDataClear(&data);
        throw;
    }
    WebPDataClear(&data);
}

std::string WebpSink::describe() const {
    char quality[32] = "lossless";
    if (options_.quality) std::snprintf(quality, sizeof quality, "quality %g", double(*options_.quality));
    return describeAs(quality);
}

} // namespace vkmorph
