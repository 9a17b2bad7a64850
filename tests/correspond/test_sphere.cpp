// The spherical parameterisation (sphere_param.h) and the crack-free morph through it (buildSphereMorph).
#include <catch2/catch.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <map>
#include <unordered_map>

#include "correspond/conformal_sphere.h"
#include "correspond/fidelity.h"
#include "correspond/mesh_stats.h"
#include "correspond/projection.h"
#include "correspond/sphere_param.h"
#include "mesh/edge_key.h"
#include "mesh/demo_shapes.h"
#include "correspond_checks.h"

using correspondtest::checkMorphable;
using correspondtest::loadModel;
using vkmorph::CorrespondenceMethod;
using vkmorph::MeshData;

namespace {

// Edges of the shared mesh that only one triangle uses once vertices at the same position at time t (to 1e-6
// of the diagonal) are welded: the rims of cracks in the frame at t (and of any hole the inputs have).
std::size_t openEdgesAt(const vkmorph::MorphTopology& m, float t) {
    return vkmorph::weldedOpenEdges(vkmorph::shapeAt(m, t));
}

// The closed genus-0 test meshes: data/models and ../shared/models/real by name, ../shared/models/more by path.
MeshData loadTestMesh(const std::string& name) {
    if (name.rfind("more/", 0) == 0)
        return vkmorph::loadObj(std::string(VKMORPH_SHARED_MODELS_DIR) + "/../" + name + ".obj");
    return loadModel(name);
}

const char* const genusZeroMeshes[] = {"spot",        "stanford-bunny",  "cow",
                                       "homer",       "fandisk",         "more/decimated-knight",
                                       "more/bumpy",  "more/horse_quad", "more/screwdriver",
                                       "more/decimated-max"};

// The best rotation R (R b_i near a_i, least squares): the orthogonal polar factor of sum a_i b_iᵀ, by Newton's
// iteration X <- (X + X^-T) / 2.
glm::dmat3 bestRotation(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
    glm::dmat3 x(0.0);
    for (std::size_t i = 0; i < a.size(); ++i) x += glm::outerProduct(a[i], b[i]);
    for (int it = 0; it < 50; ++it) x = 0.5 * (x + glm::transpose(glm::inverse(x)));
    return x;
}

// The frame at t as a mesh of its own.
MeshData frameAt(const vkmorph::MorphTopology& m, float t) {
    MeshData shape = m.start;
    for (std::size_t v = 0; v < shape.vertexCount(); ++v)
        shape.positions[v] = (1.0f - t) * m.start.positions[v] + t * m.end.positions[v];
    return shape;
}

// A closed genus-0 pair through the sphere: every frame between the ends is one closed surface (one piece, no open
// edge, genus 0; two layers would be two pieces) and both ends are within the goal.
void checkOneClosedSurface(const MeshData& a, const MeshData& b) {
    const auto m = vkmorph::buildCorrespondence(a, b, CorrespondenceMethod::Sphere);
    INFO(m.description);
    checkMorphable(m);
    CHECK(m.method == CorrespondenceMethod::Sphere);
    CHECK_THAT(m.description, Catch::Contains("one surface"));
    CHECK(m.tornEdges == 0);
    CHECK(m.edgesLeftOff == 0);
    for (const float t : {0.25f, 0.5f, 0.75f}) {
        INFO("t = " << t);
        CHECK(openEdgesAt(m, t) == 0);
        const vkmorph::MeshStats s = vkmorph::analyse(frameAt(m, t));
        CHECK(s.components == 1);
        CHECK(s.closed());
        CHECK(s.genus == 0);
    }
    const vkmorph::Fidelity f = vkmorph::measureFidelity(m, a, b);
    std::printf("%s -> %s, sphere map: fidelity %.3f %% / %.3f %%, %zu triangles, %.0f ms\n", a.source.c_str(),
                b.source.c_str(), 100 * f.start, 100 * f.end, m.start.triangleCount(), 1000 * m.seconds);
    CHECK(f.start < 0.0044);
    CHECK(f.end < 0.0044);
}

// a -> b under auto after aligning them, which must go through the sphere map.
vkmorph::MorphTopology alignedSphereMorph(MeshData& a, MeshData& b) {
    vkmorph::align(a, b);
    auto m = vkmorph::buildCorrespondence(a, b, CorrespondenceMethod::Auto);
    CHECK(m.method == CorrespondenceMethod::Sphere);
    return m;
}

// The corners of the edges that only one triangle of `triangles` uses.
std::vector<std::uint32_t> openEdgeCorners(const std::vector<std::uint32_t>& triangles) {
    std::unordered_map<std::uint64_t, int> uses;
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
        for (int k = 0; k < 3; ++k) ++uses[vkmorph::edgeKey(triangles[t + k], triangles[t + (k + 1) % 3])];
    std::vector<std::uint32_t> corners;
    for (const auto& [key, n] : uses)
        if (n == 1) corners.insert(corners.end(), {std::uint32_t(key >> 32), std::uint32_t(key & 0xffffffffu)});
    return corners;
}

// A morph to the bunny through the sphere: the open edges of the shared mesh (the punctures' rims) end, at the
// bunny's end, on vertices of the bunny's own rims (all but where a removed triangle reached out of the hole onto
// the surface beside it: a few), and no frame has more open edges than the bunny's.
void checkPuncturesOnRims(const vkmorph::MorphTopology& m, const MeshData& bunny, int bunnyEnd) {
    std::map<std::array<float, 3>, int> rim;
    for (const std::uint32_t v : openEdgeCorners(bunny.triangles))
        rim[{bunny.positions[v].x, bunny.positions[v].y, bunny.positions[v].z}] = 1;
    const MeshData& end = bunnyEnd == 0 ? m.start : m.end;
    std::size_t offRim = 0;
    const std::vector<std::uint32_t> corners = openEdgeCorners(end.triangles);
    for (const std::uint32_t v : corners)
        offRim += rim.count({end.positions[v].x, end.positions[v].y, end.positions[v].z}) == 0;
    INFO(offRim << " of " << corners.size() << " corners of open edges off the bunny's rims");
    CHECK(!corners.empty());
    CHECK(offRim * 20 < corners.size());
    const std::size_t own = vkmorph::weldedOpenEdges(bunny);
    for (const float t : {0.25f, 0.5f, 0.75f}) {
        const std::size_t open = openEdgesAt(m, t);
        std::printf("%s -> %s, sphere map: %zu open edges at t = %.2f (the bunny's own: %zu)\n", m.start.source.c_str(),
                    m.end.source.c_str(), open, double(t), own);
        CHECK(open <= own);
    }
}

} // namespace

