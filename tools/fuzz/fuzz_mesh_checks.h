// What every fuzz target over a mesh reader checks of the mesh it returns: the MeshData invariants (mesh/mesh.h).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include <glm/geometric.hpp>

#include "mesh/mesh.h"

namespace {

[[noreturn]] inline void bug(const char* what, std::size_t value = 0) {
    std::fprintf(stderr, "fuzz: %s (%zu)\n", what, value);
    std::abort();
}

inline bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Sizes agree, indices are in range, edges and points sorted and unique, positions finite, normals unit length.
inline void checkMesh(const vkmorph::MeshData& m, bool fromLoader) {
    const std::size_t n = m.positions.size();
    if (n == 0 && fromLoader) bug("a mesh without vertices loaded");
    if (m.normals.size() != n) bug("normals.size() != positions.size()", m.normals.size());
    if (!m.texcoords.empty() && m.texcoords.size() != n) bug("texcoords.size() != positions.size()", m.texcoords.size());
    if (!m.colors.empty() && m.colors.size() != n) bug("colors.size() != positions.size()", m.colors.size());
    if (m.triangles.size() % 3 != 0) bug("triangles.size() is not a multiple of 3", m.triangles.size());
    for (std::uint32_t i : m.triangles)
        if (i >= n) bug("triangle index out of range", i);
    for (std::size_t e = 0; e < m.edges.size(); ++e) {
        if (!(m.edges[e][0] < m.edges[e][1] && m.edges[e][1] < n)) bug("edge out of range or not ordered", e);
        if (fromLoader && e > 0 && !(m.edges[e - 1] < m.edges[e])) bug("edges not sorted and unique", e);
    }
    for (std::size_t p = 0; p < m.points.size(); ++p) {
        if (m.points[p] >= n) bug("point out of range", p);
        if (fromLoader && p > 0 && !(m.points[p - 1] < m.points[p])) bug("points not sorted and unique", p);
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!finite(m.positions[i])) bug("position not finite", i);
        if (!finite(m.normals[i]) || std::abs(glm::length(m.normals[i]) - 1.0f) > 1e-4f) bug("normal not unit length", i);
    }
    for (const glm::vec2& t : m.texcoords)
        if (!std::isfinite(t.x) || !std::isfinite(t.y)) bug("texture coordinate not finite");
    for (const glm::vec3& c : m.colors)
        if (!finite(c)) bug("colour not finite");
}

} // namespace
