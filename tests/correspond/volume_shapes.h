// Closed test shapes of other genus than the demo sphere, for the volumetric morph's tests.
#pragma once

#include <cmath>
#include <cstdint>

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
    return m;
}

} // namespace volumetest
