// One row of `vkmorph bench`: a morph rendered in one mode, measured per stage. The device stages (morph, cull,
// raster, readback copy) come from GPU timestamps, each in its own submission; PNG encoding and whole frames
// from host clocks; then the same frames through the pipelined path into PNG files, for the steady-state rate.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cli/stats.h"
#include "vkmorph/vkmorph.hpp"

namespace vkmorph::bench {

struct BenchRow;

struct BenchOptions {
    std::uint32_t width = 512;
    std::uint32_t height = 512;
    std::uint32_t minFrames = 5;     // measured frames per row at least ...
    std::uint32_t maxFrames = 200;   // ... and at most, taking frames until `seconds` have passed
    double seconds = 1.0;
    float vertexSize = 5.0f;          // marker size in pixels (RenderSettings::vertexSize)
    std::uint32_t encoderThreads = 1; // PNG encoder threads of the pipelined path
    std::filesystem::path scratch;    // where the pipelined path writes its PNG files (emptied after each row)
    RasterSettings raster;            // how the device does the work
    // Called after each measured frame of a row (the reference morph is measured there, so that it and the rows
    // see the same machine); may be empty.
    std::function<void(const BenchRow&)> afterFrame;
};

struct BenchRow {
    std::string model;               // "generated" or the OBJ file name
    std::size_t vertices = 0, triangles = 0, edges = 0;
    std::string mode;                // "surface", "wire", "wire+points", ...
    std::uint32_t width = 0, height = 0, frames = 0;
    Spread morph, cull, raster, readback; // ms, GPU timestamps (cull: 0 without a cull pass)
    std::size_t trianglesKept = 0;   // surface triangles drawn in the last frame: what the cull pass kept, or all
    bool culled = false;             // the row's surface went through the cull pass
    Spread encode;                   // ms, host: one frame to PNG in memory
    Spread serial;                   // ms, host: one whole frame, one submission, waited for and read
    double pipelinedMs = 0;          // ms per frame, host: frames in flight into PNG files, in steady state
    double bytesPerVertex = 0;       // what the morph pass reads and writes per vertex
    double buildMs = 0;              // ms, host: building the morph's correspondence (its first segment's; 0 when
                                     // nothing is built, as for the generated morph)
    // Loading and set-up, host clock: each stage of loading the model files (empty for the generated meshes; the
    // file name before each stage), of setting up the renderer, and the first frame after it.
    std::vector<StageTime> load, setup;
    double firstFrameMs = 0;

    static double totalMs(const std::vector<StageTime>& stages) {
        double ms = 0;
        for (const StageTime& s : stages) ms += s.ms;
        return ms;
    }

    double frameMs() const { return morph.median + cull.median + raster.median + readback.median; }
    // The stage that bounds the pipelined rate: the device's work (its stages run one after another on one
    // queue) or the encoders' (encode time shared by the encoder threads).
    double slowestStageMs(std::uint32_t encoderThreads) const;
    double morphVerticesPerSecond() const { return morph.median > 0 ? double(vertices) / morph.median * 1e3 : 0; }
    // The mesh's triangles through the cull pass and the raster pass together.
    double rasterTrianglesPerSecond() const {
        double ms = cull.median + raster.median;
        return ms > 0 ? double(triangles) / ms * 1e3 : 0;
    }
    double morphGigabytesPerSecond() const { return morphVerticesPerSecond() * bytesPerVertex / 1e9; }
};

// Renders `morph` (its first segment's shared mesh giving the counts; `edges` of it drawn in the wire modes) in
// `modes` and measures it.
BenchRow measureRow(Engine& engine, const std::string& model, Morph morph, std::size_t edges, const RenderModes& modes,
                    const BenchOptions& options);

// The reference morph's timings (ReferenceMorph::measure) at `vertices`, as a row of mode "morph-ref" that has
// only the morph stage.
BenchRow referenceRow(const std::string& model, std::size_t vertices, std::vector<double> ms,
                      const BenchOptions& options);

} // namespace vkmorph::bench
