#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared.h"

// Composites the compute raster pass's coverage over the colour image: a marker's colour, an edge's, or nothing.

layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Coverage { uint v[]; };

layout(push_constant) uniform Push { CoverageResolveParams params; };

layout(location = 0) out vec4 color;

void main() {
    uvec2 q = uvec2(gl_FragCoord.xy);
    uint covered = Coverage(params.coverage).v[q.y * params.width + q.x];
    if (covered == 0u) discard;
    color = covered == CRAST_COVER_POINT ? params.pointColor : params.edgeColor;
}
