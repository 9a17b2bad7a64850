// Closed test shapes of other genus than the demo sphere, for the volumetric morph's tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "mesh/mesh.h"

namespace volumetest {

// A torus about the y axis: `major` segments around, `minor` around the tube, radii R and r, outward and
// counter-clockwise from outside.
inline vkmorph::MeshData torus(std::uint32_t major, std::uint32_t minor, float R, float r) {
    vkmorph::MeshData m;
    m.source = "torus";
    const float tau = 6.28318530718f;
    for (std::uint32_t i = 0; i < major; ++i)
        for (std::uint32_t j = 0; j < minor; ++j) {
            float u = tau * float(i) / float(major), v = tau * float(j) / float(minor);
            m.positions.emplace_back((R + r * std::cos(v)) * std::cos(u), r * std::sin(v),
                                     (R + r * std::cos(v)) * std::sin(u));
        }
    auto at = [&](std::uint32_t i, std::uint32_t j) { return (i % major) * minor + j % minor; };
    for (std::uint32_t i = 0; i < major; ++i)
        for (std::uint32_t j = 0; j < minor; ++j) {
            std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            m.triangles.insert(m.triangles.end(), {a, d, c, a, c, b});
        }
    m.normals = vkmorph::computeNormals(m.positions, m.triangles);
    for (std::size_t t = 0; t < m.triangles.size(); t += 3)
        for (std::size_t k = 0; k < 3; ++k) {
            std::uint32_t a = m.triangles[t + k], b = m.triangles[t + (k + 1) % 3];
            m.edges.push_back({std::min(a, b), std::max(a, b)});
        }
    std::sort(m.edges.begin(), m.edges.end());
    m.edges.erase(std::unique(m.edges.begin(), m.edges.end()), m.edges.end());
    return m;
}

// A closed cylinder along x from 0 to `length`, radius r, `segments` around (corners at angle 0, 90, ...
// degrees when segments is a multiple of 4), outward and counter-clockwise from outside.
inline vkmorph::MeshData cylinder(std::uint32_t segments, float length, float r) {
    vkmorph::MeshData m;
    m.source = "cylinder";
    const float tau = 6.28318530718f;
    for (float x : {0.0f, length})
        for (std::uint32_t i = 0; i < segments; ++i) {
            float u = tau * float(i) / float(segments);
            m.positions.emplace_back(x, r * std::cos(u), r * std::sin(u));
        }
    m.positions.emplace_back(0.0f, 0.0f, 0.0f);
    m.positions.emplace_back(length, 0.0f, 0.0f);
    const std::uint32_t lowCentre = 2 * segments, highCentre = lowCentre + 1;
    for (std::uint32_t i = 0; i < segments; ++i) {
        std::uint32_t a = i, b = (i + 1) % segments, c = b + segments, d = a + segments;
        m.triangles.insert(m.triangles.end(), {a, b, c, a, c, d, lowCentre, b, a, highCentre, d, c});
    }
    m.normals = vkmorph::computeNormals(m.positions, m.triangles);
    return m;
}

// A closed surface of revolution about the x axis: ring k at x = profile[k].x, radius profile[k].y, `segments`
// around, each end closed by a fan, outward and counter-clockwise from outside (x increasing along the profile).
inline vkmorph::MeshData revolved(std::uint32_t segments, const std::vector<glm::vec2>& profile) {
    vkmorph::MeshData m;
    m.source = "revolved";
    const float tau = 6.28318530718f;
    for (const glm::vec2& ring : profile)
        for (std::uint32_t i = 0; i < segments; ++i) {
            float u = tau * float(i) / float(segments);
            m.positions.emplace_back(ring.x, ring.y * std::cos(u), ring.y * std::sin(u));
        }
    const std::uint32_t rings = std::uint32_t(profile.size()), low = rings * segments, high = low + 1;
    m.positions.emplace_back(profile.front().x, 0.0f, 0.0f);
    m.positions.emplace_back(profile.back().x, 0.0f, 0.0f);
    for (std::uint32_t i = 0; i < segments; ++i) {
        const std::uint32_t next = (i + 1) % segments;
        for (std::uint32_t k = 0; k + 1 < rings; ++k) {
            std::uint32_t a = k * segments + i, b = k * segments + next, c = b + segments, d = a + segments;
            m.triangles.insert(m.triangles.end(), {a, b, c, a, c, d});
        }
        m.triangles.insert(m.triangles.end(), {low, next, i, high, (rings - 1) * segments + i,
                                               (rings - 1) * segments + next});
    }
    m.normals = vkmorph::computeNormals(m.positions, m.triangles);
    return m;
}

} // namespace volumetest
