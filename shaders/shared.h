// Layouts shared by the GLSL shaders and the C++ code that feeds them, so the two cannot drift apart.
// Valid as GLSL 4.60 and as C++20.
#ifndef VKMORPH_SHADERS_SHARED_H
#define VKMORPH_SHADERS_SHARED_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
namespace vkmorph::shader {
using uint = std::uint32_t;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
#endif

// Invocations per workgroup of the morph pass.
#define MORPH_WORKGROUP_SIZE 64

// The morphed vertex buffer the raster pass draws from: position xyz then unit normal xyz, tightly packed floats.
#define MORPHED_VERTEX_FLOATS 6

// Morph pass push constants.
struct MorphParams {
    float t;          // 0 = start mesh, 1 = end mesh
    uint vertexCount;
};

// Raster pass push constants (std430, 112 bytes: within the 128 bytes every device offers).
struct RasterParams {
    mat4 viewProjection;
    vec4 lightPosition;  // world space, w unused
    vec4 baseColor;      // rgb surface colour, a = output alpha
    vec4 lighting;       // x = ambient, y = diffuse intensity, zw unused
};

#ifdef __cplusplus
} // namespace vkmorph::shader
#endif

#endif
