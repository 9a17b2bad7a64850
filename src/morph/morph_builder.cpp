#include "morph/morph_builder.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/option_values.h"
#include "core/error.h"
#include "correspond/align.h"
#include "correspond/correspondence.h"
#include "shared.h"

namespace vkmorph {

namespace {

// Per-vertex start along the sweep axis: 0 at the lowest vertex of the segment's start shape, 1 at the highest.
std::vector<float> sweepPhase(const Mesh& start, const std::string& axis) {
    const std::vector<std::string> axes = {"x", "y", "z", "-x", "-y", "-z"};
    std::size_t index = parseChoice("sweep", axis, axes);
    float sign = index >= 3 ? -1.0f : 1.0f;
    int component = int(index % 3);
    std::vector<float> phase(start.vertexCount());
    float lo = INFINITY, hi = -INFINITY;
    for (const glm::vec3& p : start.positions) {
        lo = std::min(lo, sign * p[component]);
        hi = std::max(hi, sign * p[component]);
    }
    float range = hi > lo ? hi - lo : 1.0f;
    for (std::size_t v = 0; v < phase.size(); ++v) phase[v] = (sign * start.positions[v][component] - lo) / range;
    return phase;
}

} // namespace

std::vector<float> readWeightMap(const std::string& path, std::size_t vertexCount) {
    std::ifstream in(path);
    if (!in) throw Error(ErrorKind::Input, path + ": cannot open the weight map");
    std::vector<float> values;
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        std::string word;
        while (words >> word) {
            float value = 0.0f;
            auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
            if (ec != std::errc() || ptr != word.data() + word.size() || !(value >= 0.0f && value <= 1.0f))
                throw inputError(path, number, "'" + word + "' is not a number in 0..1");
            values.push_back(value);
        }
    }
    if (values.size() != vertexCount)
        throw inputError(path, 0, "has " + std::to_string(values.size()) + " values; the morph has " +
                                      std::to_string(vertexCount) + " vertices (one value per vertex)");
    return values;
}

PreparedMorph buildMorph(std::vector<Mesh> keyframes, const MorphSetup& job) {
    if (keyframes.size() < 2)
        throw Error(ErrorKind::Usage, "a morph takes two or more meshes (A.obj B.obj [C.obj ...])");
    PreparedMorph morph;
    auto method = parseMethod(job.correspondence);
    if (!method) parseChoice("correspondence", job.correspondence, {"auto", "sphere", "two-way", "project", "index"});
    auto alignment = parseAlignment(job.align);
    if (!alignment) parseChoice("align", job.align, {"none", "center", "bounds"});
    auto easing = parseEasing(job.easing);
    if (!easing) parseChoice("easing", job.easing, {"linear", "smoothstep", "quad-in-out", "cubic-in-out", "sine-in-out"});
    morph.easing = *easing;
    std::size_t normals = parseChoice("normals", job.normals, {"auto", "recompute", "lerp"});
    if (job.sweep != "none") sweepPhase(Mesh{}, job.sweep); // checks the axis name early
    if (!(job.sweepSoftness > 0.0f && job.sweepSoftness <= 10.0f))
        throw Error(ErrorKind::Usage, "--sweep-softness must be in (0, 10]");
    if (job.sweep != "none" && !job.weightMap.empty())
        throw Error(ErrorKind::Usage, "--sweep and --weight-map both set when each vertex morphs: choose one");

    morph.keyframes = std::move(keyframes);
    for (std::size_t k = 1; k < morph.keyframes.size(); ++k) align(morph.keyframes[0], morph.keyframes[k], *alignment);

    bool fileNormals = std::any_of(morph.keyframes.begin(), morph.keyframes.end(),
                                   [](const Mesh& m) { return m.normalsFromFile; });

    std::size_t count = morph.keyframes.size();
    std::size_t segments = job.loop ? count : count - 1;
    for (std::size_t s = 0; s < segments; ++s) {
        std::uint32_t a = std::uint32_t(s), b = std::uint32_t((s + 1) % count);
        MorphTopology topology = buildCorrespondence(morph.keyframes[a], morph.keyframes[b], *method);
        MorphSegment segment{.start = std::move(topology.start), .end = std::move(topology.end), .startKey = a,
                             .endKey = b};
        // Recomputing is right where the normals came from the triangles anyway and the segment is one mesh in two
        // shapes. A two-way correspondence lays each mesh's triangles onto the other surface, where their own
        // geometry gives poor normals; the surface's normals at the closest points (interpolated) shade right.
        bool identity = sameTopology(morph.keyframes[a], morph.keyframes[b]);
        segment.options.recomputeNormals = normals == 1 || (normals == 0 && !fileNormals && identity);
        segment.options.softness = job.sweepSoftness;
        if (job.sweep != "none") segment.options.phase = sweepPhase(segment.start, job.sweep);
        if (!job.weightMap.empty()) segment.options.phase = readWeightMap(job.weightMap, segment.start.vertexCount());
        morph.methods.push_back(topology.method);
        morph.segments.push_back(std::move(segment));
    }
    return morph;
}

} // namespace vkmorph
