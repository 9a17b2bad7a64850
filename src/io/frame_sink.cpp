#include "io/frame_sink.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#include "core/error.h"
#include "io/contact_sheet.h"
#include "io/background_sink.h"
#include "io/file_pattern.h"
#include "io/gif_sink.h"
#include "io/output_location.h"
#include "io/png_sequence_sink.h"
#include "io/stream_sink.h"
#include "io/video_sink.h"
#include "io/webp_sink.h"
#include "io/y4m.h"
#include "io/y4m_file_sink.h"

namespace vkmorph {
namespace fs = std::filesystem;

FrameSink::~FrameSink() = default;

namespace {

constexpr double kMaxFps = 1000;

// Several sinks fed the same frames: the frames and a contact sheet of them.
class SinkGroup : public FrameSink {
public:
    explicit SinkGroup(std::vector<std::unique_ptr<FrameSink>> sinks) : sinks_(std::move(sinks)) {}
    void write(std::uint32_t index, const RgbaImage& frame) override {
        for (auto& sink : sinks_) sink->write(index, frame);
    }
    void finish() override {
        for (auto& sink : sinks_) sink->finish();
    }
    std::string describe() const override {
        std::string text;
        for (const auto& sink : sinks_) text += (text.empty() ? "" : ", ") + sink->describe();
        return text;
    }
    bool framesStandAlone() const override {
        return std::all_of(sinks_.begin(), sinks_.end(), [](const auto& sink) { return sink->framesStandAlone(); });
    }

private:
    std::vector<std::unique_ptr<FrameSink>> sinks_;
};

std::string lowerExtension(const fs::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return extension;
}

bool isDirectory(const std::string& path) {
    std::error_code error;
    return fs::is_directory(path, error);
}

// "-o morph.y4m": the Y4M stream as a file.
bool isY4mFile(const OutputSpec& spec) { return lowerExtension(spec.out) == ".y4m" && spec.format != "png"; }

// Names that are surely meant as a file of another kind, not as a new directory to put PNG frames in.
bool looksLikeOtherFile(const std::string& out) {
    static const char* const kExtensions[] = {".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".y4m", ".mkv",
                                              ".mov", ".avi", ".rgba", ".raw"};
    std::string extension = lowerExtension(out);
    return std::find(std::begin(kExtensions), std::end(kExtensions), extension) != std::end(kExtensions);
}

std::string formatNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string escapePercent(const std::string& text) {
    std::string escaped;
    for (char c : text) escaped += c == '%' ? "%%" : std::string(1, c);
    return escaped;
}

// The file names frames go to, from the output as given (not "-", not empty): "DIR/", an existing directory, or
// a name with neither a '%' nor a .png ending is a directory for DIR/frame_%04d.png; anything else is a pattern,
// which is one file when it has no conversion.
FilePattern framePattern(const OutputSpec& spec) {
    const std::string& out = spec.out;
    const bool literal = out.find('%') == std::string::npos;
    const bool directory = out.back() == '/' || isDirectory(out) || (literal && lowerExtension(out) != ".png");
    if (directory && !isDirectory(out) && looksLikeOtherFile(out))
        throw Error(ErrorKind::Usage,
                    "output \"" + out + "\": frames are written as PNG files (a directory \"out/\", a pattern "
                    "\"out/f_%04d.png\" or one \"frame.png\"), as one animation or video (morph.webp, morph.gif, "
                    "morph.mp4, morph.webm) or as a Y4M stream to stdout (\"-\")");
    if (directory) return FilePattern((fs::path(escapePercent(out)) / "frame_%04d.png").string());

    FilePattern pattern(out);
    if (!pattern.numbered() && spec.frameCount > 1)
        throw Error(ErrorKind::Usage, "output \"" + out + "\" is one file but there are " +
                                          std::to_string(spec.frameCount) +
                                          " frames: give a directory (\"out/\") or a pattern with the frame number "
                                          "(\"out/frame_%04d.png\")");
    if (lowerExtension(pattern.expand(0)) != ".png")
        throw Error(ErrorKind::Usage, "output \"" + out + "\": frames are PNG files, the name must end in .png");
    return pattern;
}

constexpr const char* kAnimationFormats[] = {"webp", "gif", "mp4", "webm", "apng"};

bool isAnimationFormat(const std::string& format) {
    return std::find(std::begin(kAnimationFormats), std::end(kAnimationFormats), format) != std::end(kAnimationFormats);
}

// The animation or video format a name ends in; empty for any other name.
std::string animationFormat(const std::string& out) {
    std::string extension = lowerExtension(out);
    return extension.size() > 1 && isAnimationFormat(extension.substr(1)) ? extension.substr(1) : "";
}

// One animation or video file. Its encoder runs on a thread of its own (BackgroundSink).
std::unique_ptr<FrameSink> makeAnimation(const OutputSpec& spec, const std::string& format) {
    const fs::path path = spec.out;
    if (format == "apng")
        throw Error(ErrorKind::Usage, "output \"" + spec.out + "\": animated PNG is not supported (no library of "
                                      "Debian 12 writes it): write morph.webp (lossless, every browser plays it), "
                                      "morph.gif or PNG frames");
    if (spec.out.back() == '/' || isDirectory(spec.out))
        throw Error(ErrorKind::Input, spec.out + ": is a directory, not a ." + format + " file");
    if (spec.quality && format != "webp")
        throw settingError("quality", "is for WebP, not for " + format);
    if (spec.quality && !(*spec.quality >= 0.0f && *spec.quality <= 100.0f))
        throw settingError("quality", formatNumber(double(*spec.quality)) + " is not between 0 and 100");
    if (spec.dither && format != "gif") throw settingError("dither", "is for GIF, not for " + format);
    checkOutputDirectory(path.parent_path());
    const AnimationOptions options{.fps = spec.fps, .loopCount = spec.loopCount, .quality = spec.quality,
                                   .dither = spec.dither};
    std::unique_ptr<FrameSink> sink;
    if (format == "webp")
        sink = std::make_unique<WebpSink>(path, spec.frameCount, spec.width, spec.height, options);
    else if (format == "gif")
        sink = std::make_unique<GifSink>(path, spec.frameCount, spec.width, spec.height, options);
    else
        sink = std::make_unique<VideoSink>(path, format == "mp4" ? VideoContainer::Mp4 : VideoContainer::Webm,
                                           spec.frameCount, spec.width, spec.height, spec.fps, spec.ffmpeg);
    return std::make_unique<BackgroundSink>(std::move(sink));
}

std::unique_ptr<FrameSink> makeFrameOutput(const OutputSpec& spec, std::FILE* stdoutStream) {
    const std::string& format = spec.format;
    if (spec.out != "-") {
        const std::string animation = animationFormat(spec.out);
        if (!animation.empty() && (format == "auto" || format == animation)) return makeAnimation(spec, animation);
        if (isAnimationFormat(format))
            throw Error(ErrorKind::Usage, "format " + format + ": the output's name must end in ." + format + ", not \"" +
                                              spec.out + "\"");
    }
    if (spec.quality) throw settingError("quality", "is for a WebP output only");
    if (spec.dither) throw settingError("dither", "is for a GIF output only");
    if (spec.out == "-") {
        if (format == "png")
            throw Error(ErrorKind::Usage, "PNG frames cannot go to stdout (\"-\"): use the format y4m or rgba");
        const StreamFormat stream = format == "rgba" ? StreamFormat::Rgba : StreamFormat::Y4m;
        return std::make_unique<StreamSink>(stdoutStream, "stdout", stream, spec.width, spec.height,
                                            frameRateRatio(spec.fps), spec.frameCount);
    }
    if ((format == "y4m" && lowerExtension(spec.out) != ".y4m") || format == "rgba")
        throw Error(ErrorKind::Usage, "the format " + format + " is a stream to stdout: use the output \"-\" (and "
                                      "redirect it, \"> morph." + format + "\"), or the format png for files");
    if (isY4mFile(spec)) {
        checkOutputDirectory(fs::path(spec.out).parent_path());
        return std::make_unique<Y4mFileSink>(spec.out, spec.width, spec.height, frameRateRatio(spec.fps),
                                             spec.frameCount);
    }
    FilePattern pattern = framePattern(spec);
    checkOutputDirectory(pattern.expand(0).parent_path());
    return std::make_unique<PngSequenceSink>(std::move(pattern), spec.frameCount, spec.encoderThreads);
}

// The path as the file system sees it ("./x.png" and "x.png", through symbolic links), for comparing outputs.
fs::path resolved(const fs::path& path) {
    const fs::path given = path.empty() ? fs::path(".") : path;
    std::error_code error;
    fs::path full = fs::weakly_canonical(fs::absolute(given, error), error);
    return error ? fs::absolute(given).lexically_normal() : full;
}

// Whether the contact sheet would be written over one of the frames.
bool sheetIsAFrame(const OutputSpec& spec) {
    if (spec.out.empty() || spec.out == "-" || isY4mFile(spec) || spec.sheet.empty()) return false;
    const FilePattern pattern = framePattern(spec);
    const fs::path sheet = resolved(spec.sheet);
    if (resolved(pattern.expand(0).parent_path()) != sheet.parent_path()) return false;
    for (std::uint32_t i = 0; i < (pattern.numbered() ? spec.frameCount : 1); ++i)
        if (pattern.expand(i).filename() == sheet.filename()) return true;
    return false;
}

std::unique_ptr<FrameSink> makeSheet(const OutputSpec& spec) {
    const std::string& sheet = spec.sheet;
    if (sheet == "-") throw Error(ErrorKind::Usage, "the contact sheet is a PNG file and cannot go to stdout");
    if (lowerExtension(sheet) != ".png")
        throw Error(ErrorKind::Usage, "contact sheet \"" + sheet + "\": the name must end in .png");
    if (isDirectory(sheet)) throw Error(ErrorKind::Input, sheet + ": is a directory, not a contact sheet file");
    checkOutputDirectory(fs::path(sheet).parent_path());
    return std::make_unique<ContactSheetSink>(sheet, spec.frameCount, spec.width, spec.height, spec.sheetColumns);
}

} // namespace

std::vector<fs::path> framesBeyond(const OutputSpec& spec) {
    std::vector<fs::path> stale;
    if (spec.out.empty() || spec.out == "-" || isY4mFile(spec)) return stale;
    const FilePattern pattern = framePattern(spec);
    if (!pattern.numbered()) return stale;
    const fs::path directory = pattern.expand(0).parent_path();
    std::error_code error;
    fs::directory_iterator entries(directory.empty() ? fs::path(".") : directory, error);
    if (error) return stale;
    for (const fs::directory_entry& entry : entries) {
        const fs::path file = directory / entry.path().filename();
        if (std::optional<std::uint32_t> index = pattern.indexOf(file); index && *index >= spec.frameCount)
            stale.push_back(file);
    }
    std::sort(stale.begin(), stale.end());
    return stale;
}

std::unique_ptr<FrameSink> makeFrameSink(const OutputSpec& spec, std::FILE* stdoutStream) {
    if (spec.frameCount == 0) throw Error(ErrorKind::Usage, "the frame count must be at least 1");
    if (spec.width == 0 || spec.height == 0) throw Error(ErrorKind::Usage, "the frame size must be at least 1x1");
    if (!(spec.fps > 0 && spec.fps <= kMaxFps))
        throw Error(ErrorKind::Usage, "frame rate " + formatNumber(spec.fps) + ": must be more than 0 and at most " +
                                          formatNumber(kMaxFps));
    const std::string& format = spec.format;
    if (format != "auto" && format != "png" && format != "y4m" && format != "rgba" && !isAnimationFormat(format))
        throw Error(ErrorKind::Usage, "format \"" + format + "\": expected auto, png, y4m, rgba, webp, gif, mp4 or webm");
    if (spec.out.empty() && spec.sheet.empty())
        throw Error(ErrorKind::Usage, "no output and no contact sheet: nothing would be written");
    if (spec.sheetColumns > 0 && spec.sheet.empty())
        throw Error(ErrorKind::Usage, "contact sheet columns given, but no contact sheet");
    if (spec.out.empty() && format != "auto")
        throw Error(ErrorKind::Usage, "format " + format + " given, but no output for the frames");
    if (!spec.out.empty() && (spec.out == spec.sheet || sheetIsAFrame(spec)))
        throw Error(ErrorKind::Usage, "the contact sheet \"" + spec.sheet + "\" would be written over a frame of \"" +
                                          spec.out + "\": give it another name");

    std::vector<std::unique_ptr<FrameSink>> sinks;
    if (!spec.out.empty()) sinks.push_back(makeFrameOutput(spec, stdoutStream));
    if (!spec.sheet.empty()) sinks.push_back(makeSheet(spec));
    if (sinks.size() == 1) return std::move(sinks.front());
    return std::make_unique<SinkGroup>(std::move(sinks));
}

} // namespace vkmorph
