// `vkmorph bench --grids`: a model pair's volumetric morph at each grid size: how long the fields take to build,
// what the device's blend and surface nets cost per frame, how many triangles they make, how close the fields'
// surface is to the ends and how much the blend shrinks halfway.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/bench_run.h"
#include "cli/stats.h"

namespace vkmorph::bench {

struct VolumeRow {
    std::string model;        // "start.obj->end.obj"
    std::uint32_t grid = 0;   // samples along the longest axis (MorphSettings::grid)
    std::string align;        // how the end was aligned onto the start: bounds, principal, ...
    std::string lattice;      // "nx x ny x nz", the correspondence report's volume grid
    double buildMs = 0;       // host: the whole morph build (alignment, winding numbers, both fields)
    std::uint32_t frames = 0; // measured frames
    Spread volume, raster;    // ms, GPU timestamps: blend + surface nets, and the raster pass of what they made
    std::size_t triangles = 0; // made at t = 1/2
    double fidelityStart = 0, fidelityEnd = 0; // the fields' surface at t = 0 and 1 against the inputs (fractions)
    double middleVolume = 0;  // volume enclosed at t = 1/2 over the ends' mean
};

// Builds start -> end as a volume on `grid`, the end aligned by `align`, and renders its surface in between the
// ends, measured.
VolumeRow measureVolumeRow(Engine& engine, const std::string& model, const Mesh& start, const Mesh& end,
                           std::uint32_t grid, Alignment align, const BenchOptions& options);

std::string volumeCsvHeader();
std::string volumeCsvLine(const std::string& device, const VolumeRow& row);
void printVolumeRow(std::FILE* out, const VolumeRow& row, bool header);

} // namespace vkmorph::bench
