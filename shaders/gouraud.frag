#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(constant_id = SPEC_TWO_SIDED) const uint twoSided = TWO_SIDED_NONE;

layout(location = 0) in vec3 gouraud;
layout(location = 1) in vec3 gouraudBack;

layout(push_constant) uniform Push { RasterParams params; };

layout(location = 0) out vec4 color;

void main() {
    // Whether the side seen is the one the normal points to.
    bool normalSide = twoSided == TWO_SIDED_NONE || (twoSided == TWO_SIDED_FOLLOW) == gl_FrontFacing;
    color = vec4(normalSide ? gouraud : gouraudBack, params.baseColor.a);
}
