#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared.h"

// 1-pixel solid edges or vertex markers (SPEC_CRAST_KIND), one invocation each, into the colour image or the
// coverage buffer: the pixels the graphics pipeline's lines and marker quads cover (overlay.vert, line.vert), with
// the same depth bias, clipping and depth test (LESS_OR_EQUAL against the surface's depth). lavapipe runs the
// graphics front end (vertex shading, primitive setup, binning) on one thread; this runs on every core
// (docs/performance.md).

layout(local_size_x = CRAST_WORKGROUP_SIZE) in;

layout(constant_id = SPEC_CRAST_KIND) const uint kind = CRAST_EDGES;
layout(constant_id = SPEC_CRAST_TEXELS) const uint texels = 1;
layout(constant_id = SPEC_CRAST_DEPTH_TEST) const uint depthTest = 1;

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Vertices { vec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Uints { uint v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) writeonly buffer Coverage { uint v[]; };

PUSH_CONSTANTS(ComputeRasterParams);

layout(set = 0, binding = 0) uniform samplerBuffer vertexTexels;
layout(set = 0, binding = 1) uniform usamplerBuffer elementTexels;
layout(set = 0, binding = 2) uniform sampler2D depthImage;
layout(set = 0, binding = 3, r32ui) uniform writeonly uimage2D colorImage; // RGBA8 packed into a uint

uint elementAt(uint i) {
    return texels != 0u ? texelFetch(elementTexels, int(i)).x : Uints(params.elements).v[i];
}

vec4 clipPosition(uint vertex) {
    vec3 p = texels != 0u ? texelFetch(vertexTexels, int(2 * vertex)).xyz : Vertices(params.morphed).v[2 * vertex].xyz;
    vec4 c = params.viewProjection * vec4(p, 1.0);
    c.z -= params.depthBias * c.w; // pulled toward the camera, as the overlay shaders do
    return c;
}

// Positions as the rasteriser takes them: snapped to 1/256 pixel (8 sub-pixel bits, lavapipe's and most GPUs').
vec2 snapped(vec2 pixels) { return round(pixels * 256.0) / 256.0; }

vec2 toPixels(vec4 clip) { return snapped((clip.xy / clip.w * 0.5 + 0.5) * params.sizing.zw); }

// Pixel q at depth z (in [0, 1]): covered unless the surface is nearer.
void cover(ivec2 q, float z, uint value) {
    if (params.depthLevels > 0.0) z = round(z * params.depthLevels) / params.depthLevels;
    if (depthTest != 0u && z > texelFetch(depthImage, q, 0).r) return;
    if (params.coverage != uvec2(0u))
        Coverage(params.coverage).v[uint(q.y) * uint(params.sizing.z) + uint(q.x)] = value;
    else
        imageStore(colorImage, q, uvec4(value == CRAST_COVER_POINT ? params.pointColor : params.edgeColor));
}

// A marker: the quad of side `size` around the vertex (overlay.vert), at the vertex's depth; its pixels are those
// whose centres lie in [lo, hi) (the top-left rule), and a round one keeps those within its inscribed circle as
// the fragment shader measures it (local coordinates -1 .. 1 across the quad).
void marker(uint index) {
    vec4 c = clipPosition(elementAt(index));
    if (!(c.w > 0.0 && c.z >= 0.0 && c.z <= c.w)) return; // the whole quad is clipped by the near or far plane
    float z = c.z / c.w;
    vec2 centre = (c.xy / c.w * 0.5 + 0.5) * params.sizing.zw;
    float halfSize = 0.5 * params.sizing.x;
    vec2 lo = snapped(centre - halfSize), hi = snapped(centre + halfSize);
    vec2 size = params.sizing.zw;
    ivec2 q0 = ivec2(clamp(ceil(lo - 0.5), vec2(0.0), size));
    ivec2 q1 = ivec2(clamp(ceil(hi - 0.5), vec2(0.0), size));
    bool isRound = params.sizing.y > 0.5;
    for (int y = q0.y; y < q1.y; ++y) {
        for (int x = q0.x; x < q1.x; ++x) {
            vec2 local = (vec2(x, y) + 0.5 - lo) / (hi - lo) * 2.0 - 1.0;
            if (isRound && dot(local, local) > 1.0) continue;
            cover(ivec2(x, y), z, CRAST_COVER_POINT);
        }
    }
}

// Clips the segment a..b in clip space to 0 <= z <= w and to a guard band a few pixels outside the frame
// (|x|, |y| <= g w); false when nothing is left.
bool clipSegment(inout vec4 a, inout vec4 b) {
    vec2 g = 1.0 + 8.0 / params.sizing.zw;
    float t0 = 0.0, t1 = 1.0;
    vec4 planes[6] = vec4[6](vec4(0, 0, 1, 0), vec4(0, 0, -1, 1), vec4(-1, 0, 0, g.x), vec4(1, 0, 0, g.x),
                             vec4(0, -1, 0, g.y), vec4(0, 1, 0, g.y));
    for (int i = 0; i < 6; ++i) {
        float fa = dot(planes[i], a), fb = dot(planes[i], b);
        if (fa < 0.0 && fb < 0.0) return false;
        if (fa < 0.0) t0 = max(t0, fa / (fa - fb));
        else if (fb < 0.0) t1 = min(t1, fa / (fa - fb));
    }
    if (t0 > t1) return false;
    vec4 ca = t0 > 0.0 ? mix(a, b, t0) : a;
    vec4 cb = t1 < 1.0 ? mix(a, b, t1) : b;
    a = ca;
    b = cb;
    return true;
}

// The interval of the minor coordinate m where lo <= k * m + d <= hi (k != 0), as [first, last].
vec2 between(float k, float d, float lo, float hi) {
    float m0 = (lo - d) / k, m1 = (hi - d) / k;
    return vec2(min(m0, m1), max(m0, m1));
}

// An edge: Vulkan's rectangular line, the 1-pixel-wide rectangle along the segment (no caps), with the depth
// interpolated along it. Column by column of the major axis, the rectangle covers the pixel centres between two
// bounds on the minor axis (one or two pixels).
void edge(uint index) {
    vec4 a = clipPosition(elementAt(2 * index));
    vec4 b = clipPosition(elementAt(2 * index + 1));
    if (!clipSegment(a, b)) return;
    vec2 pa = toPixels(a), pb = toPixels(b);
    float za = a.z / a.w, zb = b.z / b.w;
    vec2 d = pb - pa;
    float len = length(d);
    if (len == 0.0) return;
    bool xMajor = abs(d.x) >= abs(d.y);
    // In (major, minor) coordinates.
    vec2 u = d / len;
    vec2 n = vec2(-u.y, u.x);
    if (!xMajor) {
        u = u.yx;
        n = n.yx;
        pa = pa.yx;
        pb = pb.yx;
    }
    ivec2 limit = xMajor ? ivec2(params.sizing.zw) : ivec2(params.sizing.wz);
    float reach = 0.5 * abs(n.x);
    float first = min(pa.x, pb.x) - reach, last = max(pa.x, pb.x) + reach;
    int c0 = int(clamp(ceil(first - 0.5), 0.0, float(limit.x)));
    int c1 = int(clamp(ceil(last - 0.5), 0.0, float(limit.x)));
    bool axisAligned = abs(u.y) < 1e-6;
    for (int c = c0; c < c1; ++c) {
        float dc = float(c) + 0.5 - pa.x;
        // Across the line: |n . (p - pa)| <= 1/2; n.y is at least 1/sqrt(2) on the major axis.
        vec2 span = between(n.y, n.x * dc, -0.5, 0.5);
        // Along it: 0 <= u . (p - pa) <= len.
        if (axisAligned) {
            float s = u.x * dc;
            if (s < 0.0 || s > len) continue;
        } else {
            vec2 along = between(u.y, u.x * dc, 0.0, len);
            span = vec2(max(span.x, along.x), min(span.y, along.y));
        }
        int r0 = max(int(ceil(span.x + pa.y - 0.5)), 0);
        int r1 = min(int(ceil(span.y + pa.y - 0.5)), limit.y);
        for (int r = r0; r < r1; ++r) {
            float s = clamp(dot(u, vec2(dc, float(r) + 0.5 - pa.y)) / len, 0.0, 1.0);
            cover(xMajor ? ivec2(c, r) : ivec2(r, c), mix(za, zb, s), CRAST_COVER_EDGE);
        }
    }
}

void main() {
    READ_PUSH_CONSTANTS();
    uint index = LINEAR_INVOCATION_INDEX;
    if (index >= params.count) return;
    if (kind == CRAST_POINTS)
        marker(index);
    else
        edge(index);
}
