// The Hausdorff measurement on cases with a known answer, and the fidelity goal on the real meshes.
#include <catch2/catch.hpp>

#include <random>

#include "correspond/closest_point.h"
#include "correspond/fidelity.h"
#include "correspond_checks.h"

using correspondtest::cube;
using correspondtest::grid;
using vkmorph::MeshData;

namespace {

// Brute force: a fine barycentric grid on every triangle of `from`, every triangle of `to` tried for each.
double bruteDirected(const MeshData& from, const MeshData& to, int n) {
    double worst = 0.0;
    for (std::size_t t = 0; t < from.triangles.size(); t += 3) {
        const glm::vec3 a = from.positions[from.triangles[t]], b = from.positions[from.triangles[t + 1]],
                        c = from.positions[from.triangles[t + 2]];
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const glm::vec3 p = a + float(i) / float(n) * (b - a) + float(j) / float(n) * (c - a);
                float best = std::numeric_limits<float>::infinity();
                for (std::size_t u = 0; u < to.triangles.size(); u += 3)
                    best = std::min(best, glm::length(vkmorph::closestPointOnTriangle(
                                                          p, to.positions[to.triangles[u]], to.positions[to.triangles[u + 1]],
                                                          to.positions[to.triangles[u + 2]])
                                                          .point -
                                                      p));
                worst = std::max(worst, double(best));
            }
    }
    return worst;
}

} // namespace

TEST_CASE("hausdorff: a mesh against itself is 0, against a shifted copy the shift", "[correspond]") {
    const MeshData a = grid(5, 0, 1, 0, 1);
    CHECK(vkmorph::hausdorff(a, a, 0.01) < 1e-6);
    const MeshData b = grid(7, 0, 1, 0, 1, 0.25f); // another tessellation, 0.25 above
    CHECK(vkmorph::hausdorff(a, b, 0.01) == Approx(0.25).margin(1e-5));
}

TEST_CASE("hausdorff is found between the vertices, not only at them", "[correspond]") {
    // A square of 2 triangles against a tent over it whose ridge runs across the square's diagonal: the largest
    // distance is in the middle of the square's faces, where no vertex of either is.
    const MeshData flat = grid(1, 0, 1, 0, 1);
    MeshData tent = grid(2, 0, 1, 0, 1);
    tent.positions[4].y = 0.5f; // the centre vertex raised
    const double directed = vkmorph::directedHausdorff(tent, flat, 0.001);
    CHECK(directed == Approx(0.5).margin(1e-5));
    // Tent -> flat is 0.5 at the peak (a vertex); flat -> tent is the distance from the flat square's points to
    // the tent, whose maximum lies inside a face: check it against brute force.
    const double spacing = 0.002;
    const double measured = vkmorph::directedHausdorff(flat, tent, spacing);
    const double brute = bruteDirected(flat, tent, 400);
    CHECK(measured <= brute + 1e-5);
    CHECK(measured >= brute - spacing / std::sqrt(3.0) - 1e-5);
    CHECK(measured > 0.1); // far more than at any vertex of the flat square (0)
}

TEST_CASE("hausdorff agrees with brute force on a real mesh against a perturbed copy", "[correspond]") {
    MeshData a = correspondtest::loadModel("suzanne"), b = a;
    std::mt19937 rng(3);
    std::normal_distribution<float> noise(0.0f, 0.01f);
    for (auto& p : b.positions) p += glm::vec3(noise(rng), noise(rng), noise(rng));
    const double diagonal = vkmorph::computeBounds(a).diagonal(), spacing = 0.002 * diagonal;
    const double measured = vkmorph::directedHausdorff(a, b, spacing);
    const double brute = bruteDirected(a, b, 6);
    // Brute force samples less densely, so it may only find less.
    CHECK(measured >= brute - 1e-6);
    CHECK(measured <= brute + 0.05 * diagonal);
}

TEST_CASE("hausdorff: point clouds, and empty meshes", "[correspond]") {
    MeshData p, q, empty;
    p.positions = {{0, 0, 0}, {1, 0, 0}};
    q.positions = {{0, 0, 0}, {1, 0, 3}};
    CHECK(vkmorph::hausdorff(p, q, 0.01) == Approx(3.0));
    CHECK(vkmorph::hausdorff(empty, empty, 0.01) == 0.0);
    CHECK(std::isinf(vkmorph::hausdorff(p, empty, 0.01)));
    CHECK(vkmorph::directedHausdorff(empty, p, 0.01) == 0.0);
}

// The goal: symmetric Hausdorff distance <= 0.5 % of the bounding-box diagonal at both ends, after alignment. The
// measurement can fall short of the true distance by the sampling slack (fidelitySpacing / sqrt(3) = 0.058 %), so
// a measured 0.44 % proves a true distance under 0.5 %.
TEST_CASE("fidelity goal: both ends within 0.5 % of the diagonal of the inputs", "[correspond][shared]") {
    const double limit = 0.005 - vkmorph::fidelitySpacing / std::sqrt(3.0);
    const std::pair<const char*, const char*> pairs[] = {
        {"spot", "stanford-bunny"}, {"cow", "homer"}, {"stanford-bunny", "spot"},
        {"homer", "fandisk"},       {"spot", "cow"},  {"teapot", "suzanne"}, // holes, several pieces, non-manifold
    };
    for (const auto& [an, bn] : pairs) {
        INFO(an << " -> " << bn);
        MeshData a = correspondtest::loadModel(an), b = correspondtest::loadModel(bn);
        vkmorph::align(a, b);
        // Auto would take the volume for the teapot, whose ends are the inputs themselves (test_volume.cpp
        // measures its fields' surface); the two-way projection's ends are measured here.
        const bool open = std::string(an) == "teapot";
        const auto m = vkmorph::buildCorrespondence(a, b, open ? vkmorph::CorrespondenceMethod::TwoWay
                                                               : vkmorph::CorrespondenceMethod::Auto);
        const vkmorph::Fidelity f = vkmorph::measureFidelity(m, a, b);
        INFO(m.description);
        CHECK(f.start <= limit);
        CHECK(f.end <= limit);
    }
}
