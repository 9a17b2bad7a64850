#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include <unistd.h>

#include "io/frame_sink.h"
#include "io/png.h"
#include "io_test_support.h"

using namespace vkmorph;
using vkmorph::test::errorOf;
using vkmorph::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

OutputSpec spec(const std::string& out, std::uint32_t frames = 3, std::uint32_t width = 8, std::uint32_t height = 6) {
    OutputSpec s;
    s.out = out;
    s.frameCount = frames;
    s.width = width;
    s.height = height;
    return s;
}

// Writes `frames` pattern frames through a sink made from `s` and returns the sink's description.
std::string writeAll(const OutputSpec& s) {
    auto sink = makeFrameSink(s);
    for (std::uint32_t i = 0; i < s.frameCount; ++i) sink->write(i, test::patternFrame(s.width, s.height, i));
    sink->finish();
    return sink->describe();
}

void checkFrameFile(const fs::path& path, std::uint32_t index, std::uint32_t width = 8, std::uint32_t height = 6) {
    INFO(path.string());
    REQUIRE(fs::is_regular_file(path));
    RgbaImage read = readPng(path);
    CHECK(read.width == width);
    CHECK(read.height == height);
    CHECK(read.pixels == test::patternFrame(width, height, index).pixels);
}

void touch(const fs::path& path) { std::ofstream(path) << "x"; }

} // namespace

TEST_CASE("a directory gets frame_0000.png .. and the files decode to the frames written", "[io][sink]") {
    ScratchDir dir("sink-dir");
    for (std::string form : {"/frames/", "/frames"}) {
        INFO(form);
        fs::remove_all(dir / "frames");
        std::string described = writeAll(spec(dir.path.string() + form));
        for (std::uint32_t i = 0; i < 3; ++i)
            checkFrameFile(dir / ("frames/frame_000" + std::to_string(i) + ".png"), i);
        CHECK(dir.entryCount() == 4); // the directory and its three frames: no temporary files left
        CHECK(described == (dir / "frames/frame_0000.png").string() + " .. frame_0002.png");
    }
}

TEST_CASE("an existing directory is a directory even when its name ends in .png", "[io][sink]") {
    ScratchDir dir("sink-png-dir");
    fs::create_directories(dir / "odd.png");
    writeAll(spec((dir / "odd.png").string(), 2));
    checkFrameFile(dir / "odd.png/frame_0001.png", 1);
}

TEST_CASE("a % in a directory output's name is taken literally", "[io][sink]") {
    ScratchDir dir("sink-percent-dir");
    writeAll(spec((dir / "50%").string() + "/", 2));
    checkFrameFile(dir / "50%/frame_0001.png", 1);
}

TEST_CASE("a printf pattern names the frames and creates its directory", "[io][sink]") {
    ScratchDir dir("sink-pattern");
    std::string described = writeAll(spec((dir / "a/b/f_%03d.png").string(), 11));
    checkFrameFile(dir / "a/b/f_000.png", 0);
    checkFrameFile(dir / "a/b/f_010.png", 10);
    CHECK(described == (dir / "a/b/f_000.png").string() + " .. f_010.png");
    writeAll(spec((dir / "g%d.png").string(), 11));
    checkFrameFile(dir / "g7.png", 7);
    checkFrameFile(dir / "g10.png", 10);
}

TEST_CASE("one frame can go to one PNG file", "[io][sink]") {
    ScratchDir dir("sink-single");
    std::string described = writeAll(spec((dir / "sub/frame.png").string(), 1));
    checkFrameFile(dir / "sub/frame.png", 0);
    CHECK(described == (dir / "sub/frame.png").string());
    CHECK(dir.entryCount() == 2);
}

