// The project's own triangle mesh: what every loader produces and what the morph and render passes consume.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/report.h"

namespace vkmorph {

struct SceneContents; // mesh/scene.h

using Edge = std::array<std::uint32_t, 2>; // always edge[0] < edge[1]

struct MeshData {
    std::string source;                 // file path or built-in name, for messages

    // One entry per vertex. For OBJ files a vertex is an OBJ position (`v` line), in file order, so two exports
    // of the same mesh correspond vertex by vertex.
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;     // unit length, same size as positions
    std::vector<glm::vec2> texcoords;   // empty, or same size as positions
    std::vector<glm::vec3> colors;      // empty, or same size as positions (OBJ `v x y z r g b`)

    std::vector<std::uint32_t> triangles; // triangle list, 3 indices each, counter-clockwise from outside
    // The file's faces as they were, where some had more than three corners (empty otherwise): each face's size,
    // then its corners, in file order. Two meshes with the same polygons are one topology whatever their shapes,
    // though their polygons may have been split into triangles differently (see sameTopology).
    std::vector<std::uint32_t> polygons;
    std::vector<Edge> edges;            // unique undirected edges of the original polygons and `l` elements
    std::vector<std::uint32_t> points;  // vertices named by OBJ `p` elements

    bool normalsFromFile = false;       // false: computed area-weighted from the triangles
    // Known to be a closed surface (see isClosedSurface) by whoever made it; unset: not known, computed on demand.
    std::optional<bool> closed;
    // Where the positions are measured from: a mesh far from the origin for its size is centred when it is loaded
    // (its positions would lose their precision as floats), and this is the centre taken off. (0, 0, 0) otherwise.
    glm::dvec3 origin{0.0};
    std::vector<std::string> warnings;  // from loading (a missing material file, ...)
    std::vector<StageTime> loadStages;  // how long each stage of loading it took (empty for meshes not from a file)
    std::string format;                 // the file format it was read from ("OBJ", "PLY", ...; empty for none)
    // A glTF scene's meshes, morph targets and animations; null for other formats.
    std::shared_ptr<const SceneContents> scene;

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const { return triangles.size() / 3; }
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};

    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 extent() const { return max - min; }
    float diagonal() const;
};

// Axis-aligned bounds of all positions; {0,0} for an empty mesh.
Bounds computeBounds(const MeshData& mesh);
// Smallest box holding both.
Bounds merge(const Bounds& a, const Bounds& b);

// Area-weighted vertex normals from the triangles; vertices no triangle uses get (0, 0, 1).
std::vector<glm::vec3> computeNormals(const std::vector<glm::vec3>& positions,
                                      const std::vector<std::uint32_t>& triangles);

// True when every edge of the triangles joins exactly two of them, used once in each direction: a watertight,
// consistently oriented surface, whose back faces are never visible from outside (unless it intersects itself).
// Uses mesh.closed when set. Costs a sort of 3 x triangles edges.
bool isClosedSurface(const MeshData& mesh);

// True when b can be morphed from a vertex by vertex: same vertex count and the same triangles, or the same
// polygons (then a's triangles serve both).
bool sameTopology(const MeshData& a, const MeshData& b);

} // namespace vkmorph
