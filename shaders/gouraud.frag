#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(location = 0) in vec3 gouraud;

layout(push_constant) uniform Push { RasterParams params; };

layout(location = 0) out vec4 color;

void main() { color = vec4(gouraud, params.baseColor.a); }
