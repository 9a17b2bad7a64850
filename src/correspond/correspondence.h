// Morphing between any two meshes: the pair of vertex arrays and the one shared triangle list that the GPU morph
// pass interpolates, built once per morph on the CPU.
//
// The method for different topologies is a two-way closest-point projection (see projection.h for why that one):
// A's triangles are drawn with A's vertices going to their closest points on B, and B's triangles with B's
// vertices coming from their closest points on A, both refined until they lie on the surface they were projected
// onto. So at t=0 the shape is A (plus B's triangles lying on A) and at t=1 it is B (plus A's lying on B).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "mesh/mesh.h"

namespace vkmorph {

enum class CorrespondenceMethod {
    Auto,    // vertex by vertex when the two have the same vertices and triangles, else Sphere, else TwoWay
    Index,   // the original program's mode, kept to show the difference: vertex i of A goes to vertex i % nB of B
    Project, // one-sided: A's triangles, refined, with A's vertices going to their closest points on B
    TwoWay,  // A's and B's triangles together, each projected onto the other mesh at its other end
    Sphere,  // A's and B's triangles together, each mapped through a common spherical parameterisation (genus 0)
};

// "auto", "index", "project", "two-way", "sphere": the names the CLI and job files use.
std::string_view methodName(CorrespondenceMethod method);
// The method with that name, or none.
std::optional<CorrespondenceMethod> parseMethod(std::string_view name);

// What the GPU interpolates.
struct MorphTopology {
    Mesh start;         // positions and normals at t=0; triangles (and edges) are the shared list
    Mesh end;           // positions and normals at t=1, same vertex count, the same triangles and edges
    std::string method; // what was done, in words, for `vkmorph info`
    double seconds = 0; // how long building it took
};

// Builds the morph from a to b (as given: align them first, see align.h). Texture coordinates and colours are
// carried at an end when that end's mesh has them. Throws an Input Error naming the mesh when a method that needs
// triangles meets a mesh without any, or when a mesh has no vertices at all.
//
// Index: the shared mesh is A (its vertices, triangles, edges); end vertex i is B's vertex i % nB, so a longer B
// is truncated and a shorter one repeated cyclically. Visibly wrong unless the meshes correspond by index.
// Auto: same vertex count and same triangles gives the two meshes unchanged ("vertex by vertex"); else Sphere
// when both meshes can be made closed genus-0 manifolds (a continuous map: no cracks between the ends), else
// TwoWay, whose method string then says why not ("two-way closest-point projection (no sphere map: teapot.obj:
// 4 pieces): …"). Sphere asked for explicitly falls back the same way.
MorphTopology buildCorrespondence(const Mesh& a, const Mesh& b, CorrespondenceMethod method = CorrespondenceMethod::Auto);

} // namespace vkmorph
