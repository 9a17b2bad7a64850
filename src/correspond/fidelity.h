// How faithful a morph's end shapes are to the meshes they stand for: symmetric Hausdorff distance between
// surfaces, measured on points sampled densely on the triangles (vertices alone would miss chords that cut across
// the other surface's concavities, exactly the error projection makes).
#pragma once

#include "correspond/correspondence.h"
#include "mesh/mesh.h"

namespace vkmorph {

// Both as fractions of the bounding-box diagonal of the input they are compared with.
struct Fidelity {
    double start = 0; // Hausdorff(topology.start, a) / diagonal(a)
    double end = 0;   // Hausdorff(topology.end, b) / diagonal(b)
};

// The default sample spacing, as a fraction of the diagonal: a measured value can be below the true one by at most
// spacing / sqrt(3) (see directedHausdorff), 0.06 % of the diagonal.
inline constexpr double fidelitySpacing = 0.001;

// The morph's ends against the inputs, sampled every `spacing` x diagonal.
Fidelity measureFidelity(const MorphTopology& topology, const Mesh& a, const Mesh& b, double spacing = fidelitySpacing);

// max over points x of `from` of the distance from x to the surface of `to`. The points are a barycentric grid on
// each triangle of `from`, fine enough that no grid cell has an edge longer than `spacing` (a distance, in the
// meshes' units), so every point of the
// surface is within spacing / sqrt(3) of a sample and (distance being 1-Lipschitz) the result is below the true
// value by at most that. Distances to `to` are exact (closest point on its triangles, through a hierarchy).
// A mesh with no triangles counts as its vertices, both as samples and as a target. 0 when `from` is empty;
// infinity when `to` is empty and `from` is not.
double directedHausdorff(const Mesh& from, const Mesh& to, double spacing);

// max(directedHausdorff(x, y), directedHausdorff(y, x)).
double hausdorff(const Mesh& x, const Mesh& y, double spacing);

} // namespace vkmorph
