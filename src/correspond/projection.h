// Closest-point projection between two meshes of any topology: the real correspondence methods behind
// buildCorrespondence.
//
// Why this method. The goal is fidelity at both ends: the t=0 shape within 0.5 % of the bounding-box diagonal of
// A in symmetric Hausdorff distance, the t=1 shape as close to B, for any pair, including meshes with holes,
// several components or non-manifold edges. Options considered:
// - One-sided projection (Blender's Shrinkwrap): subdivide A, move each vertex to its closest point on B. At t=0
//   it is exactly A, but at t=1 the parts of B that are nobody's closest point (the bunny's ears, seen from spot)
//   are missing, so the B-to-shape half of the Hausdorff distance is large: 21 % of the diagonal for spot to
//   bunny. Kept as CorrespondenceMethod::Project, to show that.
// - A common spherical parameterisation (Alexa; Kraevoy & Sheffer's cross-parameterisation; Praun & Hoppe): the
//   nicest in-between shapes and no cracks, but only for closed genus-0 manifolds. Closed genus 0 as given are
//   spot, homer and fandisk; cow is pinched at one vertex and the bunny has five holes in its base, both easily
//   repaired (sphere_param.h), so five of the seven test meshes qualify; suzanne (three pieces, a non-manifold
//   edge) and the teapot (four open pieces) do not. Resampling both onto one template would need a template fine
//   enough for 0.5 %; instead the sphere map reuses the two-way construction below with the sphere's continuous
//   map in place of closest points (buildSphereMorph): what `auto` uses for genus-0 pairs.
// - Two-way projection (chosen for every other pair): draw both meshes' triangles in one shared list. A's vertices
//   go from A to their closest points on B, B's vertices from their closest points on A to B. At t=0, A's
//   triangles are A itself and B's lie on A, so every point of A is covered exactly and the shape is within the
//   refinement bound of A; t=1 likewise. It needs nothing of the topology, so every pair works, and both
//   directions of the Hausdorff distance are bounded by construction rather than by luck. The price: about twice
//   the triangles; at each end the other mesh's triangles lie within the tolerance of the surface, so the end
//   frames can z-fight between two nearly coincident surfaces (shaded alike: same interpolated normals); and where
//   closest points jump, edges are torn (refine.h), which opens cracks in the frames between the ends. In between,
//   the parts of B that A lacks (ears) grow out of the nearest region of A.
// The projected triangles' chords leave the surface where a triangle spans finer detail or a concavity, or where
// the projection jumps across the other mesh's medial axis; refine.h subdivides the first two until they lie
// within the bound and tears the third.
//
// Normals at projected points are the target's vertex normals interpolated at the closest point, so a frame at
// t=0 shades like A; texture coordinates and colours are interpolated there too.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "correspond/correspondence.h"

namespace vkmorph {

struct ProjectionOptions {
    bool twoWay = true;        // false: A's triangles only (one-sided)
    // Refinement (see RefineLimits), as fractions of the target mesh's bounding-box diagonal: no sample farther
    // than `tolerance`, samples every `spacing`, so no point farther than 0.2 % + 0.4 % / sqrt(3) = 0.43 %.
    double tolerance = 0.002;
    double spacing = 0.004;
    double maxStretch = 4.0;   // off-surface edges stretched more than this are torn (see RefineLimits)
    int maxPasses = 10;        // refinement passes (see RefineLimits)
    std::size_t maxVertices = 4'000'000; // refinement stops before the shared mesh grows past this
    int sphereBase = -1; // the sphere map's one surface: 0 A's triangles, 1 B's, -1 chosen (buildSphereMorph)
    CorrespondenceStage stage; // told each stage of the sphere map as it begins, for a status line
};

// Builds the projection morph from a to b. Both must have triangles (an Input Error names the one that has none).
MorphTopology buildProjection(const MeshData& a, const MeshData& b, const ProjectionOptions& options = {});

// The continuous alternative for genus-0 pairs (sphere_param.h): both meshes made closed genus-0 manifolds
// (small holes closed, pinched vertices split), embedded on the unit sphere, the embeddings aligned, and then one
// surface: the triangles of one mesh (the base: one without filled holes, of two the one whose embedding crowds its
// surface most), each vertex going to the point of the other mesh at the same place on the sphere, refined until
// its chords lie on the other mesh and the other mesh's vertices and edge points lie on it (refine.h's samples).
// The map is continuous (a bijection between the two closed surfaces), so no edge is torn and every frame is one
// surface as closed as the base: exact at the base's end, within the refinement bound at the other. Where the map
// lands in a hole that the parameterisation closed (the bunny's base), the fill collapses radially onto the hole's
// rim instead (the closest point of the real surface where a fill triangle was split), and only at the hole's
// centre edges can tear: the hole opens as one puncture as t goes to 1. Two meshes that both have filled holes
// keep two parts, each mesh's triangles mapped onto the other. `options.sphereBase` picks the base instead. None,
// with the reason in *whyNot, when a mesh cannot be made genus 0 (several pieces, handles, non-manifold edges).
std::optional<MorphTopology> buildSphereMorph(const MeshData& a, const MeshData& b, const ProjectionOptions& options = {},
                                              std::string* whyNot = nullptr);

} // namespace vkmorph
