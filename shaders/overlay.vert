#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared.h"

// Edges and vertex markers as screen-space quads, six vertices each, no vertex buffers: widths, dashes and marker
// shapes then look the same on every driver (wide lines and large points are optional Vulkan features).

layout(constant_id = SPEC_OVERLAY_KIND) const uint kind = OVERLAY_EDGES;

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Vertices { vec4 v[]; }; // see MORPHED_VERTEX_FLOATS
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Uints { uint v[]; };

layout(push_constant) uniform Push { OverlayParams params; };

// The same data as texels: lavapipe gathers texel fetches, while it loads through addresses lane by lane.
layout(constant_id = SPEC_OVERLAY_TEXELS) const uint texels = 1;
layout(set = 0, binding = 0) uniform samplerBuffer vertexTexels;
layout(set = 0, binding = 1) uniform usamplerBuffer elementTexels;

uint elementAt(uint i) {
    return texels != 0u ? texelFetch(elementTexels, int(i)).x : Uints(params.elements).v[i];
}

layout(location = 0) noperspective out vec2 local; // edges: x = pixels along the edge; markers: position in [-1, 1]^2

vec4 clipPosition(uint vertex) {
    vec3 p = texels != 0u ? texelFetch(vertexTexels, int(2 * vertex)).xyz : Vertices(params.morphed).v[2 * vertex].xyz;
    return params.viewProjection * vec4(p, 1.0);
}

vec2 toPixels(vec4 clip) { return (clip.xy / clip.w * 0.5 + 0.5) * params.sizing.zw; }

vec4 toClip(vec2 pixels, vec4 reference) {
    vec2 ndc = pixels / params.sizing.zw * 2.0 - 1.0;
    // Pulled slightly toward the camera so that edges on a surface win the depth test against it.
    return vec4(ndc * reference.w, reference.z - params.options.x * reference.w, reference.w);
}

void main() {
    uint element = gl_VertexIndex / 6;
    uint corner = gl_VertexIndex % 6;
    // Two triangles: corners 0 1 2 and 0 2 3 of the quad, as (end, side) pairs.
    const uvec2 quad[6] = uvec2[6](uvec2(0, 0), uvec2(1, 0), uvec2(1, 1), uvec2(0, 0), uvec2(1, 1), uvec2(0, 1));
    uvec2 q = quad[corner];
    float halfSize = 0.5 * params.sizing.x;

    if (kind == OVERLAY_EDGES) {
        vec4 a = clipPosition(elementAt(2 * element));
        vec4 b = clipPosition(elementAt(2 * element + 1));
        vec2 pa = toPixels(a), pb = toPixels(b);
        float len = length(pb - pa);
        vec2 along = len > 1e-6 ? (pb - pa) / len : vec2(1.0, 0.0);
        vec2 across = vec2(-along.y, along.x);
        float side = q.y == 1 ? halfSize : -halfSize;
        // Square caps: each end reaches halfSize a width past its vertex, so joints have no gaps.
        vec2 p = (q.x == 1 ? pb + along * halfSize : pa - along * halfSize) + across * side;
        gl_Position = toClip(p, q.x == 1 ? b : a);
        local = vec2(q.x == 1 ? len + halfSize : -halfSize, side);
    } else {
        vec4 c = clipPosition(elementAt(element));
        vec2 offset = vec2(q.x == 1 ? 1.0 : -1.0, q.y == 1 ? 1.0 : -1.0);
        gl_Position = toClip(toPixels(c) + offset * halfSize, c);
        local = offset;
    }
}
