// `vkmorph bench`: every row measured and written as CSV and JSON; bad options refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/validated_context.h"

using namespace vkmorph;
namespace fs = std::filesystem;
using test::CliResult;
using test::readText;
using test::runCli;

TEST_CASE("vkmorph bench measures every count and mode into CSV and JSON", "[cli][gpu][bench]") {
    fs::path dir = test::testOutputDir("cli-bench");
    CliResult r = runCli("bench --counts 8,2210 --modes surface,wire+points -s 64x48 --frames 2 --seconds 0 "
                         "--no-startup --csv b.csv --json b.json",
                         dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Catch::Contains("STREAM add:"));
    CHECK_THAT(r.output, Catch::Contains("wire+points"));

    std::istringstream csv(readText(dir / "b.csv"));
    std::string header, line;
    std::getline(csv, header);
    auto columns = [](const std::string& text) { return std::count(text.begin(), text.end(), ',') + 1; };
    std::vector<std::string> rows;
    while (std::getline(csv, line)) rows.push_back(line);
    // Each count's rows, then its reference morph (measured once after every frame of them).
    REQUIRE(rows.size() == 6);
    for (const std::string& row : rows) CHECK(columns(row) == columns(header));
    CHECK(rows[0].find(",generated,8,12,0,surface,64,48,") != std::string::npos);
    CHECK(rows[2].find(",generated,8,0,0,morph-ref,64,48,4,") != std::string::npos);
    CHECK(rows[4].find(",generated,2210,4416,6624,wire+points,64,48,") != std::string::npos);
    CHECK(rows[5].find(",generated,2210,0,0,morph-ref,64,48,4,") != std::string::npos);
    CHECK_THAT(r.output, Catch::Contains("morph pass at 2210 vertices:") && Catch::Contains("% of morph-ref"));

    nlohmann::json json = nlohmann::json::parse(readText(dir / "b.json"));
    REQUIRE(json["rows"].size() == 6);
    CHECK(json["stream"]["gb_per_s"].get<double>() > 0);
    for (const auto& row : json["rows"]) {
        CHECK(row["morph"]["median_ms"].get<double>() > 0);
        if (row["mode"] == "morph-ref") continue;
        CHECK(row["raster"]["median_ms"].get<double>() > 0);
        CHECK(row["readback"]["median_ms"].get<double>() > 0);
        CHECK(row["encode"]["median_ms"].get<double>() > 0);
        CHECK(row["pipelined_ms"].get<double>() > 0);
        CHECK(row["frames"].get<int>() >= 2);
    }
}

