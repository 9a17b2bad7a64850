#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared.h"

// The volumetric morph's frame: blend the two fields, take out its specks and fragments (removeSpecks,
// removeFragments), find the cells whose corners change sign (one vertex each, at the mean of the crossings on the
// cell's edges, normal from the trilinear field's gradient) and the grid edges that change sign (a quad each between
// the four cells about it, two triangles counter-clockwise from outside). A prefix sum over 32-sample words puts every vertex and quad in the
// slot polygonise() gives it on the CPU, so frames are deterministic and the raster passes draw them with indirect
// draws.

layout(local_size_x = VOLUME_WORKGROUP_SIZE) in;
layout(constant_id = SPEC_VOLUME_STAGE) const uint stage = VOLUME_STAGE_BLEND;

layout(buffer_reference, std430, buffer_reference_align = 4) buffer Uints { uint v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer Floats { float v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) buffer Vec4s { vec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer VolumeBuffers {
    address fields;     // field a, then field b: one float per sample each
    address blended;    // one float per sample
    address cellMasks;  // per word of 32 samples, a bit per sample whose cell changes sign
    address quadCounts; // per word, the quads of its samples' edges
    address cellStarts; // per word, the index of its first vertex
    address quadStarts; // per word, the index of its first quad
    address vertices;   // MORPHED_VERTEX_FLOATS floats per vertex (two vec4)
    address triangles;  // 6 uint per quad
    address edges;      // 8 uint per quad (its four sides)
    address commands;   // VOLUME_COMMAND_UINTS uint
    address liveWords;  // a bit per word: clear where no blend changes sign (VolumeField::liveWords)
    address keep;       // a bit per sample of the inputs' own specks, which stay (VolumeField::keep)
    address speckMasks; // two masks of a bit per sample (removeSpecks): inside ones, then outside ones, to change sign
    address candidates; // a count, then the samples within speckReach cells of 0, for the specks stage
    address owner;      // VolumeField::owner: the part of each sample inside a, then inside b
    address labels;     // a uint per sample: its piece's lowest sample once labelled (VOLUME_NO_OWNER outside)
    address partDepth;  // a uint per part: the bits of its deepest (most negative) value in the blend
    address partSample; // a uint per part: its lowest sample of that value
    address keptPieces; // a bit per sample: set at the label of a piece that stays
};

layout(buffer_reference, std430, buffer_reference_align = 4) coherent buffer Labels { uint v[]; };

PUSH_CONSTANTS(VolumeParams);

const float FLT_MIN_NORMAL = 1.17549435e-38; // std::numeric_limits<float>::min()

shared uint partialCells[VOLUME_WORKGROUP_SIZE];
shared uint partialQuads[VOLUME_WORKGROUP_SIZE];

uint sampleCount() { return params.nx * params.ny * params.nz; }
uint wordCount() { return (sampleCount() + 31u) / 32u; }
uint at(uvec3 p) { return p.x + params.nx * (p.y + params.ny * p.z); }
uvec3 position(uint s) { return uvec3(s % params.nx, (s / params.nx) % params.ny, s / (params.nx * params.ny)); }

float field(Floats g, uvec3 p) { return g.v[at(p)]; }

bool activeCell(Floats g, uvec3 p) {
    if (p.x + 1u >= params.nx || p.y + 1u >= params.ny || p.z + 1u >= params.nz) return false;
    uint inside = 0u;
    for (uint c = 0u; c < 8u; ++c)
        inside += field(g, p + uvec3(c & 1u, (c >> 1) & 1u, (c >> 2) & 1u)) < 0.0 ? 1u : 0u;
    return inside > 0u && inside < 8u;
}

// Bit per axis: the edge from p along it changes sign and its four cells exist.
uint quadAxes(Floats g, uvec3 p) {
    uvec3 n = uvec3(params.nx, params.ny, params.nz);
    bool inside = field(g, p) < 0.0;
    uint axes = 0u;
    for (uint axis = 0u; axis < 3u; ++axis) {
        uint u = (axis + 1u) % 3u, v = (axis + 2u) % 3u;
        if (p[axis] + 1u >= n[axis] || p[u] < 1u || p[v] < 1u || p[u] + 1u >= n[u] || p[v] + 1u >= n[v]) continue;
        uvec3 q = p;
        q[axis] += 1u;
        if ((field(g, q) < 0.0) != inside) axes |= 1u << axis;
    }
    return axes;
}

void blend() {
    uint s = LINEAR_INVOCATION_INDEX;
    uint n = sampleCount();
    if (s < n) {
        Floats fields = Floats(VolumeBuffers(params.buffers).fields);
        // The outside distances capped as blendCaps says (the caps leave every sign and both ends as they are).
        precise float x = (1.0 - params.t) * min(fields.v[s], params.capA);
        precise float y = params.t * min(fields.v[n + s], params.capB);
        precise float sum = x + y;
        Floats(VolumeBuffers(params.buffers).blended).v[s] = sum;
        // The specks stage looks at the samples near the surface only (removeSpecks), as one list: lanes with
        // work of the same kind.
        if (params.speckReach > 0u && abs(sum) <= float(params.speckReach) * params.cell) {
            Uints candidates = Uints(VolumeBuffers(params.buffers).candidates);
            candidates.v[1u + atomicAdd(candidates.v[0], 1u)] = s;
        }
        if (s % 32u == 0u) {
            Uints masks = Uints(VolumeBuffers(params.buffers).speckMasks);
            masks.v[s / 32u] = 0u;
            masks.v[wordCount() + s / 32u] = 0u;
        }
    }
}

bool insideAt(Floats g, ivec3 p) {
    return all(greaterThanEqual(p, ivec3(0))) && all(lessThan(p, ivec3(params.nx, params.ny, params.nz))) &&
           field(g, uvec3(p)) < 0.0;
}

bool kept(uint s) { return (Uints(VolumeBuffers(params.buffers).keep).v[s / 32u] & (1u << (s % 32u))) != 0u; }

// removeSpecks: a sample whose piece (its sign's samples joined to it through cells) lies within speckReach - 1
// of it and has no kept sample marks the piece's samples (inside ones in the first mask, outside ones in the
// second). The piece is followed depth first, in a window of (2 SPECK_REACH_MOST + 1)^3 samples about the sample.
#define SPECK_WINDOW (2 * SPECK_REACH_MOST + 1)
#define SPECK_INNER ((2 * SPECK_REACH_MOST - 1) * (2 * SPECK_REACH_MOST - 1) * (2 * SPECK_REACH_MOST - 1))
void speckAt(uint s) {
    VolumeBuffers buffers = VolumeBuffers(params.buffers);
    Floats g = Floats(buffers.blended);
    float value = g.v[s];
    int r = int(params.speckReach);
    bool inside = value < 0.0;
    ivec3 p = ivec3(position(s));
    // A straight run of the sample's sign out to the shell: its piece is larger (most samples).
    for (int axis = 0; axis < 6; ++axis) {
        ivec3 e = ivec3(0);
        e[axis / 2] = (axis & 1) != 0 ? -1 : 1;
        bool run = true;
        for (int d = 1; d <= r && run; ++d) run = insideAt(g, p + d * e) == inside;
        if (run) return;
    }
    if (kept(s)) return;
    const int w = SPECK_WINDOW;
    uint seen[(SPECK_WINDOW * SPECK_WINDOW * SPECK_WINDOW + 31) / 32];
    for (int i = 0; i < seen.length(); ++i) seen[i] = 0u;
    uint stack[SPECK_INNER];
    int top = 0;
    int centre = SPECK_REACH_MOST * (1 + w + w * w);
    seen[centre / 32] |= 1u << (centre % 32);
    stack[top++] = uint(centre);
    bool enclosed = true;
    ivec3 n = ivec3(params.nx, params.ny, params.nz);
    while (top > 0 && enclosed) {
        int c = int(stack[--top]);
        ivec3 o = ivec3(c % w, (c / w) % w, c / (w * w)) - SPECK_REACH_MOST;
        for (int q = 0; q < 27 && enclosed; ++q) {
            ivec3 d = o + ivec3(q % 3, (q / 3) % 3, q / 9) - 1;
            int l = (d.x + SPECK_REACH_MOST) + w * ((d.y + SPECK_REACH_MOST) + w * (d.z + SPECK_REACH_MOST));
            if ((seen[l / 32] & (1u << (l % 32))) != 0u) continue;
            ivec3 a = p + d;
            if (any(lessThan(a, ivec3(0))) || any(greaterThanEqual(a, n))) {
                if (!inside) enclosed = false; // a bubble open to the grid's border
                continue;
            }
            if ((field(g, uvec3(a)) < 0.0) != inside) continue;
            if (max(abs(d.x), max(abs(d.y), abs(d.z))) == r || kept(at(uvec3(a)))) {
                enclosed = false;
                continue;
            }
            seen[l / 32] |= 1u << (l % 32);
            stack[top++] = uint(l);
        }
    }
    if (!enclosed) return;
    Uints masks = Uints(buffers.speckMasks);
    uint offset = inside ? 0u : wordCount();
    for (int l = 0; l < w * w * w; ++l) {
        if ((seen[l / 32] & (1u << (l % 32))) == 0u) continue;
        uint q = at(uvec3(p + ivec3(l % w, (l / w) % w, l / (w * w)) - SPECK_REACH_MOST));
        atomicOr(masks.v[offset + q / 32u], 1u << (q % 32u));
    }
}

// The blend's list of samples within the reach of 0 (farther ones have no sample of the other sign within it, so
// their pieces are larger), an invocation per 32 samples of the grid, each taking every wordCount()-th of the list.
void specks() {
    uint i = LINEAR_INVOCATION_INDEX;
    if (i >= wordCount()) return;
    Uints candidates = Uints(VolumeBuffers(params.buffers).candidates);
    uint count = candidates.v[0];
    for (uint c = i; c < count; c += wordCount()) speckAt(candidates.v[1u + c]);
}

// The marked samples change sign: inside ones in the first mask, outside ones in the second.
void flip() {
    uint w = LINEAR_INVOCATION_INDEX;
    if (w >= wordCount()) return;
    VolumeBuffers buffers = VolumeBuffers(params.buffers);
    Uints masks = Uints(buffers.speckMasks);
    uint mask = masks.v[w] | masks.v[wordCount() + w];
    Floats g = Floats(buffers.blended);
    while (mask != 0u) {
        uint bit = uint(findLSB(mask));
        mask &= mask - 1u;
        uint s = 32u * w + bit;
        float v = g.v[s];
        if (v < 0.0) {
            if ((masks.v[w] & (1u << bit)) != 0u) g.v[s] = -v;
        } else if ((masks.v[wordCount() + w] & (1u << bit)) != 0u) {
            g.v[s] = v > 0.0 ? -v : -FLT_MIN_NORMAL;
        }
    }
}

// removeFragments. Union-find over the inside's samples (Playne & Hawick 2018): a link always goes from a root to a
// lower sample, so each piece's root is its lowest sample, whatever the order the invocations run in.
uint findRoot(Labels labels, uint s) {
    uint parent = labels.v[s];
    while (parent != s) {
        s = parent;
        parent = labels.v[s];
    }
    return s;
}

// Joins the pieces of samples x and y.
void join(Labels labels, uint x, uint y) {
    for (;;) {
        x = findRoot(labels, x);
        y = findRoot(labels, y);
        if (x == y) return;
        if (x > y) {
            uint swap = x;
            x = y;
            y = swap;
        }
        uint old = atomicMin(labels.v[y], x);
        if (old == y) return;
        y = old;
    }
}

// The fragments stages but keep() run an invocation per 32 samples, each over its samples inside the blend (the
// labels of samples outside are never read). A run of inside samples along x within the 32 is one piece at once.
void label(uint s, uint j) {
    Labels labels = Labels(VolumeBuffers(params.buffers).labels);
    bool joined = j > 0u && s % params.nx > 0u && Floats(VolumeBuffers(params.buffers).blended).v[s - 1u] < 0.0;
    labels.v[s] = joined ? labels.v[s - 1u] : s;
}

// Every two inside samples that share a cell end in one piece: a run along x is joined to the run before it across
// the 32 samples' border, and to each run of the four rows after it (+y; -y, 0, +y at +z) that lies within a sample
// of it along x: the one at or before its first sample, from that sample, and each that starts beside it, from
// the sample next to its start.
void uniteRow(Floats g, Labels labels, uint s, bool first, ivec3 q) {
    bool here = insideAt(g, q);
    if (!here && insideAt(g, q + ivec3(1, 0, 0))) join(labels, s, at(uvec3(q + ivec3(1, 0, 0))));
    if (!first) return;
    if (insideAt(g, q - ivec3(1, 0, 0))) join(labels, s, at(uvec3(q - ivec3(1, 0, 0))));
    if (here) join(labels, s, at(uvec3(q)));
}

void unite(uint s, uint j) {
    VolumeBuffers buffers = VolumeBuffers(params.buffers);
    Floats g = Floats(buffers.blended);
    Labels labels = Labels(buffers.labels);
    ivec3 p = ivec3(position(s));
    bool first = !insideAt(g, p - ivec3(1, 0, 0));
    if (j == 0u && !first) join(labels, s, s - 1u);
    uniteRow(g, labels, s, first, p + ivec3(0, 1, 0));
    uniteRow(g, labels, s, first, p + ivec3(0, -1, 1));
    uniteRow(g, labels, s, first, p + ivec3(0, 0, 1));
    uniteRow(g, labels, s, first, p + ivec3(0, 1, 1));
}

void depth(uint s, float value) {
    VolumeBuffers buffers = VolumeBuffers(params.buffers);
    Labels labels = Labels(buffers.labels);
    labels.v[s] = findRoot(labels, s);
    // A negative float's bits are larger the larger its magnitude.
    Uints owner = Uints(buffers.owner), partDepth = Uints(buffers.partDepth);
    uint bits = floatBitsToUint(value);
    for (uint side = 0u; side < 2u; ++side) {
        uint part = owner.v[side * sampleCount() + s];
        if (part != VOLUME_NO_OWNER) atomicMax(partDepth.v[part], bits);
    }
}

void deepest(uint s, float value) {
    VolumeBuffers buffers = VolumeBuffers(params.buffers);
    Uints owner = Uints(buffers.owner), partDepth = Uints(buffers.partDepth);
    Uints partSample = Uints(buffers.partSample);
    uint bits = floatBitsToUint(value);
    for (uint side = 0u; side < 2u; ++side) {
        uint part = owner.v[side * sampleCount() + s];
        if (part != VOLUME_NO_OWNER && partDepth.v[part] == bits) atomicMin(partSample.v[part], s);
    }
}

void cut(uint s, float value) {
    VolumeBuffers buffers = VolumeBuffers(params.buffers);
    uint piece = Labels(buffers.labels).v[s];
    if ((Uints(buffers.keptPieces).v[piece / 32u] & (1u << (piece % 32u))) == 0u)
        Floats(buffers.blended).v[s] = -value;
}

void fragments() {
    uint w = LINEAR_INVOCATION_INDEX;
    if (w >= wordCount()) return;
    Floats g = Floats(VolumeBuffers(params.buffers).blended);
    for (uint j = 0u; j < 32u; ++j) {
        uint s = 32u * w + j;
        if (s >= sampleCount()) break;
        float value = g.v[s];
        if (!(value < 0.0)) continue;
        if (stage == VOLUME_STAGE_LABEL) label(s, j);
        else if (stage == VOLUME_STAGE_UNITE) unite(s, j);
        else if (stage == VOLUME_STAGE_DEPTH) depth(s, value);
        else if (stage == VOLUME_STAGE_DEEPEST) deepest(s, value);
        else cut(s, value);
    }
}

void keep() {
    uint part = LINEAR_INVOCATION_INDEX;
    if (part >= params.parts) return;
    VolumeBuffers buffers = VolumeBuffers(params.buffers);
    uint s = Uints(buffers.partSample).v[part];
    if (s == VOLUME_NO_OWNER) return;
    uint piece = Labels(buffers.labels).v[s];
    atomicOr(Uints(buffers.keptPieces).v[piece / 32u], 1u << (piece % 32u));
}

void classify() {
    uint w = LINEAR_INVOCATION_INDEX;
    if (w < wordCount()) {
        VolumeBuffers buffers = VolumeBuffers(params.buffers);
        Floats g = Floats(buffers.blended);
        uint mask = 0u, quads = 0u;
        bool live = (Uints(buffers.liveWords).v[w / 32u] & (1u << (w % 32u))) != 0u;
        for (uint j = 0u; j < (live ? 32u : 0u); ++j) {
            uint s = 32u * w + j;
            if (s >= sampleCount()) break;
            uvec3 p = position(s);
            if (activeCell(g, p)) mask |= 1u << j;
            quads += bitCount(quadAxes(g, p));
        }
        Uints(buffers.cellMasks).v[w] = mask;
        Uints(buffers.quadCounts).v[w] = quads;
    }
}

void scan() {
    VolumeBuffers buffers = VolumeBuffers(params.buffers);
    Uints masks = Uints(buffers.cellMasks), quadCounts = Uints(buffers.quadCounts);
    Uints cellStarts = Uints(buffers.cellStarts), quadStarts = Uints(buffers.quadStarts);
    uint local = gl_LocalInvocationID.x, n = wordCount();
    uint chunk = (n + VOLUME_WORKGROUP_SIZE - 1) / VOLUME_WORKGROUP_SIZE;
    uint first = min(local * chunk, n), end = min(first + chunk, n);
    uint cells = 0u, quads = 0u;
    for (uint w = first; w < end; ++w) {
        cells += bitCount(masks.v[w]);
        quads += quadCounts.v[w];
    }
    partialCells[local] = cells;
    partialQuads[local] = quads;
    barrier();
    if (local == 0u) {
        uint runningCells = 0u, runningQuads = 0u;
        for (uint i = 0u; i < VOLUME_WORKGROUP_SIZE; ++i) {
            uint c = partialCells[i], q = partialQuads[i];
            partialCells[i] = runningCells;
            partialQuads[i] = runningQuads;
            runningCells += c;
            runningQuads += q;
        }
        uint drawnQuads = min(runningQuads, params.quadCapacity);
        uint drawnVertices = min(runningCells, params.vertexCapacity);
        Uints commands = Uints(buffers.commands);
        for (uint i = 0u; i < VOLUME_COMMAND_UINTS; ++i) commands.v[i] = 0u;
        commands.v[VOLUME_COMMAND_SURFACE] = 6u * drawnQuads;
        commands.v[VOLUME_COMMAND_SURFACE + 1] = 1u;
        commands.v[VOLUME_COMMAND_LINES] = 8u * drawnQuads;
        commands.v[VOLUME_COMMAND_LINES + 1] = 1u;
        commands.v[VOLUME_COMMAND_EDGE_QUADS] = 6u * 4u * drawnQuads;
        commands.v[VOLUME_COMMAND_EDGE_QUADS + 1] = 1u;
        commands.v[VOLUME_COMMAND_MARKERS] = 6u * drawnVertices;
        commands.v[VOLUME_COMMAND_MARKERS + 1] = 1u;
        commands.v[VOLUME_COMMAND_VERTICES] = runningCells;
        commands.v[VOLUME_COMMAND_QUADS] = runningQuads;
    }
    barrier();
    cells = partialCells[local];
    quads = partialQuads[local];
    for (uint w = first; w < end; ++w) {
        cellStarts.v[w] = cells;
        quadStarts.v[w] = quads;
        cells += bitCount(masks.v[w]);
        quads += quadCounts.v[w];
    }
}

// The vertex of the (active) cell at sample s.
uint vertexOf(VolumeBuffers buffers, uint s) {
    uint w = s / 32u, bit = s % 32u;
    return Uints(buffers.cellStarts).v[w] + bitCount(Uints(buffers.cellMasks).v[w] & ((1u << bit) - 1u));
}

void emitVertex(VolumeBuffers buffers, Floats g, uvec3 p, uint index) {
    float v[8];
    for (uint c = 0u; c < 8u; ++c) v[c] = field(g, p + uvec3(c & 1u, (c >> 1) & 1u, (c >> 2) & 1u));
    vec3 sum = vec3(0.0);
    float count = 0.0;
    for (uint c = 0u; c < 8u; ++c)
        for (uint bit = 1u; bit < 8u; bit <<= 1) {
            uint d = c | bit;
            if (d == c || (v[c] < 0.0) == (v[d] < 0.0)) continue;
            float s = v[c] / (v[c] - v[d]);
            vec3 pc = vec3(uvec3(c & 1u, (c >> 1) & 1u, (c >> 2) & 1u));
            vec3 pd = vec3(uvec3(d & 1u, (d >> 1) & 1u, (d >> 2) & 1u));
            sum += pc + s * (pd - pc);
            count += 1.0;
        }
    vec3 local = sum / count;
    vec3 grad = vec3(0.0);
    for (uint c = 0u; c < 8u; ++c) {
        vec3 o = vec3(uvec3(c & 1u, (c >> 1) & 1u, (c >> 2) & 1u));
        vec3 w = o * local + (1.0 - o) * (1.0 - local);
        vec3 dw = 2.0 * o - 1.0;
        grad += v[c] * vec3(dw.x * w.y * w.z, w.x * dw.y * w.z, w.x * w.y * dw.z);
    }
    vec3 world = (params.model * vec4(vec3(p) + local, 1.0)).xyz;
    vec3 normal = transpose(inverse(mat3(params.model))) * grad;
    float length2 = dot(normal, normal);
    normal = length2 > 0.0 ? normal * inversesqrt(length2) : vec3(0.0, 0.0, 1.0);
    Vec4s out4 = Vec4s(buffers.vertices);
    out4.v[2u * index] = vec4(world, normal.x);
    out4.v[2u * index + 1u] = vec4(normal.yz, 0.0, 0.0);
}

void emitQuad(VolumeBuffers buffers, uvec3 p, uint axis, bool inside, uint index) {
    uint u = (axis + 1u) % 3u, v = (axis + 2u) % 3u;
    const int du[4] = int[4](-1, 0, 0, -1), dv[4] = int[4](-1, -1, 0, 0);
    uint quad[4];
    bool valid = true;
    for (uint c = 0u; c < 4u; ++c) {
        ivec3 q = ivec3(p);
        q[u] += du[c];
        q[v] += dv[c];
        quad[c] = vertexOf(buffers, at(uvec3(q)));
        valid = valid && quad[c] < params.vertexCapacity;
    }
    if (!inside) {
        uint swap = quad[1];
        quad[1] = quad[3];
        quad[3] = swap;
    }
    if (!valid) quad = uint[4](0u, 0u, 0u, 0u); // past the vertex buffer: a degenerate quad
    Uints triangles = Uints(buffers.triangles), edges = Uints(buffers.edges);
    const uint corners[6] = uint[6](0u, 1u, 2u, 0u, 2u, 3u);
    for (uint k = 0u; k < 6u; ++k) triangles.v[6u * index + k] = quad[corners[k]];
    for (uint k = 0u; k < 4u; ++k) {
        edges.v[8u * index + 2u * k] = quad[k];
        edges.v[8u * index + 2u * k + 1u] = quad[(k + 1u) % 4u];
    }
}

void emit() {
    uint w = LINEAR_INVOCATION_INDEX;
    if (w < wordCount()) {
        VolumeBuffers buffers = VolumeBuffers(params.buffers);
        Floats g = Floats(buffers.blended);
        uint mask = Uints(buffers.cellMasks).v[w];
        uint vertex = Uints(buffers.cellStarts).v[w];
        while (mask != 0u && vertex < params.vertexCapacity) {
            uint s = 32u * w + uint(findLSB(mask));
            mask &= mask - 1u;
            emitVertex(buffers, g, position(s), vertex);
            ++vertex;
        }
        if (Uints(buffers.quadCounts).v[w] == 0u) return;
        uint quad = Uints(buffers.quadStarts).v[w];
        for (uint j = 0u; j < 32u && quad < params.quadCapacity; ++j) {
            uint s = 32u * w + j;
            if (s >= sampleCount()) break;
            uvec3 p = position(s);
            uint axes = quadAxes(g, p);
            bool inside = field(g, p) < 0.0;
            for (uint axis = 0u; axis < 3u; ++axis) {
                if ((axes & (1u << axis)) == 0u || quad >= params.quadCapacity) continue;
                emitQuad(buffers, p, axis, inside, quad);
                ++quad;
            }
        }
    }
}

void main() {
    READ_PUSH_CONSTANTS();
    if (stage == VOLUME_STAGE_BLEND) blend();
    else if (stage == VOLUME_STAGE_SPECKS) specks();
    else if (stage == VOLUME_STAGE_FLIP) flip();
    else if (stage == VOLUME_STAGE_CLASSIFY) classify();
    else if (stage == VOLUME_STAGE_SCAN) scan();
    else if (stage == VOLUME_STAGE_KEEP) keep();
    else if (stage >= VOLUME_STAGE_LABEL && stage <= VOLUME_STAGE_CUT) fragments();
    else emit();
}
