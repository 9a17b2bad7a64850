#include "mesh/vertex_cache.h"

#include <cstdlib>
#include <string>
#include <vector>

#include <meshoptimizer.h>

namespace vkmorph {

bool optimizeTriangleOrder(Mesh& mesh) {
    if (const char* off = std::getenv("VKMORPH_NO_REORDER"); off && *off && std::string(off) != "0") return false;
    if (mesh.triangles.size() < 3 || mesh.triangleCount() > kLargestReordered) return false;
    std::vector<std::uint32_t> ordered(mesh.triangles.size());
    meshopt_optimizeVertexCache(ordered.data(), mesh.triangles.data(), mesh.triangles.size(), mesh.vertexCount());
    mesh.triangles.swap(ordered);
    return true;
}

} // namespace vkmorph
