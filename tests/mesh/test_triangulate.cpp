#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <random>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "mesh/triangulate.h"

namespace {

using Indices = std::vector<std::uint32_t>;

Indices triangulate(const std::vector<glm::vec3>& positions, const Indices& polygon) {
    Indices out;
    vkmorph::triangulatePolygon(positions, polygon, out);
    return out;
}

Indices iota(std::size_t n) {
    Indices i(n);
    std::iota(i.begin(), i.end(), 0u);
    return i;
}

std::vector<glm::vec3> inPlaneZ0(const std::vector<glm::vec2>& pts) {
    std::vector<glm::vec3> p;
    for (const auto& q : pts) p.emplace_back(q.x, q.y, 0.0f);
    return p;
}

double signedArea(const std::vector<glm::dvec2>& poly) {
    double a = 0.0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const auto& p = poly[i];
        const auto& q = poly[(i + 1) % poly.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return a / 2.0;
}

bool insidePolygon(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
    bool inside = false; // even-odd crossing count
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const auto& a = poly[i];
        const auto& b = poly[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
    }
    return inside;
}

// 2D coordinates of points of a plane through `origin` spanned by orthonormal u and v.
struct Plane {
    glm::dvec3 origin{0.0}, u{1, 0, 0}, v{0, 1, 0};
    glm::dvec2 project(const glm::vec3& p) const {
        const glm::dvec3 d = glm::dvec3(p) - origin;
        return {glm::dot(d, u), glm::dot(d, v)};
    }
};

// What must hold for a triangulation of a simple polygon: n-2 triangles, each inside the polygon and wound like
// it, covering exactly its area.
void checkTriangulation(const std::vector<glm::vec3>& positions, const Indices& polygon, const Indices& tris,
                        const Plane& plane = {}) {
    std::vector<glm::dvec2> poly;
    for (auto i : polygon) poly.push_back(plane.project(positions[i]));
    const double area = signedArea(poly);
    REQUIRE(tris.size() == 3 * (polygon.size() - 2));
    double sum = 0.0;
    for (std::size_t t = 0; t < tris.size(); t += 3) {
        const glm::dvec2 a = plane.project(positions[tris[t]]), b = plane.project(positions[tris[t + 1]]),
                         c = plane.project(positions[tris[t + 2]]);
        const double triArea = ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2.0;
        INFO("triangle " << t / 3 << ": " << tris[t] << " " << tris[t + 1] << " " << tris[t + 2]);
        CHECK(triArea * area > 0.0); // same winding as the polygon
        CHECK(insidePolygon(poly, (a + b + c) / 3.0));
        sum += std::abs(triArea);
    }
    CHECK(sum == Approx(std::abs(area)).epsilon(1e-9));
}

} // namespace

TEST_CASE("a triangle is passed through as it is", "[triangulate]") {
    const auto p = inPlaneZ0({{0, 0}, {1, 0}, {0, 1}});
    CHECK(triangulate(p, {0, 1, 2}) == Indices{0, 1, 2});
    CHECK(triangulate(p, {2, 1, 0}) == Indices{2, 1, 0});
}

TEST_CASE("fewer than three distinct vertices give no triangle", "[triangulate]") {
    const auto p = inPlaneZ0({{0, 0}, {1, 0}, {0, 1}});
    CHECK(triangulate(p, {}).empty());
    CHECK(triangulate(p, {0}).empty());
    CHECK(triangulate(p, {0, 1}).empty());
    CHECK(triangulate(p, {0, 0, 1}).empty());
    CHECK(triangulate(p, {0, 1, 0, 1}).empty());
    CHECK(triangulate(p, {2, 2, 2, 2, 2}).empty());
}

TEST_CASE("triangulatePolygon appends to what is already there", "[triangulate]") {
    const auto p = inPlaneZ0({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    Indices out = {7, 7, 7};
    vkmorph::triangulatePolygon(p, Indices{0, 1, 2, 3}, out);
    REQUIRE(out.size() == 9);
    CHECK(out[0] == 7);
}

TEST_CASE("a convex quad gives two triangles with its winding", "[triangulate]") {
    const auto p = inPlaneZ0({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    const Indices ccw = triangulate(p, {0, 1, 2, 3});
    checkTriangulation(p, {0, 1, 2, 3}, ccw);
    const Indices cw = triangulate(p, {3, 2, 1, 0});
    checkTriangulation(p, {3, 2, 1, 0}, cw);
}

TEST_CASE("a concave quad is split along the diagonal that stays inside", "[triangulate]") {
    // A dart: vertex 3 is the reflex one, so the diagonal 0-2 would run outside.
    const auto p = inPlaneZ0({{0, 2}, {0, 0}, {2, 0}, {0.5f, 0.5f}});
    for (const Indices& quad : {Indices{0, 1, 2, 3}, Indices{1, 2, 3, 0}, Indices{3, 2, 1, 0}, Indices{2, 1, 0, 3}}) {
        const Indices tris = triangulate(p, quad);
        checkTriangulation(p, quad, tris);
        for (std::size_t t = 0; t < tris.size(); t += 3) { // every triangle uses the reflex vertex
            CHECK((tris[t] == 3 || tris[t + 1] == 3 || tris[t + 2] == 3));
        }
    }
}

TEST_CASE("concave polygons: L shape, star, comb", "[triangulate]") {
    SECTION("L shape") {
        const auto p = inPlaneZ0({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}});
        checkTriangulation(p, iota(6), triangulate(p, iota(6)));
    }
    SECTION("star, both windings") {
        std::vector<glm::vec2> pts;
        for (int i = 0; i < 14; ++i) {
            const float r = i % 2 ? 0.3f : 1.0f, a = static_cast<float>(i) * 3.14159265f / 7.0f;
            pts.emplace_back(r * std::cos(a), r * std::sin(a));
        }
        const auto p = inPlaneZ0(pts);
        Indices poly = iota(14);
        checkTriangulation(p, poly, triangulate(p, poly));
        std::reverse(poly.begin(), poly.end());
        checkTriangulation(p, poly, triangulate(p, poly));
    }
    SECTION("comb with deep teeth") {
        // A base y in [0, 1] with five teeth x in [2t, 2t+1] up to y = 5, counter-clockwise.
        std::vector<glm::vec2> pts = {{0, 0}, {9, 0}};
        for (int t = 4; t >= 0; --t) {
            const float x0 = 2.0f * static_cast<float>(t), x1 = x0 + 1.0f;
            if (t != 4) pts.emplace_back(x1, 1);
            pts.insert(pts.end(), {{x1, 5}, {x0, 5}});
            if (t != 0) pts.emplace_back(x0, 1);
        }
        const auto p = inPlaneZ0(pts);
        checkTriangulation(p, iota(pts.size()), triangulate(p, iota(pts.size())));
    }
}

TEST_CASE("polygons in a tilted plane are triangulated in that plane", "[triangulate]") {
    // The L shape on a plane tilted about two axes, well away from the origin.
    Plane plane;
    plane.origin = {10, -5, 3};
    plane.u = glm::normalize(glm::dvec3(1, 1, 0.5));
    plane.v = glm::normalize(glm::cross(glm::dvec3(0.2, -0.3, 1), plane.u));
    const std::vector<glm::dvec2> l = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
    std::vector<glm::vec3> p;
    for (const auto& q : l) p.emplace_back(plane.origin + q.x * plane.u + q.y * plane.v);
    checkTriangulation(p, iota(6), triangulate(p, iota(6)), plane);

    // Each triangle's normal agrees with the polygon's (u x v), i.e. the winding survives in 3D.
    const Indices tris = triangulate(p, iota(6));
    const glm::dvec3 n = glm::cross(plane.u, plane.v);
    for (std::size_t t = 0; t < tris.size(); t += 3) {
        const glm::dvec3 a(p[tris[t]]), b(p[tris[t + 1]]), c(p[tris[t + 2]]);
        CHECK(glm::dot(glm::cross(b - a, c - a), n) > 0.0);
    }
}

TEST_CASE("a polygon with a hole joined by a seam keeps the hole open", "[triangulate]") {
    // Outer square 0..3 counter-clockwise, inner square 4..7 clockwise, joined along the seam 0-4 walked twice.
    const auto p = inPlaneZ0({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {1, 3}, {3, 3}, {3, 1}});
    const Indices poly = {0, 1, 2, 3, 0, 4, 5, 6, 7, 4};
    const Indices tris = triangulate(p, poly);
    REQUIRE(tris.size() == 3 * (poly.size() - 2));
    double sum = 0.0;
    for (std::size_t t = 0; t < tris.size(); t += 3) {
        const glm::vec3 a = p[tris[t]], b = p[tris[t + 1]], c = p[tris[t + 2]];
        const double area = ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2.0;
        CHECK(area >= 0.0);
        sum += area;
        const glm::vec3 g = (a + b + c) / 3.0f;
        if (area > 0.0) CHECK_FALSE((g.x > 1 && g.x < 3 && g.y > 1 && g.y < 3)); // not in the hole
    }
    CHECK(sum == Approx(16.0 - 4.0));
}

TEST_CASE("a polygon walking the same loop several times counts once", "[triangulate]") {
    // As in box_longline.obj: `f 1 2 3 4 1 2 3 4 ...`.
    const auto p = inPlaneZ0({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    Indices poly;
    for (int k = 0; k < 300; ++k) poly.insert(poly.end(), {0, 1, 2, 3});
    const Indices tris = triangulate(p, poly);
    checkTriangulation(p, {0, 1, 2, 3}, tris);
}

TEST_CASE("repeated consecutive vertices are dropped", "[triangulate]") {
    const auto p = inPlaneZ0({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    const Indices tris = triangulate(p, {0, 0, 1, 2, 2, 2, 3, 0});
    checkTriangulation(p, {0, 1, 2, 3}, tris);
}

TEST_CASE("degenerate polygons neither hang nor crash and only use their own vertices", "[triangulate]") {
    auto checkIndices = [](const Indices& poly, const Indices& tris) {
        CHECK(tris.size() % 3 == 0);
        for (auto i : tris) CHECK(std::find(poly.begin(), poly.end(), i) != poly.end());
    };
    SECTION("all collinear") {
        const auto p = inPlaneZ0({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}});
        const Indices tris = triangulate(p, iota(5));
        CHECK(tris.size() == 9); // fanned: no area to lose, but the count stays n - 2
        checkIndices(iota(5), tris);
    }
    SECTION("all at one point") {
        const std::vector<glm::vec3> p(6, glm::vec3(1, 2, 3));
        const Indices tris = triangulate(p, iota(6));
        CHECK(tris.size() == 12);
        checkIndices(iota(6), tris);
    }
    SECTION("self-intersecting bow tie") {
        const auto p = inPlaneZ0({{0, 0}, {2, 2}, {2, 0}, {0, 2}});
        const Indices tris = triangulate(p, iota(4));
        CHECK(tris.size() == 6);
        checkIndices(iota(4), tris);
    }
    SECTION("self-intersecting pentagram") {
        std::vector<glm::vec2> pts;
        for (int i = 0; i < 5; ++i) {
            const float a = static_cast<float>(i * 2) * 2.0f * 3.14159265f / 5.0f;
            pts.emplace_back(std::cos(a), std::sin(a));
        }
        const auto p = inPlaneZ0(pts);
        const Indices tris = triangulate(p, iota(5));
        CHECK(tris.size() == 9);
        checkIndices(iota(5), tris);
    }
    SECTION("a spike: collinear vertices going out and back") {
        const auto p = inPlaneZ0({{0, 0}, {2, 0}, {2, 2}, {1, 2}, {1, 5}, {1, 2}, {0, 2}});
        const Indices tris = triangulate(p, iota(7));
        CHECK(tris.size() == 15);
        checkIndices(iota(7), tris);
    }
    SECTION("random points") {
        std::mt19937 rng(1234);
        std::uniform_real_distribution<float> d(-1.0f, 1.0f);
        for (int round = 0; round < 200; ++round) {
            std::vector<glm::vec3> p;
            const std::size_t n = 3 + rng() % 20;
            for (std::size_t i = 0; i < n; ++i) p.emplace_back(d(rng), d(rng), round % 2 ? d(rng) : 0.0f);
            const Indices tris = triangulate(p, iota(n));
            CHECK(tris.size() == 3 * (n - 2));
            checkIndices(iota(n), tris);
        }
    }
}

TEST_CASE("a large concave polygon is triangulated correctly", "[triangulate]") {
    // A star of 2000 spikes with random radii: very concave, far more vertices than any real face.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> radius(0.2f, 1.0f);
    std::vector<glm::vec2> pts;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
        const float a = static_cast<float>(i) * 2.0f * 3.14159265f / static_cast<float>(n);
        const float r = i % 2 ? radius(rng) * 0.5f : 1.0f;
        pts.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    const auto p = inPlaneZ0(pts);
    const Indices poly = iota(pts.size());
    checkTriangulation(p, poly, triangulate(p, poly));
}
