// The compute pass that blends the shapes of a morph into the vertex buffer the raster passes draw: the start and
// end of a morph, the keyframes of a segment, or a base mesh and its blend-shape targets (the glTF model,
// p = base + sum_k w_k (target_k - base)). Optionally a second pass recomputes smooth normals from the blended
// positions.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/buffer.h"
#include "gpu/pipeline.h"
#include "gpu/texel_buffers.h"
#include "mesh/mesh.h"
#include "morph/morph_segment.h"

namespace vkmorph {

namespace gpu { class Context; }

// Shape weights at progress 0 and 1 (one per shape); `progress` runs from one to the other.
struct MorphWeights {
    std::vector<float> from;
    std::vector<float> to;
    float progress = 0.0f;

    // The linear morph from shape `a` to shape `b` of `count`, at t.
    static MorphWeights between(std::size_t count, std::size_t a, std::size_t b, float t);
    // Fixed blend-shape weights: shape 0 is the base, w[k - 1] the weight of target k; the base gets 1 - sum(w).
    static MorphWeights blend(const std::vector<float>& targetWeights);
};

class MorphPass {
public:
    // Uploads the shapes once: 2 to MORPH_MAX_SHAPES meshes with the same vertex count (an Input Error if not);
    // shape 0's triangles are the topology. Colours and texture coordinates are blended when every shape has them.
    MorphPass(gpu::Context& context, const std::vector<const MeshData*>& shapes, const MorphPassOptions& options = {});
    // The linear morph from start (t = 0) to end (t = 1).
    MorphPass(gpu::Context& context, const MeshData& start, const MeshData& end, const MorphPassOptions& options = {});

    // Records the dispatch(es) and the barrier that makes the output visible to the raster passes' vertex input and
    // vertex shaders. Also waits, at its start, for earlier draws that read the output buffers.
    void record(VkCommandBuffer cmd, const MorphWeights& weights) const;
    void record(VkCommandBuffer cmd, float t) const { record(cmd, MorphWeights::between(shapeCount_, 0, 1, t)); }

    // Morphed vertices: MORPHED_VERTEX_FLOATS floats each (position xyz, unit normal xyz, two unused).
    const gpu::Buffer& output() const { return morphed_; }
    // Blended colours (3 floats per vertex) and texture coordinates (2), when every shape has them.
    const gpu::Buffer* colors() const { return hasColors_ ? &morphedColors_ : nullptr; }
    const gpu::Buffer* texcoords() const { return hasTexcoords_ ? &morphedTexcoords_ : nullptr; }
    // Whether the morphed vertices are written through a storage-buffer descriptor (see SPEC_STORAGE_OUTPUT), as
    // they are wherever they fit its range; else by address.
    bool outputByDescriptor() const { return storageOutput_; }
    // Whether the normal pass reads and writes through descriptors (see SPEC_NORMALS_DESCRIPTORS), else by address;
    // false without a normal pass.
    bool normalsByDescriptor() const { return normalDescriptors_; }
    std::uint32_t vertexCount() const { return vertexCount_; }
    std::uint32_t shapeCount() const { return shapeCount_; }

private:
    const gpu::Context* context_ = nullptr;
    std::uint32_t vertexCount_ = 0;
    std::uint32_t shapeCount_ = 0;
    bool hasColors_ = false, hasTexcoords_ = false, hasPhase_ = false;
    float softness_ = 0.25f;
    gpu::Buffer shapes_, colors_, texcoords_, phase_;
    gpu::Buffer morphed_, morphedColors_, morphedTexcoords_;
    gpu::Buffer table_; // the addresses of the buffers above, for the shader
    gpu::Buffer placeholder_;
    bool texelShapes_ = false;      // the shapes are read as texels (see SPEC_TEXEL_SHAPES)
    bool storageOutput_ = false;    // the morphed vertices are written through a descriptor (SPEC_STORAGE_OUTPUT)
    gpu::TexelBufferSet shapeTexels_; // binding 0 the shapes' texels, binding 1 the morphed vertices
    gpu::Pipeline pipeline_;
    // The normal pass, with MorphPassOptions::recomputeNormals.
    std::uint32_t triangleCount_ = 0;
    gpu::Buffer triangles_, adjacencyStart_, adjacency_;
    bool normalDescriptors_ = false;  // SPEC_NORMALS_DESCRIPTORS
    gpu::TexelBufferSet normalSet_;   // bindings 0-3 the morphed vertices, triangles, adjacency as texels, 4 the output
    gpu::Pipeline normalPipeline_;
};

// Vertex -> triangle adjacency in compressed rows: the triangles around vertex v are
// triangles[start[v]] .. triangles[start[v + 1] - 1], in increasing order.
struct VertexTriangles {
    std::vector<std::uint32_t> start;     // vertexCount + 1
    std::vector<std::uint32_t> triangles; // 3 * triangleCount
};
VertexTriangles vertexTriangles(std::size_t vertexCount, const std::vector<std::uint32_t>& triangles);

} // namespace vkmorph
