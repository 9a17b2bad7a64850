// Every kind of output of `vkmorph render`, end to end.
#include <catch2/catch.hpp>

#include <filesystem>

#include "io/png.h"
#include "support/cli_runner.h"
#include "support/validated_context.h"

using namespace vkmorph;
namespace fs = std::filesystem;
using test::CliResult;
using test::runCli;

TEST_CASE("a single frame at --t goes to one PNG file", "[cli][gpu][outputs]") {
    fs::path dir = test::testOutputDir("cli-single");
    CliResult r = runCli("render --t 0.37 --size 40x30 --out frame.png", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    RgbaImage frame = readPng(dir / "frame.png");
    CHECK(frame.width == 40);
    CHECK(frame.height == 30);
    CHECK(fs::directory_iterator(dir) != fs::directory_iterator());
}

TEST_CASE("a printf pattern names the frames", "[cli][gpu][outputs]") {
    fs::path dir = test::testOutputDir("cli-pattern");
    CliResult r = runCli("render -n 3 -s 16x16 --out 'seq/f_%03d.png'", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    for (const char* name : {"f_000.png", "f_001.png", "f_002.png"}) CHECK(fs::exists(dir / "seq" / name));
    CHECK(runCli("render -n 3 --out 'seq/f_%s.png'", dir).exitCode == 2);
    CHECK(runCli("render -n 3 --out one.png", dir).exitCode == 2); // several frames into one file
}

TEST_CASE("a stream on stdout (--out -) is Y4M that ffmpeg decodes to the right frame count and size", "[cli][gpu][outputs][ffmpeg]") {
    fs::path dir = test::testOutputDir("cli-y4m");
    CliResult r = test::runScript("set -e -o pipefail\n"
                                  "$VKMORPH render -n 5 -s 48x32 --out - 2>log.txt > morph.y4m\n"
                                  "ffmpeg -v error -i morph.y4m -f rawvideo -pix_fmt rgb24 out.rgb\n"
                                  "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                  "stream=width,height,nb_read_frames -of csv=p=0 morph.y4m\n"
                                  "$VKMORPH render -n 4 -s 32x32 -q --out - | ffmpeg -v error -i - -y piped.mp4\n",
                                  dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(fs::file_size(dir / "out.rgb") == 5u * 48 * 32 * 3);
    CHECK_THAT(r.output, Catch::Contains("48,32,5"));
    CHECK(fs::file_size(dir / "piped.mp4") > 0); // the README's `vkmorph render -o - | ffmpeg -i - morph.mp4`
    CHECK_THAT(test::readText(dir / "log.txt"), Catch::Contains("rendered")); // the summary goes to stderr
}

TEST_CASE("a stream with --format rgba is raw frames", "[cli][gpu][outputs]") {
    fs::path dir = test::testOutputDir("cli-rgba");
    CliResult r = test::runScript("$VKMORPH render -n 3 -s 20x10 -q --out - --format rgba > frames.rgba", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(fs::file_size(dir / "frames.rgba") == 3u * 20 * 10 * 4);
}

TEST_CASE("a reader that goes away is a clear runtime error, not a crash", "[cli][gpu][outputs]") {
    fs::path dir = test::testOutputDir("cli-closed-pipe");
    // head exits after a few bytes; bash's PIPESTATUS gives vkmorph's own exit code.
    CliResult r = test::runScript("$VKMORPH render -n 40 -s 64x64 --out - | head -c 10 > /dev/null\n"
                                  "exit ${PIPESTATUS[0]}",
                                  dir);
    INFO(r.output);
    CHECK(r.exitCode == 1);
    CHECK_THAT(r.output, Catch::Contains("pipe"));
}

TEST_CASE("a contact sheet (--sheet) shows frames across the morph", "[cli][gpu][outputs]") {
    fs::path dir = test::testOutputDir("cli-sheet");
    CliResult r = runCli("render -n 9 -s 64x64 --out '' --sheet sheet.png --sheet-columns 3", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    RgbaImage sheet = readPng(dir / "sheet.png");
    CHECK(sheet.width > 3 * 64);
    CHECK(sheet.width < 3 * 64 + 40);
    CHECK(sheet.height > 3 * 64);
    CHECK_FALSE(fs::exists(dir / "vkmorph-frames"));
}
