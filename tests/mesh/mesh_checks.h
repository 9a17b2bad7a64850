// Checks every loaded mesh must pass, shared by the mesh tests.
#pragma once

#include "support/models.h"

#include <catch2/catch.hpp>

#include <string>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mesh/mesh.h"
#include "mesh/mesh_file.h"

namespace meshtest {

inline std::string objFile(const std::string& name) { return std::string(VKMORPH_TEST_DATA_DIR) + "/obj/" + name; }
// The real meshes shipped in data/models (credits there).
inline std::string realFile(const std::string& name) { return vkmorph::test::modelFile(name); }

// Sizes agree, indices are in range, edges sorted and unique with edge[0] < edge[1], normals unit length.
inline void checkWellFormed(const vkmorph::MeshData& m) {
    const std::size_t n = m.positions.size();
    REQUIRE(m.normals.size() == n);
    CHECK((m.texcoords.empty() || m.texcoords.size() == n));
    CHECK((m.colors.empty() || m.colors.size() == n));
    REQUIRE(m.triangles.size() % 3 == 0);
    std::size_t badIndices = 0, badNormals = 0, badEdges = 0, badPoints = 0;
    for (auto i : m.triangles) badIndices += i >= n;
    for (const auto& v : m.normals) badNormals += !(std::abs(glm::length(v) - 1.0f) < 1e-5f);
    for (std::size_t e = 0; e < m.edges.size(); ++e) {
        badEdges += !(m.edges[e][0] < m.edges[e][1] && m.edges[e][1] < n);
        if (e > 0) badEdges += !(m.edges[e - 1] < m.edges[e]);
    }
    for (std::size_t p = 0; p < m.points.size(); ++p) {
        badPoints += m.points[p] >= n;
        if (p > 0) badPoints += !(m.points[p - 1] < m.points[p]);
    }
    CHECK(badIndices == 0);
    CHECK(badNormals == 0);
    CHECK(badEdges == 0);
    CHECK(badPoints == 0);
}

struct Failure {
    vkmorph::ErrorKind kind = vkmorph::ErrorKind::Runtime;
    std::string message;
};

// The vkmorph::Error that f throws; fails the test when it throws none.
template <class F>
Failure failureOf(F&& f) {
    try {
        f();
    } catch (const vkmorph::Error& e) {
        return {e.kind(), e.what()};
    }
    FAIL("expected a vkmorph::Error");
    return {};
}

// The mesh of `bytes` in whatever format they are (parseMeshBytes), checked well formed.
inline vkmorph::MeshData parsedMesh(const std::string& bytes, const std::string& name) {
    vkmorph::MeshData m = vkmorph::parseMeshBytes(bytes, name);
    checkWellFormed(m);
    return m;
}

// The message of the Input error that parsing `bytes` gives.
inline std::string meshErrorOf(const std::string& bytes, const std::string& name) {
    const Failure f = failureOf([&] { vkmorph::parseMeshBytes(bytes, name); });
    CHECK(f.kind == vkmorph::ErrorKind::Input);
    return f.message;
}

} // namespace meshtest
