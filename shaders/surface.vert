#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(constant_id = SPEC_SHADING) const uint shading = SHADING_GOURAUD;

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 albedo; // per-vertex colours, or one colour for all (binding stride 0)

layout(push_constant) uniform Push { RasterParams params; };

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec3 vertexAlbedo;
layout(location = 3) out vec3 gouraud;
layout(location = 4) flat out vec3 provokingPosition; // flat shading lights a face from one of its corners

void main() {
    gl_Position = params.viewProjection * vec4(position, 1.0);
    worldPosition = position;
    worldNormal = normal;
    vertexAlbedo = albedo;
    provokingPosition = position;
    if (shading == SHADING_GOURAUD) {
        // The lighting of the original program: ambient + diffuse * max(0, N.L), evaluated per vertex.
        vec3 toLight = normalize(params.lightPosition.xyz - position);
        float diffuse = max(dot(normal, toLight), 0.0);
        gouraud = min(albedo * (params.lighting.x + params.lighting.y * diffuse * params.lightColor.rgb), vec3(1.0));
    } else {
        gouraud = vec3(0.0);
    }
}
