#include <catch2/catch.hpp>

#include <filesystem>
#include <locale>
#include <sstream>

#include "core/error.h"
#include "correspond/obj_writer.h"
#include "correspond_checks.h"
#include "mesh/obj_loader.h"

using vkmorph::MeshData;

namespace {

MeshData roundTrip(const MeshData& m) {
    std::ostringstream out;
    vkmorph::writeObj(out, m);
    return vkmorph::parseObj(out.str(), "round-trip.obj");
}

} // namespace

TEST_CASE("writeObj -> parseObj gives back positions, normals, texture coordinates and triangles", "[correspond]") {
    const MeshData spot = correspondtest::loadModel("spot");
    const MeshData back = roundTrip(spot);
    CHECK(back.positions == spot.positions); // shortest round-trip decimals: bit for bit
    CHECK(back.triangles == spot.triangles);
    CHECK(back.edges == spot.edges);
    CHECK(back.texcoords == spot.texcoords);
    REQUIRE(back.normals.size() == spot.normals.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < spot.normals.size(); ++i) differ += glm::length(back.normals[i] - spot.normals[i]) > 1e-6f;
    CHECK(differ == 0);
    CHECK(back.normalsFromFile);
}

TEST_CASE("writeObj: a morph at t exported and read back", "[correspond]") {
    MeshData a = correspondtest::cube(glm::vec3(-0.5f)), b = correspondtest::grid(6, -0.5f, 0.5f, -0.5f, 0.5f);
    vkmorph::align(a, b);
    const auto m = vkmorph::buildCorrespondence(a, b, vkmorph::CorrespondenceMethod::TwoWay);
    MeshData mid = m.start;
    for (std::size_t i = 0; i < mid.positions.size(); ++i) {
        mid.positions[i] = 0.5f * (m.start.positions[i] + m.end.positions[i]);
        mid.normals[i] = glm::normalize(m.start.normals[i] + m.end.normals[i] + glm::vec3(1e-6f));
    }
    const MeshData back = roundTrip(mid);
    CHECK(back.positions == mid.positions);
    CHECK(back.triangles == mid.triangles);
}

TEST_CASE("writeObj: colours, loose edges and points survive, and the locale does not matter", "[correspond]") {
    MeshData m;
    m.positions = {{0.5f, -1.25f, 3e-8f}, {1, 0, 0}, {0, 1, 0}, {2, 2, 2}, {3, 3, 3}};
    m.normals.assign(5, glm::vec3(0, 0, 1));
    m.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5f, 0.5f, 0.5f}, {0.25f, 0.75f, 1}};
    m.triangles = {0, 1, 2};
    m.edges = {{0, 1}, {0, 2}, {1, 2}, {3, 4}};
    m.points = {3};
    std::ostringstream out;
    try {
        out.imbue(std::locale("de_DE.UTF-8")); // a comma for the decimal point, where the locale is installed
    } catch (const std::runtime_error&) {
    }
    vkmorph::writeObj(out, m);
    CHECK(out.str().find("0.5 -1.25 3e-08") != std::string::npos);
    const MeshData back = vkmorph::parseObj(out.str(), "colours.obj");
    CHECK(back.positions == m.positions);
    CHECK(back.colors == m.colors);
    CHECK(back.triangles == m.triangles);
    CHECK(back.edges == m.edges);
    CHECK(back.points == m.points);
}

TEST_CASE("writeObj to a file, and to a place that cannot be written", "[correspond]") {
    const MeshData c = correspondtest::cube();
    const auto path = std::filesystem::temp_directory_path() / "vkmorph-writeobj-test.obj";
    vkmorph::writeObj(path, c);
    const MeshData back = vkmorph::loadObj(path);
    CHECK(back.positions == c.positions);
    CHECK(back.triangles == c.triangles);
    std::filesystem::remove(path);
    try {
        vkmorph::writeObj(std::filesystem::path("/nonexistent-directory/x.obj"), c);
        FAIL("no error");
    } catch (const vkmorph::Error& e) {
        CHECK(e.kind() == vkmorph::ErrorKind::Runtime);
        CHECK_THAT(e.what(), Catch::Contains("/nonexistent-directory/x.obj"));
    }
}
