#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

// One vertex per invocation: a weighted sum of the shapes (see MorphParams), normals normalised.
// `precise` forbids fusing into fma or reassociating, so weights 1 and 0 give a shape back bit for bit.

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

// Shape k's vertex v is at [k * vertexCount + v], three floats each (two for texture coordinates).
layout(std430, set = 0, binding = 0) readonly buffer Positions { float positions[]; };
layout(std430, set = 0, binding = 1) readonly buffer Normals { float normals[]; };
layout(std430, set = 0, binding = 2) readonly buffer Colors { float colors[]; };
layout(std430, set = 0, binding = 3) readonly buffer Texcoords { float texcoords[]; };
layout(std430, set = 0, binding = 4) readonly buffer Phase { float phase[]; };
layout(std430, set = 0, binding = 5) writeonly buffer Morphed { float morphed[]; };
layout(std430, set = 0, binding = 6) writeonly buffer MorphedColors { float morphedColors[]; };
layout(std430, set = 0, binding = 7) writeonly buffer MorphedTexcoords { float morphedTexcoords[]; };

layout(push_constant) uniform Push { MorphParams params; };

vec3 load3(uint k, uint i, uint which) {
    uint o = 3 * (k * params.vertexCount + i);
    if (which == 0) return vec3(positions[o], positions[o + 1], positions[o + 2]);
    if (which == 1) return vec3(normals[o], normals[o + 1], normals[o + 2]);
    return vec3(colors[o], colors[o + 1], colors[o + 2]);
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= params.vertexCount) return;

    precise float s = params.progress;
    // The ends are taken as they are: rounding in the ramp must not keep a vertex a hair short of its shape.
    if ((params.flags & MORPH_FLAG_PHASE) != 0u && s > 0.0 && s < 1.0)
        s = clamp((params.progress * (1.0 + params.softness) - phase[i]) / params.softness, 0.0, 1.0);
    precise float r = 1.0 - s;

    precise vec3 p = vec3(0.0);
    vec3 n = vec3(0.0);
    precise vec3 c = vec3(0.0);
    precise vec2 uv = vec2(0.0);
    for (uint k = 0; k < params.shapeCount; ++k) {
        precise float w = params.from[k / 4][k % 4] * r + params.to[k / 4][k % 4] * s;
        if (w == 0.0) continue;
        p += w * load3(k, i, 0);
        n += w * load3(k, i, 1);
        if ((params.flags & MORPH_FLAG_COLORS) != 0u) c += w * load3(k, i, 2);
        if ((params.flags & MORPH_FLAG_TEXCOORDS) != 0u) {
            uint o = 2 * (k * params.vertexCount + i);
            uv += w * vec2(texcoords[o], texcoords[o + 1]);
        }
    }
    // Opposite normals cancel at some weights; keep a defined direction rather than NaN.
    float len = length(n);
    n = len > 1e-20 ? n / len : vec3(0.0, 0.0, 1.0);

    uint o = MORPHED_VERTEX_FLOATS * i;
    morphed[o + 0] = p.x;
    morphed[o + 1] = p.y;
    morphed[o + 2] = p.z;
    morphed[o + 3] = n.x;
    morphed[o + 4] = n.y;
    morphed[o + 5] = n.z;
    if ((params.flags & MORPH_FLAG_COLORS) != 0u) {
        morphedColors[3 * i] = c.r;
        morphedColors[3 * i + 1] = c.g;
        morphedColors[3 * i + 2] = c.b;
    }
    if ((params.flags & MORPH_FLAG_TEXCOORDS) != 0u) {
        morphedTexcoords[2 * i] = uv.x;
        morphedTexcoords[2 * i + 1] = uv.y;
    }
}
