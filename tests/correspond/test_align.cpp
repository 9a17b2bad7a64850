#include <catch2/catch.hpp>

#include "correspond/align.h"
#include "correspond/volume_field.h"
#include "correspond_checks.h"

using correspondtest::cube;
using vkmorph::Alignment;
using vkmorph::computeBounds;

TEST_CASE("align by bounds centres both meshes and gives them a's diagonal", "[correspond]") {
    vkmorph::MeshData a = correspondtest::loadModel("spot"), b = correspondtest::loadModel("stanford-bunny");
    const float diagonalA = computeBounds(a).diagonal();
    const auto normalsB = b.normals;
    vkmorph::align(a, b, Alignment::Bounds);
    const auto ba = computeBounds(a), bb = computeBounds(b);
    CHECK(glm::length(ba.center()) < 1e-5f * diagonalA);
    CHECK(glm::length(bb.center()) < 1e-5f * diagonalA);
    CHECK(ba.diagonal() == Approx(diagonalA).epsilon(1e-5));
    CHECK(bb.diagonal() == Approx(diagonalA).epsilon(1e-5));
    CHECK(b.normals == normalsB); // a uniform scale leaves normals as they are
}

TEST_CASE("align: center moves without scaling, none leaves both alone", "[correspond]") {
    vkmorph::MeshData a = cube(glm::vec3(5.0f), 2.0f), b = cube(glm::vec3(-3.0f), 0.5f);
    vkmorph::MeshData a0 = a, b0 = b;
    vkmorph::align(a, b, Alignment::None);
    CHECK(a.positions == a0.positions);
    CHECK(b.positions == b0.positions);
    vkmorph::align(a, b, Alignment::Center);
    CHECK(computeBounds(a).center() == glm::vec3(0.0f));
    CHECK(computeBounds(b).center() == glm::vec3(0.0f));
    CHECK(computeBounds(a).diagonal() == Approx(computeBounds(a0).diagonal()));
    CHECK(computeBounds(b).diagonal() == Approx(computeBounds(b0).diagonal()));
}

TEST_CASE("align: a mesh of one point is centred, not scaled to infinity", "[correspond]") {
    vkmorph::MeshData a = cube(), b;
    b.positions = {{4, 4, 4}};
    b.normals = {{0, 0, 1}};
    vkmorph::align(a, b);
    CHECK(b.positions[0] == glm::vec3(0.0f));
    CHECK(computeBounds(a).diagonal() == Approx(std::sqrt(3.0f)));
}

TEST_CASE("alignment and method names for reports", "[correspond]") {
    CHECK(vkmorph::alignmentName(Alignment::Bounds) == "bounds");
    CHECK(vkmorph::alignmentName(Alignment::None) == "none");
    CHECK(vkmorph::methodName(vkmorph::CorrespondenceMethod::TwoWay) == "two-way");
    CHECK(vkmorph::methodName(vkmorph::CorrespondenceMethod::VertexByVertex) == "vertex");
}

namespace {

// A box of the given size with its lower corner at the origin (the test cube stretched).
vkmorph::MeshData box(glm::vec3 size) {
    vkmorph::MeshData m = cube();
    for (glm::vec3& p : m.positions) p *= size;
    return m;
}

} // namespace

TEST_CASE("align: principal turns b's long axis onto a's and its normals with it", "[correspond]") {
    vkmorph::MeshData a = box({4.0f, 1.0f, 1.5f}), b = box({1.0f, 2.0f, 8.0f}); // b: z long, y middle
    for (glm::vec3& p : b.positions) p += glm::vec3(10.0f, -3.0f, 2.0f);
    vkmorph::align(a, b, Alignment::Principal);
    const auto ba = computeBounds(a), bb = computeBounds(b);
    CHECK(glm::length(ba.center()) < 1e-5f);
    CHECK(glm::length(bb.center()) < 1e-5f);
    // Turned onto a's axes (x long, z middle) and scaled to a's spread: the same proportions as b had.
    const glm::vec3 e = bb.extent();
    CHECK(e.x > e.z);
    CHECK(e.z > e.y);
    CHECK(e.x / e.y == Approx(8.0f).epsilon(1e-4));
    CHECK(e.z / e.y == Approx(2.0f).epsilon(1e-4));
    for (std::size_t v = 0; v < b.normals.size(); ++v) CHECK(glm::length(b.normals[v]) == Approx(1.0f));
    CHECK(vkmorph::alignmentName(Alignment::Principal) == "principal");
}

TEST_CASE("align: principal makes a volume's blend of two crossed bars shrink less than bounds does",
          "[correspond][volume]") {
    // A bar along x into one along z: centred on each other they cross, and halfway the blend keeps little more
    // than the cross; turned onto each other they overlap.
    auto middle = [](Alignment alignment) {
        vkmorph::MeshData a = box({4.0f, 1.0f, 1.0f}), b = box({1.0f, 1.0f, 4.0f});
        vkmorph::align(a, b, alignment);
        vkmorph::VolumeField field = vkmorph::buildVolumeField(a, b, 24);
        double ends = (vkmorph::enclosedVolume(vkmorph::polygonise(field, 0.0f)) +
                       vkmorph::enclosedVolume(vkmorph::polygonise(field, 1.0f))) / 2.0;
        return vkmorph::enclosedVolume(vkmorph::polygonise(field, 0.5f)) / ends;
    };
    const double bounds = middle(Alignment::Bounds), principal = middle(Alignment::Principal);
    CHECK(bounds < 0.75);
    CHECK(principal > 0.95);
}

TEST_CASE("enclosedVolume measures a closed surface", "[correspond][volume]") {
    CHECK(vkmorph::enclosedVolume(box({2.0f, 3.0f, 0.5f})) == Approx(3.0));
}
