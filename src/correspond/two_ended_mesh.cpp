#include "correspond/two_ended_mesh.h"

namespace vkmorph {

SurfacePoint ProjectionTarget::project(const glm::vec3& p) const {
    const SurfaceHit hit = bvh.closest(p);
    // Only a mesh with no triangles (refused before any projection) or a non-finite p finds nothing.
    if (!hit.found()) return SurfacePoint{p};
    return interpolatePoint(mesh, hit.triangle, hit.barycentric);
}

} // namespace vkmorph
