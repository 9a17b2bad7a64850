// Every job file the fuzzer (tools/fuzz/fuzz_job.cpp) found a bug with, kept in tests/data/fuzz-regressions/job/
// (README.md there says what each one did). Through the CLI: a job file is either refused with exit code 2 and an
// error naming it, or read and printed (--print-job) as a job that reads back to the same bytes; anything else
// (exit code 1 for an exception that is not a vkmorph::Error, a crash, a sanitizer report, a printed job that does
// not read back) is the bug coming back.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "support/cli_runner.h"
#include "support/validated_context.h"

namespace fs = std::filesystem;
namespace test = vkmorph::test;
using Catch::Matchers::Contains;

TEST_CASE("job files the fuzzer found bugs with are read or refused cleanly", "[cli][job][fuzz]") {
    const fs::path dir = test::testOutputDir("fuzz-regressions-job");
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(test::testData("fuzz-regressions/job"))) {
        if (entry.path().extension() != ".json") continue;
        ++files;
        const std::string path = entry.path().string();
        const test::CliResult r = test::runCli("render --job '" + path + "' --print-job", dir);
        INFO(path << "\n" << r.output);
        CHECK((r.exitCode == 0 || r.exitCode == 2));
        if (r.exitCode == 2) CHECK_THAT(r.output, Contains("vkmorph: error: " + path + ":"));
        if (r.exitCode != 0) continue;
        CHECK_THAT(r.output, Contains("\"meshes\""));
        {
            std::ofstream(dir / "printed.json", std::ios::binary) << r.output;
        }
        const test::CliResult again = test::runCli("render --job printed.json --print-job", dir);
        INFO("printed:\n" << again.output);
        CHECK(again.exitCode == 0);
        CHECK(again.output == r.output);
    }
    CHECK(files > 0);
}
