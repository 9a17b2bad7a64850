// The surface's small triangles rasterised in compute (RasterPath): lavapipe sets up every triangle on one thread
// (vertex shading, primitive setup, binning), the same work for a triangle of one pixel as for a large one, while
// a compute shader runs on every core (docs/performance.md, "The surface in compute").
//
// A frame: before the surface's rendering scope, recordClear() empties the visibility buffer (one 64-bit key a
// pixel), the cull pass's split variant (CullPass with split(), shaders/cull.glsl) rasterises the triangles whose
// screen box is small into it, keeping for each pixel the least (depth << 32 | Gouraud colour), and leaves them out
// of the graphics draw, and recordRasterised() makes the keys visible to the resolve. Inside the scope, after the
// graphics pipeline's triangles, recordResolve() draws over the whole frame: each covered pixel gets its colour
// and its depth, through the depth test, so that the two halves hide each other as one draw would and the edges
// and markers drawn after them are tested against both.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "core/settings.h"
#include "gpu/buffer.h"
#include "gpu/pipeline.h"
#include "gpu/texel_buffers.h"
#include "render/cull_pass.h"

namespace vkmorph {

namespace gpu { class Context; }
class SurfacePass;

// Triangles whose screen box is at most this many pixels across (both ways) are rasterised in compute.
constexpr float kComputeTriangleMaxBox = 3.0f;

// Whether a segment's surface of `vertices` and `triangles` is drawn with its small triangles in compute
// (RasterSettings::path; Auto: from half a triangle a pixel on a CPU device, never on a GPU; docs/performance.md).
// Only what the resolve reproduces: Gouraud shading (or the depth-only surface of hidden-line), one sample a pixel,
// a device with 64-bit buffer atomics, and the cull pass possible and not turned off.
bool chooseComputeSurface(gpu::Context& context, const RenderSettings& settings, std::uint64_t vertices,
                          std::uint64_t triangles);

class VisibilityPass {
public:
    // `surface` and `morphedColors` (when given and the surface has per-vertex colours, they replace its own) must
    // outlive the pass. `color` false: depth only (hidden-line).
    VisibilityPass(gpu::Context& context, std::uint32_t width, std::uint32_t height, const SurfacePass& surface,
                   const gpu::Buffer* morphedColors, bool color, VkFormat colorFormat, VkFormat depthFormat);

    // What the cull pass rasterises into, with what.
    CullSplit split() const;

    // Outside a rendering scope: before the cull pass, and after it.
    void recordClear(VkCommandBuffer cmd) const;
    void recordRasterised(VkCommandBuffer cmd) const;
    // Inside the surface's rendering scope, after the graphics pipeline's triangles.
    void recordResolve(VkCommandBuffer cmd, float alpha) const;

private:
    std::uint32_t width_ = 0, height_ = 0;
    const gpu::Buffer* colors_ = nullptr;
    bool perVertexColors_ = false;
    std::uint32_t twoSided_ = 0;
    bool color_ = true;
    gpu::Buffer keys_;
    gpu::TexelBufferSet keyTexels_;
    gpu::Pipeline resolve_;
};

} // namespace vkmorph
