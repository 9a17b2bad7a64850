#include "cli/bench_volume.h"

#include <algorithm>
#include <chrono>

#include "cli/bench_report.h"
#include "cli/option_values.h"

namespace vkmorph::bench {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// "nx x ny x nz": the volume's grid, as the report gives it.
std::string latticeOf(const CorrespondenceReport& report) {
    return std::to_string(report.volumeGridX) + " x " + std::to_string(report.volumeGridY) + " x " +
           std::to_string(report.volumeGridZ);
}

} // namespace

VolumeRow measureVolumeRow(Engine& engine, const std::string& model, const Mesh& start, const Mesh& end,
                           std::uint32_t grid, Alignment align, const BenchOptions& options) {
    VolumeRow row;
    row.model = model;
    row.grid = grid;
    row.align = kAlignmentNames.at(std::size_t(align));
    Clock::time_point begin = Clock::now();
    Morph morph({start, end}, {.align = align, .correspondence = CorrespondenceMethod::Volume, .grid = grid});
    row.buildMs = msSince(begin);
    row.lattice = latticeOf(morph.report(0));
    Fidelity fidelity = morph.fidelity(0);
    row.fidelityStart = fidelity.start;
    row.fidelityEnd = fidelity.end;
    row.middleVolume = fidelity.middleVolume;

    RenderSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    settings.raster = options.raster;
    Renderer renderer(engine, std::move(morph), settings);
    RgbaImage frame;
    renderer.render(0.5, frame); // warm-up: first-use compilation, caches
    row.triangles = renderer.renderMeasured(0.5, frame).triangles;
    std::vector<double> volume, raster;
    Clock::time_point first = Clock::now();
    // Frames strictly between the ends (the ends draw the inputs), at least minFrames, then until `seconds`.
    while (row.frames < options.maxFrames &&
           (row.frames < options.minFrames || msSince(first) < options.seconds * 1e3)) {
        FrameTimings timings = renderer.renderMeasured(((row.frames % 16) + 0.5) / 16.0, frame);
        volume.push_back(timings.morphMs);
        raster.push_back(timings.rasterMs);
        ++row.frames;
    }
    row.volume = summarize(volume);
    row.raster = summarize(raster);
    return row;
}

std::string volumeCsvHeader() {
    return "device,model,grid,lattice,build_ms,frames,volume_ms,volume_p10,volume_p90,raster_ms,raster_p10,"
           "raster_p90,triangles,fidelity_start_pct,fidelity_end_pct,middle_volume_pct,align\n";
}

std::string volumeCsvLine(const std::string& device, const VolumeRow& row) {
    std::string name = device;
    std::replace(name.begin(), name.end(), ',', ';');
    std::string line = name + "," + row.model + "," + std::to_string(row.grid) + "," + row.lattice + "," +
                       number(row.buildMs, 1) + "," + std::to_string(row.frames);
    for (const Spread* s : {&row.volume, &row.raster})
        line += "," + number(s->median, 4) + "," + number(s->p10, 4) + "," + number(s->p90, 4);
    line += "," + std::to_string(row.triangles) + "," + number(100.0 * row.fidelityStart, 3) + "," +
            number(100.0 * row.fidelityEnd, 3) + "," + number(100.0 * row.middleVolume, 2) + "," + row.align;
    return line + "\n";
}

void printVolumeRow(std::FILE* out, const VolumeRow& row, bool header) {
    if (header) {
        std::fprintf(out, "volume rows: build = the morph's fields on the host; volume = blend + surface nets per "
                          "frame on the device (GPU timestamps, medians); tri 1/2 = triangles made at t = 0.5; "
                          "t=0, t=1 = the fields' surface against the inputs (%% of the diagonal); vol 1/2 = volume "
                          "enclosed at t = 0.5 over the ends' mean; the end aligned by %s\n",
                     row.align.c_str());
        std::fprintf(out, "%-24s %5s %-15s %10s %10s %9s %9s %8s %8s %7s\n", "volume pair", "grid", "lattice",
                     "build ms", "volume ms", "raster ms", "tri 1/2", "t=0 %", "t=1 %", "vol 1/2");
    }
    std::string model = row.model.size() > 24 ? row.model.substr(0, 23) + "~" : row.model;
    std::fprintf(out, "%-24s %5u %-15s %10.0f %10.3f %9.3f %9zu %8.3f %8.3f %6.1f%%\n", model.c_str(), row.grid,
                 row.lattice.c_str(), row.buildMs, row.volume.median, row.raster.median, row.triangles,
                 100.0 * row.fidelityStart, 100.0 * row.fidelityEnd, 100.0 * row.middleVolume);
    std::fflush(out);
}

} // namespace vkmorph::bench
