// What buildCorrespondence gives for each method, and that every pair of the real meshes can be morphed.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>

#include <glm/common.hpp>

#include "core/error.h"
#include "correspond/fidelity.h"
#include "correspond_checks.h"

using correspondtest::checkMorphable;
using correspondtest::cube;
using correspondtest::loadModel;
using vkmorph::CorrespondenceMethod;
using vkmorph::MeshData;

namespace {

// The Input error that f throws.
template <class F>
std::string inputErrorOf(F&& f) {
    try {
        f();
    } catch (const vkmorph::Error& e) {
        CHECK(e.kind() == vkmorph::ErrorKind::Input);
        return e.what();
    }
    FAIL("expected an Input error");
    return {};
}

} // namespace

TEST_CASE("auto on meshes of the same topology is vertex by vertex, the meshes as given", "[correspond]") {
    const MeshData a = correspondtest::grid(4, 0, 1, 0, 1);
    MeshData b = a;
    for (auto& p : b.positions) p.y += p.x * p.z; // the same grid, bent
    b.normals = vkmorph::computeNormals(b.positions, b.triangles);
    const auto m = vkmorph::buildCorrespondence(a, b, CorrespondenceMethod::Auto);
    checkMorphable(m);
    CHECK(m.method == vkmorph::CorrespondenceMethod::VertexByVertex);
    CHECK(m.start.positions == a.positions);
    CHECK(m.start.normals == a.normals);
    CHECK(m.end.positions == b.positions);
    CHECK(m.end.normals == b.normals);
    CHECK(m.start.triangles == a.triangles);
    CHECK(m.start.edges == a.edges);
}

TEST_CASE("auto on the same vertices with other triangles is not vertex by vertex", "[correspond]") {
    const MeshData a = correspondtest::grid(4, 0, 1, 0, 1);
    MeshData b = a;
    for (std::size_t t = 0; t < b.triangles.size(); t += 3) std::swap(b.triangles[t + 1], b.triangles[t + 2]);
    // Open meshes: the volume, whose ends are the two meshes as they are.
    const auto m = vkmorph::buildCorrespondence(a, b, CorrespondenceMethod::Auto, 16);
    CHECK(m.method == vkmorph::CorrespondenceMethod::Volume);
    CHECK(m.start.triangles == a.triangles);
    CHECK(m.end.triangles == b.triangles);
    checkMorphable(vkmorph::buildCorrespondence(a, b, CorrespondenceMethod::TwoWay));
}

TEST_CASE("index mode repeats a shorter end cyclically and truncates a longer one", "[correspond]") {
    const MeshData small = cube();                               // 8 vertices
    const MeshData large = correspondtest::grid(3, 0, 1, 0, 1); // 16 vertices
    SECTION("shorter end: repeated") {
        const auto m = vkmorph::buildCorrespondence(large, small, CorrespondenceMethod::Index);
        checkMorphable(m);
        REQUIRE(m.end.vertexCount() == 16);
        for (std::size_t i = 0; i < 16; ++i) {
            CHECK(m.end.positions[i] == small.positions[i % 8]);
            CHECK(m.end.normals[i] == small.normals[i % 8]);
        }
        CHECK(m.start.positions == large.positions);
        CHECK(m.start.triangles == large.triangles); // A's triangles
    }
    SECTION("longer end: truncated") {
        const auto m = vkmorph::buildCorrespondence(small, large, CorrespondenceMethod::Index);
        checkMorphable(m);
        REQUIRE(m.end.vertexCount() == 8);
        for (std::size_t i = 0; i < 8; ++i) CHECK(m.end.positions[i] == large.positions[i]);
        CHECK(m.end.triangles == small.triangles);
    }
}

TEST_CASE("meshes without vertices or faces give a clear Input error", "[correspond]") {
    MeshData points; // a point cloud: vertices, no faces
    points.source = "points.obj";
    points.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    points.normals.assign(3, glm::vec3(0, 0, 1));
    const MeshData c = cube();
    for (const auto method : {CorrespondenceMethod::Auto, CorrespondenceMethod::Project, CorrespondenceMethod::TwoWay}) {
        CHECK_THAT(inputErrorOf([&] { vkmorph::buildCorrespondence(points, c, method); }),
                   Catch::Contains("points.obj") && Catch::Contains("no faces"));
        CHECK_THAT(inputErrorOf([&] { vkmorph::buildCorrespondence(c, points, method); }), Catch::Contains("points.obj"));
    }
    // The naive mode needs no faces.
    checkMorphable(vkmorph::buildCorrespondence(points, c, CorrespondenceMethod::Index));
    MeshData empty;
    empty.source = "empty.obj";
    CHECK_THAT(inputErrorOf([&] { vkmorph::buildCorrespondence(empty, c, CorrespondenceMethod::Index); }),
               Catch::Contains("empty.obj") && Catch::Contains("no vertices"));
}

