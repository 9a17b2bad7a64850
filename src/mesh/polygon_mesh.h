// Assembling a MeshData from positions and polygons, the part every file format's loader shares.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "mesh/mesh.h"

namespace vkmorph {

// Sets mesh.positions (and mesh.origin) from x y z per vertex in double precision. A mesh that lies far from the
// origin for its size (more than 1024 of its diagonals) is centred first, from the doubles, so that floats keep its
// detail; any other keeps the numbers as read: `asRead` (3 floats per vertex, as a parser rounded them) where given,
// else the doubles rounded. Sizes past what floats compute with are input errors naming `sourceName`.
void placePositions(MeshData& mesh, std::span<const double> xyz, std::span<const float> asRead,
                    const std::string& sourceName);

// The triangles, polygons, edges and points of `mesh` from a file's faces (`faceSizes[i]` corners each, taken in
// turn from `corners`), polylines (likewise) and point elements, all valid vertex indices. Faces are ear-clipped
// as OBJ polygons are, and kept in mesh.polygons when one has more than three corners; the edges are the faces'
// and the polylines', unique; the points sorted and unique, or every vertex for a file of bare vertices.
void addElements(MeshData& mesh, std::span<const std::uint32_t> faceSizes, std::span<const std::uint32_t> corners,
                 std::span<const std::uint32_t> lineSizes, std::span<const std::uint32_t> lineVertices,
                 std::vector<std::uint32_t> points);

// A file's mesh before it becomes a MeshData: what PLY, STL, OFF and glTF readers produce.
struct PolygonSoup {
    std::vector<double> positions;        // x y z per vertex
    std::vector<std::uint32_t> faceSizes; // corners per face, in file order
    std::vector<std::uint32_t> corners;   // the faces' vertex indices, checked by the reader
    std::vector<std::uint32_t> lineSizes; // polylines (glTF lines), and their vertices
    std::vector<std::uint32_t> lineVertices;
    std::vector<std::uint32_t> pointVertices;
    std::vector<glm::vec3> normals;       // empty or one per vertex (any length; normalised here)
    std::vector<glm::vec3> colors;        // empty or one per vertex, 0..1
    std::vector<glm::vec2> texcoords;     // empty or one per vertex
};

// The mesh of `soup`: positions placed as placePositions does, faces as addPolygons does, the edges of faces and
// lines, the points (every vertex for a file of bare vertices), normals from the file where it has them (unit
// length; a zero one is replaced by the computed one), else area-weighted from the triangles. Throws an Input
// error "sourceName: no vertices" for an empty soup.
MeshData buildPolygonMesh(PolygonSoup&& soup, const std::string& sourceName);

} // namespace vkmorph
