#include "mesh/mesh.h"

#include <algorithm>
#include <numeric>

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace vkmorph {

float Bounds::diagonal() const { return glm::length(extent()); }

Bounds computeBounds(const MeshData& mesh) {
    if (mesh.positions.empty()) return {};
    Bounds b{mesh.positions.front(), mesh.positions.front()};
    for (const glm::vec3& p : mesh.positions) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

Bounds merge(const Bounds& a, const Bounds& b) { return {glm::min(a.min, b.min), glm::max(a.max, b.max)}; }

std::vector<glm::vec3> computeNormals(const std::vector<glm::vec3>& positions,
                                      const std::vector<std::uint32_t>& triangles) {
    // Doubles, so that tiny or huge models neither underflow nor lose the small faces next to big ones.
    std::vector<glm::dvec3> sums(positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const std::uint32_t i0 = triangles[t], i1 = triangles[t + 1], i2 = triangles[t + 2];
        const glm::dvec3 p0(positions[i0]), p1(positions[i1]), p2(positions[i2]);
        // Unnormalised: its length is twice the triangle's area, which is the weight we want.
        const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
        sums[i0] += n;
        sums[i1] += n;
        sums[i2] += n;
    }

    std::vector<glm::vec3> normals(positions.size());
    for (std::size_t i = 0; i < sums.size(); ++i) {
        const double len = glm::length(sums[i]);
        normals[i] = len > 0.0 && std::isfinite(len) ? glm::vec3(sums[i] / len) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return normals;
}

bool sameTopology(const MeshData& a, const MeshData& b) {
    if (a.positions.size() != b.positions.size()) return false;
    if (!a.polygons.empty() || !b.polygons.empty()) return a.polygons == b.polygons;
    return a.triangles == b.triangles;
}

bool isClosedSurface(const MeshData& mesh) {
    if (mesh.closed) return *mesh.closed;
    if (mesh.triangles.empty()) return false;
    // The directed edges bucketed by their first vertex (a counting sort: linear in the size), each bucket sorted:
    // then every edge must be unique in its bucket and its reverse in the bucket of its second vertex.
    const std::size_t n = mesh.positions.size();
    std::vector<std::size_t> start(n + 1, 0);
    for (std::size_t i = 0; i < mesh.triangles.size(); i += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.triangles[i + k], b = mesh.triangles[i + (k + 1) % 3];
            if (a == b || a >= n || b >= n) return false; // a degenerate triangle
            ++start[a + 1];
        }
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<std::uint32_t> to(mesh.triangles.size());
    {
        std::vector<std::size_t> next(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < mesh.triangles.size(); i += 3)
            for (int k = 0; k < 3; ++k) to[next[mesh.triangles[i + k]]++] = mesh.triangles[i + (k + 1) % 3];
    }
    auto bucket = [&](std::uint32_t a) {
        return std::pair(to.begin() + static_cast<std::ptrdiff_t>(start[a]),
                         to.begin() + static_cast<std::ptrdiff_t>(start[a + 1]));
    };
    for (std::uint32_t a = 0; a < n; ++a) {
        auto [first, last] = bucket(a);
        std::sort(first, last);
        if (std::adjacent_find(first, last) != last) return false; // an edge used twice the same way
    }
    for (std::uint32_t a = 0; a < n; ++a) {
        auto [first, last] = bucket(a);
        for (auto b = first; b != last; ++b) {
            auto [rfirst, rlast] = bucket(*b);
            if (!std::binary_search(rfirst, rlast, a)) return false; // a boundary
        }
    }
    return true;
}

} // namespace vkmorph
