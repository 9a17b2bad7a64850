#include "correspond/closest_point.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace vkmorph {

namespace {

// Closest point of segment (a, b) to p, as the weight t of b (a + t (b - a)).
float segmentParameter(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    if (!(len2 > 0.0f)) return 0.0f;
    return glm::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f);
}

float distance2(const glm::vec3& x, const glm::vec3& y) {
    const glm::vec3 d = x - y;
    return glm::dot(d, d);
}

// The nearest of the three edges: what a triangle with no area reduces to.
TrianglePoint closestOnEdges(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const float tab = segmentParameter(p, a, b), tbc = segmentParameter(p, b, c), tca = segmentParameter(p, c, a);
    const TrianglePoint candidates[3] = {
        {a + tab * (b - a), {1.0f - tab, tab, 0.0f}},
        {b + tbc * (c - b), {0.0f, 1.0f - tbc, tbc}},
        {c + tca * (a - c), {tca, 0.0f, 1.0f - tca}},
    };
    int best = 0;
    for (int i = 1; i < 3; ++i)
        if (distance2(p, candidates[i].point) < distance2(p, candidates[best].point)) best = i;
    return candidates[best];
}

} // namespace

TrianglePoint closestPointOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    // Voronoi regions of the corners, then of the edges, then the face (the classic region test, e.g. Ericson,
    // Real-Time Collision Detection 5.1.5). Each edge case divides by |edge|^2 and the face case by |ab x ac|^2,
    // which vanish only for degenerate triangles: those are caught first.
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const glm::vec3 n = glm::cross(ab, ac);
    const float n2 = glm::dot(n, n);
    const float scale = glm::dot(ab, ab) * glm::dot(ac, ac);
    if (!(n2 > 1e-12f * scale) || !std::isfinite(n2)) return closestOnEdges(p, a, b, c);

    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f) return {a, {1, 0, 0}};

    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3) return {b, {0, 1, 0}};

    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) {
        const float v = d1 / (d1 - d3);
        return {a + v * ab, {1.0f - v, v, 0.0f}};
    }

    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6) return {c, {0, 0, 1}};

    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) {
        const float w = d2 / (d2 - d6);
        return {a + w * ac, {1.0f - w, 0.0f, w}};
    }

    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f) {
        const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {b + w * (c - b), {0.0f, 1.0f - w, w}};
    }

    const float denom = 1.0f / (va + vb + vc);
    const float v = vb * denom, w = vc * denom;
    return {a + ab * v + ac * w, {1.0f - v - w, v, w}};
}

} // namespace vkmorph