TEST_CASE("genus 0: closed meshes pass, the bunny's holes are closed, cow's pinch split, others refused",
          "[correspond][sphere][shared]") {
    std::string why;
    for (const char* name : {"spot", "homer", "fandisk"}) {
        const auto g = vkmorph::makeGenusZero(loadModel(name), &why);
        INFO(name << ": " << why);
        REQUIRE(g);
        CHECK(g->holesFilled == 0);
        CHECK(g->pinchesSplit == 0);
    }
    const auto bunny = vkmorph::makeGenusZero(loadModel("stanford-bunny"), &why);
    REQUIRE(bunny);
    CHECK(bunny->holesFilled == 5);
    const auto cow = vkmorph::makeGenusZero(loadModel("cow"), &why);
    REQUIRE(cow);
    CHECK(cow->pinchesSplit == 1);
    for (const auto* g : {&*bunny, &*cow}) {
        const vkmorph::MeshStats s = vkmorph::analyse(g->mesh);
        CHECK(s.closed());
        CHECK(s.manifold());
        CHECK(s.genus == 0);
        CHECK(s.components == 1);
    }
    CHECK_FALSE(vkmorph::makeGenusZero(loadModel("teapot"), &why));
    CHECK_FALSE(vkmorph::makeGenusZero(loadModel("suzanne"), &why));
    CHECK_FALSE(vkmorph::makeGenusZero(correspondtest::grid(4, 0, 1, 0, 1), &why)); // one hole as big as itself
}

