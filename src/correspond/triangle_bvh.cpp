#include "correspond/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "correspond/closest_point.h"

namespace vkmorph {

namespace {

// Small leaves: a triangle test costs a few box tests, and closest-point queries prune well on tight boxes.
constexpr std::uint32_t leafSize = 4;

float boxDistance2(const glm::vec3& p, const glm::vec3& min, const glm::vec3& max) {
    const glm::vec3 d = glm::max(glm::max(min - p, p - max), glm::vec3(0.0f));
    return glm::dot(d, d);
}

// Where the ray enters the box, as a distance along it, or infinity where it misses the box within `limit`.
float rayBoxEntry(const glm::vec3& origin, const glm::vec3& inverse, const glm::vec3& min, const glm::vec3& max,
                  float limit) {
    float near = 0.0f, far = limit;
    for (int axis = 0; axis < 3; ++axis) {
        if (std::isinf(inverse[axis])) { // parallel to the slab: inside it or never
            if (origin[axis] < min[axis] || origin[axis] > max[axis]) return INFINITY;
            continue;
        }
        float a = (min[axis] - origin[axis]) * inverse[axis], b = (max[axis] - origin[axis]) * inverse[axis];
        near = std::max(near, std::min(a, b));
        far = std::min(far, std::max(a, b));
    }
    return near <= far ? near : INFINITY;
}

// The distance along the ray to triangle (a, b, c) (Moller-Trumbore), or infinity where it misses.
float rayTriangle(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& a, const glm::vec3& b,
                  const glm::vec3& c, glm::vec3& barycentric) {
    const glm::vec3 e1 = b - a, e2 = c - a, p = glm::cross(direction, e2);
    const float det = glm::dot(e1, p);
    if (det == 0.0f) return INFINITY;
    const float inv = 1.0f / det;
    const glm::vec3 s = origin - a;
    const float u = glm::dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f) return INFINITY;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(direction, q) * inv;
    if (v < 0.0f || u + v > 1.0f) return INFINITY;
    barycentric = glm::vec3(1.0f - u - v, u, v);
    return glm::dot(e2, q) * inv;
}

} // namespace

TriangleBvh::TriangleBvh(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& triangles) {
    const auto count = static_cast<std::uint32_t>(triangles.size() / 3);
    if (count == 0) return;
    std::vector<glm::vec3> centroids(count);
    corners_.resize(3 * std::size_t(count));
    ids_.resize(count);
    std::iota(ids_.begin(), ids_.end(), 0u);
    for (std::uint32_t t = 0; t < count; ++t) {
        for (int k = 0; k < 3; ++k) corners_[3 * t + k] = positions[triangles[3 * t + k]];
        centroids[t] = (corners_[3 * t] + corners_[3 * t + 1] + corners_[3 * t + 2]) / 3.0f;
    }
    nodes_.reserve(2 * std::size_t(count / leafSize + 1));
    nodes_.push_back({});
    build(0, 0, count, centroids);

    // Put the corners in hierarchy order so that a leaf's triangles sit together in memory.
    std::vector<glm::vec3> ordered(corners_.size());
    for (std::uint32_t i = 0; i < count; ++i)
        for (int k = 0; k < 3; ++k) ordered[3 * i + k] = corners_[3 * std::size_t(ids_[i]) + k];
    corners_ = std::move(ordered);
}

// Splits at the median centroid along the box's longest axis: a balanced tree whatever the triangle sizes, which
// bounds the query depth on meshes with very uneven tessellation (fandisk's flat faces next to its fillets).
void TriangleBvh::build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, std::vector<glm::vec3>& centroids) {
    glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
    glm::vec3 clo = lo, chi = hi;
    for (std::uint32_t i = begin; i < end; ++i) {
        const std::uint32_t t = ids_[i];
        for (int k = 0; k < 3; ++k) {
            lo = glm::min(lo, corners_[3 * std::size_t(t) + k]);
            hi = glm::max(hi, corners_[3 * std::size_t(t) + k]);
        }
        clo = glm::min(clo, centroids[t]);
        chi = glm::max(chi, centroids[t]);
    }
    nodes_[node].min = lo;
    nodes_[node].max = hi;
    if (end - begin <= leafSize) {
        nodes_[node].first = begin;
        nodes_[node].count = end - begin;
        return;
    }
    const glm::vec3 extent = chi - clo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(ids_.begin() + begin, ids_.begin() + mid, ids_.begin() + end,
                     [&](std::uint32_t x, std::uint32_t y) { return centroids[x][axis] < centroids[y][axis]; });
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({});
    nodes_.push_back({});
    nodes_[node].first = left;
    nodes_[node].count = 0;
    build(left, begin, mid, centroids);
    build(left + 1, mid, end, centroids);
}

