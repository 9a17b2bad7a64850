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

// Surface pass push constants (std430, 128 bytes: the most every device offers).
struct RasterParams {
    mat4 viewProjection;
    vec4 lightPosition;  // world space, w unused
    vec4 lightColor;     // rgb, a unused
    vec4 baseColor;      // rgb unused (the colour comes from vertex binding 1), a = output alpha
    vec4 lighting;       // x = ambient, y = diffuse intensity, zw unused
};

// Surface pass specialization constant: how the lighting is interpolated.
#define SPEC_SHADING 0
#define SHADING_GOURAUD 0 // per vertex, colour interpolated
#define SHADING_FLAT 1    // per face, from the triangle's own plane
#define SHADING_PHONG 2   // per pixel, normal interpolated

// Overlay pass (edges and vertex markers drawn as screen-space quads, the same on every driver).
struct OverlayParams {
    mat4 viewProjection;
    vec4 color;
    vec4 sizing;         // x = edge width or marker size in pixels, y = dash length in pixels (0: solid),
                         // zw = viewport width and height in pixels
    vec4 options;        // x = depth bias toward the camera (clip space, times w), y = 1 for round markers
};

// Overlay pass specialization constant: what the elements buffer holds.
#define SPEC_OVERLAY_KIND 0
#define OVERLAY_EDGES 0  // two vertex indices per edge
#define OVERLAY_POINTS 1 // one vertex index per marker

#ifdef __cplusplus
} // namespace vkmorph::shader
#endif

#endif
