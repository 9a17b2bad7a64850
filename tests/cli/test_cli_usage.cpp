// The command line as people use it: options that take lists, slips in names, job files beside their meshes and on
// stdin, one mesh, and outputs that must not clash or be broken by what a past run left.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "support/cli_runner.h"
#include "support/validated_context.h"

using namespace vkmorph;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using test::CliResult;
using test::runCli;

namespace {

std::string boxArg() { return test::quotedTestData("obj/box.obj"); }

} // namespace

TEST_CASE("list options take one x,y,z argument and leave the meshes after them", "[cli][gpu]") {
    const fs::path dir = test::testOutputDir("cli-usage-lists");
    for (const char* option : {"--rotate 0,30,0", "--view 10,20", "--camera 3,2,3", "--model-scale 0:1,2,1",
                               "--translate 0,0,1"}) {
        CliResult r = runCli(std::string("render ") + option + " " + boxArg() + " " + boxArg() + " -n 1 -s 16x16 -q -o f.png", dir);
        INFO(option << "\n" << r.output);
        CHECK(r.exitCode == 0);
    }
}

TEST_CASE("a mistyped option or job key is answered with the likely one", "[cli]") {
    const fs::path dir = test::testOutputDir("cli-usage-slips");
    CliResult r = runCli("render --fram 3", dir);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Contains("vkmorph: error: unknown option --fram: did you mean --frames?"));
    r = runCli("render --frames=x", dir);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Contains("vkmorph: error: ")); // CLI11's own messages in the same style
    std::ofstream(dir / "job.json") << R"({"colour": "#ffffff"})";
    r = runCli("render --job job.json", dir);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Contains("vkmorph: error: job.json: unknown key 'colour': did you mean 'color'?"));
    r = runCli("render --t 1.5", dir);
    CHECK_THAT(r.output, Contains("--t 1.5: must be between 0 and 1"));
}

TEST_CASE("a job's paths are relative to the job file, and --job - reads stdin", "[cli][gpu][job]") {
    const fs::path dir = test::testOutputDir("cli-usage-job-paths");
    fs::create_directories(dir / "jobs");
    fs::copy_file(test::testData("obj/box.obj"), dir / "jobs/box.obj", fs::copy_options::overwrite_existing);
    std::ofstream(dir / "jobs/job.json") << R"({"meshes": ["box.obj"], "t": 0, "size": "16x16", "out": "box.png"})";
    CliResult r = runCli("render --job jobs/job.json", dir);
    INFO(r.output);
    CHECK(r.exitCode == 0);
    CHECK(fs::exists(dir / "jobs/box.png"));
    CHECK_THAT(r.output, Contains("rendered jobs/box.obj on") && Contains(": 1 frame of 16x16"));
    // On stdin, relative to the working directory; an option on the command line still wins.
    r = test::runScript("cd jobs && \"$VKMORPH\" render --job - -o stdin.png -q < job.json", dir);
    CHECK(r.exitCode == 0);
    CHECK(fs::exists(dir / "jobs/stdin.png"));
}

TEST_CASE("one mesh renders as a still", "[cli][gpu]") {
    const fs::path dir = test::testOutputDir("cli-usage-one-mesh");
    CliResult r = runCli("render " + boxArg() + " -n 2 --orbit 90 -s 16x16 -o frames/", dir);
    INFO(r.output);
    CHECK(r.exitCode == 0);
    CHECK(fs::exists(dir / "frames/frame_0001.png"));
    CHECK(test::readText(dir / "frames/frame_0000.png") != test::readText(dir / "frames/frame_0001.png"));

    // Without an orbit every frame would be the same: one frame, into one file, unless frames are asked for.
    r = runCli("render " + boxArg() + " -s 16x16 -o still.png", dir);
    CHECK(r.exitCode == 0);
    CHECK_THAT(r.output, Contains(": 1 frame of 16x16: still.png"));
    r = runCli("render " + boxArg() + " -s 16x16 --print-job", dir);
    CHECK_THAT(r.output, Contains("\"frames\": 1,"));
    r = runCli("render " + boxArg() + " -s 16x16 -n 3 -q -o three/", dir);
    CHECK(r.exitCode == 0);
    CHECK(fs::exists(dir / "three/frame_0002.png"));
    std::ofstream(dir / "three.json") << R"({"frames": 2, "size": "16x16", "out": "two/"})";
    r = runCli("render " + boxArg() + " --job three.json -q", dir);
    CHECK(r.exitCode == 0);
    CHECK(fs::exists(dir / "two/frame_0001.png"));
}