SurfaceHit TriangleBvh::closest(const glm::vec3& p, float maxDistance) const {
    SurfaceHit hit;
    if (nodes_.empty()) return hit;
    float best = maxDistance * maxDistance; // infinity stays infinity
    struct Entry {
        std::uint32_t node;
        float distance2;
    };
    Entry stack[64]; // the tree is balanced: depth ~ log2(F / leafSize) + 1, far below 64 for any 32-bit count
    int top = 0;
    stack[top++] = {0, boxDistance2(p, nodes_[0].min, nodes_[0].max)};
    while (top > 0) {
        const Entry e = stack[--top];
        if (!(e.distance2 < best)) continue;
        const Node& n = nodes_[e.node];
        if (n.count > 0) {
            for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
                const TrianglePoint tp = closestPointOnTriangle(p, corners_[3 * std::size_t(i)],
                                                                corners_[3 * std::size_t(i) + 1],
                                                                corners_[3 * std::size_t(i) + 2]);
                const glm::vec3 d = tp.point - p;
                const float d2 = glm::dot(d, d);
                if (d2 < best) {
                    best = d2;
                    hit = {ids_[i], tp.barycentric, tp.point, d2};
                }
            }
            continue;
        }
        // Nearer child on top of the stack, so it is searched first and tightens `best` for the other.
        const float dl = boxDistance2(p, nodes_[n.first].min, nodes_[n.first].max);
        const float dr = boxDistance2(p, nodes_[n.first + 1].min, nodes_[n.first + 1].max);
        if (dl <= dr) {
            if (dr < best) stack[top++] = {n.first + 1, dr};
            if (dl < best) stack[top++] = {n.first, dl};
        } else {
            if (dl < best) stack[top++] = {n.first, dl};
            if (dr < best) stack[top++] = {n.first + 1, dr};
        }
    }
    return hit;
}

bool TriangleBvh::anyWithin(const glm::vec3& p, float radius) const {
    if (nodes_.empty()) return false;
    const float r2 = radius * radius;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        if (boxDistance2(p, n.min, n.max) > r2) continue;
        if (n.count > 0) {
            for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
                const TrianglePoint tp = closestPointOnTriangle(p, corners_[3 * std::size_t(i)],
                                                                corners_[3 * std::size_t(i) + 1],
                                                                corners_[3 * std::size_t(i) + 2]);
                const glm::vec3 d = tp.point - p;
                if (glm::dot(d, d) <= r2) return true;
            }
            continue;
        }
        // Nearer child last, so it is popped first.
        const float dl = boxDistance2(p, nodes_[n.first].min, nodes_[n.first].max);
        const float dr = boxDistance2(p, nodes_[n.first + 1].min, nodes_[n.first + 1].max);
        if (dl <= dr) {
            stack[top++] = n.first + 1;
            stack[top++] = n.first;
        } else {
            stack[top++] = n.first;
            stack[top++] = n.first + 1;
        }
    }
    return false;
}

SurfaceHit TriangleBvh::firstHit(const glm::vec3& origin, const glm::vec3& direction, float maxDistance,
                                 std::uint32_t skip) const {
    SurfaceHit hit;
    if (nodes_.empty()) return hit;
    glm::vec3 inverse;
    for (int axis = 0; axis < 3; ++axis) inverse[axis] = direction[axis] != 0.0f ? 1.0f / direction[axis] : INFINITY;
    float best = maxDistance;
    struct Entry {
        std::uint32_t node;
        float entry;
    };
    Entry stack[64];
    int top = 0;
    stack[top++] = {0, rayBoxEntry(origin, inverse, nodes_[0].min, nodes_[0].max, best)};
    while (top > 0) {
        const Entry e = stack[--top];
        if (!(e.entry <= best)) continue;
        const Node& n = nodes_[e.node];
        if (n.count > 0) {
            for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
                if (ids_[i] == skip) continue;
                glm::vec3 barycentric(0.0f);
                const float s = rayTriangle(origin, direction, corners_[3 * std::size_t(i)],
                                            corners_[3 * std::size_t(i) + 1], corners_[3 * std::size_t(i) + 2],
                                            barycentric);
                if (s > 0.0f && s < best) {
                    best = s;
                    hit = {ids_[i], barycentric, origin + s * direction, s * s};
                }
            }
            continue;
        }
        // Nearer child on top of the stack.
        const float el = rayBoxEntry(origin, inverse, nodes_[n.first].min, nodes_[n.first].max, best);
        const float er = rayBoxEntry(origin, inverse, nodes_[n.first + 1].min, nodes_[n.first + 1].max, best);
        if (el <= er) {
            if (er <= best) stack[top++] = {n.first + 1, er};
            if (el <= best) stack[top++] = {n.first, el};
        } else {
            if (el <= best) stack[top++] = {n.first, el};
            if (er <= best) stack[top++] = {n.first + 1, er};
        }
    }
    return hit;
}

} // namespace vkmorph
