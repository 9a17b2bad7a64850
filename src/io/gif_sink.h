// Frames as one animated GIF file (giflib), streamed out frame by frame: each frame its own palette (median cut,
// io/palette.h), so nothing but the file being written is held.
#pragma once

#include <cstdint>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>

#include "io/atomic_file.h"
#include "io/animation_sink.h"

struct GifFileType;

namespace vkmorph {

class GifSink : public AnimationSink {
public:
    // Frame delays are whole hundredths of a second (see animation_timing.h); `loopCount` 1 writes no loop
    // extension (played once), 0 or N the NETSCAPE2.0 one (for ever, or N plays: N - 1 repeats).
    GifSink(std::filesystem::path path, std::uint32_t frameCount, std::uint32_t width, std::uint32_t height,
            AnimationOptions options);
    // Without finish(), the temporary file is removed.
    ~GifSink() override;
    // Creates the directory and the temporary file with the first frame; quantises and writes each frame.
    void write(std::uint32_t index, const RgbaImage& frame) override;
    // Writes the trailer and renames the file into place.
    void finish() override;
    // "morph.gif (animated GIF, 30 frames of 512x512 at 30 fps)".
    std::string describe() const override;

    // Called by giflib to write bytes.
    struct Output {
        std::unique_ptr<AtomicFile> file;
        std::exception_ptr error;
    };

private:
    void begin();
    void check(int result, const char* what);
    void closeGif();

    Output output_;
    GifFileType* gif_ = nullptr;
};

} // namespace vkmorph
