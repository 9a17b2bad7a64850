// One segment of a morph, as the renderer draws it: a mesh in two (or more) shapes, with per-vertex timing. CPU
// data only; render/morph_pass.h uploads and blends it.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "correspond/volume_field.h"
#include "mesh/mesh.h"

namespace vkmorph {

struct MorphPassOptions {
    // Per-vertex timing (see MorphParams in shaders/shared.h): phase[v] in [0, 1] is where vertex v starts along
    // the morph, `softness` (> 0) how long it takes. Empty: every vertex follows the morph at once.
    std::vector<float> phase;
    float softness = 0.25f;
    // Recompute smooth, area-weighted normals from the blended positions (right for meshes whose normals are
    // themselves computed from the triangles); otherwise the shapes' normals are blended and normalised.
    bool recomputeNormals = false;
};

struct MorphSegment {
    MeshData start;              // its triangles, edges and points are drawn throughout the segment
    MeshData end;                // same vertex count
    std::uint32_t startKey = 0;  // keyframe indices, for RenderSettings::models
    std::uint32_t endKey = 1;
    MorphPassOptions options;    // per-vertex timing, normal recomputation
    // Blend-shape targets beyond `end` (same vertex count): the segment's shapes are start, end, these.
    std::vector<MeshData> moreShapes;
    // A volumetric morph: start and end are the two meshes as they are (each its own topology), drawn at t = 0
    // and t = 1; between them the surface of the blended fields.
    std::shared_ptr<const VolumeField> volume;
};

} // namespace vkmorph
