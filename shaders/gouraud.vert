#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

// The surface pass for Gouraud shading: lighting per vertex and one interpolated colour, nothing else. lavapipe
// sets up every varying of every triangle, so the general surface.vert (five varyings, for flat and Phong
// shading) costs more per triangle than this needs (README: Performance).

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 albedo; // per-vertex colours, or one colour for all (binding stride 0)

layout(constant_id = SPEC_TWO_SIDED) const uint twoSided = TWO_SIDED_NONE;

layout(push_constant) uniform Push { RasterParams params; };

layout(location = 0) out vec3 gouraud;
layout(location = 1) out vec3 gouraudBack; // two-sided: the colour of the side the normal points away from

// The lighting of the original program: ambient + diffuse * max(0, N.L), evaluated per vertex.
vec3 lit(float nDotL) {
    return min(albedo * (params.lighting.x + params.lighting.y * max(nDotL, 0.0) * params.lightColor.rgb), vec3(1.0));
}

void main() {
    gl_Position = params.viewProjection * vec4(position, 1.0);
    float nDotL = dot(normal, normalize(params.lightPosition.xyz - position));
    gouraud = lit(nDotL);
    gouraudBack = twoSided != TWO_SIDED_NONE ? lit(-nDotL) : vec3(0.0);
}
