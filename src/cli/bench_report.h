// What `vkmorph bench` prints and writes: a table on the terminal, CSV (one line per row) and JSON (everything).
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli/bench_run.h"
#include "cli/bench_volume.h"
#include "cli/startup_probe.h"
#include "cli/stream_probe.h"

namespace vkmorph::bench {

struct BenchReport {
    std::string device;                  // the device's name
    std::string driver;
    std::string lavapipeThreads;         // LP_NUM_THREADS as set, or "default"
    std::uint32_t encoderThreads = 1;
    std::optional<StreamResult> stream;  // measured in the same run
    std::optional<StartupResult> startup;
    std::vector<BenchRow> rows;
    std::vector<VolumeRow> volumeRows; // --grids: the model pair as a volume at each grid
};

// A number with `decimals` digits after the point, as the table and the CSV write them.
std::string number(double value, int decimals = 4);

// The CSV columns (see README: Performance): one header line, then one line per row.
std::string csvHeader();
std::string csvLine(const BenchReport& report, const BenchRow& row);
std::string toJson(const BenchReport& report);

// A fixed-width table of the rows, then the STREAM and startup figures.
void printRow(std::FILE* out, const BenchReport& report, const BenchRow& row, bool header);
void printSummary(std::FILE* out, const BenchReport& report);
// The morph pass against the reference morph (rows of mode "morph-ref") at each vertex count that has both.
void printReferenceSummary(std::FILE* out, const BenchReport& report);
// Under a row: its load stages (model files) and set-up stages, each with its time, host clock.
void printStages(std::FILE* out, const BenchRow& row);

} // namespace vkmorph::bench
