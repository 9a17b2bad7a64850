#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

// Smooth vertex normals from the morphed positions: each vertex gathers the (area-weighted) normals of the
// triangles around it through a precomputed vertex -> triangle adjacency, so no two invocations write the same
// place and no float atomics are needed. Vertices that no triangle uses keep the interpolated normal.

layout(local_size_x = NORMALS_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = 0) buffer Morphed { float morphed[]; };
layout(std430, set = 0, binding = 1) readonly buffer Triangles { uint triangles[]; };
layout(std430, set = 0, binding = 2) readonly buffer AdjacencyStart { uint adjacencyStart[]; }; // vertexCount + 1
layout(std430, set = 0, binding = 3) readonly buffer Adjacency { uint adjacency[]; };           // triangle ids

layout(push_constant) uniform Push { NormalsParams params; };

vec3 position(uint v) {
    uint o = MORPHED_VERTEX_FLOATS * v;
    return vec3(morphed[o], morphed[o + 1], morphed[o + 2]);
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= params.vertexCount) return;
    vec3 sum = vec3(0.0);
    for (uint a = adjacencyStart[i]; a < adjacencyStart[i + 1]; ++a) {
        uint t = 3 * adjacency[a];
        vec3 p0 = position(triangles[t]), p1 = position(triangles[t + 1]), p2 = position(triangles[t + 2]);
        sum += cross(p1 - p0, p2 - p0);
    }
    float len = length(sum);
    if (len > 0.0) {
        uint o = MORPHED_VERTEX_FLOATS * i;
        morphed[o + 3] = sum.x / len;
        morphed[o + 4] = sum.y / len;
        morphed[o + 5] = sum.z / len;
    }
}
