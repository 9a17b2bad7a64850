// What a scene file (glTF) holds besides the one mesh vkmorph makes of it: its meshes, morph targets and
// animations of their weights.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace vkmorph {

// A morph target of the whole mesh: deltas per vertex of MeshData (zero for vertices of other glTF meshes).
struct MorphTarget {
    std::string name;                    // extras.targetNames, else "target K"
    std::vector<glm::vec3> positions;    // deltas, one per vertex
    std::vector<glm::vec3> normals;      // deltas, one per vertex, or empty
};

enum class Interpolation { Linear, Step, CubicSpline };

// The weights animation of the morphed node: one sampler over the targets.
struct WeightsAnimation {
    std::string name;
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times;            // keyframe times in seconds, non-decreasing
    // targets values per keyframe; for CUBICSPLINE in-tangents, values, out-tangents per keyframe (3 x targets).
    std::vector<float> values;
    std::size_t channels = 0;            // channels of the file's animation (all kinds)
    double duration() const { return times.empty() ? 0.0 : times.back(); }
};

struct SceneMeshSummary {
    std::string name;
    std::size_t instances = 0, primitives = 0, targets = 0;
    std::vector<std::string> targetNames;
};

struct SceneContents {
    std::vector<SceneMeshSummary> meshes;
    std::vector<MorphTarget> targets;    // of the one morphed mesh instance (the first with targets)
    std::vector<float> weights;          // its default weights: the node's, else the mesh's, else zeros
    std::vector<WeightsAnimation> animations; // every animation of the file; empty `times` where it moves no weights
};

// The weights of `animation` at `seconds` (clamped to its keyframes), as the glTF specification defines its
// interpolation; `targetCount` weights.
std::vector<float> sampleWeights(const WeightsAnimation& animation, std::size_t targetCount, double seconds);

} // namespace vkmorph