TEST_CASE("outputs: a sheet over a frame, a cache in the way, a read-only directory, stale temporaries",
          "[cli][gpu]") {
    const fs::path dir = test::testOutputDir("cli-usage-outputs");
    // The same file by another name.
    CliResult r = runCli("render -n 1 -s 16x16 -o x.png --sheet ./x.png", dir);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Contains("the contact sheet \"./x.png\" would be written over a frame of \"x.png\""));
    r = runCli("render -n 3 -s 16x16 -o d/ --sheet d/../d/frame_0002.png", dir);
    CHECK(r.exitCode == 2);
    CHECK_FALSE(fs::exists(dir / "d"));

    // A pipeline cache is only a help: a directory where its file would be is passed over.
    fs::remove_all(dir / "cache");
    r = runCli("render -n 1 -s 16x16 -q -o c.png", dir, "XDG_CACHE_HOME='" + (dir / "cache").string() + "'");
    REQUIRE(r.exitCode == 0);
    std::size_t caches = 0;
    for (const auto& entry : fs::directory_iterator(dir / "cache/vkmorph")) {
        const fs::path path = entry.path();
        fs::remove(path);
        fs::create_directory(path);
        ++caches;
    }
    CHECK(caches > 0);
    r = runCli("render -n 1 -s 16x16 -q -o c.png", dir, "XDG_CACHE_HOME='" + (dir / "cache").string() + "'");
    CHECK(r.exitCode == 0);

    // What a killed process left (its number no longer runs) goes; a running one's temporary stays.
    fs::create_directories(dir / "frames");
    std::ofstream(dir / "frames/frame_0000.png.tmp-999999999") << "half";
    const std::string running = "frames/frame_0001.png.tmp-" + std::to_string(::getpid());
    std::ofstream(dir / running) << "in progress";
    r = runCli("render -n 2 -s 16x16 -q -o frames/", dir);
    CHECK(r.exitCode == 0);
    CHECK_FALSE(fs::exists(dir / "frames/frame_0000.png.tmp-999999999"));
    CHECK(fs::exists(dir / running));
}

// As root every directory is writable, so the CLI is run as `nobody` (setpriv) there, as for unreadable files.
TEST_CASE("export into a directory it cannot write is an input error, as for render", "[cli][gpu]") {
    std::string asUser;
    const fs::path dir = test::testOutputDir("cli-usage-export-read-only");
    if (::geteuid() == 0) {
        asUser = "setpriv --reuid=65534 --regid=65534 --clear-groups env";
        if (runCli("--version", dir, asUser).exitCode != 0) {
            WARN("running as root without a way to run vkmorph as nobody (setpriv): not tested");
            return;
        }
    }
    fs::create_directories(dir / "ro");
    fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                    fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    CliResult r = runCli("export --t 0.5 -q -o ro/x.obj", dir, asUser);
    INFO(r.output);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Contains("ro/x.obj: cannot create the file: Permission denied"));
    r = runCli("render -n 1 -s 16x16 -q -o ro/x.png", dir, asUser);
    CHECK(r.exitCode == 2);
}

