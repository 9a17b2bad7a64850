// Determinism, sharding and interruption: what lets a long render be split, repeated and stopped safely.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>

#include "io/png.h"
#include "support/cli_runner.h"
#include "support/validated_context.h"

using namespace vkmorph;
namespace fs = std::filesystem;
using test::CliResult;
using test::readText;
using test::runCli;

namespace {

const char* kJob = "-n 7 -s 40x32 --mode surface+wire --orbit 60 --sweep x -q";

std::vector<std::string> names(const fs::path& dir) {
    std::vector<std::string> all;
    for (const auto& entry : fs::directory_iterator(dir)) all.push_back(entry.path().filename().string());
    std::sort(all.begin(), all.end());
    return all;
}

} // namespace

TEST_CASE("the same job renders the same bytes, and shards together are one run", "[cli][gpu][shards]") {
    fs::path dir = test::testOutputDir("cli-shards");
    REQUIRE(runCli(std::string("render ") + kJob + " -o whole", dir).exitCode == 0);
    REQUIRE(runCli(std::string("render ") + kJob + " -o again", dir).exitCode == 0);
    for (const char* shard : {"0/3", "1/3", "2/3"})
        REQUIRE(runCli(std::string("render ") + kJob + " -o shards --shard " + shard, dir).exitCode == 0);
    REQUIRE(runCli(std::string("render ") + kJob + " -o range --frames-range 2:5", dir).exitCode == 0);

    std::vector<std::string> frames = names(dir / "whole");
    REQUIRE(frames.size() == 7);
    CHECK(names(dir / "shards") == frames);
    CHECK(names(dir / "range") == std::vector<std::string>{"frame_0002.png", "frame_0003.png", "frame_0004.png"});
    for (const std::string& f : frames) {
        INFO(f);
        std::string whole = readText(dir / "whole" / f);
        CHECK(readText(dir / "again" / f) == whole);  // deterministic
        CHECK(readText(dir / "shards" / f) == whole); // shards are byte-identical to one run
        if (fs::exists(dir / "range" / f)) CHECK(readText(dir / "range" / f) == whole);
    }
}

TEST_CASE("bad shard and range options are usage errors", "[cli][shards]") {
    fs::path dir = test::testOutputDir("cli-shard-errors");
    const std::pair<const char*, const char*> cases[] = {
        {"--shard 3/3 -o never", "--shard 3/3: I/N needs 0 <= I < N"},
        {"--shard 1 -o never", "--shard 1: expected I/N"},
        {"--shard a/b -o never", "--shard a/b: expected I/N"},
        {"--frames-range 5:2 -o never", "--frames-range 5:2: must satisfy A < B <= 10"},
        {"--frames-range 0:99 -o never", "--frames-range 0:99: must satisfy A < B <= 10"},
        {"--shard 0/2 --out -", "write numbered PNG files: not a stream"},
        {"--shard 0/2 --sheet s.png -o never", "write numbered PNG files: not a stream"},
    };
    for (const auto& [args, needle] : cases) {
        CliResult r = runCli(std::string("render -n 10 ") + args, dir);
        INFO(args << "\n" << r.output);
        CHECK(r.exitCode == 2);
        CHECK(r.output.find(needle) != std::string::npos);
        CHECK_FALSE(fs::exists(dir / "never"));
        CHECK_FALSE(fs::exists(dir / "s.png"));
    }
}

TEST_CASE("SIGINT stops a render promptly, leaving only complete frames", "[cli][gpu][signals]") {
    fs::path dir = test::testOutputDir("cli-sigint");
    CliResult r = test::runScript("$VKMORPH render -n 100000 -s 64x64 -q -o frames &\n"
                                  "pid=$!\n"
                                  "for i in $(seq 100); do [ -e frames/frame_0003.png ] && break; sleep 0.1; done\n"
                                  "kill -INT $pid\n"
                                  "start=$(date +%s%N)\n"
                                  "wait $pid; code=$?\n"
                                  "echo \"exit $code after $(( ($(date +%s%N) - start) / 1000000 )) ms\"\n"
                                  "[ $code -ne 0 ]",
                                  dir);
    INFO(r.output);
    CHECK(r.exitCode == 0);
    CHECK_THAT(r.output, Catch::Contains("interrupted by signal 2"));
    std::size_t frames = 0;
    for (const auto& entry : fs::directory_iterator(dir / "frames")) {
        INFO(entry.path());
        CHECK(entry.path().extension() == ".png"); // no temporary files
        RgbaImage frame = readPng(entry.path());  // each one whole
        CHECK(frame.width == 64);
        ++frames;
    }
    CHECK(frames >= 4);
    CHECK(frames < 100000);
}
