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

// A job that once crashed the process (a value nested 70,000 deep) fails alone; the jobs after it run.
TEST_CASE("a batch job's failure stays that job's", "[cli][gpu][batch][hostile]") {
    fs::path dir = test::testOutputDir("cli-batch-own-failure");
    {
        std::ofstream jobs(dir / "jobs.jsonl");
        jobs << R"({"frames": 1, "size": "16x16", "out": "a"})" << "\n"
             << "{\"frames\": " << std::string(70000, '[') << std::string(70000, ']') << "}\n"
             << "{\"frames\": 1, \"size\": \"16x16\", \"out\": \"b\", \"device\": \"nowhere\"}\n"
             << "{\"frames\": 1, \"size\": \"16x16\", \"out\": \"c\"}\n"
             << "{\"frames\": 1,\n";
    }
    CliResult r = runCli("batch jobs.jsonl", dir);
    INFO(r.output);
    CHECK(r.exitCode == 1);
    CHECK_THAT(r.output, Catch::Contains("jobs.jsonl:2: job failed (exit 2): jobs.jsonl:2:43: values nested more than 32"));
    CHECK_THAT(r.output, Catch::Contains("jobs.jsonl:3: job failed (exit 2): 'device' is the batch's"));
    CHECK_THAT(r.output, Catch::Contains("jobs.jsonl:5: job failed (exit 2): jobs.jsonl:5:14: not valid JSON"));
    CHECK_THAT(r.output, Catch::Contains("5 jobs, 3 failed"));
    CHECK(fs::exists(dir / "a/frame_0000.png"));
    CHECK_FALSE(fs::exists(dir / "b"));
    CHECK(fs::exists(dir / "c/frame_0000.png"));
}

TEST_CASE("a batch reads stdin, and paths in it are relative to the batch file", "[cli][gpu][batch]") {
    fs::path dir = test::testOutputDir("cli-batch-paths");
    fs::create_directories(dir / "jobs");
    std::ofstream(dir / "jobs/jobs.jsonl") << R"({"frames": 1, "size": "16x16", "out": "a"})" << "\n";
    CHECK(runCli("batch -q jobs/jobs.jsonl", dir).exitCode == 0);
    CHECK(fs::exists(dir / "jobs/a/frame_0000.png"));
    CHECK(test::runScript("\"$VKMORPH\" batch -q - < jobs/jobs.jsonl", dir).exitCode == 0);
    CHECK(fs::exists(dir / "a/frame_0000.png")); // stdin: relative to the working directory
    // A directory, and a file of no jobs, are errors.
    CliResult r = runCli("batch jobs", dir);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Catch::Contains("jobs: is a directory, not a batch file"));
    std::ofstream(dir / "empty.jsonl") << "\n\n";
    r = runCli("batch empty.jsonl", dir);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Catch::Contains("empty.jsonl: no jobs"));
}

// SIGINT during the first job: it stops between frames, and the jobs after it never start.
TEST_CASE("SIGINT stops a batch", "[cli][gpu][batch][signals]") {
    fs::path dir = test::testOutputDir("cli-batch-sigint");
    {
        std::ofstream jobs(dir / "jobs.jsonl");
        jobs << R"({"frames": 100000, "size": "16x16", "out": "a"})" << "\n"
             << R"({"frames": 1, "size": "16x16", "out": "b"})" << "\n"
             << R"({"frames": 1, "size": "16x16", "out": "c"})" << "\n";
    }
    CliResult r = test::runScript("timeout 120 \"$VKMORPH\" batch -q jobs.jsonl &\n"
                                  "pid=$!\n"
                                  "for i in $(seq 300); do [ -e a/frame_0001.png ] && break; sleep 0.1; done\n"
                                  "kill -INT $pid\n"
                                  "wait $pid; echo \"exit $?\"",
                                  dir);
    INFO(r.output);
    CHECK_THAT(r.output, Catch::Contains("exit 1"));
    CHECK_THAT(r.output, Catch::Contains("interrupted by signal 2"));
    CHECK_THAT(r.output, Catch::Contains("no further job started"));
    CHECK(fs::exists(dir / "a/frame_0001.png"));
    CHECK_FALSE(fs::exists(dir / "a/frame_99999.png"));
    CHECK_FALSE(fs::exists(dir / "b"));
    CHECK_FALSE(fs::exists(dir / "c"));
}
