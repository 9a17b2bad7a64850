// Edges and vertex markers over (or without) the surface, drawn as screen-space quads from the morphed vertex
// buffer: widths in pixels, dotted edges, round or square markers, identical on every driver.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/buffer.h"
#include "gpu/pipeline.h"
#include "gpu/texel_buffers.h"
#include "shared.h"

namespace vkmorph {

namespace gpu { class Context; }

enum class OverlayKind { Edges, Points };

class OverlayPass {
public:
    // `elements`: two vertex indices per edge, or one per marker. `morphed` is read by address.
    OverlayPass(gpu::Context& context, OverlayKind kind, const std::vector<std::uint32_t>& elements,
                const gpu::Buffer& morphed, VkFormat colorFormat, VkFormat depthFormat, VkSampleCountFlagBits samples);

    // Draws inside an active dynamic rendering scope of a width x height target (fills in the addresses of
    // `params`).
    void record(VkCommandBuffer cmd, shader::OverlayParams params, std::uint32_t width,
                std::uint32_t height) const;

private:
    std::uint32_t count_ = 0; // edges or markers
    gpu::Buffer elements_;
    VkDeviceAddress morphed_ = 0;
    bool texels_ = false; // read as texels (see SPEC_OVERLAY_TEXELS)
    gpu::Buffer placeholder_;
    gpu::TexelBufferSet texelSet_;
    gpu::Pipeline pipeline_;
};

} // namespace vkmorph
