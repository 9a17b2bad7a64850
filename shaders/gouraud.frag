#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(constant_id = SPEC_TWO_SIDED) const uint twoSided = 0;

layout(location = 0) in vec3 gouraud;
layout(location = 1) in vec3 gouraudBack;

layout(push_constant) uniform Push { RasterParams params; };

layout(location = 0) out vec4 color;

void main() { color = vec4(twoSided != 0u && !gl_FrontFacing ? gouraudBack : gouraud, params.baseColor.a); }
