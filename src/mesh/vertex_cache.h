// Triangle order for the rasterizer's vertex reuse: meshoptimizer's vertex-cache optimisation (Forsyth-like),
// applied to the triangles the surface pass draws. lavapipe shades each vertex once per batch of indices it
// finds it in, so a mesh whose triangles come in file order (a scan, a decimation) shades most vertices two or
// three times; the Stanford bunny's raster pass went from 16-18 ms to 10-11 ms at 512 x 512 (README: Performance).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "mesh/mesh.h"

namespace vkmorph {

// Past this many triangles the order is left as it is: the pass would add a copy of the index array to the
// memory peak and seconds to the start-up, and the cull pass already thins such meshes.
constexpr std::size_t kLargestReordered = 4'000'000;

// Reorders mesh.triangles (the same triangles, each with its corners in the same cyclic order) for vertex reuse,
// unless the mesh has more than kLargestReordered triangles. Returns whether it did.
bool optimizeTriangleOrder(MeshData& mesh);

// The same order as a new array, the triangles left as they are (so that it can be made on a thread while others
// read them); nothing where optimizeTriangleOrder would leave the order as it is.
std::optional<std::vector<std::uint32_t>> vertexCacheOrder(const std::vector<std::uint32_t>& triangles,
                                                          std::size_t vertexCount);

} // namespace vkmorph
