// The compute pass that interpolates the start and end meshes into the vertex buffer the raster pass draws.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/pipeline.h"
#include "mesh/mesh.h"

namespace vkmorph {

namespace gpu { class Context; }

class MorphPass {
public:
    // Uploads both meshes' positions and normals once. They must have the same vertex count (Input error if not).
    MorphPass(gpu::Context& context, const Mesh& start, const Mesh& end);

    // Records the dispatch for `t` (0 = start, 1 = end) and the barrier that makes its output visible to vertex
    // input. Also waits, at its start, for earlier draws that read the output buffer.
    void record(VkCommandBuffer cmd, float t) const;

    // Morphed vertices: MORPHED_VERTEX_FLOATS floats each (position xyz, unit normal xyz).
    const gpu::Buffer& output() const { return morphed_; }
    std::uint32_t vertexCount() const { return vertexCount_; }

private:
    std::uint32_t vertexCount_ = 0;
    gpu::Buffer startPositions_, startNormals_, endPositions_, endNormals_;
    gpu::Buffer morphed_;
    gpu::StorageBufferSet descriptors_;
    gpu::Pipeline pipeline_;
};

} // namespace vkmorph
