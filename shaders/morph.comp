#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

// One vertex per invocation: p = a*(1-t) + b*t, n = normalize(na*(1-t) + nb*t).
// `precise` forbids fusing into fma or reassociating, so t=0 gives a and t=1 gives b bit for bit.

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = 0) readonly buffer StartPositions { float startPositions[]; };
layout(std430, set = 0, binding = 1) readonly buffer StartNormals { float startNormals[]; };
layout(std430, set = 0, binding = 2) readonly buffer EndPositions { float endPositions[]; };
layout(std430, set = 0, binding = 3) readonly buffer EndNormals { float endNormals[]; };
layout(std430, set = 0, binding = 4) writeonly buffer Morphed { float morphed[]; };

layout(push_constant) uniform Push { MorphParams params; };

vec3 load(uint i, bool end, bool normal) {
    uint k = 3 * i;
    if (!end && !normal) return vec3(startPositions[k], startPositions[k + 1], startPositions[k + 2]);
    if (!end && normal) return vec3(startNormals[k], startNormals[k + 1], startNormals[k + 2]);
    if (end && !normal) return vec3(endPositions[k], endPositions[k + 1], endPositions[k + 2]);
    return vec3(endNormals[k], endNormals[k + 1], endNormals[k + 2]);
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= params.vertexCount) return;

    precise float t = params.t;
    precise float s = 1.0 - t;
    precise vec3 p = load(i, false, false) * s + load(i, true, false) * t;
    vec3 n = load(i, false, true) * s + load(i, true, true) * t;
    // Opposite normals cancel at some t; keep a defined direction rather than NaN.
    float len = length(n);
    n = len > 1e-20 ? n / len : vec3(0.0, 0.0, 1.0);

    uint o = MORPHED_VERTEX_FLOATS * i;
    morphed[o + 0] = p.x;
    morphed[o + 1] = p.y;
    morphed[o + 2] = p.z;
    morphed[o + 3] = n.x;
    morphed[o + 4] = n.y;
    morphed[o + 5] = n.z;
}
