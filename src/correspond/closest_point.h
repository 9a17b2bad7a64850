// The closest point of one triangle to a query point: the primitive under every distance in src/correspond.
#pragma once

#include <glm/vec3.hpp>

namespace vkmorph {

struct TrianglePoint {
    glm::vec3 point{0.0f};       // the closest point itself
    glm::vec3 barycentric{0.0f}; // its weights for the corners a, b, c (sum 1, each >= 0)
};

// The point of triangle (a, b, c) nearest to p. Degenerate triangles (collinear or coincident corners) are treated
// as the segments between their corners, so the result is always finite for finite input.
TrianglePoint closestPointOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

} // namespace vkmorph
