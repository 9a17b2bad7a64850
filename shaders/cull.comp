#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared.h"

// Drops the triangles that cannot produce a fragment, keeping the others in their order, so that the image is the
// same while the rasterizer's front end (vertex shading, setup, binning) sees a fraction of a dense mesh.
// A triangle is dropped only when that is certain: all its vertices in front of the eye (w > 0), and either no
// pixel centre inside its screen box widened by a margin (for the rasterizer's snapping to sub-pixel positions and
// for float rounding), or (closed surfaces) clearly facing away. NaN compares false and keeps the triangle.

layout(local_size_x = CULL_WORKGROUP_SIZE) in;
layout(constant_id = SPEC_CULL_STAGE) const uint stage = CULL_STAGE_CLASSIFY;
layout(constant_id = SPEC_CULL_BACK_FACES) const uint backFaces = 0;

layout(buffer_reference, std430, buffer_reference_align = 4) buffer Uints { uint v[]; };
layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer CullBuffers {
    address masks;       // (triangleCount + 31) / 32 words, bit t % 32 of word t / 32 for triangle t
    address wordStarts;  // per mask word, the output slot of its first kept triangle
    address compacted;   // 3 uint per kept triangle, `capacity` triangles
    address commands;    // two VkDrawIndexedIndirectCommand (5 uint each): the compacted draw, the full draw
};

layout(push_constant) uniform Push { CullParams params; };

layout(set = 0, binding = 0) uniform samplerBuffer vertices; // the morphed vertices, two texels each
layout(set = 0, binding = 1) uniform usamplerBuffer triangles; // RGB32UI: a triangle's three indices a texel

shared uint partial[CULL_WORKGROUP_SIZE];

// Whether no sample of [lo, hi] (pixels, centres at k + 0.5) lies inside the target's `size` pixels.
bool noCentre(float lo, float hi, float size, float margin) {
    float first = max(ceil(lo - margin - 0.5), 0.0);
    float last = min(floor(hi + margin - 0.5), size - 1.0);
    return first > last;
}

bool mayCover(uint t) {
    uvec3 v = texelFetch(triangles, int(t)).xyz;
    vec4 c[3];
    for (int k = 0; k < 3; ++k) c[k] = params.viewProjection * vec4(texelFetch(vertices, int(2 * v[k])).xyz, 1.0);
    // Near the eye plane or behind it the rasterizer clips: leave those to it.
    if (!(c[0].w > 1e-6 && c[1].w > 1e-6 && c[2].w > 1e-6)) return true;
    vec2 s[3];
    for (int k = 0; k < 3; ++k) s[k] = (c[k].xy / c[k].w * 0.5 + 0.5) * params.viewport.xy;
    vec2 lo = min(min(s[0], s[1]), s[2]), hi = max(max(s[0], s[1]), s[2]);
    float margin = params.viewport.z;
    if (noCentre(lo.x, hi.x, params.viewport.x, margin) || noCentre(lo.y, hi.y, params.viewport.y, margin))
        return false;
    if (backFaces != 0u) {
        // Vulkan's signed area with y down: front faces (counter-clockwise) have a negative cross product here.
        // Snapping moves each vertex by under 1/256 pixel, which changes the cross product by less than the
        // perimeter / 128: only a triangle beyond that is certainly back-facing.
        vec2 e0 = s[1] - s[0], e1 = s[2] - s[0], e2 = s[2] - s[1];
        float cross = e0.x * e1.y - e0.y * e1.x;
        float perimeter = length(e0) + length(e1) + length(e2);
        if (cross > perimeter * (1.0 / 64.0) + 1e-3) return false;
    }
    return true;
}

uint wordCount() { return (params.triangleCount + 31u) / 32u; }

// One invocation per mask word (32 triangles): on lavapipe a loop costs less than as many invocations, and the
// word needs no shared memory or barrier.
void classify() {
    uint w = LINEAR_INVOCATION_INDEX;
    if (w < wordCount()) {
        uint mask = 0u;
        for (uint j = 0; j < 32u; ++j) {
            uint t = 32u * w + j;
            if (t < params.triangleCount && mayCover(t)) mask |= 1u << j;
        }
        Uints(CullBuffers(params.buffers).masks).v[w] = mask;
    }
}

void scan() {
    CullBuffers buffers = CullBuffers(params.buffers);
    Uints masks = Uints(buffers.masks), starts = Uints(buffers.wordStarts);
    uint local = gl_LocalInvocationID.x, n = wordCount();
    uint chunk = (n + CULL_WORKGROUP_SIZE - 1) / CULL_WORKGROUP_SIZE;
    uint first = min(local * chunk, n), end = min(first + chunk, n);
    uint sum = 0u;
    for (uint w = first; w < end; ++w) sum += bitCount(masks.v[w]);
    partial[local] = sum;
    barrier();
    if (local == 0u) {
        uint running = 0u;
        for (uint i = 0; i < CULL_WORKGROUP_SIZE; ++i) {
            uint count = partial[i];
            partial[i] = running;
            running += count;
        }
        // The compacted draw when it fits, else the full one: one of the two has an instance count of 0.
        bool fits = running <= params.capacity;
        Uints commands = Uints(buffers.commands);
        commands.v[0] = 3u * running;
        commands.v[1] = fits ? 1u : 0u;
        commands.v[2] = 0u;
        commands.v[3] = 0u;
        commands.v[4] = 0u;
        commands.v[5] = 3u * params.triangleCount;
        commands.v[6] = fits ? 0u : 1u;
        commands.v[7] = 0u;
        commands.v[8] = 0u;
        commands.v[9] = 0u;
    }
    barrier();
    uint running = partial[local];
    for (uint w = first; w < end; ++w) {
        starts.v[w] = running;
        running += bitCount(masks.v[w]);
    }
}

// One invocation per mask word, a loop over its kept triangles only: most words of a dense mesh have few.
void compact() {
    uint w = LINEAR_INVOCATION_INDEX;
    if (w < wordCount()) {
        CullBuffers buffers = CullBuffers(params.buffers);
        uint mask = Uints(buffers.masks).v[w];
        uint slot = Uints(buffers.wordStarts).v[w];
        Uints kept = Uints(buffers.compacted);
        while (mask != 0u && slot < params.capacity) {
            uint t = 32u * w + uint(findLSB(mask));
            mask &= mask - 1u;
            uvec3 v = texelFetch(triangles, int(t)).xyz;
            kept.v[3 * slot] = v.x;
            kept.v[3 * slot + 1] = v.y;
            kept.v[3 * slot + 2] = v.z;
            ++slot;
        }
    }
}

void main() {
    if (stage == CULL_STAGE_CLASSIFY) classify();
    else if (stage == CULL_STAGE_SCAN) scan();
    else compact();
}
