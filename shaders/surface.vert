#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

// Flat and Phong shading, lit per fragment (surface.frag); Gouraud has its own shaders (gouraud.vert).

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 albedo; // per-vertex colours, or one colour for all (binding stride 0)

layout(push_constant) uniform Push { RasterParams params; };

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec3 vertexAlbedo;
layout(location = 3) flat out vec3 provokingPosition; // flat shading lights a face from one of its corners

void main() {
    gl_Position = params.viewProjection * vec4(position, 1.0);
    worldPosition = position;
    worldNormal = normal;
    vertexAlbedo = albedo;
    provokingPosition = position;
}
