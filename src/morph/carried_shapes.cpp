#include "morph/carried_shapes.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "correspond/triangle_bvh.h"

namespace vkmorph {
namespace {

// Whether the segment morphs the mesh the shapes are carried on, starting from where they are.
bool continues(const MorphSegment& segment, const std::vector<std::uint32_t>& triangles,
               const std::vector<glm::vec3>& at) {
    return segment.start.triangles == triangles && segment.start.positions == at;
}

} // namespace

std::vector<CarriedShape> carryShapes(const std::vector<MorphSegment>& segments, const std::vector<std::string>& sources) {
    std::vector<CarriedShape> out;
    if (segments.empty()) return out;
    const std::vector<std::uint32_t>& triangles = segments[0].start.triangles;
    std::vector<glm::vec3> at = segments[0].start.positions;
    auto name = [&](const MorphSegment& s) {
        auto source = [&](std::uint32_t k) { return k < sources.size() ? sources[k] : "keyframe " + std::to_string(k); };
        return source(s.startKey) + " -> " + source(s.endKey);
    };
    for (const MorphSegment& segment : segments) {
        if (segment.volume)
            throw Error(ErrorKind::Input, name(segment) +
                                              ": a volumetric morph, whose surface is made anew in every frame, so glTF "
                                              "morph targets cannot carry it (choose the two-way correspondence, or "
                                              "write one shape at a t)");
        CarriedShape shape;
        if (continues(segment, triangles, at)) {
            shape.positions = segment.end.positions;
            shape.normals = segment.end.normals;
            shape.carried = !out.empty() && out.back().carried;
        } else {
            if (segment.start.triangles.empty() || segment.end.positions.size() != segment.start.positions.size())
                throw Error(ErrorKind::Input,
                            name(segment) + ": its shared mesh has no triangles to carry the first segment's vertices "
                                            "on, so its keyframes cannot be targets of the first segment's glTF mesh");
            const TriangleBvh surface(segment.start.positions, segment.start.triangles);
            const std::vector<glm::vec3>& endPositions = segment.end.positions;
            const std::vector<glm::vec3>& endNormals = segment.end.normals;
            shape.carried = true;
            shape.positions.resize(at.size());
            shape.normals.resize(at.size());
            float worst = 0.0f;
            for (std::size_t v = 0; v < at.size(); ++v) {
                const SurfaceHit hit = surface.closest(at[v]);
                if (!hit.found())
                    throw Error(ErrorKind::Input, name(segment) + ": a vertex of the first segment's mesh is not "
                                                                  "near its shared mesh (not a finite position)");
                const std::uint32_t* corner = &segment.start.triangles[3 * std::size_t(hit.triangle)];
                glm::vec3 p(0.0f), n(0.0f);
                for (int c = 0; c < 3; ++c) {
                    p += hit.barycentric[c] * endPositions[corner[c]];
                    if (!endNormals.empty()) n += hit.barycentric[c] * endNormals[corner[c]];
                }
                const float length = glm::length(n);
                shape.positions[v] = p;
                shape.normals[v] = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
                worst = std::max(worst, hit.distanceSquared);
            }
            shape.carryDistance = std::sqrt(double(worst));
        }
        at = shape.positions;
        out.push_back(std::move(shape));
    }
    return out;
}

} // namespace vkmorph