TEST_CASE("two-way projection between two cubes of different tessellation", "[correspond]") {
    const MeshData a = cube(glm::vec3(-0.5f)), b = [] {
        MeshData m = correspondtest::grid(8, -0.5f, 0.5f, -0.5f, 0.5f, 0.0f); // a square through the middle
        return m;
    }();
    const auto m = vkmorph::buildCorrespondence(a, b, CorrespondenceMethod::TwoWay);
    checkMorphable(m);
    CHECK(m.method == vkmorph::CorrespondenceMethod::TwoWay);
    CHECK_THAT(m.description, Catch::StartsWith("two-way closest-point projection"));
    // Both meshes' triangles are in the shared list, each at least once.
    CHECK(m.start.triangleCount() >= a.triangleCount() + b.triangleCount());
    const vkmorph::Fidelity f = vkmorph::measureFidelity(m, a, b);
    CHECK(f.start < 0.005);
    CHECK(f.end < 0.005);
}

TEST_CASE("two-way projection carries each end's texture coordinates", "[correspond]") {
    MeshData spot = loadModel("spot"), c = cube(glm::vec3(-0.5f));
    vkmorph::align(spot, c);
    REQUIRE(!spot.texcoords.empty());
    const auto m = vkmorph::buildCorrespondence(spot, c);
    checkMorphable(m);
    CHECK(m.start.texcoords.size() == m.start.vertexCount());
    CHECK(m.end.texcoords.empty()); // the cube has none
    // Interpolated on spot's triangles, so within the range of spot's own.
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (const auto& uv : spot.texcoords) lo = glm::min(lo, uv), hi = glm::max(hi, uv);
    std::size_t outside = 0;
    for (const auto& uv : m.start.texcoords)
        outside += !glm::all(glm::greaterThanEqual(uv, lo - 1e-5f)) || !glm::all(glm::lessThanEqual(uv, hi + 1e-5f));
    CHECK(outside == 0);
}

TEST_CASE("where the projection jumps between two pieces, the edges are torn and both ends stay faithful",
          "[correspond]") {
    // A strip over two strips with a gap between them: the start's points over the gap go to one strip or the
    // other, so some of its edges would bridge the gap at t=1.
    const MeshData a = correspondtest::grid(20, -1, 1, -0.2f, 0.2f, 0.05f);
    const MeshData b = correspondtest::combined(correspondtest::grid(10, -1, -0.15f, -0.2f, 0.2f),
                                            correspondtest::grid(10, 0.15f, 1, -0.2f, 0.2f));
    const auto m = vkmorph::buildCorrespondence(a, b, CorrespondenceMethod::TwoWay);
    checkMorphable(m);
    CHECK(m.tornEdges > 0);
    CHECK_THAT(m.description, Catch::Contains("edges torn"));
    const vkmorph::Fidelity f = vkmorph::measureFidelity(m, a, b);
    CHECK(f.start < 0.005);
    CHECK(f.end < 0.005);
}

TEST_CASE("one-sided projection is exact at t=0 but misses what of the end nobody projects to", "[correspond]") {
    MeshData spot = loadModel("spot"), bunny = loadModel("stanford-bunny");
    vkmorph::align(spot, bunny);
    const auto m = vkmorph::buildCorrespondence(spot, bunny, CorrespondenceMethod::Project);
    checkMorphable(m);
    const vkmorph::Fidelity f = vkmorph::measureFidelity(m, spot, bunny);
    CHECK(f.start < 1e-4);
    CHECK(f.end > 0.05); // the bunny's ears: 21 % of the diagonal when this was written
}

// A sample of the pairs (each mesh into itself and into the next two of the list, so every mesh is a start and an
// end of a different mesh twice); every ordered pair is the report's: tools/reports/vkmorph_pair_tables.
TEST_CASE("pairs of the real meshes build a morphable topology", "[correspond][shared]") {
    std::map<std::string, MeshData> meshes;
    for (const auto& name : correspondtest::realMeshes) meshes[name] = loadModel(name);
    const std::size_t count = correspondtest::realMeshes.size();
    for (std::size_t i = 0; i < count; ++i)
        for (std::size_t step = 0; step < 3; ++step) {
            const std::string an = correspondtest::realMeshes[i], bn = correspondtest::realMeshes[(i + step) % count];
            INFO(an << " -> " << bn);
            MeshData a = meshes[an], b = meshes[bn];
            vkmorph::align(a, b);
            vkmorph::MorphTopology m;
            // A coarse grid where auto takes the volume: its fields are tested in test_volume.cpp.
            REQUIRE_NOTHROW(m = vkmorph::buildCorrespondence(a, b, CorrespondenceMethod::Auto, 16));
            if (m.volume) {
                CHECK(m.method == vkmorph::CorrespondenceMethod::Volume);
                CHECK((an == "suzanne" || an == "teapot" || bn == "suzanne" || bn == "teapot"));
                continue;
            }
            checkMorphable(m);
            if (an == bn) {
                CHECK(m.method == vkmorph::CorrespondenceMethod::VertexByVertex);
                continue;
            }
            // The shared mesh has no loose vertices (the bunny's 1,113 are left out).
            std::vector<bool> used(m.start.vertexCount(), false);
            for (const auto v : m.start.triangles) used[v] = true;
            CHECK(std::count(used.begin(), used.end(), false) == 0);
        }
}

