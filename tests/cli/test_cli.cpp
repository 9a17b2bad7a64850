#include <catch2/catch.hpp>

#include <filesystem>

#include "io/png.h"
#include "support/cli_runner.h"
#include "support/image_compare.h"
#include "support/validated_context.h"

using namespace vkmorph;
namespace fs = std::filesystem;

using test::CliResult;
using test::runCli;

namespace {

std::string data(const std::string& relative) { return test::testData(relative); }

std::size_t fileCount(const fs::path& dir) {
    if (!fs::exists(dir)) return 0;
    return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

} // namespace

TEST_CASE("vkmorph render with no meshes writes the demo morph's frames", "[cli][gpu]") {
    fs::path dir = test::testOutputDir("cli-demo");
    CliResult r = runCli("render --frames 3 --size 64x48 --out frames", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Catch::Contains("frames/frame_0000.png"));
    REQUIRE(fileCount(dir / "frames") == 3);

    const std::uint8_t background[3] = {31, 33, 41}; // RenderSettings' default background, 0.12 0.13 0.16
    std::vector<RgbaImage> frames;
    for (int i = 0; i < 3; ++i) {
        RgbaImage frame = readPng(dir / "frames" / ("frame_000" + std::to_string(i) + ".png"));
        CHECK(frame.width == 64);
        CHECK(frame.height == 48);
        // Not blank: the model covers a good part of the frame.
        CHECK(test::pixelsDifferentFrom(frame, background, 4) > 64 * 48 / 10);
        frames.push_back(std::move(frame));
    }
    CHECK(frames[0].pixels != frames[2].pixels);
}

TEST_CASE("vkmorph render morphs two OBJ files of the same topology", "[cli][gpu]") {
    fs::path dir = test::testOutputDir("cli-obj");
    std::string box = data("obj/box.obj");
    CliResult r = runCli("render '" + box + "' '" + box + "' -n 2 -s 32x32 -o out", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(fileCount(dir / "out") == 2);
}

TEST_CASE("vkmorph reports bad input with exit code 2 and writes nothing", "[cli]") {
    fs::path dir = test::testOutputDir("cli-errors");
    struct Case {
        std::string args;
        std::string message;
    };
    std::vector<Case> cases = {
        {"render missing.obj missing.obj", "missing.obj"},
        {"render '" + data("obj/box.obj") + "' --hold x", "--hold"},
        {"render --size 0x0", "--size 0x0"},
        {"render --size 64", "WIDTHxHEIGHT"},
        {"render --frames 0", "--frames 0"},
        {"render '" + data("obj/invalid-malformed.obj") + "' '" + data("obj/box.obj") + "'", "invalid-malformed.obj:"},
        {"render '" + data("obj/invalid-empty.obj") + "' '" + data("obj/box.obj") + "'", "invalid-empty.obj"},
        {"render '" + data("obj/box.obj") + "' '" + data("obj/regr01.obj") + "' --correspondence magic", "--correspondence magic"},
        {"render '" + data("obj/testpoints.obj") + "' '" + data("obj/testpoints.obj") + "'", "no faces"},
        {"render --no-such-flag", "no-such-flag"},
        {"frobnicate", "frobnicate"},
    };
    for (const Case& c : cases) {
        CliResult r = runCli(c.args + " --out never-written", dir);
        INFO(c.args << "\n" << r.output);
        CHECK(r.exitCode == 2);
        CHECK_THAT(r.output, Catch::Contains(c.message));
        CHECK_FALSE(fs::exists(dir / "never-written"));
    }
}

// The keyframes load two at a time: the error is still the first failing file's in the list, alone.
TEST_CASE("vkmorph reports the first of several bad keyframes, as reading them in turn would", "[cli]") {
    fs::path dir = test::testOutputDir("cli-first-bad");
    const std::string box = "'" + data("obj/box.obj") + "' ", malformed = "'" + data("obj/invalid-malformed.obj") + "' ",
                      empty = "'" + data("obj/invalid-empty.obj") + "' ";
    struct Case {
        std::string meshes, reported, notReported;
    };
    for (const Case& c : {Case{malformed + empty, "invalid-malformed.obj:", "invalid-empty.obj"},
                          Case{empty + malformed, "invalid-empty.obj", "invalid-malformed.obj"},
                          Case{box + box + empty + malformed, "invalid-empty.obj", "invalid-malformed.obj"},
                          Case{box + malformed + box + empty, "invalid-malformed.obj:", "invalid-empty.obj"}}) {
        CliResult r = runCli("render " + c.meshes + "--out never-written", dir);
        INFO(c.meshes << "\n" << r.output);
        CHECK(r.exitCode == 2);
        CHECK_THAT(r.output, Catch::Contains(c.reported));
        CHECK_THAT(r.output, !Catch::Contains(c.notReported));
        CHECK_FALSE(fs::exists(dir / "never-written"));
    }
}

TEST_CASE("without a Vulkan driver vkmorph says what to install, exits 1 and writes nothing", "[cli]") {
    fs::path dir = test::testOutputDir("cli-no-device");
    for (std::string command : {"render --out never-written", "devices"}) {
        CliResult r = runCli(command, dir, "VK_ICD_FILENAMES=/nonexistent/icd.json VK_DRIVER_FILES=/nonexistent/icd.json");
        INFO(command << "\n" << r.output);
        CHECK(r.exitCode == 1);
        CHECK_THAT(r.output, Catch::Contains("no Vulkan") && Catch::Contains("mesa-vulkan-drivers"));
        CHECK_FALSE(fs::exists(dir / "never-written"));
    }
}

TEST_CASE("vkmorph --version and --help exit 0", "[cli]") {
    fs::path dir = test::testOutputDir("cli-help");
    CliResult version = runCli("--version", dir);
    CHECK(version.exitCode == 0);
    CHECK_THAT(version.output, Catch::StartsWith("vkmorph "));
    for (std::string sub : {"render", "info", "devices"}) {
        CliResult help = runCli(sub + " --help", dir);
        INFO(help.output);
        CHECK(help.exitCode == 0);
        CHECK_THAT(help.output, Catch::Contains("Usage"));
    }
}

TEST_CASE("vkmorph info describes a mesh", "[cli]") {
    fs::path dir = test::testOutputDir("cli-info");
    CliResult r = runCli("info '" + data("obj/box.obj") + "'", dir);
    INFO(r.output);
    CHECK(r.exitCode == 0);
    CHECK_THAT(r.output, Catch::Contains("vertices   8") && Catch::Contains("triangles  12") &&
                             Catch::Contains("edges      12"));
}

TEST_CASE("vkmorph devices lists at least one usable device", "[cli][gpu]") {
    fs::path dir = test::testOutputDir("cli-devices");
    CliResult r = runCli("devices", dir);
    INFO(r.output);
    CHECK(r.exitCode == 0);
    CHECK_THAT(r.output, Catch::Contains("0: "));
}
