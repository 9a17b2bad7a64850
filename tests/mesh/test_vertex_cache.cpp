// optimizeTriangleOrder: the same triangles, in an order with more vertex reuse.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <deque>
#include <vector>

#include "mesh/sphere_pair.h"
#include "mesh/vertex_cache.h"

using namespace vkmorph;

namespace {

// Each triangle rotated so that its smallest index comes first (the same triangle, the same winding), sorted.
std::vector<std::array<std::uint32_t, 3>> canonical(const std::vector<std::uint32_t>& triangles) {
    std::vector<std::array<std::uint32_t, 3>> out;
    for (std::size_t i = 0; i < triangles.size(); i += 3) {
        std::array<std::uint32_t, 3> t{triangles[i], triangles[i + 1], triangles[i + 2]};
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        out.push_back(t);
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Vertex loads per triangle through a FIFO cache of 16 vertices.
double missesPerTriangle(const std::vector<std::uint32_t>& triangles) {
    std::deque<std::uint32_t> cache;
    std::size_t misses = 0;
    for (std::uint32_t v : triangles) {
        if (std::find(cache.begin(), cache.end(), v) != cache.end()) continue;
        ++misses;
        cache.push_back(v);
        if (cache.size() > 16) cache.pop_front();
    }
    return double(misses) / double(triangles.size() / 3);
}

} // namespace

TEST_CASE("the triangle order is optimised for vertex reuse, keeping every triangle and its winding", "[mesh]") {
    MeshData mesh = makeSpherePair(5530, false).sphere;
    // Shuffle the triangles as a scanned or decimated mesh has them.
    std::vector<std::uint32_t> shuffled;
    std::size_t n = mesh.triangleCount();
    for (std::size_t k = 0; k < n; ++k) {
        std::size_t t = (k * 7919) % n; // 7919 is prime and does not divide n
        shuffled.insert(shuffled.end(), mesh.triangles.begin() + 3 * t, mesh.triangles.begin() + 3 * t + 3);
    }
    REQUIRE(canonical(shuffled) == canonical(mesh.triangles));
    mesh.triangles = shuffled;
    double before = missesPerTriangle(mesh.triangles);
    REQUIRE(optimizeTriangleOrder(mesh));
    CHECK(canonical(mesh.triangles) == canonical(shuffled));
    double after = missesPerTriangle(mesh.triangles);
    CHECK(before > 2.0);
    CHECK(after < 0.8);
}

// The renderer makes the order on a thread while other set-up steps read the triangles: vertexCacheOrder leaves
// them as they are and gives the order optimizeTriangleOrder puts in place.
TEST_CASE("the vertex-cache order as a new array leaves the triangles alone", "[mesh]") {
    MeshData mesh = makeSpherePair(530, false).sphere;
    std::reverse(mesh.triangles.begin(), mesh.triangles.end()); // winding reversed: any order that is not optimal
    const std::vector<std::uint32_t> before = mesh.triangles;
    std::optional<std::vector<std::uint32_t>> ordered = vertexCacheOrder(mesh.triangles, mesh.vertexCount());
    REQUIRE(ordered);
    CHECK(mesh.triangles == before);
    CHECK(*ordered != before);
    REQUIRE(optimizeTriangleOrder(mesh));
    CHECK(mesh.triangles == *ordered);
    CHECK_FALSE(vertexCacheOrder({0, 1}, 2)); // less than one triangle
}
