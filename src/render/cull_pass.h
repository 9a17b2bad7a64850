// A compute pass between the morph and the surface draw that drops the triangles which cannot produce a fragment
// (no pixel centre in their screen box, or, for closed surfaces, clearly facing away) and draws the others, in
// their original order, with an indirect draw: the image is the same, but lavapipe's single-threaded front end
// (vertex shading, setup, binning) sees only the triangles that matter. At 512 x 512 most triangles of a mesh of a
// million vertices cover no pixel centre (README: Performance).
#pragma once

#include <cstdint>

#include <glm/mat4x4.hpp>
#include <vulkan/vulkan.h>

#include "gpu/buffer.h"
#include "gpu/pipeline.h"
#include "gpu/texel_buffers.h"

#include "core/settings.h"

namespace vkmorph {

namespace gpu { class Context; }

// What the cull pass's split variant needs (see VisibilityPass::split): the small triangles go to `visibility`.
struct CullSplit {
    const gpu::Buffer* visibility = nullptr;
    const gpu::Buffer* colors = nullptr; // the surface's: 3 floats a vertex where perVertexColors, else one
    bool perVertexColors = false;
    bool shade = true;                   // false: depth only (hidden-line)
    float smallBox = 0.0f;               // the largest screen box, in pixels, of a triangle rasterised in compute
    std::uint32_t twoSided = 0;          // the surface pass's lighting of back faces (SPEC_TWO_SIDED)
};

// The surface's lighting, for the split variant's colours (the surface pass's RasterParams).
struct CullLighting {
    glm::vec4 position{0.0f}; // world space; w = ambient
    glm::vec4 color{0.0f};    // rgb; a = diffuse intensity
};

class CullPass {
public:
    // Whether to cull a mesh of this size into a width x height target on this device: a dense mesh (more than two
    // triangles a pixel), within the device's texel-buffer limits. `choice` Off turns the pass off, On on wherever
    // the device allows it.
    static bool wanted(const gpu::Context& context, Switch choice, std::uint64_t vertexCount,
                       std::uint64_t triangleCount, std::uint32_t width, std::uint32_t height);

    // `indices`: the surface's triangles (3 uint each, made with VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT);
    // `morphed`: the morph pass's output. Both must outlive the pass. `capacity` > 0 caps the compacted list at
    // that many triangles (see RasterSettings::cullCapacity). With `split` (its buffers must outlive the pass;
    // needs Context::bufferInt64Atomics and one sample a pixel), the triangles whose screen box is at most
    // split->smallBox pixels across are rasterised into split->visibility and left out of the draw
    // (shaders/cull.glsl).
    CullPass(gpu::Context& context, const gpu::Buffer& indices, std::uint32_t triangleCount,
             const gpu::Buffer& morphed, bool backFaces, VkSampleCountFlagBits samples, std::uint32_t capacity = 0,
             const CullSplit* split = nullptr);

    // Outside a rendering scope, after the morph pass: the three dispatches and the barriers around them.
    void record(VkCommandBuffer cmd, const glm::mat4& viewProjection, std::uint32_t width, std::uint32_t height,
                const CullLighting& lighting = {}) const;
    // Inside the rendering scope, with the surface's pipeline and vertex buffers bound: the kept triangles, or
    // all of `indices` when more were kept than the compacted buffer holds.
    void draw(VkCommandBuffer cmd) const;

    std::uint32_t capacity() const { return capacity_; }
    // The triangles drawn by the last frame recorded and finished (reads the draw commands back; for tests and the
    // benchmark).
    std::uint32_t keptTriangles() const;

private:
    gpu::Context* context_ = nullptr;
    VkBuffer indices_ = VK_NULL_HANDLE;
    std::uint32_t triangleCount_ = 0;
    std::uint32_t capacity_ = 0;
    float margin_ = 0.0f;
    float smallBox_ = 0.0f;
    gpu::Buffer masks_, wordStarts_, compacted_, commands_, table_;
    gpu::Buffer smallMasks_, smallStarts_, smallList_; // the split variant's

    gpu::TexelBufferSet texels_;
    gpu::Pipeline classify_, scan_, compact_, raster_;
};

} // namespace vkmorph
