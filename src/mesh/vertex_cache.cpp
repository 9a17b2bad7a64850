#include "mesh/vertex_cache.h"

#include <cstdlib>
#include <string>
#include <vector>

#include <meshoptimizer.h>

namespace vkmorph {

std::optional<std::vector<std::uint32_t>> vertexCacheOrder(const std::vector<std::uint32_t>& triangles,
                                                          std::size_t vertexCount) {
    if (triangles.size() < 3 || triangles.size() / 3 > kLargestReordered) return std::nullopt;
    std::vector<std::uint32_t> ordered(triangles.size());
    meshopt_optimizeVertexCache(ordered.data(), triangles.data(), triangles.size(), vertexCount);
    return ordered;
}

bool optimizeTriangleOrder(MeshData& mesh) {
    std::optional<std::vector<std::uint32_t>> ordered = vertexCacheOrder(mesh.triangles, mesh.vertexCount());
    if (!ordered) return false;
    mesh.triangles.swap(*ordered);
    return true;
}

} // namespace vkmorph
