// Layouts shared by the GLSL shaders and the C++ code that feeds them, so the two cannot drift apart.
// Valid as GLSL 4.60 and as C++20.
#ifndef VKMORPH_SHADERS_SHARED_H
#define VKMORPH_SHADERS_SHARED_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
namespace vkmorph::shader {
using uint = std::uint32_t;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using address = std::uint64_t; // a VkDeviceAddress
#else
// Buffer addresses as uvec2 (low, high) for GL_EXT_buffer_reference_uvec2: no 64-bit integers needed.
#define address uvec2
#endif

#ifndef __cplusplus
// One invocation per element over a 2D grid of workgroups: a dimension holds at most 65,535 workgroups (the
// least maxComputeWorkGroupCount devices offer), 4.2 M vertices at 64 per workgroup. See gpu::dispatchLinear.
#define LINEAR_INVOCATION_INDEX \
    ((gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * gl_WorkGroupSize.x + gl_LocalInvocationID.x)

// A compute shader's push constants as `params`, a copy that main() fills first with READ_PUSH_CONSTANTS: lavapipe
// loads a push constant once for all SIMD lanes only outside conditional code, and lane by lane (a bounds check
// each) inside it (docs/performance.md, "The morph pass against its reference").
#define PUSH_CONSTANTS(Type) \
    layout(push_constant) uniform Push { Type pushed; }; \
    Type params
#define READ_PUSH_CONSTANTS() params = pushed
#endif

// Invocations per workgroup of the morph pass.
#define MORPH_WORKGROUP_SIZE 256

// The morphed vertex buffer the raster pass draws from: position xyz, unit normal xyz and two unused floats, so
// that a vertex is two vec4: lavapipe's shaders load and store a vec4 at the cost of one float (README:
// Performance). The morph pass's inputs have the same layout, one such vertex per shape.
#define MORPHED_VERTEX_FLOATS 8

// Invocations per workgroup of the normal pass (recomputing vertex normals from the morphed positions).
#define NORMALS_WORKGROUP_SIZE 64

struct NormalsParams {
    address morphed;        // MORPHED_VERTEX_FLOATS floats per vertex, read and written
    address triangles;      // 3 uint per triangle
    address adjacencyStart; // vertexCount + 1 uint
    address adjacency;      // triangle ids
    uint vertexCount;
};

// Morph pass specialization constants. lavapipe runs both sides of every branch (masked, one SIMD vector of
// invocations at a time), so what a morph does not use must be compiled out rather than skipped at run time:
// SPEC_TEXEL_SHAPES: 1 = read the shapes through the uniform texel buffer at set 0, binding 0 (RGBA32F, two texels
// per vertex), 0 = by address (when they are more texels than the device allows);
// SPEC_MORPH_SHAPES: the number of shapes (2 .. MORPH_MAX_SHAPES); SPEC_MORPH_FLAGS: MORPH_FLAG_* bits.
// SPEC_STORAGE_OUTPUT: 1 = write the morphed vertices through the storage buffer at set 0, binding 1, 0 = by
// address (when they are more bytes than maxStorageBufferRange). lavapipe stores through an address lane by lane,
// about 4x slower than through a descriptor (the pass then ran at a fifth of the reference: README: Performance).
// The normal pass's SPEC_NORMALS_DESCRIPTORS: 1 = the morphed positions, triangles and adjacency read as uniform
// texel buffers (set 0, bindings 0 to 3: lavapipe gathers texel fetches, and loads through an address or a storage
// buffer lane by lane) and the normals written through the storage buffer at binding 4; 0 = all by address (the
// morphed vertices past maxStorageBufferRange, or more texels than maxTexelBufferElements).
#define SPEC_NORMALS_DESCRIPTORS 0
#define SPEC_TEXEL_SHAPES 0
#define SPEC_MORPH_SHAPES 1
#define SPEC_MORPH_FLAGS 2
#define SPEC_STORAGE_OUTPUT 3

// At most this many shapes (keyframes or blend-shape targets, the base included) in one morph pass.
#define MORPH_MAX_SHAPES 8

#define MORPH_FLAG_PHASE 1u     // per-vertex timing: each vertex has its own start along the morph
#define MORPH_FLAG_COLORS 2u    // every shape has vertex colours: interpolate them too
#define MORPH_FLAG_TEXCOORDS 4u // every shape has texture coordinates: interpolate them too

// Morph pass push constants. Vertex v gets p = sum_k w_k * shape_k with w = from * (1 - s) + to * s, where
// s = progress, or with MORPH_FLAG_PHASE s = clamp((progress * (1 + softness) - phase_v) / softness, 0, 1).
// Weights are exact at s = 0 and s = 1, and a weight of 0 adds nothing, so the ends are the shapes themselves.
// `buffers` is the address of the table of buffer addresses declared in morph.comp (MorphBuffers): the
// addresses of all eight do not fit in the 128 bytes of push constants every device offers.
struct MorphParams {
    address buffers;
    uint vertexCount;
    float progress;
    vec4 from[MORPH_MAX_SHAPES / 4]; // shape weights at progress 0, four per vec4
    vec4 to[MORPH_MAX_SHAPES / 4];   // shape weights at progress 1
    float softness;
};

// The cull pass (shaders/cull.comp, src/render/cull_pass.h): three dispatches of one shader, picked by
// SPEC_CULL_STAGE, compact the triangles that can cover a pixel centre into an index buffer in their original
// order and write the indirect draw that renders them.
#define SPEC_CULL_STAGE 0
#define CULL_STAGE_CLASSIFY 0u // a bit per triangle, can it produce a fragment? An invocation per 32-bit word
#define CULL_STAGE_SCAN 1u     // one workgroup: each mask word's first output slot, and the draw commands
#define CULL_STAGE_COMPACT 2u  // an invocation per mask word: its kept triangles' indices into their slots
#define CULL_STAGE_RASTER 3u   // cull_split.comp: an invocation per small triangle, into the visibility buffer
#define CULL_COMMAND_RASTER 10 // cull_split.comp: the raster stage's dispatch (3 uint) and count (1), in commands
#define CULL_WORKGROUP_SIZE 256 // the scan stage is one such workgroup
#define SPEC_CULL_BACK_FACES 1 // 1: also drop triangles that face away (closed surfaces)
#define SPEC_CULL_COLOR 2      // cull_split.comp: 1 = shade the small triangles' pixels, 0 = depth only
#define SPEC_CULL_VERTEX_COLORS 3 // cull_split.comp: 1 = a colour per vertex, 0 = one for all
#define SPEC_CULL_TWO_SIDED 4     // cull_split.comp: the surface pass's SPEC_TWO_SIDED (TWO_SIDED_*)

// Cull pass push constants. `buffers` is the address of the table declared in cull.glsl (CullBuffers).
struct CullParams {
    mat4 viewProjection;
    vec4 viewport;      // width, height in pixels; z = how far outside its box a triangle may still reach a sample;
                        // w = cull_split.comp: the largest screen box (pixels) of a triangle rasterised in compute
    address buffers;
    uint triangleCount;
    uint capacity;      // triangles the compacted index buffer holds; past it the full draw is used
    // cull_split.comp: the surface's lighting (RasterParams), for the small triangles' colours.
    vec4 lightPosition; // world space; w = ambient
    vec4 lightColor;    // rgb; a = diffuse intensity
};

// The volume pass (shaders/volume.comp, src/render/volume_pass.h): dispatches of one shader, picked by
// SPEC_VOLUME_STAGE, blend two signed distance fields at t and make their zero set into triangles (surface nets),
// in the same order as polygonise() on the CPU (src/correspond/volume_field.h), with the indirect draws of them.
#define SPEC_VOLUME_STAGE 0
#define VOLUME_STAGE_BLEND 0u    // an invocation per sample: (1 - t) a + t b
#define VOLUME_STAGE_CLASSIFY 1u // an invocation per 32 samples: a bit per cell that changes sign, quads per word
#define VOLUME_STAGE_SCAN 2u     // one workgroup: each word's first vertex and quad, and the draw commands
#define VOLUME_STAGE_EMIT 3u     // an invocation per 32 samples: their vertices and quads
#define VOLUME_STAGE_SPECKS 4u   // over the blend's list of samples near the surface: mark the specks' samples
#define VOLUME_STAGE_FLIP 5u     // an invocation per 32 samples: the marked samples change sign
// removeFragments, where the frame takes them out: the pieces of the blend's inside by union-find (each sample's
// label ends at the lowest sample of its piece), each input part's deepest sample in the blend, the pieces that
// hold one, and the rest's change of sign.
#define VOLUME_STAGE_LABEL 6u    // an invocation per 32 samples: each inside sample is its own piece
#define VOLUME_STAGE_UNITE 7u    // per 32 samples: each inside one joined to its inside neighbours of higher index
#define VOLUME_STAGE_DEPTH 8u    // per 32 samples: each inside one's label to its piece's; its parts' deepest value
#define VOLUME_STAGE_DEEPEST 9u  // per 32 samples: the lowest sample of each part's deepest value
#define VOLUME_STAGE_KEEP 10u    // an invocation per part: the piece of its deepest sample is kept
#define VOLUME_STAGE_CUT 11u     // per 32 samples: inside samples of pieces not kept change sign
#define VOLUME_NO_OWNER 0xffffffffu // kNoOwner: VolumeField::owner outside a field, a part with no sample inside
#define SPECK_REACH_MOST 3       // kSpeckReach: the most removeSpecks takes
#define VOLUME_WORKGROUP_SIZE 256
// The commands buffer, in uints: the surface (VkDrawIndexedIndirectCommand), the edges as lines (the same), the
// edges as quads (VkDrawIndirectCommand), the markers (the same), then the vertices and quads made (unclamped).
#define VOLUME_COMMAND_SURFACE 0
#define VOLUME_COMMAND_LINES 5
#define VOLUME_COMMAND_EDGE_QUADS 10
#define VOLUME_COMMAND_MARKERS 14
#define VOLUME_COMMAND_VERTICES 18
#define VOLUME_COMMAND_QUADS 19
#define VOLUME_COMMAND_UINTS 20

// Volume pass push constants. `buffers` is the address of the table declared in volume.comp (VolumeBuffers).
struct VolumeParams {
    mat4 model;         // grid coordinates (sample i, j, k at (i, j, k)) to world space
    address buffers;
    uint nx, ny, nz;    // samples per axis
    float t;
    uint vertexCapacity, quadCapacity; // what the output buffers hold
    float capA, capB;   // the outside distances of a and b at this t are read as at most these (blendCaps)
    uint speckReach;    // removeSpecks' reach at this t (speckReach); 0: the specks stages do not run
    float cell;         // the grid's spacing in world units (VolumeField::cell)
    uint parts;         // VolumeField::ownerCount where the frame takes out fragments (removeFragments); else 0
};

// Surface pass push constants (std430, 128 bytes: the most every device offers).
struct RasterParams {
    mat4 viewProjection;
    vec4 lightPosition;  // world space, w unused
    vec4 lightColor;     // rgb, a unused
    vec4 baseColor;      // rgb unused (the colour comes from vertex binding 1), a = output alpha
    vec4 lighting;       // x = ambient, y = diffuse intensity, zw unused
};

// Surface pass specialization constant: how the lighting is interpolated.
#define SPEC_SHADING 0
#define SHADING_GOURAUD 0 // per vertex, colour interpolated
#define SHADING_FLAT 1    // per face, from the triangle's own plane
#define SHADING_PHONG 2   // per pixel, normal interpolated
// Surface pass specialization constant, where back faces are drawn (the surface is not a closed one, culled): the
// side of a face that is seen is lit with the normal turned to it, as OpenGL's two-sided lighting does, so that a
// face wound the other way, or the inside of an open mesh, is not dark.
#define SPEC_TWO_SIDED 1
#define TWO_SIDED_NONE 0    // one-sided: every face lit with its normal (back faces are culled)
#define TWO_SIDED_FOLLOW 1  // the normals point to the faces' front sides (counter-clockwise): back faces reverse them
#define TWO_SIDED_AGAINST 2 // the normals point to the back sides (wound inside out): front faces reverse them

// Overlay pass (edges and vertex markers drawn as screen-space quads, the same on every driver).
struct OverlayParams {
    mat4 viewProjection;
    vec4 color;
    vec4 sizing;         // x = edge width or marker size in pixels, y = dash length in pixels (0: solid),
                         // zw = viewport width and height in pixels
    vec4 options;        // x = depth bias toward the camera (clip space, times w), y = 1 for round markers
    address morphed;     // the morphed vertices, MORPHED_VERTEX_FLOATS floats each
    address elements;    // vertex indices: two per edge, or one per marker
};

// Overlay pass specialization constants: what the elements buffer holds, and whether the vertices and elements
// are read as texels (set 0: binding 0 the morphed vertices as RGBA32F, binding 1 the elements as R32_UINT) or,
// past maxTexelBufferElements, by address.
#define SPEC_OVERLAY_KIND 0
#define SPEC_OVERLAY_TEXELS 1
#define OVERLAY_EDGES 0  // two vertex indices per edge
#define OVERLAY_POINTS 1 // one vertex index per marker

// The compute raster pass (shaders/crast_raster.comp, src/render/compute_raster_pass.h): 1-pixel solid edges and
// vertex markers rasterised by a compute shader, tested against the depth the graphics pipeline wrote, straight
// into the colour image (a storage image); into an application's image, which may not be one, through a coverage
// buffer of one uint per pixel that a full-screen draw composites (shaders/crast_resolve.*). Edges and markers
// write no depth and each has one colour, so a pixel needs only to know which of them covers it: markers are
// rasterised after edges and overwrite them, as their draws do.
#define CRAST_WORKGROUP_SIZE 64
#define SPEC_CRAST_KIND 0       // CRAST_EDGES or CRAST_POINTS
#define SPEC_CRAST_TEXELS 1     // 1: vertices and elements read as texels (set 0, bindings 0 and 1), 0: by address
#define SPEC_CRAST_DEPTH_TEST 2 // 1: tested against the depth image (set 0, binding 2); 0: nothing drew depth
#define SPEC_CRAST_TARGET 3     // where a covered pixel goes: CRAST_TARGET_*
#define SPEC_CRAST_UNDER_MARKERS 4 // edges, 1: every vertex's marker is drawn over them and nothing tests depth
                                   // (an edge pixel inside an endpoint's marker is left to the marker)
#define SPEC_CRAST_SKIP_SAME 5  // 1: a pixel that already holds the colour is not stored again (dense markers)
#define CRAST_EDGES 0
#define CRAST_POINTS 1
#define CRAST_TARGET_IMAGE 0    // its colour into the colour image (set 0, binding 4)
#define CRAST_TARGET_COVERAGE 1 // CRAST_COVER_* into the coverage buffer (binding 3), resolved afterwards
#define CRAST_TARGET_BUFFER 2   // its colour into a buffer of RGBA8 pixels row by row (binding 3): the readback
#define CRAST_COVER_EDGE 1u     // coverage values; 0 is empty
#define CRAST_COVER_POINT 2u

// Compute raster push constants (120 bytes).
struct ComputeRasterParams {
    mat4 viewProjection;
    vec4 sizing;         // x = marker size in pixels, y = 1 for round markers, zw = target width and height
    float depthBias;     // toward the camera (clip space, times w)
    float depthLevels;   // 2^bits - 1 of a UNORM depth image (the depth is rounded to it as the attachment stores
                         // it), 0 for a float one
    uint edgeColor;      // RGBA8 (packUnorm4x8), written into the colour image or buffer
    uint pointColor;
    address morphed;     // MORPHED_VERTEX_FLOATS floats per vertex
    address elements;    // two vertex indices per edge, or one per marker
    uint count;          // edges or markers
    float markerBias;    // the markers' depth bias (for edges under markers: which endpoints' markers are drawn)
};

// Push constants of the full-screen draw that composites the coverage buffer.
struct CoverageResolveParams {
    vec4 edgeColor;
    vec4 pointColor;
    address coverage;
    uint width;
};

// The surface in compute (src/render/visibility_pass.h): the cull pass's split variant (shaders/cull_split.comp)
// rasterises small triangles into a visibility buffer of one 64-bit key a pixel, (depth bits << 32 | the pixel's
// Gouraud colour as RGBA8), both halves VIS_EMPTY_WORD where none; a full-screen draw in the surface's rendering
// scope (shaders/vis_resolve.frag) writes each covered pixel's colour and depth, depth-tested against what the
// graphics pipeline drew.
#define VIS_EMPTY_WORD 0xffffffffu
#define SPEC_VIS_COLOR 0           // 1: write colour and depth; 0: depth only (hidden-line)

// Vis resolve push constants.
struct VisibilityResolveParams {
    uint width;          // of the keys, row by row (set 0, binding 0: an RG32UI texel buffer)
    float alpha;         // the output alpha
};

#ifdef __cplusplus
} // namespace vkmorph::shader
#endif

#endif
