// Nearest-surface queries on a triangle mesh, through a bounding volume hierarchy over its triangles: what makes
// projection and Hausdorff measurement O(n log m) instead of O(n m).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

namespace vkmorph {

struct SurfaceHit {
    static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

    std::uint32_t triangle = none; // index of the triangle (its corners are triangles[3t .. 3t+2]); none: no hit
    glm::vec3 barycentric{0.0f};   // weights of that triangle's three corners, in the order of the triangle list
    glm::vec3 point{0.0f};
    float distanceSquared = std::numeric_limits<float>::infinity();

    bool found() const { return triangle != none; }
};

class TriangleBvh {
public:
    // Builds the hierarchy over `triangles` (3 indices into `positions` each; indices must be in range). Keeps its
    // own copy of the corners, so the arguments may go away. O(F log F).
    TriangleBvh(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& triangles);

    // The point of the surface nearest to p among those closer than maxDistance; not found() when there is none
    // (or the mesh has no triangles). Ties go to whichever triangle is met first, deterministically.
    SurfaceHit closest(const glm::vec3& p, float maxDistance = std::numeric_limits<float>::infinity()) const;

    // Whether some point of the surface lies within `radius` of p (inclusive). Stops at the first triangle that
    // does, so it is much cheaper than closest() when the answer is yes.
    bool anyWithin(const glm::vec3& p, float radius) const;

    // The first point of the surface on the ray origin + s * direction for 0 < s <= maxDistance (direction of unit
    // length, so distanceSquared is s squared), leaving out triangle `skip` (the one the ray starts on); not
    // found() when there is none. Ties go to whichever triangle is met first, deterministically.
    SurfaceHit firstHit(const glm::vec3& origin, const glm::vec3& direction, float maxDistance,
                        std::uint32_t skip = SurfaceHit::none) const;

    bool empty() const { return nodes_.empty(); }

private:
    struct Node {
        glm::vec3 min, max;
        std::uint32_t first; // leaf: first entry in corners_/ids_; inner: index of the left child (right is first+1)
        std::uint32_t count; // leaf: number of triangles (> 0); inner: 0
    };
    void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, std::vector<glm::vec3>& centroids);

    std::vector<Node> nodes_;
    std::vector<glm::vec3> corners_;    // 3 per triangle, in hierarchy order
    std::vector<std::uint32_t> ids_;    // original triangle index, in hierarchy order
};

} // namespace vkmorph
