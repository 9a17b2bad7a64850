// `vkmorph batch`: many jobs in one process, each failing or succeeding on its own.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "support/cli_runner.h"
#include "support/validated_context.h"

using namespace vkmorph;
namespace fs = std::filesystem;
using test::CliResult;
using test::readText;
using test::runCli;

TEST_CASE("a batch renders every good job, reports each bad one with its line, and goes on", "[cli][gpu][batch]") {
    fs::path dir = test::testOutputDir("cli-batch");
    {
        std::ofstream jobs(dir / "jobs.jsonl");
        jobs << R"({"frames": 2, "size": "40x30", "out": "a", "mode": "wire"})" << "\n"
             << "\n" // blank lines are skipped
             << R"({"frames": "two"})" << "\n"
             << R"({"frames": 2, "size": "40x30", "out": "b", "meshes": ["missing.obj", "missing.obj"]})" << "\n"
             << R"({"frames": 3, "size": "40x30", "out": "c", "shading": "phong"})" << "\n";
    }
    CliResult r = runCli("batch jobs.jsonl", dir);
    INFO(r.output);
    CHECK(r.exitCode == 1); // some jobs failed
    CHECK_THAT(r.output, Catch::Contains("jobs.jsonl:3") && Catch::Contains("'frames' must be"));
    CHECK_THAT(r.output, Catch::Contains("jobs.jsonl:4") && Catch::Contains("missing.obj"));
    CHECK_THAT(r.output, Catch::Contains("4 jobs, 2 failed"));
    CHECK(fs::exists(dir / "a/frame_0001.png"));
    CHECK(fs::exists(dir / "c/frame_0002.png"));
    CHECK_FALSE(fs::exists(dir / "b"));

    // A job renders the same bytes in a batch as on its own.
    {
        std::ofstream job(dir / "c.json");
        job << R"({"frames": 3, "size": "40x30", "out": "c-alone", "shading": "phong"})";
    }
    REQUIRE(runCli("render --job c.json -q", dir).exitCode == 0);
    for (const char* frame : {"frame_0000.png", "frame_0002.png"})
        CHECK(readText(dir / "c" / frame) == readText(dir / "c-alone" / frame));

    {
        std::ofstream good(dir / "good.jsonl");
        good << R"({"frames": 1, "size": "16x16", "out": "g"})" << "\n";
    }
    CHECK(runCli("batch good.jsonl -q", dir).exitCode == 0);
    CHECK(runCli("batch nowhere.jsonl", dir).exitCode == 2);
}
