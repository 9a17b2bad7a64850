#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

// Gouraud shading: the lighting is evaluated per vertex and interpolated across the triangle.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

layout(push_constant) uniform Push { RasterParams params; };

layout(location = 0) out vec3 shade;

void main() {
    gl_Position = params.viewProjection * vec4(position, 1.0);
    vec3 toLight = normalize(params.lightPosition.xyz - position);
    float diffuse = max(dot(normal, toLight), 0.0);
    float intensity = params.lighting.x + params.lighting.y * diffuse;
    shade = min(params.baseColor.rgb * intensity, vec3(1.0));
}
