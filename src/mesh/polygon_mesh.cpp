#include "mesh/polygon_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/edge_key.h"
#include "mesh/triangulate.h"

namespace vkmorph {
namespace {

// The sizes single precision renders faithfully: a mesh larger than this cannot have its squared distances taken
// in floats, one smaller has edges whose cross products fall below them.
constexpr double kLargestSize = 1e18, kSmallestSize = 1e-9;
// How far from the origin, in its own diagonals, a mesh may lie: the file's doubles there are 1.1e-16 of the
// distance apart, so at 1e12 diagonals the positions still hold its shape to 1.1e-4 of its size after centring.
constexpr double kFarthestInDiagonals = 1e12;

std::string sizeText(double d) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", d);
    return std::string(text);
}

} // namespace

// At 1024 diagonals from the origin the floats' spacing is 1.2e-4 of the diagonal: a tenth of a pixel at 512 x 512,
// below what the fidelity measure resolves; past it the mesh is centred.
void placePositions(MeshData& mesh, std::span<const double> p, std::span<const float> asRead,
                    const std::string& sourceName) {
    const std::size_t n = p.size() / 3;
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 v(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    const double diagonal = glm::length(hi - lo);
    const double farthest = std::max(glm::length(lo), glm::length(hi));
    if (!(diagonal <= kLargestSize))
        throw inputError(sourceName, 0, "is " + sizeText(diagonal) + " units across: larger than " +
                                            sizeText(kLargestSize) +
                                            ", more than single precision renders; scale it down");
    if (diagonal > 0.0 && diagonal < kSmallestSize)
        throw inputError(sourceName, 0, "is " + sizeText(diagonal) + " units across: smaller than " +
                                            sizeText(kSmallestSize) +
                                            ", less than single precision renders; scale it up");
    if (diagonal > 0.0 && farthest > kFarthestInDiagonals * diagonal)
        throw inputError(sourceName, 0, "lies " + sizeText(farthest) + " units from the origin but is only " +
                                            sizeText(diagonal) + " across: more than " +
                                            sizeText(kFarthestInDiagonals) +
                                            " times its size, so its coordinates cannot hold its shape; move it "
                                            "nearer the origin");
    mesh.positions.resize(n);
    if (diagonal > 0.0 && farthest > 1024.0 * diagonal) {
        mesh.origin = (lo + hi) * 0.5;
        for (std::size_t i = 0; i < n; ++i)
            mesh.positions[i] = glm::vec3(glm::dvec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]) - mesh.origin);
    } else if (asRead.size() == 3 * n) {
        for (std::size_t i = 0; i < n; ++i) mesh.positions[i] = glm::vec3(asRead[3 * i], asRead[3 * i + 1], asRead[3 * i + 2]);
    } else {
        for (std::size_t i = 0; i < n; ++i) mesh.positions[i] = glm::vec3(glm::dvec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]));
    }
}

namespace {

void addPolygons(MeshData& mesh, std::span<const std::uint32_t> faceSizes, std::span<const std::uint32_t> corners,
                 std::vector<std::uint64_t>& edgeKeys) {
    edgeKeys.reserve(edgeKeys.size() + corners.size());
    mesh.triangles.reserve(mesh.triangles.size() + 3 * corners.size());
    const bool polygons = std::any_of(faceSizes.begin(), faceSizes.end(), [](std::uint32_t n) { return n > 3; });
    if (polygons) mesh.polygons.reserve(faceSizes.size() + corners.size());
    std::size_t offset = 0;
    for (std::uint32_t size : faceSizes) {
        const std::span<const std::uint32_t> polygon = corners.subspan(offset, size);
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
}

// The keys (edgeKey: smaller vertex in the high half) as unique edges in ascending order, in time linear in their
// number: a counting sort by the smaller vertex, then each vertex's few neighbours sorted and deduplicated.
std::vector<Edge> uniqueEdges(std::vector<std::uint64_t>& keys, std::size_t vertexCount) {
    std::vector<std::size_t> start(vertexCount + 1, 0);
    for (std::uint64_t key : keys) ++start[(key >> 32) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<std::uint32_t> other(keys.size());
    {
        std::vector<std::size_t> next(start.begin(), start.end() - 1);
        for (std::uint64_t key : keys) other[next[key >> 32]++] = static_cast<std::uint32_t>(key);
    }
    std::vector<std::uint64_t>().swap(keys);
    std::vector<Edge> edges;
    edges.reserve(other.size());
    for (std::size_t a = 0; a < vertexCount; ++a) {
        const auto first = other.begin() + static_cast<std::ptrdiff_t>(start[a]);
        const auto last = other.begin() + static_cast<std::ptrdiff_t>(start[a + 1]);
        std::sort(first, last);
        for (auto b = first; b != last; ++b)
            if (b == first || *b != b[-1]) edges.push_back({static_cast<std::uint32_t>(a), *b});
    }
    edges.shrink_to_fit();
    return edges;
}

} // namespace

void addElements(MeshData& mesh, std::span<const std::uint32_t> faceSizes, std::span<const std::uint32_t> corners,
                 std::span<const std::uint32_t> lineSizes, std::span<const std::uint32_t> lineVertices,
                 std::vector<std::uint32_t> points) {
    std::vector<std::uint64_t> edgeKeys;
    addPolygons(mesh, faceSizes, corners, edgeKeys);
    std::size_t offset = 0;
    for (std::uint32_t size : lineSizes) {
        for (std::size_t k = 0; k + 1 < size; ++k) {
            const std::uint32_t a = lineVertices[offset + k], b = lineVertices[offset + k + 1];
            if (a != b) edgeKeys.push_back(edgeKey(a, b));
        }
        offset += size;
    }
    mesh.edges = uniqueEdges(edgeKeys, mesh.positions.size());
    const bool bare = faceSizes.empty() && lineSizes.empty() && points.empty();
    mesh.points = std::move(points);
    std::sort(mesh.points.begin(), mesh.points.end());
    mesh.points.erase(std::unique(mesh.points.begin(), mesh.points.end()), mesh.points.end());
    if (bare) {
        mesh.points.resize(mesh.positions.size()); // bare vertices are a point cloud: all of them are points
        std::iota(mesh.points.begin(), mesh.points.end(), std::uint32_t{0});
    }
}

MeshData buildPolygonMesh(PolygonSoup&& soup, const std::string& sourceName) {
    const std::size_t n = soup.positions.size() / 3;
    if (n == 0) throw inputError(sourceName, 0, "no vertices: the file has none");
    MeshData mesh;
    mesh.source = sourceName;
    placePositions(mesh, soup.positions, {}, sourceName);
    soup.positions = {};

    addElements(mesh, soup.faceSizes, soup.corners, soup.lineSizes, soup.lineVertices, std::move(soup.pointVertices));

    std::vector<glm::vec3> computed = computeNormals(mesh.positions, mesh.triangles);
    if (soup.normals.size() == n) {
        mesh.normalsFromFile = true;
        mesh.normals = std::move(soup.normals);
        for (std::size_t i = 0; i < n; ++i) {
            const float len = glm::length(mesh.normals[i]);
            mesh.normals[i] = len > 1e-6f && std::isfinite(len) ? mesh.normals[i] / len : computed[i];
        }
    } else {
        mesh.normals = std::move(computed);
    }
    if (soup.colors.size() == n) mesh.colors = std::move(soup.colors);
    if (soup.texcoords.size() == n) mesh.texcoords = std::move(soup.texcoords);
    return mesh;
}

} // namespace vkmorph
