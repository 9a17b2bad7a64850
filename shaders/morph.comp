#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared.h"

// One vertex per invocation: a weighted sum of the shapes (see MorphParams), normals normalised.
// `precise` forbids fusing into fma or reassociating, so weights 1 and 0 give a shape back bit for bit.

layout(local_size_x = MORPH_WORKGROUP_SIZE) in;

// Buffers by address, so no descriptor range limit caps the vertex count. Shape k's vertex v is at
// [k * vertexCount + v]: two vec4 (position xyz and normal x; normal yz) in `shapes`, three floats in `colors`,
// two in `texcoords`.
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Vec4s { vec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) writeonly buffer OutVec4s { vec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Floats { float v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) writeonly buffer OutFloats { float v[]; };
layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer MorphBuffers {
    address shapes, colors, texcoords, phase, morphed, morphedColors, morphedTexcoords;
};

layout(push_constant) uniform Push { MorphParams params; };

// What this morph has (see SPEC_MORPH_SHAPES): compiled in, since lavapipe would run an unused branch anyway.
layout(constant_id = SPEC_MORPH_SHAPES) const uint shapeCount = 2;
layout(constant_id = SPEC_MORPH_FLAGS) const uint flags = 0;
const bool hasPhase = (flags & MORPH_FLAG_PHASE) != 0u;
const bool hasColors = (flags & MORPH_FLAG_COLORS) != 0u;
const bool hasTexcoords = (flags & MORPH_FLAG_TEXCOORDS) != 0u;

// The same shapes as texels: lavapipe gathers texel fetches, while it loads through addresses lane by lane.
layout(constant_id = SPEC_TEXEL_SHAPES) const uint texelShapes = 1;
layout(set = 0, binding = 0) uniform samplerBuffer shapeTexels;
// The morphed vertices through a descriptor: lavapipe stores through an address one lane at a time.
layout(constant_id = SPEC_STORAGE_OUTPUT) const uint storageOutput = 1;
layout(std430, set = 0, binding = 1) writeonly buffer MorphedVertices { vec4 morphedVertices[]; };

// The push constants main reads before its first branch.
uint vertexCount;
float fromWeights[MORPH_MAX_SHAPES], toWeights[MORPH_MAX_SHAPES];

vec3 load3(Floats data, uint k, uint i) {
    uint o = 3 * (k * vertexCount + i);
    return vec3(data.v[o], data.v[o + 1], data.v[o + 2]);
}

float weight(uint k, float r, float s) {
    precise float w = fromWeights[k] * r + toWeights[k] * s;
    return w;
}

// No loop around the work: lavapipe runs masked SIMD vectors. Every push constant is read before the first branch,
// where lavapipe reads it once for all lanes; inside an `if`, or past an early return, it gathers it lane by lane
// (eight loads of one value for eight invocations; docs/performance.md: the morph pass against its reference).
void main() {
    vertexCount = params.vertexCount;
    const float progress = params.progress, softness = params.softness;
    for (uint k = 0; k < shapeCount; ++k) {
        fromWeights[k] = params.from[k / 4][k % 4];
        toWeights[k] = params.to[k / 4][k % 4];
    }
    MorphBuffers buffers = MorphBuffers(params.buffers);

    uint i = LINEAR_INVOCATION_INDEX;
    if (i < vertexCount) {
        precise float s = progress;
        // The ends are taken as they are: rounding in the ramp must not keep a vertex a hair short of its shape.
        if (hasPhase && s > 0.0 && s < 1.0)
            s = clamp((progress * (1.0 + softness) - Floats(buffers.phase).v[i]) / softness, 0.0, 1.0);
        precise float r = 1.0 - s;

        precise vec3 p = vec3(0.0);
        vec3 n = vec3(0.0);
        precise vec3 c = vec3(0.0);
        precise vec2 uv = vec2(0.0);
        // shapeCount is a constant: the loop unrolls. With more than two shapes most have weight 0 at any one time
        // (keyframes), and a device that branches saves their reads; 0 * x adds nothing either way.
        for (uint k = 0; k < shapeCount; ++k) {
            precise float w = weight(k, r, s);
            if (shapeCount > 2 && w == 0.0) continue;
            uint o = 2 * (k * vertexCount + i);
            vec4 a, b;
            if (texelShapes != 0u) {
                a = texelFetch(shapeTexels, int(o));
                b = texelFetch(shapeTexels, int(o + 1));
            } else {
                Vec4s shapes = Vec4s(buffers.shapes);
                a = shapes.v[o];
                b = shapes.v[o + 1];
            }
            p += w * a.xyz;
            n += w * vec3(a.w, b.xy);
            if (hasColors) c += w * load3(Floats(buffers.colors), k, i);
            if (hasTexcoords) {
                Floats texcoords = Floats(buffers.texcoords);
                uv += w * vec2(texcoords.v[o], texcoords.v[o + 1]);
            }
        }
        // Opposite normals cancel at some weights; keep a defined direction rather than NaN.
        float len = length(n);
        n = len > 1e-20 ? n / len : vec3(0.0, 0.0, 1.0);

        if (storageOutput != 0u) {
            morphedVertices[2 * i] = vec4(p, n.x);
            morphedVertices[2 * i + 1] = vec4(n.yz, 0.0, 0.0);
        } else {
            OutVec4s morphed = OutVec4s(buffers.morphed);
            morphed.v[2 * i] = vec4(p, n.x);
            morphed.v[2 * i + 1] = vec4(n.yz, 0.0, 0.0);
        }
        if (hasColors) {
            OutFloats morphedColors = OutFloats(buffers.morphedColors);
            morphedColors.v[3 * i] = c.r;
            morphedColors.v[3 * i + 1] = c.g;
            morphedColors.v[3 * i + 2] = c.b;
        }
        if (hasTexcoords) {
            OutFloats morphedTexcoords = OutFloats(buffers.morphedTexcoords);
            morphedTexcoords.v[2 * i] = uv.x;
            morphedTexcoords.v[2 * i + 1] = uv.y;
        }
    }
}
