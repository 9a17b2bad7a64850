// Job files: --print-job writes every option, --job reads them back, flags override the file.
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

namespace {

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

} // namespace

TEST_CASE("a printed job read back prints the same bytes and renders the same frames", "[cli][gpu][job]") {
    fs::path dir = test::testOutputDir("cli-job-roundtrip");
    std::string options = "--frames 2 --size 48x40 --mode surface+wire --shading phong --edge-style dotted "
                          "--rotate 0,30,0 --model-scale 1:1,1.5,1 --projection perspective --orbit 40 "
                          "--background '#102030' --light 1,2,3 --no-vertex-colors --raster compute";
    CliResult printed = runCli("render " + options + " --out from-flags --print-job", dir);
    INFO(printed.output);
    REQUIRE(printed.exitCode == 0);
    CHECK_FALSE(fs::exists(dir / "from-flags")); // printing a job renders nothing
    CHECK_THAT(printed.output, Catch::Contains("\"mode\": \"surface+wire\"") && Catch::Contains("\"orbit\": 40") &&
                                     Catch::Contains("\"raster\": \"compute\""));
    writeText(dir / "job.json", printed.output);

    CliResult again = runCli("render --job job.json --print-job", dir);
    CHECK(again.exitCode == 0);
    CHECK(again.output == printed.output);

    REQUIRE(runCli("render " + options + " --out from-flags -q", dir).exitCode == 0);
    REQUIRE(runCli("render --job job.json --out from-job -q", dir).exitCode == 0);
    for (const char* frame : {"frame_0000.png", "frame_0001.png"}) {
        INFO(frame);
        std::string a = readText(dir / "from-flags" / frame), b = readText(dir / "from-job" / frame);
        CHECK(!a.empty());
        CHECK(a == b);
    }
}

TEST_CASE("options given on the command line override the job file", "[cli][job]") {
    fs::path dir = test::testOutputDir("cli-job-override");
    writeText(dir / "job.json", R"({"frames": 7, "mode": "wire", "size": "20x10"})");
    CliResult r = runCli("render --job job.json --frames 3 --print-job", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Catch::Contains("\"frames\": 3") && Catch::Contains("\"mode\": \"wire\"") &&
                             Catch::Contains("\"size\": \"20x10\""));
}

TEST_CASE("the volume's grid in job files: auto or a number, printed as given", "[cli][job]") {
    fs::path dir = test::testOutputDir("cli-job-grid");
    CliResult automatic = runCli("render --print-job", dir);
    CHECK_THAT(automatic.output, Catch::Contains("\"grid\": \"auto\""));
    CliResult given = runCli("render --grid 192 --print-job", dir);
    CHECK_THAT(given.output, Catch::Contains("\"grid\": 192,"));
    writeText(dir / "job.json", R"({"grid": 256})");
    CHECK_THAT(runCli("render --job job.json --print-job", dir).output, Catch::Contains("\"grid\": 256,"));
    writeText(dir / "job.json", R"({"grid": "auto"})");
    CHECK_THAT(runCli("render --job job.json --grid 64 --print-job", dir).output, Catch::Contains("\"grid\": 64,"));
    CHECK_THAT(runCli("render --job job.json --print-job", dir).output, Catch::Contains("\"grid\": \"auto\""));
}

TEST_CASE("bad job files are input errors naming the file and the key", "[cli][job]") {
    fs::path dir = test::testOutputDir("cli-job-errors");
    struct Case {
        const char* json;
        const char* message;
    };
    const Case cases[] = {
        {R"({"frames": "many"})", "'frames' must be a whole number"},
        {R"({"frames": -3})", "'frames' must be a whole number"},
        {R"({"fram": 3})", "unknown key 'fram'"},
        {R"({"rotate": "0,30,0"})", "'rotate' must be a list of numbers"},
        {R"({"vertex-colors": 1})", "'vertex-colors' must be true or false"},
        {"{\"frames\": 3,\n  \"mode\": wire}", "bad.json:2:"},
        {R"([1, 2])", "one JSON object"},
        {R"({"mode": "surface+wires"})", "unknown mode 'wires'"},
        {R"({"grid": "fine"})", "bad.json: 'grid' must be auto or a whole number of samples in 16..512"},
        {R"({"grid": 8})", "'grid' must be auto or a whole number of samples in 16..512, not 8"},
        {R"({"grid": 192.5})", "'grid' must be auto"},
        {R"({"grid": -128})", "'grid' must be auto"},
    };
    for (const Case& c : cases) {
        writeText(dir / "bad.json", c.json);
        CliResult r = runCli("render --job bad.json --out never-written", dir);
        INFO(c.json << "\n" << r.output);
        CHECK(r.exitCode == 2);
        CHECK_THAT(r.output, Catch::Contains(c.message));
        CHECK_FALSE(fs::exists(dir / "never-written"));
    }
    CliResult missing = runCli("render --job nowhere.json", dir);
    CHECK(missing.exitCode == 2);
    CHECK_THAT(missing.output, Catch::Contains("nowhere.json"));
}

TEST_CASE("bad style options are usage errors naming the option", "[cli]") {
    fs::path dir = test::testOutputDir("cli-style-errors");
    const std::pair<const char*, const char*> cases[] = {
        {"--shading toon", "--shading toon"},
        {"--color '#12345'", "--color"},
        {"--edge-style dashed", "--edge-style"},
        {"--raster gpu", "--raster"},
        {"--vertex-shape star", "--vertex-shape"},
        {"--msaa 3", "--msaa: 3 samples per pixel"},
        {"--projection fisheye", "--projection"},
        {"--model-rotate 2:0,0,0", "mesh index 2"},
        {"--model-rotate 0:0,0", "INDEX:x,y,z"},
        {"--t 1.5", "--t"},
        {"--fov 0", "--fov"},
        {"--mode wire --edge-width 0", "--edge-width"},
        {"--grid fine", "--grid fine: expected auto or a whole number of samples in 16..512"},
        {"--grid 0", "--grid 0: expected auto"},
        {"--grid 600", "--grid 600: expected auto"},
    };
    for (const auto& [args, message] : cases) {
        CliResult r = runCli(std::string("render ") + args + " --out never-written", dir);
        INFO(args << "\n" << r.output);
        CHECK(r.exitCode == 2);
        CHECK_THAT(r.output, Catch::Contains(message));
        CHECK_FALSE(fs::exists(dir / "never-written"));
    }
}
