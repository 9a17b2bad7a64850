// Splitting one OBJ polygon into triangles.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace vkmorph {

// Appends the triangles of `polygon` (indices into `positions`) to `out`, 3 indices each, with the polygon's own
// winding. Ear clipping in the plane of the polygon's Newell normal, so concave simple polygons come out right:
// every triangle lies inside the polygon and together they cover it. Repeated vertices are dropped first (a
// polygon that walks the same loop several times counts once); a polygon with nothing left to split yields
// nothing, and one whose remainder has no ear (self-intersecting, collinear) is fanned rather than dropped. The work
// is bounded by a constant per vertex: past it (convex faces of more than 2048 vertices, say) the rest is fanned.
void triangulatePolygon(const std::vector<glm::vec3>& positions, std::span<const std::uint32_t> polygon,
                        std::vector<std::uint32_t>& out);

} // namespace vkmorph