TEST_CASE("the same polygons are one topology whatever their shape: a quad split differently still morphs vertex by "
          "vertex", "[correspond]") {
    // Two quads side by side; in the second file the first quad's corner 2 is pushed in past the diagonal 1-3, so
    // the loader splits that quad along the other diagonal (2-4), which stays inside it.
    const std::string flat = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n";
    const std::string dart = "v 0 0 0\nv 0.4 0.5 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n";
    const vkmorph::MeshData a = vkmorph::parseObj(flat, "flat.obj"), b = vkmorph::parseObj(dart, "dart.obj");
    REQUIRE(a.triangles != b.triangles);
    CHECK(vkmorph::sameTopology(a, b));
    const auto m = vkmorph::buildCorrespondence(a, b, vkmorph::CorrespondenceMethod::Auto);
    CHECK(m.method == vkmorph::CorrespondenceMethod::VertexByVertex);
    CHECK(m.end.triangles == a.triangles);
    CHECK(m.end.positions[1] == b.positions[1]);
    // Different polygons are not the same topology, even with the vertex count in common.
    const std::string other = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3\nf 1 3 4\nf 2 5 6 3\n";
    CHECK_FALSE(vkmorph::sameTopology(a, vkmorph::parseObj(other, "other.obj")));
}

TEST_CASE("a twisted copy of a quad mesh morphs vertex by vertex", "[correspond][shared]") {
    const std::string path = std::string(VKMORPH_SHARED_MODELS_DIR) + "/../more/horse_quad.obj";
    const vkmorph::MeshData horse = vkmorph::loadObj(path);
    // Twisted by up to 90 degrees about the y axis along the model's height, and stretched along x.
    const vkmorph::Bounds bounds = vkmorph::computeBounds(horse);
    std::string twisted;
    for (const glm::vec3& p : horse.positions) {
        const float h = (p.y - bounds.min.y) / std::max(1e-6f, bounds.extent().y);
        const float angle = 1.5707963f * h, c = std::cos(angle), s = std::sin(angle);
        twisted += "v " + std::to_string(1.5f * (c * p.x + s * p.z)) + " " + std::to_string(p.y) + " " +
                   std::to_string(-s * p.x + c * p.z) + "\n";
    }
    // The same faces as the file.
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t at = 0; (at = text.find("\nf ", at)) != std::string::npos;) {
        std::size_t end = text.find('\n', at + 1);
        twisted += text.substr(at + 1, end - at);
        at = end;
    }
    const vkmorph::MeshData copy = vkmorph::parseObj(twisted, "twisted horse_quad.obj");
    std::size_t split = 0;
    for (std::size_t i = 0; i < copy.triangles.size(); ++i) split += copy.triangles[i] != horse.triangles[i];
    INFO(split << " triangle corners differ between the two files' triangulations");
    vkmorph::MeshData a = horse, b = copy;
    vkmorph::align(a, b);
    const auto m = vkmorph::buildCorrespondence(a, b, vkmorph::CorrespondenceMethod::Auto);
    CHECK(m.method == vkmorph::CorrespondenceMethod::VertexByVertex);
    CHECK(m.start.vertexCount() == horse.vertexCount());
}

TEST_CASE("a method asked for by name that cannot be used is an input error with the reason", "[correspond]") {
    const vkmorph::MeshData a = cube(), b = correspondtest::combined(cube(), cube(glm::vec3(3.0f)));
    try {
        vkmorph::buildCorrespondence(a, b, vkmorph::CorrespondenceMethod::Sphere);
        FAIL("the sphere map was built for a mesh of two pieces");
    } catch (const vkmorph::Error& e) {
        CHECK(e.kind() == vkmorph::ErrorKind::Input);
        CHECK_THAT(e.what(), Catch::Contains("the sphere map cannot be used") && Catch::Contains("2 pieces"));
    }
    CHECK_THROWS_WITH(vkmorph::buildCorrespondence(a, b, vkmorph::CorrespondenceMethod::VertexByVertex),
                      Catch::Contains("cannot morph vertex by vertex"));
    CHECK(vkmorph::buildCorrespondence(a, b, vkmorph::CorrespondenceMethod::Auto, 16).method ==
          vkmorph::CorrespondenceMethod::Volume);
}
