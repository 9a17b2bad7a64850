#include "mesh/obj_build.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/stage_clock.h"
#include "mesh/polygon_mesh.h"

namespace vkmorph {
namespace {

Error badElements(const std::string& source, const std::string& what) {
    return Error(ErrorKind::Input, source + ": the OBJ reader returned " + what + " (a bug in vkmorph)");
}

// Every index in range, so that nothing below can read out of bounds.
void checkElements(const ObjElements& e, const std::string& source) {
    const std::size_t n = e.vertexCount();
    if (e.positions.size() != 3 * n || (!e.positionsAsRead.empty() && e.positionsAsRead.size() != 3 * n) ||
        (!e.colors.empty() && e.colors.size() != 3 * n))
        throw badElements(source, "per-vertex arrays of different sizes");
    if (e.corners.size() != std::accumulate(e.faceSizes.begin(), e.faceSizes.end(), std::size_t{0}) ||
        e.lineVertices.size() != std::accumulate(e.lineSizes.begin(), e.lineSizes.end(), std::size_t{0}))
        throw badElements(source, "a wrong number of face or line vertices");
    auto below = [](const std::vector<std::uint32_t>& indices, std::size_t limit) {
        return std::all_of(indices.begin(), indices.end(), [limit](std::uint32_t i) { return i < limit; });
    };
    if (!below(e.corners, n) || !below(e.lineVertices, n) || !below(e.pointVertices, n))
        throw badElements(source, "a vertex index out of range");
    auto attribute = [&](const std::vector<std::int32_t>& indices, std::size_t limit) {
        if (!indices.empty() && indices.size() != e.corners.size()) return false;
        return std::all_of(indices.begin(), indices.end(),
                           [limit](std::int32_t i) { return i < 0 || static_cast<std::size_t>(i) < limit; });
    };
    if (!attribute(e.cornerNormals, e.normals.size() / 3) || !attribute(e.cornerTexcoords, e.texcoords.size() / 2))
        throw badElements(source, "a normal or texture coordinate index out of range");
}

// Per vertex, the sum of the normalised file normals it is used with, normalised; the computed normal where
// that is nothing.
std::vector<glm::vec3> fileNormals(const MeshData& mesh, const ObjElements& e) {
    std::vector<glm::vec3> sums(mesh.positions.size(), glm::vec3(0.0f));
    for (std::size_t k = 0; k < e.corners.size(); ++k) {
        const std::int32_t index = e.cornerNormals[k];
        if (index < 0) continue;
        const float* n = &e.normals[3 * static_cast<std::size_t>(index)];
        const glm::vec3 normal(n[0], n[1], n[2]);
        const float len = glm::length(normal);
        if (len > 0.0f && std::isfinite(len)) sums[e.corners[k]] += normal / len;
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
std::vector<glm::vec2> firstTexcoords(std::size_t vertexCount, const ObjElements& e) {
    std::vector<glm::vec2> texcoords(vertexCount, glm::vec2(0.0f));
    std::vector<bool> seen(vertexCount, false);
    for (std::size_t k = 0; k < e.corners.size(); ++k) {
        const std::int32_t index = e.cornerTexcoords[k];
        const std::uint32_t v = e.corners[k];
        if (index < 0 || seen[v]) continue;
        const float* t = &e.texcoords[2 * static_cast<std::size_t>(index)];
        texcoords[v] = glm::vec2(t[0], t[1]);
        seen[v] = true;
    }
    return texcoords;
}

bool anyIndex(const std::vector<std::int32_t>& indices) {
    return std::any_of(indices.begin(), indices.end(), [](std::int32_t i) { return i >= 0; });
}

} // namespace

MeshData buildObjMesh(ObjElements&& e, const std::string& sourceName, std::vector<StageTime>* stages) {
    std::vector<StageTime> ignored;
    StageClock clock(stages ? *stages : ignored);
    checkElements(e, sourceName);
    const std::size_t vertexCount = e.vertexCount();

    MeshData mesh;
    mesh.source = sourceName;
    // The file's doubles for placing (centring) the positions, the reader's floats (if any) as they are otherwise.
    placePositions(mesh, e.positions, e.positionsAsRead, sourceName);
    e.positions = {};
    e.positionsAsRead = {};
    clock.lap("positions (bounds, centring)");

    addElements(mesh, e.faceSizes, e.corners, e.lineSizes, e.lineVertices, std::move(e.pointVertices));
    clock.lap("triangles and unique edges");

    const bool hasNormals = anyIndex(e.cornerNormals);
    mesh.normalsFromFile = hasNormals;
    mesh.normals = hasNormals ? fileNormals(mesh, e) : computeNormals(mesh.positions, mesh.triangles);

    if (anyIndex(e.cornerTexcoords)) mesh.texcoords = firstTexcoords(vertexCount, e);

    clock.lap("normals and texture coordinates");
    if (e.colors.size() == 3 * vertexCount) {
        mesh.colors.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i)
            mesh.colors[i] = glm::vec3(e.colors[3 * i], e.colors[3 * i + 1], e.colors[3 * i + 2]);
    }
    return mesh;
}

} // namespace vkmorph