TEST_CASE("vkmorph bench measures as many frames as --frames asks, more than it takes by time", "[cli][gpu][bench]") {
    // A row takes frames until --seconds have passed, at most 200 of them; --frames is at least, past that too.
    fs::path dir = test::testOutputDir("cli-bench-frames");
    CliResult r = runCli("bench --counts 8 --modes points -s 16x16 --frames 201 --seconds 0 --no-startup --no-stream "
                         "--csv f.csv",
                         dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(readText(dir / "f.csv"), Catch::Contains(",points,16,16,201,"));
}

TEST_CASE("vkmorph bench measures start-up cold and warm, and a model", "[cli][gpu][bench]") {
    fs::path dir = test::testOutputDir("cli-bench-startup");
    CliResult r = runCli("bench --model " VKMORPH_MODELS_DIR "/spot.obj --modes surface -s 64x48 --frames 1 "
                         "--seconds 0 --no-stream --json b.json",
                         dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    nlohmann::json json = nlohmann::json::parse(readText(dir / "b.json"));
    CHECK(json["startup"]["cold"]["median_ms"].get<double>() > 0);
    CHECK(json["startup"]["warm"]["median_ms"].get<double>() > 0);
    REQUIRE(json["rows"].size() == 1);
    CHECK(json["rows"][0]["model"] == "spot.obj");
    CHECK(json["rows"][0]["vertices"].get<int>() > 2000);
}

TEST_CASE("vkmorph bench measures a model pair as a volume at each grid", "[cli][gpu][bench][volume]") {
    fs::path dir = test::testOutputDir("cli-bench-volume");
    CliResult r = runCli("bench --model " VKMORPH_MODELS_DIR "/suzanne.obj --model-end " VKMORPH_MODELS_DIR
                         "/spot.obj --grids 16,24 -s 32x32 --frames 1 --seconds 0 --no-startup --no-stream "
                         "--csv v.csv --json v.json",
                         dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK_THAT(r.output, Catch::Contains("suzanne.obj->spot.obj"));
    nlohmann::json json = nlohmann::json::parse(readText(dir / "v.json"));
    CHECK(json["rows"].empty()); // the pair's rows are the volume rows
    REQUIRE(json["volume"].size() == 2);
    for (int n = 0; n < 2; ++n) {
        const auto& row = json["volume"][n];
        CHECK(row["grid"].get<int>() == (n == 0 ? 16 : 24));
        CHECK(row["align"] == "bounds");
        CHECK(row["build_ms"].get<double>() > 0);
        CHECK(row["volume"]["median_ms"].get<double>() > 0);
        CHECK(row["raster"]["median_ms"].get<double>() > 0);
        CHECK(row["fidelity_start"].get<double>() > 0);
        CHECK(row["middle_volume"].get<double>() > 0.3);
        CHECK(row["middle_volume"].get<double>() < 1.5);
    }
    // A finer grid makes more triangles.
    CHECK(json["volume"][1]["triangles"].get<int>() > json["volume"][0]["triangles"].get<int>());
    CHECK(json["volume"][0]["triangles"].get<int>() > 100);
    std::istringstream csv(readText(dir / "v.csv"));
    std::string header, line;
    std::getline(csv, header);
    CHECK(header.find(",grid,lattice,build_ms,") != std::string::npos);
    std::vector<std::string> rows;
    while (std::getline(csv, line)) rows.push_back(line);
    REQUIRE(rows.size() == 2);
    CHECK(rows[1].find(",suzanne.obj->spot.obj,24,") != std::string::npos);
    // The lattice the library reports, in the row: 16 along the longest axis, in whole blocks of 4, plus one.
    CHECK_THAT(json["volume"][0]["lattice"].get<std::string>(), Catch::StartsWith("17 x "));
}

TEST_CASE("vkmorph bench aligns the volume rows as asked", "[cli][gpu][bench][volume]") {
    // The principal alignment turns spot onto suzanne another way than the bounds: the blend halfway encloses
    // another volume, and the row says which alignment it measured.
    fs::path dir = test::testOutputDir("cli-bench-align");
    double middle[2] = {0, 0};
    int n = 0;
    for (const char* align : {"bounds", "principal"}) {
        CliResult r = runCli(std::string("bench --model " VKMORPH_MODELS_DIR "/suzanne.obj --model-end "
                                         VKMORPH_MODELS_DIR "/spot.obj --grids 16 -s 16x16 --frames 1 --seconds 0 "
                                         "--no-startup --no-stream --json a.json --align ") + align,
                             dir);
        INFO(r.output);
        REQUIRE(r.exitCode == 0);
        CHECK_THAT(r.output, Catch::Contains(std::string("aligned by ") + align));
        nlohmann::json json = nlohmann::json::parse(readText(dir / "a.json"));
        REQUIRE(json["volume"].size() == 1);
        CHECK(json["volume"][0]["align"] == align);
        middle[n++] = json["volume"][0]["middle_volume"].get<double>();
    }
    CHECK(middle[0] != middle[1]);
}

TEST_CASE("vkmorph bench refuses bad options", "[cli][bench]") {
    fs::path dir = test::testOutputDir("cli-bench-errors");
    for (const char* args : {"--counts 0", "--counts ten", "--counts 5G", "--modes nothing", "--size 0x0",
                             "--frames 0", "--model-end x.obj", "--model missing.obj",
                             "--model " VKMORPH_MODELS_DIR "/spot.obj --grids 64",
                             "--model " VKMORPH_MODELS_DIR "/spot.obj --model-end " VKMORPH_MODELS_DIR
                             "/spot.obj --grids 8",
                             "--model " VKMORPH_MODELS_DIR "/spot.obj --model-end " VKMORPH_MODELS_DIR
                             "/spot.obj --align principal",
                             "--model " VKMORPH_MODELS_DIR "/spot.obj --model-end " VKMORPH_MODELS_DIR
                             "/spot.obj --grids 16 --align sideways"}) {
        CliResult r = runCli(std::string("bench --no-startup --no-stream ") + args, dir);
        INFO(args << "\n" << r.output);
        CHECK(r.exitCode == 2);
        CHECK_THAT(r.output, Catch::Contains("error"));
    }
}
