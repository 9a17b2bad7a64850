// Frames as an mp4 (H.264) or webm (VP9) video, encoded by the ffmpeg program: frames go to its standard input
// as raw RGBA while it writes a temporary file, which is renamed into place when it exits cleanly. yuv420p, the
// pixel format every browser plays, needs even sizes: an odd width or height is padded by one row or column.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <sys/types.h>

#include "io/frame_sink.h"

namespace vkmorph {

enum class VideoContainer { Mp4, Webm };

class VideoSink : public FrameSink {
public:
    // Checks that `program` runs (an Input Error naming it otherwise); starts nothing else.
    VideoSink(std::filesystem::path path, VideoContainer container, std::uint32_t frameCount, std::uint32_t width,
              std::uint32_t height, double fps, std::string program);
    // Without finish(), stops ffmpeg and removes its temporary file.
    ~VideoSink() override;
    // Starts ffmpeg with the first frame; sends each frame to it. Frames must come in order.
    void write(std::uint32_t index, const RgbaImage& frame) override;
    // Ends the input, waits for ffmpeg and renames the file into place; its messages are in the error if it fails.
    void finish() override;
    // "morph.mp4 (H.264 video by ffmpeg, 30 frames of 512x512 at 30 fps)".
    std::string describe() const override;

private:
    void start();
    void stop();
    [[noreturn]] void fail(const std::string& what);
    std::string log() const;

    std::filesystem::path path_, temporary_, log_;
    VideoContainer container_;
    std::uint32_t frameCount_, width_, height_;
    double fps_;
    std::string program_;
    std::uint32_t written_ = 0;
    pid_t child_ = -1;
    int input_ = -1; // our end of ffmpeg's standard input
};

} // namespace vkmorph
