#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

// The visibility buffer's pixels, drawn over the whole frame inside the surface's rendering scope after the
// graphics pipeline's triangles: where a small triangle covers the pixel, its colour (shaded by the rasteriser,
// cull.glsl) and its depth, through the depth test, so that it and what the graphics pipeline drew hide each other
// as one draw would and the edges and markers drawn after it are tested against both.

layout(constant_id = SPEC_VIS_COLOR) const uint writeColor = 1;

layout(set = 0, binding = 0) uniform usamplerBuffer keys; // RG32UI: lavapipe gathers texels, loads lane by lane

layout(push_constant) uniform Push { VisibilityResolveParams params; };

layout(location = 0) out vec4 color;

void main() {
    uvec2 q = uvec2(gl_FragCoord.xy);
    uvec2 key = texelFetch(keys, int(q.y * params.width + q.x)).xy; // (colour, depth bits)
    if (key.y == VIS_EMPTY_WORD) discard;
    gl_FragDepth = uintBitsToFloat(key.y);
    if (writeColor != 0u) color = vec4(unpackUnorm4x8(key.x).rgb, params.alpha);
}
