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
    // `native` (edges only): draw Vulkan lines, 1 pixel wide, from the morphed vertices as vertex attributes:
    // the pixels of 1-pixel solid quads but for their half-pixel caps, at a fraction of the vertex-shader work
    // (one invocation per vertex instead of six per edge; README: Performance).
    OverlayPass(gpu::Context& context, OverlayKind kind, const std::vector<std::uint32_t>& elements,
                const gpu::Buffer& morphed, VkFormat colorFormat, VkFormat depthFormat, VkSampleCountFlagBits samples,
                bool native = false);

    // Elements made on the device (the volume pass's): `elements` holds up to `capacity` of them, and the draw
    // counts are read from `commands` at byte offset `linesOffset` (VkDrawIndexedIndirectCommand, native edges) or
    // `quadsOffset` (VkDrawIndirectCommand, quads). `elements` and `commands` must outlive the pass.
    struct Indirect {
        const gpu::Buffer* elements = nullptr;
        std::uint32_t capacity = 0;
        const gpu::Buffer* commands = nullptr;
        VkDeviceSize linesOffset = 0, quadsOffset = 0;
    };
    OverlayPass(gpu::Context& context, OverlayKind kind, const Indirect& indirect, const gpu::Buffer& morphed,
                VkFormat colorFormat, VkFormat depthFormat, VkSampleCountFlagBits samples, bool native = false);

    // Draws inside an active dynamic rendering scope of a width x height target (fills in the addresses of
    // `params`).
    void record(VkCommandBuffer cmd, shader::OverlayParams params, std::uint32_t width,
                std::uint32_t height) const;

private:
    void create(gpu::Context& context, OverlayKind kind, const gpu::Buffer& elements, std::uint64_t elementCount,
                const gpu::Buffer& morphed, VkFormat colorFormat, VkFormat depthFormat, VkSampleCountFlagBits samples,
                bool native);

    std::uint32_t count_ = 0; // edges or markers
    gpu::Buffer ownElements_;
    VkBuffer elements_ = VK_NULL_HANDLE;
    VkDeviceAddress elementsAddress_ = 0;
    Indirect indirect_;
    VkDeviceAddress morphed_ = 0;
    bool texels_ = false; // read as texels (see SPEC_OVERLAY_TEXELS)
    bool native_ = false;
    std::uint32_t perElement_ = 1;
    VkBuffer morphedBuffer_ = VK_NULL_HANDLE;
    gpu::Buffer placeholder_;
    gpu::TexelBufferSet texelSet_;
    gpu::Pipeline pipeline_;
};

} // namespace vkmorph
