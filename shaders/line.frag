#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(push_constant) uniform Push { OverlayParams params; };

layout(location = 0) out vec4 color;

void main() { color = params.color; }
