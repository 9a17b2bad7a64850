#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
#include "shared.h"

// The cull pass that also rasterises the small triangles of the surface into the visibility buffer (CULL_SPLIT in
// cull.glsl): those leave the compacted draw, and the graphics pipeline draws the rest.
#define CULL_SPLIT 1
#include "cull.glsl"
