// Where rendered frames go: numbered PNG files, a single PNG, a Y4M or raw RGBA stream on stdout, an animated WebP
// or GIF, an mp4 or webm video (by ffmpeg), a contact sheet, or a sheet beside one of the others. The renderer hands each frame to a FrameSink and does not care which.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/settings.h"

namespace vkmorph {

// Receives the frames of one run, 0 .. frameCount - 1, in order, each `width` x `height` as the run was set up.
// Nothing is created or written before the first write(): a run that fails earlier leaves nothing behind.
// Errors (disk full, a closed pipe) are vkmorph::Error of kind Runtime.
class FrameSink {
public:
    virtual ~FrameSink();
    // Takes frame `index`; the sink keeps no reference to `frame`.
    virtual void write(std::uint32_t index, const RgbaImage& frame) = 0;
    // Completes the output after the last frame (flushes a stream, writes a contact sheet). Not called when the
    // run failed, so a sink must leave nothing half-made behind without it (every file is written atomically).
    virtual void finish() = 0;
    // What was written, for the final message: "out/frame_0000.png .. frame_0029.png".
    virtual std::string describe() const = 0;
    // Whether each frame is a file of its own, so that a run may write any subset of the frames (shards); a
    // stream, an animation, a video or a contact sheet needs every frame, in order.
    virtual bool framesStandAlone() const { return false; }
};

using OutputSpec = OutputSettings; // core/settings.h

// Validates `spec` entirely and returns the sink, creating no file or directory. Bad options (an unknown format,
// a bad pattern, several frames into one file, nothing to write) are vkmorph::Error of kind Usage; a path that
// cannot be used (a file where a directory must be, no permission) is of kind Input. A stream goes to
// `stdoutStream`, which the sink does not close.
// Files in the frames' directory that match the output's pattern with a frame number this run does not write
// (>= frameCount): left by an earlier, longer run, they would be taken for frames of this one (ffmpeg -i
// frame_%04d.png). None for a stream or a single file.
std::vector<std::filesystem::path> framesBeyond(const OutputSpec& spec);

std::unique_ptr<FrameSink> makeFrameSink(const OutputSpec& spec, std::FILE* stdoutStream = stdout);

} // namespace vkmorph
