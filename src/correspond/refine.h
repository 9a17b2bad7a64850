// Adaptive subdivision of a TwoEndedMesh until, at each triangle's projected end, its edges and faces lie on the
// surface they were projected onto.
//
// Why it is needed: projecting a triangle's corners onto another surface puts the corners on it, but not the
// flat triangle between them. Where a big triangle spans finer detail of the other surface, or a concavity, or
// where closest-point projection jumps (two corners on either side of a ridge of the other mesh's medial axis land
// far apart), the chord leaves the surface. Splitting such edges, and placing each new vertex on the surface
// again, shrinks the chords until they follow it; jumps, which no splitting mends, are torn (below).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "correspond/two_ended_mesh.h"

namespace vkmorph {

struct RefineLimits {
    float tolerance[2] = {0.0f, 0.0f}; // per end: how far a sample of a triangle may be from the surface
    float spacing[2] = {0.0f, 0.0f};   // per end: the largest distance between a triangle's samples
    float maxStretch = 4.0f;           // an off-surface edge this many times longer at its projected end is torn
    int maxPasses = 10;                // each pass splits every flagged edge once, so edges shrink by up to 2^passes
    std::size_t maxVertices = 0;       // no pass starts that would go beyond this many vertices
    double chartJump = 1e-3;           // through a chart: an edge may be torn once this short there (see below)
};

inline constexpr const ChartTarget* noCharts[2] = {nullptr, nullptr};

// Points of one end's surface that the shared mesh must pass near at that end, beyond its own samples: for a
// morph drawn as one mesh through a chart, the other mesh's vertices and points along its edges (its creases and
// thin parts, which the mesh's own chords could cut across). Each has its place in the chart and on the surface;
// refine keeps `triangle` up to date as it splits.
struct ChartSamples {
    int end = 1;                         // the end whose surface they lie on (the triangles' projected end)
    std::vector<glm::dvec3> chart;       // in the common parameter space
    std::vector<glm::vec3> position;     // on that end's surface
    std::vector<std::uint32_t> triangle; // the mesh's triangle whose chart holds the sample; none (~0u): ignored
};

struct RefineReport {
    int passes = 0;                    // passes that split something
    std::size_t splits = 0;            // edges split, i.e. vertices added by splitting
    std::size_t limited = 0;           // edges still off the surface when a limit stopped the splitting (torn too)
    std::size_t leftOff = 0;           // through a chart: edges still off the surface at a limit, left whole
    std::size_t tornEdges = 0;         // edges torn
    std::size_t detachedTriangles = 0; // triangles detached from a neighbour at their projected end (through a
                                       // chart: removed, see below)
};

// Splits, pass by pass, every edge that has a point (sampled every `spacing` along it) farther than the tolerance
// from its projected end's surface, and the longest edge of every triangle with such an interior point (on a
// barycentric grid of the same spacing). When no sample is off, no point of the triangle is farther than
// tolerance + spacing / sqrt(3), the distance to a surface being 1-Lipschitz: that is the bound on fidelity.
// Triangles are re-split by the usual 1-, 2- and 3-edge patterns, so the mesh stays conforming (no T-junctions)
// and keeps its orientation. A new vertex is the edge midpoint at the exact end (on the same flat triangle, so
// exact again) and, at the projected end, the projection of that midpoint, unless that lands far from where the
// edge's two projected ends are (a jump across the medial axis), where it is the projection of the projected
// chord's midpoint, which walks along the surface instead. Only triangles made by the last pass are examined again.
//
// Some edges cannot be mended by splitting: where the projection jumps across the other surface's medial axis
// (the two sides of a thin part, the two flanks of a ridge), every split leaves one half still spanning the jump,
// whose chord cuts through the inside or across empty space. Such an edge shows itself by its stretch: split
// again and again, its length at the exact end halves while at the projected end it stays. So an off-surface
// edge stretched more than maxStretch times, and whatever is left off the surface when a limit stops the
// splitting, is torn instead: each triangle beside it is detached from the other at the projected end (see
// tear() in refine.cpp) and laid flat on the surface. At the exact end the two sides still meet, so nothing
// shows there; in between, a crack opens along the tear (the other mesh's triangles are there to cover it).
//
// With `charts` (a morph through a common parameterisation, mesh.chart filled in), a new vertex's projected
// point is instead the chart's map at the average of the edge's two parameters: the map is continuous, so splitting
// always mends an edge and only edges with both corners where the map fell back (viaClosest: a filled hole), and
// already shorter than chartJump in the chart, are torn by their stretch (the fall-back jumps only at the hole's
// centre); the rest are split until they lie on the surface or a limit stops it. There the triangles beside a torn
// edge, a small disc about the hole's centre in the chart, are removed instead of detached, and the disc's rim is
// drawn onto one point at the exact end (its corners' mean), so that the surface stays closed there and opens as
// one puncture whose rim goes to the hole's rim; at the projected end each of the disc's rim points goes onto the
// hole rim's nearest vertex (ChartTarget::rimVertex), so that the puncture's rim has no more edges than the hole's.
//
// With `samples` (through a chart only), a triangle is also split at its longest edge while one of the samples in
// it is farther than the tolerance from the triangle's point at the same place in the chart (central projection
// onto the chart triangle, so linear in the chart as the map of an edge's midpoint is): both distances of the
// Hausdorff measure are then bounded by the refinement, not only the one from the mesh to the surface.
RefineReport refine(TwoEndedMesh& mesh, const ProjectionTarget (&targets)[2], const RefineLimits& limits,
                    const ChartTarget* const (&charts)[2] = noCharts, ChartSamples* samples = nullptr);

} // namespace vkmorph