namespace {

// `text` with every match of `pattern` replaced by `with`.
std::string replaceAll(std::string text, const std::regex& pattern, const std::string& with) {
    return std::regex_replace(text, pattern, with);
}

// The README's usage examples ("    vkmorph ..." after "Examples:"), each made small: a.obj, b.obj, c.obj are test
// meshes, frames are 16x16 and few, a volume's grid is coarse (the test meshes' pairs go through the volume, whose
// fields are most of such a run's time at the default grid), data/ is the project's.
std::vector<std::string> readmeExamples() {
    const std::string root = test::testData("../..");
    std::istringstream readme(test::readText(root + "/README.md"));
    std::vector<std::string> examples;
    bool inExamples = false;
    for (std::string line; std::getline(readme, line);) {
        if (line == "Examples:") inExamples = true;
        else if (inExamples && !line.empty() && !line.starts_with("    ")) break;
        if (!inExamples || !line.starts_with("    vkmorph ")) continue;
        std::string command = line.substr(4, line.find("  #") == std::string::npos ? std::string::npos
                                                                                   : line.find("  #") - 4);
        command = replaceAll(command, std::regex(R"(\bdata/)"), root + "/data/");
        command = replaceAll(command, std::regex(R"(\ba\.obj)"), test::testData("obj/box.obj"));
        command = replaceAll(command, std::regex(R"(\bb\.obj)"), test::testData("obj/regr01.obj"));
        command = replaceAll(command, std::regex(R"(\bc\.obj)"), test::testData("obj/concave_polygon.obj"));
        command = replaceAll(command, std::regex(R"((-n|--frames) [0-9]+)"), "$1 4");
        command = replaceAll(command, std::regex(R"(--hold [0-9]+)"), "--hold 1");
        command = replaceAll(command, std::regex(R"(-s [0-9]+x[0-9]+)"), "-s 16x16");
        if (command.starts_with("vkmorph render")) {
            std::string extra;
            if (command.find(" -s ") == std::string::npos) extra += " -s 16x16";
            // A frame count where the example renders a sequence by default (one mesh alone is a still).
            const bool still = std::regex_search(command, std::regex(R"(^vkmorph render [^ -][^ ]*\.obj( -[^-]| --[^o]|$))"));
            if (!still && !std::regex_search(command, std::regex(R"((-n|--frames|--t) )"))) extra += " -n 4";
            command.insert(std::string("vkmorph render").size(), extra);
        }
        if ((command.starts_with("vkmorph render") || command.starts_with("vkmorph info")) &&
            command.find("--job") == std::string::npos && command.find("--grid") == std::string::npos) {
            const std::size_t end = std::min(command.find(" >"), command.find(" |"));
            command.insert(std::min(end, command.size()), " --grid 32");
        }
        examples.push_back("\"$VKMORPH\"" + command.substr(std::string("vkmorph").size()));
    }
    return examples;
}

} // namespace

// Each example of the README's usage section runs as written (small), in order (the job one prints is read next).
TEST_CASE("the README's usage examples run", "[cli][gpu][readme]") {
    const fs::path dir = test::testOutputDir("cli-usage-readme");
    const std::vector<std::string> examples = readmeExamples();
    CHECK(examples.size() >= 8);
    const bool ffmpeg = std::system("command -v ffmpeg >/dev/null 2>&1") == 0;
    for (const std::string& example : examples) {
        if (!ffmpeg && example.find("ffmpeg") != std::string::npos) {
            WARN("no ffmpeg: not run: " << example);
            continue;
        }
        const CliResult r = test::runScript(
            "set -o pipefail\n" + std::regex_replace(example, std::regex("\\| ffmpeg "), "| ffmpeg -y -loglevel error "), dir);
        INFO(example << "\n" << r.output);
        CHECK(r.exitCode == 0);
        CHECK_THAT(r.output, !Contains("error"));
    }
}

