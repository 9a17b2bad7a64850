#include "mesh/obj_build.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/triangulate.h"
#include "mesh/edge_key.h"

namespace vkmorph {
namespace {

Error mismatch(const std::string& source, const std::string& what) {
    return Error(ErrorKind::Input, source + ": tinyobjloader and the checking pass disagree about " + what);
}

// Every face corner in file order, each index checked so that nothing below can read out of bounds.
std::vector<tinyobj::index_t> faceCorners(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
                                          const ObjScan& scan, const std::string& source) {
    std::vector<tinyobj::index_t> corners;
    for (const tinyobj::shape_t& shape : shapes)
        corners.insert(corners.end(), shape.mesh.indices.begin(), shape.mesh.indices.end());
    if (corners.size() != std::accumulate(scan.faceSizes.begin(), scan.faceSizes.end(), std::size_t{0}))
        throw mismatch(source, "the number of face vertices");
    const auto inRange = [](int i, std::size_t n) { return i < 0 || static_cast<std::size_t>(i) < n; };
    for (const tinyobj::index_t& c : corners) {
        if (c.vertex_index < 0 || !inRange(c.vertex_index, scan.positionCount) ||
            !inRange(c.normal_index, attrib.normals.size() / 3) || !inRange(c.texcoord_index, attrib.texcoords.size() / 2))
            throw mismatch(source, "a face index");
    }
    return corners;
}

std::vector<Edge> uniqueEdges(std::vector<std::uint64_t>& keys) {
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    std::vector<Edge> edges(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i)
        edges[i] = {static_cast<std::uint32_t>(keys[i] >> 32), static_cast<std::uint32_t>(keys[i])};
    return edges;
}

// Per vertex, the sum of the normalised file normals it is used with, normalised; the computed normal where
// that is nothing.
std::vector<glm::vec3> fileNormals(const MeshData& mesh, const tinyobj::attrib_t& attrib,
                                   const std::vector<tinyobj::index_t>& corners) {
    std::vector<glm::vec3> sums(mesh.positions.size(), glm::vec3(0.0f));
    for (const tinyobj::index_t& c : corners) {
        if (c.normal_index < 0) continue;
        const float* n = &attrib.normals[3 * static_cast<std::size_t>(c.normal_index)];
        const glm::vec3 normal(n[0], n[1], n[2]);
        const float len = glm::length(normal);
        if (len > 0.0f && std::isfinite(len)) sums[static_cast<std::size_t>(c.vertex_index)] += normal / len;
    }
    std::vector<glm::vec3> computed;
    for (std::size_t i = 0; i < sums.size(); ++i) {
        const float len = glm::length(sums[i]);
        if (len > 1e-6f) {
            sums[i] /= len;
            continue;
        }
        if (computed.empty()) computed = computeNormals(mesh.positions, mesh.triangles);
        sums[i] = computed[i];
    }
    return sums;
}

// The first texture coordinate each vertex is used with; (0, 0) for those never used with one.
std::vector<glm::vec2> firstTexcoords(std::size_t vertexCount, const tinyobj::attrib_t& attrib,
                                      const std::vector<tinyobj::index_t>& corners) {
    std::vector<glm::vec2> texcoords(vertexCount, glm::vec2(0.0f));
    std::vector<bool> seen(vertexCount, false);
    for (const tinyobj::index_t& c : corners) {
        const auto v = static_cast<std::size_t>(c.vertex_index);
        if (c.texcoord_index < 0 || seen[v]) continue;
        const float* t = &attrib.texcoords[2 * static_cast<std::size_t>(c.texcoord_index)];
        texcoords[v] = glm::vec2(t[0], t[1]);
        seen[v] = true;
    }
    return texcoords;
}

// The sizes single precision renders faithfully: a mesh larger than this cannot have its squared distances taken
// in floats, one smaller has edges whose cross products fall below them.
constexpr double kLargestSize = 1e18, kSmallestSize = 1e-9;
// How far from the origin, in its own diagonals, a mesh may lie: the file's doubles there are 1.1e-16 of the
// distance apart, so at 1e12 diagonals the positions still hold its shape to 1.1e-4 of its size after centring.
constexpr double kFarthestInDiagonals = 1e12;

// The positions as floats. A mesh that lies far from the origin for its size (more than 1024 of its diagonals) is
// centred first, from the file's doubles, so that floats keep its detail (at 1024 diagonals their spacing is 1.2e-4
// of the diagonal: a tenth of a pixel at 512 x 512, below what the fidelity measure resolves); any other keeps the
// file's numbers as tinyobjloader read them. Sizes past what floats compute with are input errors.
void placePositions(MeshData& mesh, const tinyobj::attrib_t& attrib, const ObjScan& scan, const std::string& sourceName) {
    const std::vector<double>& p = scan.positions;
    const std::size_t n = scan.positionCount;
    if (p.size() != 3 * n) throw mismatch(sourceName, "the number of vertices");
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 v(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    const double diagonal = glm::length(hi - lo);
    const double farthest = std::max(glm::length(lo), glm::length(hi));
    auto size = [](double d) {
        char text[32];
        std::snprintf(text, sizeof text, "%.3g", d);
        return std::string(text);
    };
    if (!(diagonal <= kLargestSize))
        throw inputError(sourceName, 0, "is " + size(diagonal) + " units across: larger than " + size(kLargestSize) +
                                            ", more than single precision renders; scale it down");
    if (diagonal > 0.0 && diagonal < kSmallestSize)
        throw inputError(sourceName, 0, "is " + size(diagonal) + " units across: smaller than " +
                                            size(kSmallestSize) + ", less than single precision renders; scale it up");
    if (diagonal > 0.0 && farthest > kFarthestInDiagonals * diagonal)
        throw inputError(sourceName, 0, "lies " + size(farthest) + " units from the origin but is only " +
                                            size(diagonal) + " across: more than " + size(kFarthestInDiagonals) +
                                            " times its size, so its coordinates cannot hold its shape; move it "
                                            "nearer the origin");
    mesh.positions.resize(n);
    if (diagonal > 0.0 && farthest > 1024.0 * diagonal) {
        mesh.origin = (lo + hi) * 0.5;
        for (std::size_t i = 0; i < n; ++i)
            mesh.positions[i] = glm::vec3(glm::dvec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]) - mesh.origin);
    } else {
        for (std::size_t i = 0; i < n; ++i)
            mesh.positions[i] = glm::vec3(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
    }
}

} // namespace

MeshData buildObjMesh(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes, const ObjScan& scan,
                  const std::string& sourceName) {
    const std::size_t vertexCount = scan.positionCount;
    if (attrib.vertices.size() != 3 * vertexCount) throw mismatch(sourceName, "the number of vertices");
    const std::vector<tinyobj::index_t> corners = faceCorners(attrib, shapes, scan, sourceName);

    MeshData mesh;
    mesh.source = sourceName;
    placePositions(mesh, attrib, scan, sourceName);

    std::vector<std::uint64_t> edgeKeys;
    edgeKeys.reserve(corners.size() + scan.lineVertices.size());
    mesh.triangles.reserve(3 * corners.size());
    std::vector<std::uint32_t> polygon;
    std::size_t offset = 0;
    const bool polygons = std::any_of(scan.faceSizes.begin(), scan.faceSizes.end(), [](std::uint32_t n) { return n > 3; });
    if (polygons) mesh.polygons.reserve(scan.faceSizes.size() + corners.size());
    for (std::uint32_t size : scan.faceSizes) {
        polygon.clear();
        for (std::size_t k = 0; k < size; ++k)
            polygon.push_back(static_cast<std::uint32_t>(corners[offset + k].vertex_index));
        offset += size;
        triangulatePolygon(mesh.positions, polygon, mesh.triangles);
        if (polygons) {
            mesh.polygons.push_back(size);
            mesh.polygons.insert(mesh.polygons.end(), polygon.begin(), polygon.end());
        }
        for (std::size_t k = 0; k < size; ++k) {
            const std::uint32_t a = polygon[k], b = polygon[(k + 1) % size];
            if (a != b) edgeKeys.push_back(edgeKey(a, b));
        }
    }
    offset = 0;
    for (std::uint32_t size : scan.lineSizes) {
        for (std::size_t k = 0; k + 1 < size; ++k) {
            const std::uint32_t a = scan.lineVertices[offset + k], b = scan.lineVertices[offset + k + 1];
            if (a != b) edgeKeys.push_back(edgeKey(a, b));
        }
        offset += size;
    }
    mesh.edges = uniqueEdges(edgeKeys);

    mesh.points = scan.pointVertices;
    std::sort(mesh.points.begin(), mesh.points.end());
    mesh.points.erase(std::unique(mesh.points.begin(), mesh.points.end()), mesh.points.end());
    if (scan.faceSizes.empty() && scan.lineSizes.empty() && scan.pointVertices.empty()) {
        // Bare vertices are a point cloud: all of them are points.
        mesh.points.resize(vertexCount);
        std::iota(mesh.points.begin(), mesh.points.end(), std::uint32_t{0});
    }

    const bool hasNormals = std::any_of(corners.begin(), corners.end(), [](const auto& c) { return c.normal_index >= 0; });
    mesh.normalsFromFile = hasNormals;
    mesh.normals = hasNormals ? fileNormals(mesh, attrib, corners) : computeNormals(mesh.positions, mesh.triangles);

    if (std::any_of(corners.begin(), corners.end(), [](const auto& c) { return c.texcoord_index >= 0; }))
        mesh.texcoords = firstTexcoords(vertexCount, attrib, corners);

    if (scan.coloredPositions == vertexCount && attrib.colors.size() == 3 * vertexCount) {
        mesh.colors.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i)
            mesh.colors[i] = glm::vec3(attrib.colors[3 * i], attrib.colors[3 * i + 1], attrib.colors[3 * i + 2]);
    }
    return mesh;
}

} // namespace vkmorph
