#include "mesh/obj_build.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/polygon_mesh.h"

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

} // namespace

MeshData buildObjMesh(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes, const ObjScan& scan,
                  const std::string& sourceName) {
    const std::size_t vertexCount = scan.positionCount;
    if (attrib.vertices.size() != 3 * vertexCount) throw mismatch(sourceName, "the number of vertices");
    const std::vector<tinyobj::index_t> corners = faceCorners(attrib, shapes, scan, sourceName);

    MeshData mesh;
    mesh.source = sourceName;
    // The file's doubles for placing (centring) the positions, tinyobjloader's floats as they are otherwise.
    if (scan.positions.size() != 3 * vertexCount) throw mismatch(sourceName, "the number of vertices");
    placePositions(mesh, scan.positions, attrib.vertices, sourceName);

    std::vector<std::uint32_t> cornerVertices(corners.size());
    for (std::size_t k = 0; k < corners.size(); ++k) cornerVertices[k] = static_cast<std::uint32_t>(corners[k].vertex_index);
    addElements(mesh, scan.faceSizes, cornerVertices, scan.lineSizes, scan.lineVertices, scan.pointVertices);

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
