// A common spherical parameterisation for genus-0 meshes: what makes a morph between two different meshes
// continuous, so that no edge tears in the frames between the ends (see buildSphereMorph in projection.h).
//
// Three steps, each its own function:
// 1. makeGenusZero: a closed genus-0 manifold from a mesh that nearly is one. Degenerate triangles (a repeated
//    corner) and loose vertices are dropped, a vertex where two fans of triangles touch (cow.obj has one) is split
//    into one copy per fan, and every hole is closed by a fan of triangles around a new centre vertex (the
//    bunny's five holes in its base), marked as filled so that the morph knows they are not the input's surface.
//    Anything else (several pieces, non-manifold edges, handles) is refused with the reason.
// 2. embedOnSphere: a bijection of that surface onto the unit sphere, piecewise linear on the chords: each vertex
//    gets a unit vector, and no triangle is flipped (every triangle's corners run counter-clockwise seen from
//    outside, det(a, b, c) > 0), so the spherical triangles tile the sphere once. First the surface is cut along
//    a simple cycle into two discs of about equal size, each a Tutte disc on its own hemisphere, the cut made again
//    from up to six seeds (fast; the test pairs were measured with it; one sparse Cholesky solve a cut). A
//    triangle too small on the sphere for the locator to place a direction in it (det(a, b, c) at most its walk's
//    tolerance, 1e-15) counts as flipped. Where the cut needed flipped triangles
//    repaired or every cut leaves some flipped (thin parts), mapOntoSphere (conformal_sphere.h): the mesh less one vertex's star is a disc, given a Tutte
//    embedding with positive weights (one-to-one by Floater's theorem) and put on the sphere by inverse
//    stereographic projection after a Möbius balancing; the weights are then reweighted by the stretch on the
//    sphere and the disc solved again, a few times, so that thin parts are not crowded into nothing; the few
//    triangles the sphere's curvature flips are repaired.
// 3. SphereLocator: which spherical triangle of an embedding holds a direction, and where in it (central
//    projection onto the chord triangle), so that a point of one mesh finds its partner on the other.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "correspond/triangle_bvh.h"
#include "mesh/mesh.h"

namespace vkmorph {

struct GenusZeroMesh {
    MeshData mesh;                        // a closed, consistently wound genus-0 manifold; only used vertices
    std::vector<std::uint8_t> filled; // per triangle: 1 where it closes a hole (no part of the input's surface)
    std::size_t holesFilled = 0;
    double filledArea = 0.0;          // the fill triangles' area over the input's (holes up to 5 % are filled)
    std::size_t pinchesSplit = 0;     // vertices split because several fans of triangles met there
    std::size_t degenerateDropped = 0; // triangles with a repeated corner left out
};

// The genus-0 surface of `mesh` (see above), or none with the reason in *whyNot ("3 pieces", "genus 2", …).
std::optional<GenusZeroMesh> makeGenusZero(const MeshData& mesh, std::string* whyNot = nullptr);

struct SphereEmbedding {
    std::vector<glm::dvec3> points; // per vertex of the GenusZeroMesh: a unit vector
    std::size_t repairedFlips = 0;  // triangles that came out flipped and were repaired
    double stretch = 0.0;           // L2 stretch of the map from the sphere onto the surface (1: none but scale)
    bool cut = false;               // made by the older method, two discs (stretch not measured)
};

// Embeds g (closed genus 0, as makeGenusZero makes it) on the unit sphere. The older method, only used when the
// first is refused (no test mesh needs it), may split edges of g (at their midpoints, on the same flat triangles,
// so the surface is unchanged; the new vertices' attributes are interpolated). None, with the reasons, when both
// are refused.
std::optional<SphereEmbedding> embedOnSphere(GenusZeroMesh& g, std::string* whyNot = nullptr);

// Triangles whose corners on the sphere are not counter-clockwise seen from outside (det(a, b, c) <= 0), and
// points that are not unit vectors (to 1e-9).
std::size_t flippedTriangles(const std::vector<std::uint32_t>& triangles, const std::vector<glm::dvec3>& sphere);
std::size_t offSphere(const std::vector<glm::dvec3>& sphere);

// A rotation R that best aligns the embedding of b with that of a, for points at equal positions (R * sb
// meets sa): the orthogonal Procrustes solution for the area-weighted correlations between sphere direction and
// (centred) position of each mesh, so that parts of the two shapes that point the same way (heads, feet) meet.
glm::dmat3 alignEmbeddings(const GenusZeroMesh& a, const std::vector<glm::dvec3>& sa, const GenusZeroMesh& b,
                           const std::vector<glm::dvec3>& sb);

class SphereLocator {
public:
    // Over an embedding with no flipped triangles; keeps copies.
    SphereLocator(const std::vector<std::uint32_t>& triangles, const std::vector<glm::dvec3>& sphere);

    struct Hit {
        std::uint32_t triangle = 0;
        glm::dvec3 barycentric{1.0, 0.0, 0.0}; // of the central projection of s onto the chord triangle
    };
    // The triangle whose spherical triangle holds the direction s (not necessarily unit), and where.
    Hit locate(const glm::dvec3& s) const;

private:
    std::vector<std::uint32_t> triangles_;
    std::vector<glm::dvec3> sphere_;
    std::vector<std::uint32_t> neighbour_; // 3 per triangle: across edge k (corners k, k + 1)
    TriangleBvh bvh_;
    std::uint32_t cells_ = 0;              // cube map of directions, cells_ x cells_ per face
    std::vector<std::uint32_t> cellStart_; // per cell: a triangle to start the walk from
};

} // namespace vkmorph
