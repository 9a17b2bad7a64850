#include "render/overlay_pass.h"

#include "gpu/context.h"
#include "gpu/shaders.h"

namespace vkmorph {

constexpr VkBufferUsageFlags kOverlayUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                             VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                                             VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT;

OverlayPass::OverlayPass(gpu::Context& context, OverlayKind kind, const std::vector<std::uint32_t>& elements,
                         const gpu::Buffer& morphed, VkFormat colorFormat, VkFormat depthFormat,
                         VkSampleCountFlagBits samples, bool native) {
    std::uint32_t perElement = kind == OverlayKind::Edges ? 2 : 1;
    count_ = std::uint32_t(elements.size() / perElement);
    // An empty storage buffer is not allowed; a single unused index stands in.
    std::vector<std::uint32_t> data = elements.empty() ? std::vector<std::uint32_t>{0, 0} : elements;
    ownElements_ = gpu::uploadBuffer(context, data.data(), data.size() * sizeof(std::uint32_t), kOverlayUsage);
    create(context, kind, ownElements_, data.size(), morphed, colorFormat, depthFormat, samples, native);
}

OverlayPass::OverlayPass(gpu::Context& context, OverlayKind kind, const Indirect& indirect, const gpu::Buffer& morphed,
                         VkFormat colorFormat, VkFormat depthFormat, VkSampleCountFlagBits samples, bool native) {
    indirect_ = indirect;
    count_ = indirect.capacity;
    std::uint64_t perElement = kind == OverlayKind::Edges ? 2 : 1;
    create(context, kind, *indirect.elements, perElement * indirect.capacity, morphed, colorFormat, depthFormat,
           samples, native);
}

void OverlayPass::create(gpu::Context& context, OverlayKind kind, const gpu::Buffer& elements,
                         std::uint64_t elementCount, const gpu::Buffer& morphed, VkFormat colorFormat,
                         VkFormat depthFormat, VkSampleCountFlagBits samples, bool native) {
    std::uint32_t perElement = kind == OverlayKind::Edges ? 2 : 1;
    native_ = native && kind == OverlayKind::Edges;
    perElement_ = perElement;
    morphedBuffer_ = morphed.handle();
    elements_ = elements.handle();
    elementsAddress_ = elements.address();
    morphed_ = morphed.address();
    if (!native_) {
        // Texel fetches where both fit in maxTexelBufferElements (the morphed vertices are two texels each).
        std::uint64_t limit = context.limits().maxTexelBufferElements;
        texels_ = morphed.size() / 16 <= limit && elementCount <= limit;
        std::uint32_t zero[4] = {};
        placeholder_ = gpu::uploadBuffer(context, zero, sizeof zero, kOverlayUsage);
        texelSet_ = gpu::TexelBufferSet(context,
                                        {{texels_ ? &morphed : &placeholder_, VK_FORMAT_R32G32B32A32_SFLOAT},
                                         {texels_ ? &elements : &placeholder_, VK_FORMAT_R32_UINT}},
                                        VK_SHADER_STAGE_VERTEX_BIT);
    }
    std::uint32_t kindConstant = kind == OverlayKind::Edges ? OVERLAY_EDGES : OVERLAY_POINTS;
    pipeline_ = gpu::createGraphicsPipeline(
        context, {
                     .vertexShader = native_ ? gpu::shaders::lineVertex() : gpu::shaders::overlayVertex(),
                     .fragmentShader = native_ ? gpu::shaders::lineFragment() : gpu::shaders::overlayFragment(),
                     .vertexStrides = native_ ? std::vector<std::uint32_t>{MORPHED_VERTEX_FLOATS * sizeof(float)}
                                             : std::vector<std::uint32_t>{},
                     .attributes = native_ ? std::vector<gpu::VertexAttribute>{{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}}
                                          : std::vector<gpu::VertexAttribute>{},
                     .constants = {{SPEC_OVERLAY_KIND, kindConstant}, {SPEC_OVERLAY_TEXELS, texels_ ? 1u : 0u}},
                     .setLayout = native_ ? VK_NULL_HANDLE : texelSet_.layout(),
                     .topology = native_ ? VK_PRIMITIVE_TOPOLOGY_LINE_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST,
                     .colorFormat = colorFormat,
                     .depthFormat = depthFormat,
                     // Tested against the surface, but not written: edges and markers never hide each other.
                     .depthWrite = false,
                     .depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL,
                     .samples = samples,
                     .pushConstantSize = sizeof(shader::OverlayParams),
                 });
}

void OverlayPass::record(VkCommandBuffer cmd, shader::OverlayParams params, std::uint32_t width,
                         std::uint32_t height) const {
    if (count_ == 0) return;
    VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {width, height}};
    params.morphed = morphed_;
    params.elements = elementsAddress_;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
    if (!native_) {
        VkDescriptorSet set = texelSet_.set();
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.layout(), 0, 1, &set, 0, nullptr);
    }
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(params), &params);
    if (native_) {
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &morphedBuffer_, &offset);
        vkCmdBindIndexBuffer(cmd, elements_, 0, VK_INDEX_TYPE_UINT32);
        if (indirect_.commands)
            vkCmdDrawIndexedIndirect(cmd, indirect_.commands->handle(), indirect_.linesOffset, 1, 0);
        else
            vkCmdDrawIndexed(cmd, perElement_ * count_, 1, 0, 0, 0);
    } else if (indirect_.commands) {
        vkCmdDrawIndirect(cmd, indirect_.commands->handle(), indirect_.quadsOffset, 1, 0);
    } else {
        vkCmdDraw(cmd, 6 * count_, 1, 0, 0);
    }
}

} // namespace vkmorph