TEST_CASE("nothing is created before the first frame is written", "[io][sink]") {
    ScratchDir dir("sink-lazy");
    OutputSpec s = spec((dir / "new/deeper/").string(), 4);
    s.sheet = (dir / "sheets/sheet.png").string();
    auto sink = makeFrameSink(s);
    CHECK(dir.entryCount() == 0);

    sink->write(0, test::patternFrame(8, 6, 0));
    CHECK(fs::is_regular_file(dir / "new/deeper/frame_0000.png"));
    CHECK_FALSE(fs::exists(dir / "sheets")); // the sheet is written at finish()
    for (std::uint32_t i = 1; i < 4; ++i) sink->write(i, test::patternFrame(8, 6, i));
    sink->finish();
    CHECK(fs::is_regular_file(dir / "sheets/sheet.png"));
    CHECK_THAT(sink->describe(), Catch::Contains("frame_0000.png .. frame_0003.png, contact sheet ") &&
                                     Catch::Contains("sheet.png (4 of 4 frames)"));
}

TEST_CASE("a run that fails before finish() leaves no sheet and no temporary files", "[io][sink]") {
    ScratchDir dir("sink-abandoned");
    OutputSpec s = spec((dir / "frames").string(), 5);
    s.sheet = (dir / "sheet.png").string();
    {
        auto sink = makeFrameSink(s);
        sink->write(0, test::patternFrame(8, 6, 0));
        sink->write(1, test::patternFrame(8, 6, 1));
    } // the renderer failed here
    CHECK(dir.entryCount() == 3); // frames/, frame_0000.png, frame_0001.png
    CHECK_FALSE(fs::exists(dir / "sheet.png"));
}

TEST_CASE("a contact sheet alone, without frames", "[io][sink]") {
    ScratchDir dir("sink-sheet-only");
    OutputSpec s = spec("", 6);
    s.sheet = (dir / "s.png").string();
    s.sheetColumns = 6;
    writeAll(s);
    CHECK(dir.entryCount() == 1);
    RgbaImage sheet = readPng(dir / "s.png");
    CHECK(sheet.width == 6 * 8 + 7 * 4);
    CHECK(sheet.height == 6 + 2 * 4);
}

TEST_CASE("bad output options are usage errors that name the problem", "[io][sink]") {
    ScratchDir dir("sink-usage");
    struct Case {
        std::string name;
        OutputSpec spec;
        std::string message;
    };
    auto with = [](OutputSpec s, auto change) {
        change(s);
        return s;
    };
    const std::string d = dir.path.string();
    const Case cases[] = {
        {"no frames", spec(d + "/f/", 0), "frame count must be at least 1"},
        {"no width", spec(d + "/f/", 3, 0, 6), "frame size"},
        {"zero fps", with(spec("-"), [](OutputSpec& s) { s.fps = 0; }), "frame rate 0: must be more than 0"},
        {"huge fps", with(spec("-"), [](OutputSpec& s) { s.fps = 5000; }), "frame rate 5000"},
        {"nan fps", with(spec("-"), [](OutputSpec& s) { s.fps = std::nan(""); }), "frame rate"},
        {"unknown format", with(spec(d + "/f/"), [](OutputSpec& s) { s.format = "jpeg"; }),
         "format \"jpeg\": expected auto, png, y4m, rgba, webp, gif, mp4 or webm"},
        {"nothing", spec(""), "nothing would be written"},
        {"columns only", with(spec(d + "/f/"), [](OutputSpec& s) { s.sheetColumns = 3; }), "no contact sheet"},
        {"png to stdout", with(spec("-"), [](OutputSpec& s) { s.format = "png"; }), "cannot go to stdout"},
        {"y4m to files", with(spec(d + "/f/"), [](OutputSpec& s) { s.format = "y4m"; }), "use the output \"-\""},
        {"rgba to files", with(spec(d + "/f/"), [](OutputSpec& s) { s.format = "rgba"; }), "stream to stdout"},
        {"several frames, one file", spec(d + "/frame.png", 3), "is one file but there are 3 frames"},
        {"a video name", spec(d + "/morph.mkv"), "as one animation or video (morph.webp, morph.gif, morph.mp4, morph.webm)"},
        {"animated PNG", spec(d + "/morph.apng"), "animated PNG is not supported"},
        {"quality for a GIF", with(spec(d + "/morph.gif"), [](OutputSpec& s) { s.quality = 50.0f; }), "quality: is for WebP"},
        {"quality out of range", with(spec(d + "/morph.webp"), [](OutputSpec& s) { s.quality = 101.0f; }),
         "quality: 101 is not between 0 and 100"},
        {"quality for PNG frames", with(spec(d + "/f/"), [](OutputSpec& s) { s.quality = 50.0f; }), "quality: is for a WebP"},
        {"dither for WebP", with(spec(d + "/morph.webp"), [](OutputSpec& s) { s.dither = true; }), "dither: is for GIF"},
        {"format and name disagree", with(spec(d + "/morph.gif"), [](OutputSpec& s) { s.format = "webp"; }),
         "must end in .webp"},
        {"a y4m name as PNG", with(spec(d + "/morph.y4m"), [](OutputSpec& s) { s.format = "png"; }),
         "stream to stdout"},
        {"not .png", spec(d + "/f_%04d.jpg"), "must end in .png"},
        {"bad pattern", spec(d + "/f_%s.png"), "\"%s\" is not allowed"},
        {"no number, several frames", spec(d + "/f_%%.png"), "is one file but there are 3 frames"},
        {"format without output", with(spec(""), [&](OutputSpec& s) {
             s.sheet = d + "/s.png";
             s.format = "y4m";
         }), "format y4m given, but no output"},
        {"frame and sheet one file", with(spec(d + "/one.png", 1), [&](OutputSpec& s) { s.sheet = d + "/one.png"; }),
         "would be written over a frame of"},
        {"sheet to stdout", with(spec(""), [](OutputSpec& s) { s.sheet = "-"; }), "cannot go to stdout"},
        {"sheet not png", with(spec(""), [&](OutputSpec& s) { s.sheet = d + "/s.jpg"; }), "must end in .png"},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        auto error = errorOf([&] { makeFrameSink(c.spec); });
        REQUIRE(error);
        CHECK(error->kind() == ErrorKind::Usage);
        CHECK_THAT(error->what(), Catch::Contains(c.message));
    }
    CHECK(dir.entryCount() == 0);
}

