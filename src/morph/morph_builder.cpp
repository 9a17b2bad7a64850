#include "morph/morph_builder.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "correspond/align.h"
#include "correspond/correspondence.h"

namespace vkmorph {

namespace {

// Per-vertex start along the sweep axis: 0 at the lowest vertex of the segment's start shape, 1 at the highest.
std::vector<float> sweepPhase(const MeshData& start, SweepAxis axis) {
    auto index = int(axis) - int(SweepAxis::X); // X Y Z -X -Y -Z
    float sign = index >= 3 ? -1.0f : 1.0f;
    int component = index % 3;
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

PreparedMorph buildMorph(std::vector<MeshData> keyframes, const MorphSettings& settings,
                         const MorphProgressFn& progress) {
    if (keyframes.size() < 2) throw settingError("keyframes", "a morph takes two or more meshes");
    if (!(settings.sweepSoftness > 0.0f && settings.sweepSoftness <= 10.0f))
        throw settingError("sweepSoftness", "must be in (0, 10]");
    if (settings.sweep != SweepAxis::None && !settings.weightMap.empty())
        throw settingError("weightMap", "a sweep and a weight map both say when each vertex morphs: choose one");
    for (std::size_t v = 0; v < settings.weightMap.size(); ++v)
        if (!(settings.weightMap[v] >= 0.0f && settings.weightMap[v] <= 1.0f))
            throw settingError("weightMap", "value " + std::to_string(v) + " is not in 0..1");

    if (settings.grid != kAutoVolumeGrid && (settings.grid < 16 || settings.grid > 512))
        throw settingError("grid", "must be in 16..512 samples, or 0 for automatic");

    PreparedMorph morph;
    morph.easing = settings.easing;
    morph.keyframes = std::move(keyframes);
    for (std::size_t k = 1; k < morph.keyframes.size(); ++k)
        align(morph.keyframes[0], morph.keyframes[k], settings.align);

    bool fileNormals = std::any_of(morph.keyframes.begin(), morph.keyframes.end(),
                                   [](const MeshData& m) { return m.normalsFromFile; });

    std::size_t count = morph.keyframes.size();
    std::size_t segments = settings.loop ? count : count - 1;
    for (std::size_t s = 0; s < segments; ++s) {
        std::uint32_t a = std::uint32_t(s), b = std::uint32_t((s + 1) % count);
        CorrespondenceStage stage;
        if (progress)
            stage = [&progress, s, segments](std::string_view what, double done) {
                progress(MorphProgress{.segment = s,
                                       .segments = segments,
                                       .stage = std::string(what),
                                       .fraction = (double(s) + std::clamp(done, 0.0, 1.0)) / double(segments)});
            };
        MorphTopology topology =
            buildCorrespondence(morph.keyframes[a], morph.keyframes[b], settings.correspondence, settings.grid, stage);
        morph.reports.push_back(topology.report());
        MorphSegment segment{.start = std::move(topology.start), .end = std::move(topology.end), .startKey = a,
                             .endKey = b, .volume = topology.volume};
        if (segment.volume && (settings.sweep != SweepAxis::None || !settings.weightMap.empty()))
            throw settingError(settings.sweep != SweepAxis::None ? "sweep" : "weightMap",
                               "a volumetric morph has no vertices to time: choose another correspondence");
        // Recomputing is right where the normals came from the triangles anyway and the segment is one mesh in two
        // shapes. A two-way correspondence lays each mesh's triangles onto the other surface, where their own
        // geometry gives poor normals; the surface's normals at the closest points (interpolated) shade right.
        bool identity = sameTopology(morph.keyframes[a], morph.keyframes[b]);
        segment.options.recomputeNormals = settings.normals == NormalMode::Recompute ||
                                           (settings.normals == NormalMode::Auto && !fileNormals && identity);
        segment.options.softness = settings.sweepSoftness;
        if (settings.sweep != SweepAxis::None) segment.options.phase = sweepPhase(segment.start, settings.sweep);
        if (!settings.weightMap.empty()) {
            if (settings.weightMap.size() != segment.start.vertexCount())
                throw settingError("weightMap", "has " + std::to_string(settings.weightMap.size()) +
                                                    " values; the morph has " +
                                                    std::to_string(segment.start.vertexCount()) +
                                                    " vertices (one value per vertex)");
            segment.options.phase = settings.weightMap;
        }
        morph.segments.push_back(std::move(segment));
    }
    return morph;
}

} // namespace vkmorph