TEST_CASE("frames of an earlier, longer run are warned of, and --clean removes them", "[cli][gpu]") {
    const fs::path dir = test::testOutputDir("cli-usage-stale");
    fs::remove_all(dir / "d");
    REQUIRE(runCli("render -n 5 -s 16x16 -q -o d/", dir).exitCode == 0);
    std::ofstream(dir / "d/notes.txt") << "mine";
    CliResult r = runCli("render -n 2 -s 16x16 -o d/", dir);
    CHECK(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("warning: 3 files beside the frames match the output's pattern beyond its last frame "
                                  "(d/frame_0002.png .. frame_0004.png)"));
    r = runCli("render -n 2 -s 16x16 -o d/ --clean", dir);
    CHECK(r.exitCode == 0);
    CHECK_THAT(r.output, !Contains("warning"));
    CHECK(fs::exists(dir / "d/frame_0001.png"));
    CHECK_FALSE(fs::exists(dir / "d/frame_0002.png"));
    CHECK(fs::exists(dir / "d/notes.txt")); // only files of the pattern
}

TEST_CASE("a stream is refused on a terminal, and an odd size is warned of", "[cli][gpu]") {
    const fs::path dir = test::testOutputDir("cli-usage-stream");
    // script(1) gives the command a terminal for stdout, where the system has pseudo-terminals (a container or
    // chroot without /dev/pts has none; there the terminal case cannot be made, and is said to be left out).
    if (std::system("command -v script >/dev/null 2>&1 && script -qec true /dev/null >/dev/null 2>&1") == 0) {
        const CliResult r = test::runScript("script -qec \"'$VKMORPH' render -o - -n 1 -s 16x16\" /dev/null", dir);
        CHECK(r.exitCode == 2);
        CHECK_THAT(r.output, Contains("stdout is a terminal") && Contains("-pix_fmt yuv420p"));
    } else {
        WARN("no script(1) or no pseudo-terminal here: the terminal case is not tested");
    }
    const CliResult r = test::runScript("\"$VKMORPH\" render -o - -n 1 -s 15x16 > f.y4m", dir);
    CHECK(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("warning: 15x16 has an odd side") && Contains("--size 16x16"));
}

TEST_CASE("a status line on a terminal says what stage the morph's build is at", "[cli][gpu]") {
    const fs::path dir = test::testOutputDir("cli-usage-status");
    // The pair falls back to the volume (regr01 has 275 pieces): a small grid keeps it quick.
    if (std::system("command -v script >/dev/null 2>&1 && script -qec true /dev/null >/dev/null 2>&1") != 0) {
        WARN("no script(1) or no pseudo-terminal here: the status line is not tested");
        return;
    }
    const CliResult r = test::runScript("script -qec \"'$VKMORPH' render " + boxArg() + " " +
                                            test::quotedTestData("obj/regr01.obj") + " --grid 32 -n 1 -s 16x16 -o f.png\" /dev/null",
                                        dir);
    INFO(r.output);
    CHECK(r.exitCode == 0);
    CHECK_THAT(r.output, Contains("building the morph of 2 meshes: sphere map (0 %)"));
    // Not on a pipe: the output of a script stays clean.
    const CliResult piped = runCli("render " + boxArg() + " " + test::quotedTestData("obj/regr01.obj") +
                                       " --grid 32 -n 1 -s 16x16 -o g.png", dir);
    CHECK_THAT(piped.output, !Contains("building"));
}

TEST_CASE("render -o FILE.y4m writes the stream as a file, whole or not at all", "[cli][gpu]") {
    const fs::path dir = test::testOutputDir("cli-usage-y4m-file");
    fs::remove_all(dir / "video");
    CliResult r = runCli("render -n 3 -s 16x16 -q -o video/m.y4m", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    const std::string video = test::readText(dir / "video/m.y4m");
    CHECK(video.starts_with("YUV4MPEG2 W16 H16 F30:1"));
    CHECK(video.size() == video.find('\n') + 1 + 3 * (6 + 16 * 16 * 3)); // "FRAME\n" and 4:4:4 planes
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir / "video")) files += entry.is_regular_file() ? 1 : 0;
    CHECK(files == 1); // no temporary left
    r = runCli("render -n 3 -s 16x16 -o part.y4m --shard 0/2", dir);
    CHECK(r.exitCode == 2);
    CHECK_FALSE(fs::exists(dir / "part.y4m"));
}