TEST_CASE("unusable output paths are input errors, found before anything is written", "[io][sink]") {
    ScratchDir dir("sink-input");
    touch(dir / "file");
    touch(dir / "notes.txt");
    fs::create_directories(dir / "taken.png");
    struct Case {
        std::string name;
        OutputSpec spec;
        std::string message;
    };
    auto withSheet = [](OutputSpec s, const fs::path& sheet) {
        s.sheet = sheet.string();
        return s;
    };
    const Case cases[] = {
        {"a file where the directory goes", spec((dir / "file").string()), "exists and is not a directory"},
        {"a file where the directory goes, with a slash", spec((dir / "file").string() + "/"),
         "exists and is not a directory"},
        {"through a file", spec((dir / "notes.txt/frames/").string()), "notes.txt: is not a directory, so"},
        {"pattern through a file", spec((dir / "notes.txt/f_%d.png").string()), "is not a directory"},
        {"single file through a file", spec((dir / "file/x.png").string(), 1), "is not a directory"},
        {"sheet is a directory", withSheet(spec(""), dir / "taken.png"), "is a directory"},
        {"sheet through a file", withSheet(spec(""), dir / "file/s.png"), "is not a directory"},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        auto error = errorOf([&] { makeFrameSink(c.spec); });
        REQUIRE(error);
        CHECK(error->kind() == ErrorKind::Input);
        CHECK_THAT(error->what(), Catch::Contains(c.message));
    }
    CHECK(dir.entryCount() == 3);
}

TEST_CASE("a directory without write permission is an input error", "[io][sink]") {
    if (::geteuid() == 0) {
        WARN("running as root, who may write anywhere: permission not tested");
        return;
    }
    ScratchDir dir("sink-permission");
    fs::create_directories(dir / "locked");
    fs::permissions(dir / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    auto error = errorOf([&] { makeFrameSink(spec((dir / "locked/frames/").string())); });
    fs::permissions(dir / "locked", fs::perms::owner_all);
    REQUIRE(error);
    CHECK(error->kind() == ErrorKind::Input);
    CHECK_THAT(error->what(), Catch::Contains("cannot write in this directory"));
}
