// From a job's meshes and morph options to the segments the renderer (or the exporter) draws: loading, alignment,
// correspondence per segment, per-vertex timing and the normal mode. Shared by `render`, `export` and `info`.
#pragma once

#include <string>
#include <vector>

#include "cli/render_job.h"
#include "morph/easing.h"
#include "render/morph_renderer.h"

namespace vkmorph::cli {

struct PreparedMorph {
    std::vector<Mesh> keyframes;       // as loaded (the demo's two shapes when the job names no meshes), aligned
    std::vector<MorphSegment> segments;
    std::vector<std::string> methods;  // per segment: how its correspondence was made
    Easing easing = Easing::Linear;
};

// Loads and validates everything; throws a Usage or Input Error before any GPU work. Warnings go to `warnings`.
PreparedMorph prepareMorph(const RenderJob& job, std::vector<std::string>* warnings = nullptr);

// Reads a weight map: one number in 0..1 per vertex, separated by white space; `#` starts a comment.
std::vector<float> readWeightMap(const std::string& path, std::size_t vertexCount);

} // namespace vkmorph::cli
