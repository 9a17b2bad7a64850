// The body of the cull pass's shaders, included by cull.comp and (with CULL_SPLIT) cull_split.comp, after their
// #version, extensions and shared.h.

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
    // CULL_SPLIT: the surface's colours (3 floats a vertex or one for all); the small triangles' masks, each
    // word's first slot in their list, and the list (their ids, in order). The visibility buffer is binding 2.
    address colors;
    address smallMasks;
    address smallStarts;
    address smallList;
};

PUSH_CONSTANTS(CullParams);

layout(set = 0, binding = 0) uniform samplerBuffer vertices; // the morphed vertices, two texels each
layout(set = 0, binding = 1) uniform usamplerBuffer triangles; // RGB32UI: a triangle's three indices a texel

shared uint partial[CULL_WORKGROUP_SIZE];

// Whether no sample of [lo, hi] (pixels, centres at k + 0.5) lies inside the target's `size` pixels.
bool noCentre(float lo, float hi, float size, float margin) {
    float first = max(ceil(lo - margin - 0.5), 0.0);
    float last = min(floor(hi + margin - 0.5), size - 1.0);
    return first > last;
}

#ifdef CULL_SPLIT
layout(constant_id = SPEC_CULL_COLOR) const uint shade = 1;
layout(constant_id = SPEC_CULL_VERTEX_COLORS) const uint perVertexColors = 0; // else one colour for all
layout(constant_id = SPEC_CULL_TWO_SIDED) const uint twoSided = TWO_SIDED_NONE; // the surface pass's SPEC_TWO_SIDED
// Through a descriptor: lavapipe's atomics by address go one SIMD lane at a time.
layout(set = 0, binding = 2, std430) buffer Visibility { uint64_t keys[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Floats { float v[]; };

// gouraud.vert's lighting of vertex v, of a front face (side 1) or, two-sided, of a back face (side -1).
vec3 vertexColor(uint v, float side) {
    uint at = perVertexColors != 0u ? 3u * v : 0u;
    Floats colors = Floats(CullBuffers(params.buffers).colors);
    vec3 albedo = vec3(colors.v[at], colors.v[at + 1u], colors.v[at + 2u]);
    // A morphed vertex: position xyz, normal xyz, two unused floats.
    vec4 first = texelFetch(vertices, int(2u * v)), second = texelFetch(vertices, int(2u * v + 1u));
    vec3 normal = vec3(first.w, second.xy);
    vec3 toLight = normalize(params.lightPosition.xyz - first.xyz);
    float diffuse = max(side * dot(normal, toLight), 0.0);
    return min(albedo * (params.lightPosition.w + params.lightColor.a * diffuse * params.lightColor.rgb), vec3(1.0));
}

// The signed area of the parallelogram a, b, c (fixed point): > 0 where c is on the inner side of a -> b.
int edgeFunction(ivec2 a, ivec2 b, ivec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

// Vulkan's tie rule for a sample exactly on an edge, as lavapipe applies it (top-left, y down): an edge a -> b
// with the inside on its positive side owns its samples when it is a left edge (going up) or a top edge
// (horizontal, the inside below it).
bool ownsSamples(ivec2 a, ivec2 b) { return b.y < a.y || (b.y == a.y && b.x > a.x); }

// A small triangle (screen box at most params.viewport.w pixels across, every vertex between the near and the
// far plane) is rasterised in compute (the classify stage lists it, the raster stage draws it) instead of by the
// graphics pipeline.
bool smallForCompute(vec4 c[3], vec2 lo, vec2 hi) {
    if (any(greaterThan(hi - lo, vec2(params.viewport.w)))) return false;
    for (int k = 0; k < 3; ++k)
        if (!(c[k].z >= 0.0 && c[k].z <= c[k].w)) return false; // clipped by the near or far plane
    return true;
}

// A small triangle, rasterised into the visibility buffer: its pixels are those the rasteriser gives it (vertices
// snapped to 1/256 pixel, samples at pixel centres, the tie rule above, back faces of closed surfaces culled by the
// snapped area's sign), each taking the least of (depth bits << 32 | colour), the colour gouraud.frag would give
// it: the vertices' lighting interpolated perspective-correctly at the pixel centre. On equal depths the lesser colour wins, where the graphics pipeline keeps the first triangle drawn.
// Depth against what the graphics pipeline draws is tested by the resolve (vis_resolve.frag).
void rasterise(uvec3 v, vec4 c[3], vec2 s[3]) {
    // Fixed point, 8 sub-pixel bits, with the sample of pixel (x, y) at (256 x, 256 y).
    ivec2 p0 = ivec2(roundEven(s[0] * 256.0)) - 128;
    ivec2 p1 = ivec2(roundEven(s[1] * 256.0)) - 128;
    ivec2 p2 = ivec2(roundEven(s[2] * 256.0)) - 128;
    vec3 z = vec3(c[0].z / c[0].w, c[1].z / c[1].w, c[2].z / c[2].w);
    vec3 invW = 1.0 / vec3(c[0].w, c[1].w, c[2].w);
    int area = edgeFunction(p0, p1, p2);
    if (area == 0) return; // no area: no sample
    // Front faces (counter-clockwise in Vulkan's framebuffer, y down) have a negative area here. Where back faces
    // are drawn (not a closed surface) the side seen is lit, as gouraud.frag chooses it.
    if (backFaces != 0u && area > 0) return;
    bool normalSide = twoSided == TWO_SIDED_NONE || (twoSided == TWO_SIDED_FOLLOW) == (area < 0);
    float side = normalSide ? 1.0 : -1.0;
    if (area < 0) { // the same triangle, wound so that the inside is on the positive side of every edge
        ivec2 q = p1;
        p1 = p2;
        p2 = q;
        z = z.xzy;
        invW = invW.xzy;
        v = v.xzy;
        area = -area;
    }
    mat3 colors = mat3(0.0);
    if (shade != 0u) colors = mat3(vertexColor(v.x, side), vertexColor(v.y, side), vertexColor(v.z, side));
    ivec2 boxLo = max((min(min(p0, p1), p2) + 255) >> 8, ivec2(0));
    ivec2 boxHi = min(max(max(p0, p1), p2) >> 8, ivec2(params.viewport.xy) - 1);
    ivec2 start = boxLo * 256;
    // Edge k is the one opposite vertex k; a bias of -1 leaves out the samples on an edge that does not own them.
    int b0 = ownsSamples(p1, p2) ? 0 : -1, b1 = ownsSamples(p2, p0) ? 0 : -1, b2 = ownsSamples(p0, p1) ? 0 : -1;
    int row0 = edgeFunction(p1, p2, start), row1 = edgeFunction(p2, p0, start), row2 = edgeFunction(p0, p1, start);
    ivec3 dx = 256 * ivec3(p1.y - p2.y, p2.y - p0.y, p0.y - p1.y);
    ivec3 dy = 256 * ivec3(p2.x - p1.x, p0.x - p2.x, p1.x - p0.x);
    // Depth is affine in screen space: the barycentric weights are the edge functions over the area.
    z /= float(area);
    uint width = uint(params.viewport.x);
    for (int y = boxLo.y; y <= boxHi.y; ++y) {
        ivec3 e = ivec3(row0, row1, row2);
        for (int x = boxLo.x; x <= boxHi.x; ++x) {
            if (e.x + b0 >= 0 && e.y + b1 >= 0 && e.z + b2 >= 0) {
                float depth = clamp(dot(vec3(e), z), 0.0, 1.0);
                uint rgba = 0u;
                if (shade != 0u) {
                    vec3 l = vec3(e) * invW;
                    rgba = packUnorm4x8(vec4(colors * (l / (l.x + l.y + l.z)), 1.0));
                }
                uint64_t key = (uint64_t(floatBitsToUint(depth)) << 32) | uint64_t(rgba);
                atomicMin(keys[uint(y) * width + uint(x)], key);
            }
            e += dx;
        }
        row0 += dy.x;
        row1 += dy.y;
        row2 += dy.z;
    }
}

bool smallHere = false; // set by mayCover: the triangle goes to the raster stage
#endif

// Triangle t's vertices, in clip space and (where w > 0) in pixels.
void project(uint t, out uvec3 v, out vec4 c[3], out vec2 s[3]) {
    v = texelFetch(triangles, int(t)).xyz;
    for (int k = 0; k < 3; ++k) c[k] = params.viewProjection * vec4(texelFetch(vertices, int(2 * v[k])).xyz, 1.0);
    for (int k = 0; k < 3; ++k) s[k] = (c[k].xy / c[k].w * 0.5 + 0.5) * params.viewport.xy;
}

bool mayCover(uint t) {
    uvec3 v;
    vec4 c[3];
    vec2 s[3];
    project(t, v, c, s);
    // Near the eye plane or behind it the rasterizer clips: leave those to it.
    if (!(c[0].w > 1e-6 && c[1].w > 1e-6 && c[2].w > 1e-6)) return true;
    vec2 lo = min(min(s[0], s[1]), s[2]), hi = max(max(s[0], s[1]), s[2]);
    float margin = params.viewport.z;
    if (noCentre(lo.x, hi.x, params.viewport.x, margin) || noCentre(lo.y, hi.y, params.viewport.y, margin))
        return false;
    if (backFaces != 0u) {
        // Vulkan's signed area with y down: front faces (counter-clockwise) have a negative cross product here.
        // Snapping moves each vertex by under 1/256 pixel, which changes the cross product by less than the
        // perimeter / 128: only a triangle beyond that is certainly back-facing. Before the split, so that the
        // raster stage does not take half of a closed surface's small triangles only to drop them.
        vec2 e0 = s[1] - s[0], e1 = s[2] - s[0], e2 = s[2] - s[1];
        float cross = e0.x * e1.y - e0.y * e1.x;
        float perimeter = length(e0) + length(e1) + length(e2);
        if (cross > perimeter * (1.0 / 64.0) + 1e-3) return false;
    }
#ifdef CULL_SPLIT
    smallHere = smallForCompute(c, lo, hi);
    if (smallHere) return false;
#endif
    return true;
}

uint wordCount() { return (params.triangleCount + 31u) / 32u; }

// One invocation per mask word (32 triangles): on lavapipe a loop costs less than as many invocations, and the
// word needs no shared memory or barrier.
void classify() {
    uint w = LINEAR_INVOCATION_INDEX;
    if (w < wordCount()) {
        uint mask = 0u, small = 0u;
        for (uint j = 0; j < 32u; ++j) {
            uint t = 32u * w + j;
            if (t < params.triangleCount && mayCover(t)) mask |= 1u << j;
#ifdef CULL_SPLIT
            if (smallHere) small |= 1u << j;
            smallHere = false;
#endif
        }
        Uints(CullBuffers(params.buffers).masks).v[w] = mask;
#ifdef CULL_SPLIT
        Uints(CullBuffers(params.buffers).smallMasks).v[w] = small;
#endif
    }
}

shared uint total;

// Each mask word's first slot among the set bits of all the words (starts), and the set bits in all (returned to
// every invocation of the workgroup).
uint scanWords(Uints masks, Uints starts) {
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
        total = running;
    }
    barrier();
    uint running = partial[local];
    for (uint w = first; w < end; ++w) {
        starts.v[w] = running;
        running += bitCount(masks.v[w]);
    }
    uint all = total;
    barrier(); // before partial and total are used again
    return all;
}

void scan() {
    CullBuffers buffers = CullBuffers(params.buffers);
    uint running = scanWords(Uints(buffers.masks), Uints(buffers.wordStarts));
    Uints commands = Uints(buffers.commands);
    if (gl_LocalInvocationID.x == 0u) {
        // The compacted draw when it fits, else the full one: one of the two has an instance count of 0.
        bool fits = running <= params.capacity;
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
#ifdef CULL_SPLIT
    uint small = scanWords(Uints(buffers.smallMasks), Uints(buffers.smallStarts));
    if (gl_LocalInvocationID.x == 0u) {
        // The raster stage's VkDispatchIndirectCommand (a 2D grid past 65,535 workgroups, as dispatchLinear
        // makes), then the small triangles' count.
        uint groups = (small + CULL_WORKGROUP_SIZE - 1u) / CULL_WORKGROUP_SIZE;
        commands.v[CULL_COMMAND_RASTER] = min(groups, 65535u);
        commands.v[CULL_COMMAND_RASTER + 1] = max((groups + 65534u) / 65535u, 1u);
        commands.v[CULL_COMMAND_RASTER + 2] = 1u;
        commands.v[CULL_COMMAND_RASTER + 3] = small;
    }
#endif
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
#ifdef CULL_SPLIT
        uint small = Uints(buffers.smallMasks).v[w];
        uint at = Uints(buffers.smallStarts).v[w];
        Uints list = Uints(buffers.smallList);
        for (; small != 0u; small &= small - 1u) list.v[at++] = 32u * w + uint(findLSB(small));
#endif
    }
}

#ifdef CULL_SPLIT
// One invocation per small triangle listed.
void rasterSmall() {
    CullBuffers buffers = CullBuffers(params.buffers);
    uint i = LINEAR_INVOCATION_INDEX;
    if (i >= Uints(buffers.commands).v[CULL_COMMAND_RASTER + 3]) return;
    uvec3 v;
    vec4 c[3];
    vec2 s[3];
    project(Uints(buffers.smallList).v[i], v, c, s);
    rasterise(v, c, s);
}
#endif

void main() {
    READ_PUSH_CONSTANTS();
    if (stage == CULL_STAGE_CLASSIFY) classify();
    else if (stage == CULL_STAGE_SCAN) scan();
#ifdef CULL_SPLIT
    else if (stage == CULL_STAGE_RASTER) rasterSmall();
#endif
    else compact();
}
