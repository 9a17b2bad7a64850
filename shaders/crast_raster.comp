#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared.h"

// 1-pixel solid edges or vertex markers (SPEC_CRAST_KIND), one invocation each, into the colour image, the coverage
// buffer or the readback buffer (SPEC_CRAST_TARGET): the pixels the graphics pipeline's lines and marker quads
// cover (overlay.vert, line.vert), with the same depth bias, clipping and depth test (LESS_OR_EQUAL against the
// surface's depth). lavapipe runs the graphics front end (vertex shading, primitive setup, binning) on one thread;
// this runs on every core (docs/performance.md).

layout(local_size_x = CRAST_WORKGROUP_SIZE) in;

layout(constant_id = SPEC_CRAST_KIND) const uint kind = CRAST_EDGES;
layout(constant_id = SPEC_CRAST_TEXELS) const uint texels = 1;
layout(constant_id = SPEC_CRAST_DEPTH_TEST) const uint depthTest = 1;
layout(constant_id = SPEC_CRAST_TARGET) const uint target = CRAST_TARGET_IMAGE;
layout(constant_id = SPEC_CRAST_UNDER_MARKERS) const uint underMarkers = 0;
layout(constant_id = SPEC_CRAST_SKIP_SAME) const uint skipSame = 0;

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Vertices { vec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Uints { uint v[]; };

PUSH_CONSTANTS(ComputeRasterParams);

layout(set = 0, binding = 0) uniform samplerBuffer vertexTexels;
layout(set = 0, binding = 1) uniform usamplerBuffer elementTexels;
layout(set = 0, binding = 2) uniform sampler2D depthImage;
// The coverage buffer (CRAST_TARGET_COVERAGE: CRAST_COVER_* values) or a frame slot's readback buffer
// (CRAST_TARGET_BUFFER: RGBA8 a uint), one uint a pixel row by row.
layout(set = 0, binding = 3, std430) buffer Pixels { uint pixels[]; };
layout(set = 0, binding = 4, r32ui) uniform uimage2D colorImage;        // RGBA8 packed into a uint

uint elementAt(uint i) {
    return texels != 0u ? texelFetch(elementTexels, int(i)).x : Uints(params.elements).v[i];
}

vec4 unbiasedClipPosition(uint vertex) {
    vec3 p = texels != 0u ? texelFetch(vertexTexels, int(2 * vertex)).xyz : Vertices(params.morphed).v[2 * vertex].xyz;
    return params.viewProjection * vec4(p, 1.0);
}

// Pulled toward the camera, as the overlay shaders do.
vec4 biased(vec4 c, float bias) {
    c.z -= bias * c.w;
    return c;
}

// Positions as the rasteriser takes them: snapped to 1/256 pixel (8 sub-pixel bits, lavapipe's and most GPUs').
vec2 snapped(vec2 pixels) { return round(pixels * 256.0) / 256.0; }

vec2 toPixels(vec4 clip) { return snapped((clip.xy / clip.w * 0.5 + 0.5) * params.sizing.zw); }

// Pixel q at depth z (in [0, 1]): covered unless the surface is nearer.
void cover(ivec2 q, float z, uint value) {
    if (params.depthLevels > 0.0) z = round(z * params.depthLevels) / params.depthLevels;
    if (depthTest != 0u && z > texelFetch(depthImage, q, 0).r) return;
    uint at = uint(q.y) * uint(params.sizing.z) + uint(q.x);
    if (target == CRAST_TARGET_COVERAGE) {
        pixels[at] = value;
        return;
    }
    uint color = value == CRAST_COVER_POINT ? params.pointColor : params.edgeColor;
    // lavapipe stores one SIMD lane at a time but loads a vector at once: where markers pile up, reading first
    // saves most stores (every store of this dispatch writes the same colour, so a stale read only costs one).
    if (target == CRAST_TARGET_BUFFER) {
        if (skipSame == 0u || pixels[at] != color) pixels[at] = color;
    } else {
        if (skipSame == 0u || imageLoad(colorImage, q).x != color) imageStore(colorImage, q, uvec4(color));
    }
}

// A marker's quad (overlay.vert) from the vertex's clip position: pixels from lo to hi, snapped; scale = 2 / (hi - lo)
// (to its local coordinates).
struct MarkerQuad {
    vec2 lo, hi, scale;
};

// Whether the marker with this clip position (its own depth bias applied) is drawn: the whole quad is clipped by
// the near or far plane with its centre.
bool markerDrawn(vec4 c) { return c.w > 0.0 && c.z >= 0.0 && c.z <= c.w; }

MarkerQuad markerQuad(vec4 c) {
    vec2 centre = (c.xy / c.w * 0.5 + 0.5) * params.sizing.zw;
    float halfSize = 0.5 * params.sizing.x;
    vec2 lo = snapped(centre - halfSize), hi = snapped(centre + halfSize);
    return MarkerQuad(lo, hi, 2.0 / (hi - lo));
}

// Within a round marker's inscribed circle as the fragment shader measures it (local coordinates -1 .. 1 across
// the quad); every pixel of a square one.
bool inMarkerShape(MarkerQuad m, ivec2 q) {
    vec2 local = (vec2(q) + 0.5 - m.lo) * m.scale - 1.0;
    return !(params.sizing.y > 0.5 && dot(local, local) > 1.0);
}

// A marker: the quad of side `size` around the vertex (overlay.vert), at the vertex's depth; its pixels are those
// whose centres lie in [lo, hi) (the top-left rule), and a round one keeps those within its inscribed circle.
void marker(uint index) {
    vec4 c = biased(unbiasedClipPosition(elementAt(index)), params.depthBias);
    if (!markerDrawn(c)) return;
    float z = c.z / c.w;
    MarkerQuad m = markerQuad(c);
    vec2 size = params.sizing.zw;
    ivec2 q0 = ivec2(clamp(ceil(m.lo - 0.5), vec2(0.0), size));
    ivec2 q1 = ivec2(clamp(ceil(m.hi - 0.5), vec2(0.0), size));
    for (int y = q0.y; y < q1.y; ++y) {
        for (int x = q0.x; x < q1.x; ++x) {
            if (inMarkerShape(m, ivec2(x, y))) cover(ivec2(x, y), z, CRAST_COVER_POINT);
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

// The interval of the minor coordinate m where lo <= k * m + d <= hi (k != 0, given as 1 / k), as [first, last].
vec2 between(float inverseK, float d, float lo, float hi) {
    float m0 = (lo - d) * inverseK, m1 = (hi - d) * inverseK;
    return vec2(min(m0, m1), max(m0, m1));
}

// Narrows an edge's columns [c0, c1) (along its major axis, from end a at major coordinate a to end b at b; u the
// unit direction in (major, minor) coordinates) to those with a pixel outside the round markers of the ends named
// by markerA and markerB. A pixel of the rectangle in a column at major distance d from an end lies
// at most ((d + reach) / |u.x|)^2 + 1/4 squared from it (reach = |n.x| / 2), so the columns within
// D = |u.x| sqrt(r^2 - 1/4) - reach of the end are inside a circle of radius r, here the marker's less a margin for
// rounding and for the marker's centre being snapped on its own (1/256 pixel).
void leaveToMarkers(float a, float b, vec2 u, float reach, bool markerA, bool markerB, inout int c0,
                    inout int c1) {
    if (params.sizing.y < 0.5) return; // square markers: not narrowed
    float r = 0.5 * params.sizing.x - 0.02;
    if (r * r <= 0.25) return;
    float d = abs(u.x) * sqrt(r * r - 0.25) - reach;
    if (d < reach) return; // the columns just behind an end would not be covered
    bool aLow = a <= b;
    if (aLow ? markerA : markerB) c0 = max(c0, int(floor(min(a, b) + d - 0.5)) + 1); // c + 1/2 <= low end + d
    if (aLow ? markerB : markerA) c1 = min(c1, int(ceil(max(a, b) - d - 0.5)));     // c + 1/2 >= high end - d
}

// An edge: Vulkan's rectangular line, the 1-pixel-wide rectangle along the segment (no caps), with the depth
// interpolated along it. Column by column of the major axis, the rectangle covers the pixel centres between two
// bounds on the minor axis (one or two pixels).
void edge(uint index) {
    vec4 ua = unbiasedClipPosition(elementAt(2 * index));
    vec4 ub = unbiasedClipPosition(elementAt(2 * index + 1));
    vec4 a = biased(ua, params.depthBias), b = biased(ub, params.depthBias);
    vec4 unclippedA = a, unclippedB = b;
    if (!clipSegment(a, b)) return;
    // Under markers, the pixels of an endpoint's marker (where it is drawn) get the marker's colour whatever the
    // edge does: the columns near an unclipped end whose pixels all lie in that marker are left to it.
    bool markerA = underMarkers != 0u && a == unclippedA && markerDrawn(biased(ua, params.markerBias));
    bool markerB = underMarkers != 0u && b == unclippedB && markerDrawn(biased(ub, params.markerBias));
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
    if (markerA || markerB) leaveToMarkers(pa.x, pb.x, u, reach, markerA, markerB, c0, c1);
    bool axisAligned = abs(u.y) < 1e-6;
    float inverseNy = 1.0 / n.y, inverseUy = axisAligned ? 0.0 : 1.0 / u.y;
    for (int c = c0; c < c1; ++c) {
        float dc = float(c) + 0.5 - pa.x;
        // Across the line: |n . (p - pa)| <= 1/2; n.y is at least 1/sqrt(2) on the major axis.
        vec2 span = between(inverseNy, n.x * dc, -0.5, 0.5);
        // Along it: 0 <= u . (p - pa) <= len.
        if (axisAligned) {
            float s = u.x * dc;
            if (s < 0.0 || s > len) continue;
        } else {
            vec2 along = between(inverseUy, u.x * dc, 0.0, len);
            span = vec2(max(span.x, along.x), min(span.y, along.y));
        }
        int r0 = max(int(ceil(span.x + pa.y - 0.5)), 0);
        int r1 = min(int(ceil(span.y + pa.y - 0.5)), limit.y);
        for (int r = r0; r < r1; ++r) {
            ivec2 q = xMajor ? ivec2(c, r) : ivec2(r, c);
            float s = clamp(dot(u, vec2(dc, float(r) + 0.5 - pa.y)) / len, 0.0, 1.0);
            cover(q, mix(za, zb, s), CRAST_COVER_EDGE);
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
