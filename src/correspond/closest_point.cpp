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

TrianglePoint closestPointOnTriangle(const glm::vec3& pf, const glm::vec3& af, const glm::vec3& bf, const glm::vec3& cf) {
    // Voronoi regions of the corners, then of the edges, then the face (the classic region test, e.g. Ericson,
    // Real-Time Collision Detection 5.1.5). Each edge case divides by |edge|^2 and the face case by |ab x ac|^2,
    // which vanish only for degenerate triangles: those are caught first. In double: the region tests subtract
    // products that nearly cancel on slivers (which refinement makes), and in float that misplaces the point by
    // up to 1e-5 of the triangle's size; the cost is the same on any 64-bit CPU.
    using glm::dvec3;
    const dvec3 p(pf), a(af), b(bf), c(cf);
    const dvec3 ab = b - a, ac = c - a, ap = p - a;
    const dvec3 n = glm::cross(ab, ac);
    const double n2 = glm::dot(n, n);
    const double scale = glm::dot(ab, ab) * glm::dot(ac, ac);
    if (!(n2 > 1e-20 * scale) || !std::isfinite(n2)) return closestOnEdges(pf, af, bf, cf);
    auto result = [](const dvec3& point, double u, double v, double w) {
        return TrianglePoint{glm::vec3(point), glm::vec3(float(u), float(v), float(w))};
    };

    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0) return {af, {1, 0, 0}};

    const dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3) return {bf, {0, 1, 0}};

    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        const double v = d1 / (d1 - d3);
        return result(a + v * ab, 1.0 - v, v, 0.0);
    }

    const dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6) return {cf, {0, 0, 1}};

    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        const double w = d2 / (d2 - d6);
        return result(a + w * ac, 1.0 - w, 0.0, w);
    }

    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return result(b + w * (c - b), 0.0, 1.0 - w, w);
    }

    const double denom = 1.0 / (va + vb + vc);
    const double v = vb * denom, w = vc * denom;
    return result(a + ab * v + ac * w, 1.0 - v - w, v, w);
}

} // namespace vkmorph
