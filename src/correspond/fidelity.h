// How faithful a morph's end shapes are to the meshes they stand for: symmetric Hausdorff distance between
// surfaces, measured on points sampled densely on the triangles (vertices alone would miss chords that cut across
// the other surface's concavities, exactly the error projection makes).
#pragma once

#include <optional>

#include "core/report.h"
#include "correspond/correspondence.h"
#include "mesh/mesh.h"

namespace vkmorph {


// The default sample spacing, as a fraction of the diagonal: a measured value is below the true one by at most
// spacing / sqrt(3) (see directedHausdorff), 0.06 % of the diagonal, and never above it.
inline constexpr double fidelitySpacing = 0.001;

// hausdorff(surface, input) as a fraction of input's bounding-box diagonal, sampled at `spacing` x that diagonal:
// one end of a Fidelity.
double relativeHausdorff(const MeshData& surface, const MeshData& input, double spacing = fidelitySpacing);

// The same where it is above `goal` (a fraction of the diagonal), with the same guarantee; nullopt where it is not
// (the distance is then at most goal + spacing / sqrt(3) of the diagonal). Deciding that takes far fewer samples
// than measuring it where the surfaces are near: a piece is settled once its bound is within the goal.
std::optional<double> relativeHausdorffAbove(const MeshData& surface, const MeshData& input, double goal,
                                             double spacing = fidelitySpacing);

// The morph's ends against the inputs, with a spacing of `spacing` x that input's diagonal.
Fidelity measureFidelity(const MorphTopology& topology, const MeshData& a, const MeshData& b, double spacing = fidelitySpacing);
// The same for a segment's two shapes.
Fidelity measureFidelity(const MeshData& start, const MeshData& end, const MeshData& a, const MeshData& b,
                         double spacing = fidelitySpacing);

// max over points x of the surface of `from` of the distance from x to the surface of `to`, sampled densely:
// the distance is taken at every vertex of `from` that a triangle uses, then each triangle is split in four at its edge midpoints, and
// each piece again, with the distance taken at every new midpoint, until the piece is no longer than `spacing` (a
// distance, in the meshes' units) on any side, except that a piece is left alone as soon as its corners' distances
// prove (the distance is 1-Lipschitz) that no point of it is more than spacing / sqrt(3) beyond the largest
// distance found so far. So the result is exact up to spacing / sqrt(3) below, where a grid of that spacing costs
// only where the answer is decided. Distances to `to` are exact (closest point on its triangles, through a
// hierarchy). A mesh with no triangles counts as its vertices, both as samples and as a target. 0 when `from` is
// empty; infinity when `to` is empty and `from` is not.
double directedHausdorff(const MeshData& from, const MeshData& to, double spacing);

// max(directedHausdorff(x, y), directedHausdorff(y, x)), with the same guarantee; faster than the two apart,
// since whichever direction is larger prunes the other.
double hausdorff(const MeshData& x, const MeshData& y, double spacing);
// hausdorff(x, y, spacing) where it is above `floor` (a distance), else `floor`.
double hausdorff(const MeshData& x, const MeshData& y, double spacing, double floor);

} // namespace vkmorph
