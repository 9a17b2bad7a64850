// From keyframe meshes and the morph options to the segments a renderer draws: alignment, the correspondence of
// each segment, per-vertex timing and the normal mode. Used by `render`, `export` and the library API.
#pragma once

#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "morph/easing.h"
#include "render/morph_renderer.h"

namespace vkmorph {

// The options that shape the morph itself (not how it looks); names as on the command line.
struct MorphSetup {
    std::string align = "bounds";          // none, center, bounds
    std::string correspondence = "auto";   // auto, two-way, project, index
    std::string normals = "auto";          // auto, recompute, lerp
    std::string sweep = "none";            // none, x, y, z, -x, -y, -z
    float sweepSoftness = 0.3f;
    std::string weightMap;                 // a file of per-vertex values, or empty
    std::string easing = "linear";
    bool loop = false;
};

struct PreparedMorph {
    std::vector<Mesh> keyframes;       // aligned
    std::vector<MorphSegment> segments;
    std::vector<std::string> methods;  // per segment: how its correspondence was made
    Easing easing = Easing::Linear;
};

// Validates the setup and builds the segments of the morph through `keyframes` (at least two). Throws a Usage
// Error for a bad option and an Input Error for meshes that cannot be morphed; no GPU work.
PreparedMorph buildMorph(std::vector<Mesh> keyframes, const MorphSetup& setup);

// Reads a weight map: one number in 0..1 per vertex, separated by white space; `#` starts a comment.
std::vector<float> readWeightMap(const std::string& path, std::size_t vertexCount);

} // namespace vkmorph
