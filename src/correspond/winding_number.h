// The generalized winding number of a triangle soup (Jacobson, Kavan & Sorkine-Hornung 2013): the signed solid
// angle the triangles subtend at a point, over 4 pi. 1 inside a closed, outward-oriented surface, 0 outside, and a
// smooth value in between across holes, gaps and overlaps of open or messy meshes, so w > 0.5 is an inside that
// needs no watertight input. Evaluated through a hierarchy over the triangles whose far clusters count as their
// dipole (the area-weighted normal at the area-weighted centroid, the first term of Barill et al. 2018), near ones
// triangle by triangle.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace vkmorph {

class WindingNumber {
public:
    // `triangles`: 3 indices into `positions` each (in range). Keeps its own copy of the corners. O(F log F).
    WindingNumber(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& triangles);

    // The winding number at p. A cluster is taken as its dipole where p is farther than `accuracy` times the
    // cluster's radius from its centre (the error falls as 1 / accuracy^2; 0 would be the exact sum).
    double at(const glm::vec3& p, double accuracy = 2.0) const;

private:
    struct Node {
        glm::dvec3 center{0.0};  // area-weighted centroid of the triangles below
        glm::dvec3 dipole{0.0};  // sum of area-weighted normals (half the cross products)
        double radius = 0;       // of a ball about center holding every corner below
        std::uint32_t first = 0; // leaf: first triangle in corners_; inner: left child (right is first + 1)
        std::uint32_t count = 0; // leaf: triangles (> 0); inner: 0
    };
    void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, std::vector<glm::vec3>& centroids);

    std::vector<Node> nodes_;
    std::vector<glm::vec3> corners_; // 3 per triangle, in hierarchy order
};

} // namespace vkmorph
