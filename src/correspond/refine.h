// Adaptive subdivision of a TwoEndedMesh until, at each triangle's projected end, its edges and faces lie on the
// surface they were projected onto.
//
// Why it is needed: projecting a triangle's corners onto another surface puts the corners on it, but not the
// flat triangle between them. Where a big triangle spans finer detail of the other surface, or a concavity, or
// where closest-point projection jumps (two corners on either side of a ridge of the other mesh's medial axis land
// far apart), the chord leaves the surface. Splitting such edges, and placing each new vertex on the surface
// again, shrinks the chords until they follow it.
#pragma once

#include <cstddef>

#include "correspond/two_ended_mesh.h"

namespace vkmorph {

struct RefineLimits {
    float tolerance[2] = {0.0f, 0.0f}; // per end: how far an edge midpoint or triangle centroid may be from the surface
    int maxPasses = 10;                // each pass splits every flagged edge once, so edges shrink by up to 2^passes
    std::size_t maxVertices = 0;       // no pass starts that would go beyond this many vertices
};

struct RefineReport {
    int passes = 0;             // passes that split something
    std::size_t splits = 0;     // edges split, i.e. vertices added
    std::size_t unresolved = 0; // edges or faces still off the surface when a limit stopped the refinement
};

// Splits, pass by pass, every edge whose midpoint at the triangle's projected end is farther than the tolerance
// from that end's surface, and the longest edge of every triangle whose centroid is; triangles are re-split by
// the usual 1-, 2- and 3-edge patterns, so the mesh stays conforming (no T-junctions) and keeps its orientation.
// A new vertex is the edge midpoint at the exact end (on the same flat triangle, so exact again) and, at the
// projected end, the projection of that midpoint, unless that lands far from where the edge's two projected ends
// are (a jump across the medial axis), where it is the projection of the projected chord's midpoint, which walks
// along the surface instead. Only triangles made by the last pass are examined again.
RefineReport refine(TwoEndedMesh& mesh, const ProjectionTarget (&targets)[2], const RefineLimits& limits);

} // namespace vkmorph
