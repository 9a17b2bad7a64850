#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

// Flat and Phong shading (SPEC_SHADING); Gouraud has its own shaders (gouraud.frag).
layout(constant_id = SPEC_SHADING) const uint shading = SHADING_PHONG;
layout(constant_id = SPEC_TWO_SIDED) const uint twoSided = TWO_SIDED_NONE;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec3 vertexAlbedo;
layout(location = 3) flat in vec3 provokingPosition;

layout(push_constant) uniform Push { RasterParams params; };

layout(location = 0) out vec4 color;

vec3 lit(vec3 n, vec3 p) {
    vec3 toLight = normalize(params.lightPosition.xyz - p);
    float diffuse = max(dot(n, toLight), 0.0);
    return min(vertexAlbedo * (params.lighting.x + params.lighting.y * diffuse * params.lightColor.rgb), vec3(1.0));
}

void main() {
    // Whether the side seen is the one the normal points to.
    bool normalSide = twoSided == TWO_SIDED_NONE || (twoSided == TWO_SIDED_FOLLOW) == gl_FrontFacing;
    vec3 rgb;
    if (shading == SHADING_FLAT) {
        // The triangle's own plane, lit as seen from one corner, so one colour per face (as OpenGL's flat shade
        // model gives); the normal's sign follows the vertex normals so that the outside stays the outside.
        vec3 n = normalize(cross(dFdx(worldPosition), dFdy(worldPosition)));
        if (dot(n, worldNormal) < 0.0) n = -n;
        if (!normalSide) n = -n;
        rgb = lit(n, provokingPosition);
    } else {
        vec3 n = normalize(worldNormal);
        rgb = lit(normalSide ? n : -n, worldPosition);
    }
    color = vec4(rgb, params.baseColor.a);
}
