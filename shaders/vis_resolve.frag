#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared.h"

// The visibility buffer's pixels, drawn over the whole frame inside the surface's rendering scope after the
// graphics pipeline's triangles: where a small triangle covers the pixel, its colour as gouraud.vert and
// gouraud.frag give it (lighting per vertex, interpolated perspective-correctly at the pixel centre) and its depth,
// through the depth test, so that it and what the graphics pipeline drew hide each other as one draw would and the
// edges and markers drawn after it are tested against both.

layout(constant_id = SPEC_VIS_COLOR) const uint writeColor = 1;

layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer Keys { uvec2 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Vertices { vec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Uints { uint v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Floats { float v[]; };
layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer VisibilityBuffers {
    address keys;      // width * height keys, row by row
    address morphed;   // MORPHED_VERTEX_FLOATS floats per vertex
    address triangles; // 3 uint per triangle
    address colors;    // 3 floats per vertex, or one colour for all
};

layout(push_constant) uniform Push { VisibilityResolveParams params; };

layout(location = 0) out vec4 color;

vec3 vertexColor(VisibilityBuffers buffers, uint v) {
    uint at = params.viewport.w > 0.5 ? 3u * v : 0u;
    Floats colors = Floats(buffers.colors);
    vec3 albedo = vec3(colors.v[at], colors.v[at + 1u], colors.v[at + 2u]);
    // A morphed vertex: position xyz, normal xyz, two unused floats.
    vec4 first = Vertices(buffers.morphed).v[2u * v], second = Vertices(buffers.morphed).v[2u * v + 1u];
    vec3 position = first.xyz, normal = vec3(first.w, second.xy);
    // gouraud.vert's lighting.
    vec3 toLight = normalize(params.lightPosition.xyz - position);
    float diffuse = max(dot(normal, toLight), 0.0);
    return min(albedo * (params.lightPosition.w + params.lightColor.a * diffuse * params.lightColor.rgb), vec3(1.0));
}

void main() {
    VisibilityBuffers buffers = VisibilityBuffers(params.buffers);
    uvec2 q = uvec2(gl_FragCoord.xy);
    uvec2 key = Keys(buffers.keys).v[q.y * uint(params.viewport.x) + q.x]; // (triangle id, depth bits)
    if (key.y == VIS_EMPTY_WORD) discard;
    gl_FragDepth = uintBitsToFloat(key.y);
    if (writeColor == 0u) return;
    Uints triangles = Uints(buffers.triangles);
    uint v[3] = uint[3](triangles.v[3u * key.x], triangles.v[3u * key.x + 1u], triangles.v[3u * key.x + 2u]);
    // Perspective-correct weights at the pixel centre: the screen-space ones, each over its vertex's w.
    vec2 s[3];
    float w[3];
    for (int k = 0; k < 3; ++k) {
        vec4 c = params.viewProjection * vec4(Vertices(buffers.morphed).v[2u * v[k]].xyz, 1.0);
        s[k] = (c.xy / c.w * 0.5 + 0.5) * params.viewport.xy;
        w[k] = c.w;
    }
    vec2 p = gl_FragCoord.xy;
    vec2 e1 = s[1] - s[0], e2 = s[2] - s[0], d = p - s[0];
    float area = e1.x * e2.y - e1.y * e2.x;
    if (area == 0.0) area = 1.0; // a sliver whose snapped corners still hold a sample: its first vertex's colour
    float l1 = (d.x * e2.y - d.y * e2.x) / area, l2 = (e1.x * d.y - e1.y * d.x) / area;
    vec3 l = vec3(1.0 - l1 - l2, l1, l2) / vec3(w[0], w[1], w[2]);
    l /= l.x + l.y + l.z;
    vec3 rgb = l.x * vertexColor(buffers, v[0]) + l.y * vertexColor(buffers, v[1]) + l.z * vertexColor(buffers, v[2]);
    color = vec4(rgb, params.viewport.z);
}
