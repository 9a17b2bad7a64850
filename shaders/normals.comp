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

layout(push_constant) uniform Push { NormalsParams params; };

vec3 position(Vertices morphed, uint v) { return morphed.v[2 * v].xyz; }

void main() {
    uint i = LINEAR_INVOCATION_INDEX;
    if (i >= params.vertexCount) return;
    Vertices morphed = Vertices(params.morphed);
    Uints triangles = Uints(params.triangles), adjacencyStart = Uints(params.adjacencyStart);
    Uints adjacency = Uints(params.adjacency);
    vec3 sum = vec3(0.0);
    for (uint a = adjacencyStart.v[i]; a < adjacencyStart.v[i + 1]; ++a) {
        uint t = 3 * adjacency.v[a];
        vec3 p0 = position(morphed, triangles.v[t]), p1 = position(morphed, triangles.v[t + 1]);
        vec3 p2 = position(morphed, triangles.v[t + 2]);
        sum += cross(p1 - p0, p2 - p0);
    }
    float len = length(sum);
    if (len > 0.0) {
        // Only this vertex's normal components are written; the positions others read are left alone.
        morphed.v[2 * i].w = sum.x / len;
        morphed.v[2 * i + 1].xy = sum.yz / len;
    }
}
