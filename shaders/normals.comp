#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared.h"

// Smooth vertex normals from the morphed positions: each vertex gathers the (area-weighted) normals of the
// triangles around it through a precomputed vertex -> triangle adjacency, so no two invocations write the same
// place and no float atomics are needed. Vertices that no triangle uses keep the interpolated normal.

layout(local_size_x = NORMALS_WORKGROUP_SIZE) in;

layout(buffer_reference, std430, buffer_reference_align = 16) buffer Vertices { vec4 v[]; }; // see MORPHED_VERTEX_FLOATS
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Uints { uint v[]; };

PUSH_CONSTANTS(NormalsParams);

// SPEC_NORMALS_DESCRIPTORS (see shared.h): 1 = everything through the descriptors below, 0 = by the addresses in
// the push constants.
layout(constant_id = SPEC_NORMALS_DESCRIPTORS) const uint descriptors = 1;
layout(set = 0, binding = 0) uniform samplerBuffer morphedTexels; // two texels a vertex
layout(set = 0, binding = 1) uniform usamplerBuffer triangleTexels;
layout(set = 0, binding = 2) uniform usamplerBuffer adjacencyStartTexels;
layout(set = 0, binding = 3) uniform usamplerBuffer adjacencyTexels;
layout(std430, set = 0, binding = 4) buffer MorphedVertices { vec4 morphedVertices[]; };

vec3 position(Vertices morphed, uint v) {
    return descriptors != 0u ? texelFetch(morphedTexels, int(2 * v)).xyz : morphed.v[2 * v].xyz;
}
uint corner(Uints triangles, uint k) {
    return descriptors != 0u ? texelFetch(triangleTexels, int(k)).x : triangles.v[k];
}
uint adjacencyStart(Uints starts, uint v) {
    return descriptors != 0u ? texelFetch(adjacencyStartTexels, int(v)).x : starts.v[v];
}
uint adjacent(Uints adjacency, uint a) {
    return descriptors != 0u ? texelFetch(adjacencyTexels, int(a)).x : adjacency.v[a];
}

void main() {
    READ_PUSH_CONSTANTS();
    uint i = LINEAR_INVOCATION_INDEX;
    if (i >= params.vertexCount) return;
    Vertices morphed = Vertices(params.morphed);
    Uints triangles = Uints(params.triangles), starts = Uints(params.adjacencyStart);
    Uints adjacency = Uints(params.adjacency);
    vec3 sum = vec3(0.0);
    for (uint a = adjacencyStart(starts, i); a < adjacencyStart(starts, i + 1); ++a) {
        uint t = 3 * adjacent(adjacency, a);
        vec3 p0 = position(morphed, corner(triangles, t)), p1 = position(morphed, corner(triangles, t + 1));
        vec3 p2 = position(morphed, corner(triangles, t + 2));
        sum += cross(p1 - p0, p2 - p0);
    }
    float len = length(sum);
    if (len > 0.0) {
        // Only this vertex's normal components are written; the positions others read are left alone.
        vec3 n = sum / len;
        if (descriptors != 0u) {
            morphedVertices[2 * i].w = n.x;
            morphedVertices[2 * i + 1].xy = n.yz;
        } else {
            morphed.v[2 * i].w = n.x;
            morphed.v[2 * i + 1].xy = n.yz;
        }
    }
}
