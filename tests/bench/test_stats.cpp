#include <catch2/catch.hpp>

#include "cli/bench_report.h"
#include "cli/stats.h"

using namespace vkmorph;
using namespace vkmorph::bench;

TEST_CASE("medians and percentiles of timings", "[bench]") {
    Spread s = summarize({5, 1, 4, 2, 3});
    CHECK(s.median == 3);
    CHECK(s.p10 == Approx(1.4));
    CHECK(s.p90 == Approx(4.6));
    CHECK(s.samples == 5);
    CHECK(summarize({2, 4}).median == 3);
    CHECK(summarize({7}).p90 == 7);
    CHECK(summarize({}).samples == 0);
}

TEST_CASE("a benchmark row's CSV line has every column of the header", "[bench]") {
    BenchReport report;
    report.device = "llvmpipe, test";
    report.stream = StreamResult{.gigabytesPerSecond = 10, .threads = 2, .elements = 1, .trials = 3};
    BenchRow row;
    row.model = "generated";
    row.vertices = 1000000;
    row.triangles = 2000000;
    row.mode = "surface";
    row.morph.median = 10;   // 1M vertices in 10 ms: 100 M/s, 72 bytes each: 7.2 GB/s, 72 % of 10 GB/s
    row.cull.median = 4;
    row.raster.median = 16;
    row.readback.median = 1;
    row.trianglesKept = 250000;
    row.encode.median = 8;
    row.pipelinedMs = 40;
    row.bytesPerVertex = 72;
    row.buildMs = 1234.5;    // the correspondence, built on the host
    auto columns = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
    std::string header = csvHeader(), line = csvLine(report, row);
    CHECK(columns(header) == columns(line));
    CHECK(line.rfind("llvmpipe; test,generated,1000000,2000000,", 0) == 0); // the comma in the name is replaced
    CHECK(row.frameMs() == 31);
    CHECK(row.morphVerticesPerSecond() == Approx(1e8));
    CHECK(row.morphGigabytesPerSecond() == Approx(7.2));
    CHECK(line.find(",72.00,4.0000,") != std::string::npos); // % of STREAM, then the cull pass's columns
    CHECK(line.find(",250000,") != std::string::npos); // triangles kept, then load and set-up
    CHECK(line.substr(line.size() - 15) == ",0.0000,1234.5\n"); // no first frame measured: 0 ms; then the build
    CHECK(row.slowestStageMs(1) == 31);
    CHECK(row.slowestStageMs(0) == 31);
}

TEST_CASE("a benchmark row's load and set-up stages go into the CSV as totals and into the JSON stage by stage",
          "[bench]") {
    BenchReport report;
    report.device = "llvmpipe";
    BenchRow row;
    row.model = "a.obj->b.obj";
    row.load = {{"a.obj: read", 2}, {"a.obj: parse (fast reader)", 3}};
    row.setup = {{"vertex-cache order", 1.5}};
    row.firstFrameMs = 7;
    const std::string line = csvLine(report, row);
    CHECK(line.find(",5.0000,1.5000,7.0000,0.0\n") != std::string::npos); // then no build: 0 ms
    CHECK(csvHeader().find(",triangles_kept,load_ms,setup_ms,first_frame_ms") != std::string::npos);
    report.rows.push_back(row);
    const std::string json = toJson(report);
    CHECK(json.find("\"a.obj: parse (fast reader)\"") != std::string::npos);
    CHECK(json.find("\"setup_stages\"") != std::string::npos);
    CHECK(json.find("\"first_frame_ms\": 7.0") != std::string::npos);
    // Generated meshes load nothing: an empty field.
    row.load.clear();
    const std::string generated = csvLine(report, row);
    CHECK(generated.find(",,1.5000,7.0000,") != std::string::npos);
}

TEST_CASE("the STREAM probe measures a plausible bandwidth", "[bench]") {
    StreamResult r = measureStream(1, std::size_t(1) << 20, 3);
    CHECK(r.gigabytesPerSecond > 0.1);
    CHECK(r.gigabytesPerSecond < 10000);
    CHECK(r.threads == 1);
}
