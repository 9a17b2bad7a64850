// From keyframe meshes and the morph options to the segments a renderer draws: alignment, the correspondence of
// each segment, per-vertex timing and the normal mode. Used by `render`, `export` and the library API.
#pragma once

#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "morph/easing.h"
#include "morph/morph_setup.h"
#include "render/morph_renderer.h"

namespace vkmorph {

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
