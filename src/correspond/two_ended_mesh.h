// The mesh a morph between different topologies is built as: every vertex has a point on the start surface (t=0)
// and one on the end surface (t=1), and every triangle is exact at one end (its vertices lie on a triangle of that
// mesh) and projected at the other (its vertices are closest points on the other mesh). Internal to
// src/correspond: projection.cpp builds it, refine.cpp subdivides it until it is faithful at its projected ends.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "correspond/surface_point.h"
#include "correspond/triangle_bvh.h"
#include "mesh/mesh.h"

namespace vkmorph {

struct TwoEndedMesh {
    std::vector<SurfacePoint> ends[2];       // [0]: at t=0 (on A), [1]: at t=1 (on B); one entry per vertex each
    std::vector<std::uint32_t> triangles;    // 3 indices each, counter-clockwise seen from outside at the exact end
    std::vector<std::uint8_t> projectedEnd;  // per triangle: the end (0 or 1) at which its vertices are projected
    // Only for a morph through a common parameterisation (sphere_param.h), else empty. Per vertex: its point in
    // the common parameter space, linear over each triangle at the vertex's exact end (so an edge's midpoint there
    // has the average of its ends'), and whether its projected point came from the fall-back instead of the map
    // itself (where the map lands in a hole that the target mesh has and its parameterisation filled).
    std::vector<glm::dvec3> chart;
    std::vector<std::uint8_t> viaClosest;

    std::size_t vertexCount() const { return ends[0].size(); }
};

// A map from the common parameter space onto one end's surface (sphere_param.h's embeddings), for refine.h.
class ChartTarget {
public:
    virtual ~ChartTarget() = default;
    // The surface point at parameter c, and in *viaClosest whether the map had to fall back (a filled hole: a
    // radial collapse onto its rim or a closest point), where it may jump.
    virtual SurfacePoint map(const glm::dvec3& c, bool* viaClosest) const = 0;
    // Where c falls in a filled hole whose fill collapses onto the hole's rim: the rim's vertex nearest to where
    // the map puts c (for drawing a puncture's rim onto the hole's own); otherwise none.
    virtual std::optional<SurfacePoint> rimVertex(const glm::dvec3& /*c*/) const { return std::nullopt; }
};

// One end's surface: the mesh and the hierarchy for finding points on it.
struct ProjectionTarget {
    const MeshData& mesh;
    const TriangleBvh& bvh;

    // The point of the mesh nearest to p, with the attributes interpolated there. The mesh must have triangles.
    SurfacePoint project(const glm::vec3& p) const;
};

} // namespace vkmorph
