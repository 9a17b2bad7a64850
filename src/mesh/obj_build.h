// Assembling a MeshData from an OBJ file's elements, whichever reader parsed them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace vkmorph {

// What a reader found in an OBJ file, every index resolved (0-based) and checked against the file's counts.
struct ObjElements {
    std::vector<double> positions;        // x y z of every `v` line, in double precision, in file order
    std::vector<float> positionsAsRead;   // empty, or x y z per `v` line as the reader rounded them to floats
    std::vector<float> colors;            // empty, or r g b per `v` line (when every `v` line has them)
    std::vector<float> normals;           // x y z per `vn` line
    std::vector<float> texcoords;         // u v per `vt` line (v = 0 where a line has only u)
    std::vector<std::uint32_t> faceSizes; // vertices per `f` line, in file order
    std::vector<std::uint32_t> corners;   // the faces' vertex indices, in file order
    // One per corner, or empty when no corner names one: the `vn` / `vt` index, -1 where a corner has none.
    std::vector<std::int32_t> cornerNormals;
    std::vector<std::int32_t> cornerTexcoords;
    std::vector<std::uint32_t> lineSizes; // `l` elements: vertices each, and their vertex indices
    std::vector<std::uint32_t> lineVertices;
    std::vector<std::uint32_t> pointVertices; // the vertices of `p` elements

    std::size_t vertexCount() const { return positions.size() / 3; }
};

// The mesh of `elements` (consumed). Throws an Input error naming `sourceName` when an index is out of range,
// which would be a bug in the reader rather than in the file (the readers check them all).
// Each stage's time is appended to `stages` where given.
MeshData buildObjMesh(ObjElements&& elements, const std::string& sourceName, std::vector<StageTime>* stages = nullptr);

} // namespace vkmorph
