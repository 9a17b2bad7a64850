#include "correspond/projection.h"

#include <algorithm>
#include <chrono>

#include "core/error.h"
#include "correspond/refine.h"
#include "correspond/triangle_bvh.h"
#include "correspond/two_ended_mesh.h"

namespace vkmorph {

namespace {

// Appends `mesh`'s triangles, exact at end `exactEnd` and projected onto `other` at the other end. Only the
// vertices a triangle uses come along: loose vertices (the bunny has 1,113) have no surface to stay on.
void addPart(TwoEndedMesh& m, const Mesh& mesh, int exactEnd, const ProjectionTarget& other) {
    const int projected = 1 - exactEnd;
    std::vector<std::uint32_t> remap(mesh.vertexCount(), SurfaceHit::none);
    for (const std::uint32_t v : mesh.triangles) {
        if (remap[v] != SurfaceHit::none) continue;
        remap[v] = static_cast<std::uint32_t>(m.vertexCount());
        const SurfacePoint exact = vertexPoint(mesh, v);
        m.ends[exactEnd].push_back(exact);
        m.ends[projected].push_back(other.project(exact.position));
    }
    for (const std::uint32_t v : mesh.triangles) m.triangles.push_back(remap[v]);
    m.projectedEnd.insert(m.projectedEnd.end(), mesh.triangleCount(), static_cast<std::uint8_t>(projected));
}

// Removes the vertices no triangle uses any more (tearing can orphan a corner), keeping the others' order.
void dropUnused(TwoEndedMesh& m) {
    std::vector<std::uint32_t> remap(m.vertexCount(), SurfaceHit::none);
    for (const std::uint32_t v : m.triangles) remap[v] = 0;
    std::uint32_t next = 0;
    for (std::size_t v = 0; v < remap.size(); ++v) {
        if (remap[v] == SurfaceHit::none) continue;
        remap[v] = next;
        for (auto& end : m.ends) end[next] = end[v];
        ++next;
    }
    for (auto& end : m.ends) end.resize(next);
    for (std::uint32_t& v : m.triangles) v = remap[v];
}

// The shared mesh's unique undirected edges, sorted: for wireframes.
std::vector<Edge> triangleEdges(const std::vector<std::uint32_t>& triangles) {
    std::vector<Edge> edges;
    edges.reserve(triangles.size());
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t u = triangles[t + k], v = triangles[t + (k + 1) % 3];
            if (u != v) edges.push_back({std::min(u, v), std::max(u, v)});
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
}

// One end of the result: the points at that end, with the attributes the end's own mesh has.
Mesh endMesh(const std::vector<SurfacePoint>& points, const Mesh& like, const TwoEndedMesh& m,
             const std::vector<Edge>& edges) {
    Mesh out;
    out.source = like.source;
    out.normalsFromFile = like.normalsFromFile;
    const bool uv = !like.texcoords.empty(), rgb = !like.colors.empty();
    out.positions.reserve(points.size());
    out.normals.reserve(points.size());
    for (const SurfacePoint& s : points) {
        out.positions.push_back(s.position);
        out.normals.push_back(s.normal);
        if (uv) out.texcoords.push_back(s.texcoord);
        if (rgb) out.colors.push_back(s.color);
    }
    out.triangles = m.triangles;
    out.edges = edges;
    return out;
}

std::string count(std::size_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

} // namespace

MorphTopology buildProjection(const Mesh& a, const Mesh& b, const ProjectionOptions& options) {
    const auto started = std::chrono::steady_clock::now();
    for (const Mesh* mesh : {&a, &b})
        if (mesh->triangles.empty())
            throw inputError(mesh->source, 0,
                             "has no faces: morphing between meshes of different topology needs triangles on both");

    const TriangleBvh bvhA(a.positions, a.triangles), bvhB(b.positions, b.triangles);
    const ProjectionTarget targets[2] = {{a, bvhA}, {b, bvhB}};
    TwoEndedMesh m;
    addPart(m, a, 0, targets[1]);
    if (options.twoWay) addPart(m, b, 1, targets[0]);

    RefineLimits limits;
    limits.tolerance[0] = static_cast<float>(options.tolerance * computeBounds(a).diagonal());
    limits.tolerance[1] = static_cast<float>(options.tolerance * computeBounds(b).diagonal());
    limits.spacing[0] = static_cast<float>(options.spacing * computeBounds(a).diagonal());
    limits.spacing[1] = static_cast<float>(options.spacing * computeBounds(b).diagonal());
    limits.maxStretch = static_cast<float>(options.maxStretch);
    limits.maxPasses = options.maxPasses;
    limits.maxVertices = options.maxVertices;
    const RefineReport report = refine(m, targets, limits);
    dropUnused(m);

    MorphTopology out;
    const std::vector<Edge> edges = triangleEdges(m.triangles);
    out.start = endMesh(m.ends[0], a, m, edges);
    out.end = endMesh(m.ends[1], b, m, edges);
    out.method = std::string(options.twoWay ? "two-way closest-point projection: " : "closest-point projection: ") +
                 count(a.triangleCount()) + " triangles of the start onto the end" +
                 (options.twoWay ? ", " + count(b.triangleCount()) + " of the end onto the start" : std::string()) +
                 ", refined to " + count(m.vertexCount()) + " vertices and " + count(m.triangles.size() / 3) +
                 " triangles in " + std::to_string(report.passes) + " passes";
    if (report.tornEdges > 0)
        out.method += ", " + count(report.tornEdges) + " edges torn where the projection jumps";
    if (report.limited > 0) out.method += " (" + count(report.limited) + " of them at the refinement limit)";
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return out;
}

} // namespace vkmorph
