// The Y4M stream as ffmpeg reads it: the proof that the format is right is that a real decoder agrees.
// Needs Debian's ffmpeg (apt-get install ffmpeg); fails, rather than skips, without it.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <sys/wait.h>

#include "io/frame_sink.h"
#include "io_test_support.h"

using namespace vkmorph;
using vkmorph::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

struct Captured {
    int exitCode = -1;
    std::string output;
};

// Runs a shell command; returns its exit code and what it printed on stdout.
Captured capture(const std::string& command) {
    Captured result;
    std::FILE* pipe = ::popen(command.c_str(), "r");
    REQUIRE(pipe);
    char buffer[65536];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
    int status = ::pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

void requireFfmpeg() {
    INFO("these tests need ffmpeg and ffprobe on the PATH: apt-get install ffmpeg");
    REQUIRE(std::system("command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1") == 0);
}

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

OutputSpec stdoutSpec(std::uint32_t frames, std::uint32_t width, std::uint32_t height, double fps) {
    OutputSpec s;
    s.out = "-";
    s.frameCount = frames;
    s.width = width;
    s.height = height;
    s.fps = fps;
    return s;
}

// Frame i: the pattern frame, with a solid block of a known colour in its top-left corner.
std::vector<RgbaImage> testFrames(std::uint32_t count, std::uint32_t width, std::uint32_t height) {
    const std::uint8_t colours[][3] = {{200, 120, 40}, {128, 128, 128}, {255, 0, 0}, {20, 200, 220}, {250, 250, 250}};
    std::vector<RgbaImage> frames;
    for (std::uint32_t i = 0; i < count; ++i) {
        RgbaImage frame = test::patternFrame(width, height, i);
        const std::uint8_t* c = colours[i % 5];
        for (std::uint32_t y = 0; y < 4; ++y)
            for (std::uint32_t x = 0; x < 4; ++x) std::copy(c, c + 3, &frame.pixels[(y * width + x) * 4]);
        frames.push_back(std::move(frame));
    }
    return frames;
}

void writeStream(const OutputSpec& spec, const std::vector<RgbaImage>& frames, std::FILE* stream) {
    auto sink = makeFrameSink(spec, stream);
    for (std::uint32_t i = 0; i < frames.size(); ++i) sink->write(i, frames[i]);
    sink->finish();
}

// The largest difference of any channel between the RGB frames decoded by ffmpeg and the RGBA frames written.
int maxDifference(const std::string& rgb, const std::vector<RgbaImage>& frames) {
    int worst = 0;
    std::size_t at = 0;
    for (const RgbaImage& frame : frames)
        for (std::size_t p = 0; p < frame.pixels.size(); p += 4)
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(int(std::uint8_t(rgb[at++])) - frame.pixels[p + c]));
    return worst;
}

} // namespace

TEST_CASE("ffprobe reads the Y4M file's frame count, size, pixel format, range and rate", "[io][y4m][ffmpeg]") {
    requireFfmpeg();
    ScratchDir dir("ffprobe");
    const std::uint32_t n = 7, w = 37, h = 21; // odd sizes: 4:4:4 needs no even dimensions
    std::FILE* file = std::fopen((dir / "morph.y4m").c_str(), "wb");
    REQUIRE(file);
    writeStream(stdoutSpec(n, w, h, 29.97), testFrames(n, w, h), file);
    std::fclose(file);

    Captured probe = capture("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                             "stream=width,height,pix_fmt,color_range,r_frame_rate,nb_read_frames "
                             "-of default=noprint_wrappers=1 " + quoted(dir / "morph.y4m"));
    INFO(probe.output);
    REQUIRE(probe.exitCode == 0);
    std::map<std::string, std::string> fields;
    std::istringstream lines(probe.output);
    for (std::string line; std::getline(lines, line);)
        if (auto eq = line.find('='); eq != std::string::npos) fields[line.substr(0, eq)] = line.substr(eq + 1);
    CHECK(fields["width"] == "37");
    CHECK(fields["height"] == "21");
    CHECK(fields["nb_read_frames"] == "7");
    CHECK(fields["pix_fmt"] == "yuv444p");
    CHECK(fields["color_range"] == "pc"); // full range, from XCOLORRANGE=FULL
    CHECK(fields["r_frame_rate"] == "30000/1001");
}

TEST_CASE("ffmpeg decodes the Y4M file back to the colours written", "[io][y4m][ffmpeg]") {
    requireFfmpeg();
    ScratchDir dir("ffmpeg-decode");
    const std::uint32_t n = 5, w = 48, h = 30;
    const std::vector<RgbaImage> frames = testFrames(n, w, h);
    std::FILE* file = std::fopen((dir / "morph.y4m").c_str(), "wb");
    REQUIRE(file);
    writeStream(stdoutSpec(n, w, h, 30), frames, file);
    std::fclose(file);

    Captured decoded = capture("ffmpeg -v error -i " + quoted(dir / "morph.y4m") + " -f rawvideo -pix_fmt rgb24 -");
    REQUIRE(decoded.exitCode == 0);
    REQUIRE(decoded.output.size() == std::size_t(n) * w * h * 3);
    // Rounding to 8-bit YCbCr and back loses a little; limited-range decoding would be off by up to 20.
    CHECK(maxDifference(decoded.output, frames) <= 3);
    // The known colour of frame 0's corner, (200, 120, 40).
    CHECK(std::abs(std::uint8_t(decoded.output[0]) - 200) <= 2);
    CHECK(std::abs(std::uint8_t(decoded.output[1]) - 120) <= 2);
    CHECK(std::abs(std::uint8_t(decoded.output[2]) - 40) <= 2);
}

TEST_CASE("ffmpeg reads the stream from a pipe, as in vkmorph render --out - | ffmpeg -i -", "[io][y4m][ffmpeg]") {
    requireFfmpeg();
    ScratchDir dir("ffmpeg-pipe");
    const std::uint32_t n = 12, w = 64, h = 40;
    const std::vector<RgbaImage> frames = testFrames(n, w, h);
    const std::string ffmpeg = "ffmpeg -v error -i - -f rawvideo -pix_fmt rgb24 " + quoted(dir / "decoded.rgb");
    std::FILE* pipe = ::popen(ffmpeg.c_str(), "w");
    REQUIRE(pipe);
    writeStream(stdoutSpec(n, w, h, 30), frames, pipe);
    int status = ::pclose(pipe);
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);
    std::ifstream in(dir / "decoded.rgb", std::ios::binary);
    std::string rgb((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    REQUIRE(rgb.size() == std::size_t(n) * w * h * 3);
    CHECK(maxDifference(rgb, frames) <= 3);
}