TEST_CASE("the sphere embedding is valid: every vertex on the unit sphere, no triangle flipped",
          "[correspond][sphere][shared]") {
    // The meshes of ../shared/models/more have thin parts (the knight's sword, the horse's legs, the screwdriver's
    // shaft): every cut into two discs leaves the knight with flipped triangles, so it takes the whole-surface map.
    for (const char* name : genusZeroMeshes) {
        INFO(name);
        std::string why;
        auto g = vkmorph::makeGenusZero(loadTestMesh(name), &why);
        REQUIRE(g);
        const auto e = vkmorph::embedOnSphere(*g, &why);
        INFO(why);
        REQUIRE(e);
        if (std::string(name) == "more/decimated-knight" || std::string(name) == "more/screwdriver")
            CHECK_FALSE(e->cut); // the cut method refuses both: flipped triangles, and triangles too small to locate
        REQUIRE(e->points.size() == g->mesh.vertexCount());
        CHECK(vkmorph::offSphere(e->points) == 0);
        CHECK(vkmorph::flippedTriangles(g->mesh.triangles, e->points) == 0);
        // No triangle so small that the locator's walk (tolerance 1e-15 on weights summing to about its det)
        // cannot tell it from its neighbours: the screwdriver's cuts have 111-141 (det down to 4e-19).
        std::size_t specks = 0;
        for (std::size_t t = 0; t < g->mesh.triangleCount(); ++t) {
            const auto& tri = g->mesh.triangles;
            const glm::dvec3 &p0 = e->points[tri[3 * t]], &p1 = e->points[tri[3 * t + 1]], &p2 = e->points[tri[3 * t + 2]];
            specks += !(glm::dot(p0, glm::cross(p1, p2)) > 1e-15);
        }
        CHECK(specks == 0);
        // Still the same closed surface after the edge splits.
        const vkmorph::MeshStats s = vkmorph::analyse(g->mesh);
        CHECK(s.closed());
        CHECK(s.genus == 0);
        // Every direction is in exactly the triangle the locator finds: spot-check with the vertices' own
        // directions nudged into one of their triangles.
        const vkmorph::SphereLocator locator(g->mesh.triangles, e->points);
        std::size_t wrong = 0;
        for (std::size_t t = 0; t < g->mesh.triangleCount(); t += 97) {
            const auto& tri = g->mesh.triangles;
            const glm::dvec3 c = e->points[tri[3 * t]] + e->points[tri[3 * t + 1]] + e->points[tri[3 * t + 2]];
            wrong += locator.locate(c).triangle != t;
        }
        CHECK(wrong == 0);
    }
}

TEST_CASE("spot -> bunny through the sphere: closed between the ends but for the bunny's own holes, ends within 0.5 %",
          "[correspond][sphere]") {
    MeshData spot = loadModel("spot"), bunny = loadModel("stanford-bunny");
    const auto m = alignedSphereMorph(spot, bunny);
    INFO(m.description);
    checkMorphable(m);
    // The frames are one surface, spot's triangles refined to carry the bunny (the bunny's holes would leave
    // holes in spot at t = 0). Where the map falls into the bunny's 5 filled holes, that surface opens punctures
    // whose rims are drawn onto the holes' rims; no other crack may open, so no frame has more open edges than
    // the bunny's own 223 (the rims of those holes; the two-way projection has 7,787).
    CHECK_THAT(m.description, Catch::Contains("one surface, the start's"));
    checkPuncturesOnRims(m, bunny, 1);
    CHECK(openEdgesAt(m, 0.0f) == 0); // spot itself: closed
    CHECK(m.edgesLeftOff == 0);
    CHECK_THAT(m.description, !Catch::Contains("refinement limit"));
    const vkmorph::Fidelity f = vkmorph::measureFidelity(m, spot, bunny);
    std::printf("spot -> bunny, sphere map: fidelity %.3f %% / %.3f %%, %.0f ms, %zu vertices\n", 100 * f.start,
                100 * f.end, 1000 * m.seconds, m.start.vertexCount());
    // Goal 0.5 %; the measurement reads at most 0.058 % low (fidelity.h), so assert 0.44 %.
    CHECK(f.start < 0.0044);
    CHECK(f.end < 0.0044);
}

TEST_CASE("bunny -> decimated-knight: the punctures' rims are the bunny's own, drawn by the knight's coarse triangles",
          "[correspond][sphere][shared]") {
    // The knight's 1,000 triangles are split near each hole's centre until they are short enough to tear there;
    // puncture rims drawn onto points in the middle of the bunny's rim edges gave this pair 230 open edges.
    MeshData bunny = loadModel("stanford-bunny"), knight = loadTestMesh("more/decimated-knight");
    const auto m = alignedSphereMorph(bunny, knight);
    INFO(m.description);
    CHECK(m.edgesLeftOff == 0);
    checkPuncturesOnRims(m, bunny, 0);
    CHECK(openEdgesAt(m, 1.0f) == 0); // the knight itself: closed
}

TEST_CASE("closed genus-0 pairs through the sphere morph as one closed surface with faithful ends",
          "[correspond][sphere][shared]") {
    MeshData spot = loadModel("spot"), homer = loadModel("homer");
    vkmorph::align(spot, homer);
    checkOneClosedSurface(spot, homer);
    // Thin parts on both sides (the horse's legs, the screwdriver's shaft), and the two taken the other way round
    // in the second pair (the drawn mesh is the one with more triangles).
    MeshData horse = loadTestMesh("more/horse_quad"), screwdriver = loadTestMesh("more/screwdriver");
    vkmorph::align(horse, screwdriver);
    checkOneClosedSurface(horse, screwdriver);
}

TEST_CASE("auto falls back to the volume when a mesh cannot be made genus 0, and says why",
          "[correspond][sphere][shared]") {
    MeshData spot = loadModel("spot"), teapot = loadModel("teapot");
    vkmorph::align(spot, teapot);
    const auto m = vkmorph::buildCorrespondence(spot, teapot, CorrespondenceMethod::Auto, 32);
    CHECK(m.method == CorrespondenceMethod::Volume);
    CHECK_THAT(m.sphereRefusal, Catch::StartsWith("teapot.obj:"));
    CHECK_THAT(m.description, Catch::StartsWith("volume: ") && Catch::Contains("(no sphere map: teapot.obj:"));
}

TEST_CASE("the sphere map on small closed meshes: a tetrahedron, a cube, the demo shapes", "[correspond][sphere]") {
    MeshData tetra;
    tetra.source = "tetra";
    tetra.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tetra.triangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    tetra.normals = vkmorph::computeNormals(tetra.positions, tetra.triangles);
    const std::vector<MeshData> shapes = {tetra, correspondtest::cube(glm::vec3(-0.5f)), vkmorph::demoSphere(6),
                                      vkmorph::demoCube(3)};
    // Each pair once, half of them the other way round (every shape is a start and an end): the map of each shape
    // onto the sphere is the same in both directions, and each pair costs a second under the sanitizers.
    for (std::size_t first = 0; first < shapes.size(); ++first)
        for (std::size_t second = first + 1; second < shapes.size(); ++second) {
            const bool reversed = (first + second) % 2 == 1;
            const std::size_t i = reversed ? second : first, j = reversed ? first : second;
            INFO(i << " -> " << j);
            MeshData a = shapes[i], b = shapes[j];
            vkmorph::align(a, b);
            std::string why;
            const auto m = vkmorph::buildSphereMorph(a, b, {}, &why);
            INFO(why);
            REQUIRE(m);
            checkMorphable(*m);
            CHECK(openEdgesAt(*m, 0.5f) == 0);
            const vkmorph::Fidelity f = vkmorph::measureFidelity(*m, a, b);
            CHECK(f.start < 0.0044);
            CHECK(f.end < 0.0044);
        }
}

TEST_CASE("the whole-surface map alone never flips a triangle of a closed genus-0 mesh", "[correspond][sphere][shared]") {
    for (const char* name : genusZeroMeshes) {
        INFO(name);
        std::string why;
        auto g = vkmorph::makeGenusZero(loadTestMesh(name), &why);
        REQUIRE(g);
        vkmorph::SphereMapStats stats;
        const auto points = vkmorph::mapOntoSphere(g->mesh.positions, g->mesh.triangles, &why, &stats);
        INFO(why);
        REQUIRE(points);
        REQUIRE(points->size() == g->mesh.vertexCount());
        CHECK(vkmorph::offSphere(*points) == 0);
        CHECK(vkmorph::flippedTriangles(g->mesh.triangles, *points) == 0);
        CHECK(stats.stretch < 100.0);
    }
}

TEST_CASE("the sphere embedding is stable: a copy moved by 1e-6 of the diagonal embeds within a small angle",
          "[correspond][sphere][shared]") {
    for (const char* name : {"more/decimated-knight", "more/horse_quad", "more/screwdriver"}) {
        INFO(name);
        const MeshData mesh = loadTestMesh(name);
        MeshData moved = mesh;
        const float step = 1e-6f * vkmorph::computeBounds(mesh).diagonal();
        std::uint32_t state = 12345u; // a fixed pseudo-random sequence in -1..1
        auto next = [&] {
            state = state * 1664525u + 1013904223u;
            return float(state >> 8) / float(1u << 23) - 1.0f;
        };
        for (glm::vec3& p : moved.positions) p += step * glm::vec3(next(), next(), next());
        std::string why;
        auto g = vkmorph::makeGenusZero(mesh, &why), h = vkmorph::makeGenusZero(moved, &why);
        REQUIRE(g);
        REQUIRE(h);
        const auto a = vkmorph::mapOntoSphere(g->mesh.positions, g->mesh.triangles, &why);
        const auto b = vkmorph::mapOntoSphere(h->mesh.positions, h->mesh.triangles, &why);
        REQUIRE(a);
        REQUIRE(b);
        REQUIRE(a->size() == b->size());
        const glm::dmat3 r = bestRotation(*a, *b);
        double largest = 0.0, sum = 0.0;
        for (std::size_t v = 0; v < a->size(); ++v) {
            const double angle = std::acos(std::clamp(glm::dot((*a)[v], r * (*b)[v]), -1.0, 1.0));
            largest = std::max(largest, angle);
            sum += angle;
        }
        const double degrees = 180.0 / 3.14159265358979;
        std::printf("%s: moved by 1e-6 of the diagonal, the embedding moves by %.2g degrees at most, %.2g on average\n",
                    name, degrees * largest, degrees * sum / double(a->size()));
        CHECK(degrees * largest < 0.1);
    }
}

TEST_CASE("the sphere map tells its stages as they begin, in order", "[sphere]") {
    std::vector<std::pair<std::string, double>> told;
    const vkmorph::MorphTopology t = vkmorph::buildCorrespondence(
        vkmorph::demoSphere(6), vkmorph::demoSphere(9), CorrespondenceMethod::Auto, vkmorph::kDefaultVolumeGrid,
        [&](std::string_view stage, double done) { told.emplace_back(std::string(stage), done); });
    REQUIRE(t.method == CorrespondenceMethod::Sphere);
    std::vector<std::string> stages;
    for (std::size_t i = 0; i < told.size(); ++i) {
        stages.push_back(told[i].first);
        if (i > 0) CHECK(told[i].second > told[i - 1].second);
    }
    CHECK(stages == std::vector<std::string>{"sphere map", "sphere map: embedding the start mesh",
                                             "sphere map: embedding the end mesh", "sphere map: aligning the embeddings",
                                             "sphere map: refining"});
}
